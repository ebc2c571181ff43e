"""Training's records: the config as typed sections, examples cut from instructions, the
networks' losses, and what a bundle stores of what training measured."""
import json
from dataclasses import asdict, fields, replace

import pytest
import torch

from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.nlu.embeddings import Vocabulary, char_vocabulary
from robot_nlu.nlu.encoder_config import TransformerConfig
from robot_nlu.nlu.family import family_of
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.models import ActionDetector, Batch, Encoder, EncoderConfig, Tagger
from robot_nlu.nlu.networks import REFERRED_LATER, detector_phrases
from robot_nlu.paths import config_dir, models_dir
from robot_nlu.training.config import SETTINGS, DataConfig, EmbeddingsConfig, TrainConfig, TrainingConfig
from robot_nlu.training.examples import PhraseExample, SplitExample, phrase_examples, split_examples
from robot_nlu.training.card import render_card
from robot_nlu.training.scores import TrainMetrics
from robot_nlu.training.train import STORED_FAILURES
from robot_nlu.training.trainer import network_epochs

# "go to the kitchen and find the milk there": two commands, and "kitchen" named again by "there".
GO_AND_FIND = Instruction(
    "go to the kitchen and find the milk", id="x",
    commands=[Command("motion", [Slot("destination", "kitchen")]), Command("find", [Slot("object", "milk")])],
    tokens="go to the kitchen and find the milk".split(),
    tags=["O", "O", "O", "B-destination", "O", "O", "O", "B-object"],
    spans=[(0, 4), (5, 8)])


def test_a_training_config_reads_into_typed_sections():
    cfg = TrainConfig.load(config_dir() / "train" / "tiny.yaml")
    assert cfg.data == DataConfig(train=1000, dev=120, test=120, noise=0.0, real=["huric"], real_repeat=1)
    assert cfg.embeddings == EmbeddingsConfig(kind="onehot", cap=0)
    assert cfg.models["tagger"] == EncoderConfig(hidden=32, word_dim=32, char_filters=16)
    assert cfg.training == TrainingConfig(epochs=4, batch_size=32, lr=0.005, patience=2, word_dropout=0.05,
                                          min_count=1, threads=2)


def test_settings_a_config_leaves_out_keep_their_defaults(tmp_path):
    path = tmp_path / "train.yaml"
    path.write_text("models:\n  detector: {hidden: 64}\ntraining: {epochs: 2}\n")
    cfg = TrainConfig.load(path)
    assert cfg.models["detector"] == EncoderConfig(hidden=64)
    assert cfg.models["tagger"] == TrainConfig().models["tagger"]
    assert cfg.training == TrainingConfig(epochs=2) and cfg.data == DataConfig()


def test_the_plain_dict_a_bundle_stores_reads_back_into_the_same_config():
    cfg = TrainConfig.load(config_dir() / "train" / "gpsr-separate.yaml")
    stored = json.loads(json.dumps(asdict(cfg)))
    assert stored["training"]["epochs"] == cfg.training.epochs and stored["models"]["tagger"]["layers"] == 2
    assert TrainConfig.from_dict(stored) == cfg


def test_every_config_field_has_a_check_and_every_check_a_field():
    assert set(SETTINGS) == {f.name for f in fields(TrainConfig)}
    for section, record in (("data", DataConfig), ("embeddings", EmbeddingsConfig), ("training", TrainingConfig),
                            ("transformer", TransformerConfig)):
        assert set(SETTINGS[section]) == {f.name for f in fields(record)}
    for rules in SETTINGS["models"].values():
        assert set(rules) == {f.name for f in fields(EncoderConfig)}


def test_each_network_may_have_its_own_epochs():
    tcfg = TrainingConfig(epochs=6, network_epochs={"splitter": 10, "tagger": 5})
    assert [network_epochs(tcfg, n) for n in ("splitter", "detector", "tagger[*]", "tagger[take]")] == [10, 6, 5, 5]


def test_phrase_examples_are_one_per_command():
    domain = load_domain("gpsr")
    tag_index = {t: i for i, t in enumerate(domain.iob_tags())}
    go, find = phrase_examples([GO_AND_FIND], domain, tag_index)
    assert go == PhraseExample(["go", "to", "the", "kitchen"], domain.labels.index("motion"),
                               [0, 0, 0, tag_index["B-destination"]], ["go", "to", "the", "kitchen"])
    assert find.tokens == ["find", "the", "milk"] and find.tags[-1] == tag_index["B-object"]


def test_the_detector_reads_whether_a_later_phrase_points_back():
    # "i need my watch" is a request alone and context before "bring it to me": the detector
    # sees a marker where a later phrase of the instruction points back.
    assert detector_phrases([["i", "need", "my", "watch"], ["bring", "it", "to", "me"]]) == [
        ["i", "need", "my", "watch", REFERRED_LATER], ["bring", "it", "to", "me"]]
    assert detector_phrases([["i", "need", "my", "watch"]]) == [["i", "need", "my", "watch"]]
    assert detector_phrases([["take", "that", "cup"], ["go", "there"], ["wait"]]) == [
        ["take", "that", "cup", REFERRED_LATER], ["go", "there"], ["wait"]]


def test_split_examples_tag_where_each_phrase_begins():
    (example,) = split_examples([GO_AND_FIND])
    assert example == SplitExample(GO_AND_FIND.tokens, [1, 2, 2, 2, 0, 1, 2, 2])


def _featurizer():
    words = Vocabulary.build(GO_AND_FIND.tokens)
    return Featurizer(words, Vocabulary(["<none>"]), char_vocabulary())


def _encoder(feat):
    return Encoder(EncoderConfig(hidden=8, word_dim=8, char_dim=0), len(feat.words), len(feat.chars), None)


def test_detector_and_tagger_each_score_a_batch_against_its_gold():
    torch.manual_seed(0)
    feat = _featurizer()
    batch = Batch.of(feat, [["go", "to", "the", "kitchen"], ["find", "the", "milk"]])
    detector = ActionDetector(_encoder(feat), 3).eval()  # no dropout: the same scores twice
    labels = torch.tensor([0, 2])
    assert torch.allclose(detector.loss(batch, labels), torch.nn.functional.cross_entropy(detector(batch), labels))
    tagger = Tagger(_encoder(feat), ["O", "B-x", "I-x"])
    loss = tagger.loss(batch, torch.tensor([[0, 0, 0, 1], [0, 1, 2, 0]]))
    assert loss.dim() == 0 and loss.item() > 0
    loss.backward()  # a loss fit can train on
    assert tagger.out.weight.grad is not None


def test_a_bundle_stores_what_training_measured(tiny):
    folder, metrics, _ = tiny
    stored = json.loads((folder / "metrics.json").read_text())
    assert stored == json.loads(json.dumps(metrics.to_json(failures=STORED_FAILURES)))
    assert set(stored["sets"]) >= {"test_iid", "test_vocab", "test_templates", "test_real"}
    # Real commands: most in training, some held out and scored, and the card says how many.
    assert stored["sizes"]["real_train"] + stored["sizes"]["test_real"] == 420
    assert stored["sizes"]["test_real"] == 63
    assert stored["sizes"]["dev_said"] == 63  # the part of dev people said: the held-out real commands
    card = (folder / "METRICS.md").read_text()
    assert f"Real commands in training: {stored['sizes']['real_train']} distinct from huric" in card
    assert "Held-out templates: 12 % of the plain templates of each action" in card
    assert "false rejection" in card
    assert stored["rejection"][metrics.rejection_method]["accuracy"] == metrics.rejection[metrics.rejection_method].accuracy
    config = json.loads((folder / "config.json").read_text())
    assert TrainConfig.from_dict(config["train_config"]).training.threads == 1


def test_speed_measured_on_a_bundle_joins_its_card_and_the_bundle_stays_intact(tiny, tmp_path):
    import shutil

    from robot_nlu.nlu.bundle import check_bundle, write_card_section
    folder = tmp_path / "b"
    shutil.copytree(tiny[0], folder)
    write_card_section(folder, "Speed and size", "p50 1 ms")
    write_card_section(folder, "Speed and size", "p50 2 ms")  # measured again: replaced, not added
    card = (folder / "METRICS.md").read_text()
    assert card.count("## Speed and size") == 1 and "p50 2 ms" in card and "## Config" in card
    check_bundle(folder)


@pytest.mark.parametrize("domain", ["gpsr", "fbm3"])
def test_a_shipped_bundles_train_config_reads_back_and_names_its_family(domain):
    # the default, the joint recurrent family
    default = json.loads((models_dir() / domain / "config.json").read_text())
    cfg = TrainConfig.from_dict(default["train_config"])
    assert cfg.domain == domain and cfg.family == family_of(default).name == "joint"
    assert {name: cfg.models[name] for name in default["models"]} == {
        name: EncoderConfig.from_dict(m) for name, m in default["models"].items()}


def test_a_minilm_bundles_train_config_reads_back_with_the_transformers_settings(tiny_minilm):
    # the transformer's settings in the encoder's place
    minilm = json.loads((tiny_minilm[0] / "config.json").read_text())
    cfg = TrainConfig.from_dict(minilm["train_config"])
    assert cfg.family == family_of(minilm).name == "minilm"
    assert TransformerConfig.from_dict(minilm["models"]["encoder"]) == cfg.transformer


@pytest.mark.parametrize("name", ["gpsr", "fbm3", "gpsr-separate", "fbm3-separate"])
def test_a_shipped_bundle_was_trained_from_its_config_file_as_it_is(name):
    # Its card's command retrains it: the settings it recorded are the file's.
    config = json.loads((models_dir() / name / "config.json").read_text())
    manifest = json.loads((models_dir() / name / "manifest.json").read_text())
    assert manifest["command"] == f"python -m robot_nlu train --config config/train/{name}.yaml --out models/{name}"
    assert TrainConfig.from_dict(config["train_config"]) == TrainConfig.load(config_dir() / "train" / f"{name}.yaml")


def test_a_card_says_where_the_templates_never_seen_are_measured():
    # A bundle trained on every template has no held-out-template set: its card names the
    # benchmark that trains the same config holding some out.
    cfg = TrainConfig.load(config_dir() / "train" / "fbm3.yaml")
    cfg.data = replace(cfg.data, heldout_templates=0.0)
    metrics = TrainMetrics(train_seconds=1.0, embeddings_load_seconds=0.0, sizes={}, rejection={}, sets={},
                           rejection_method="margin")
    card = render_card("fbm3", cfg, metrics, "python -m robot_nlu train --heldout-templates 0")
    assert "Held-out templates: none; this bundle learns every template" in card
    assert "bench draws --config" in card


def test_a_card_says_how_many_networks_are_averaged():
    cfg = TrainConfig.load(config_dir() / "train" / "fbm3.yaml")
    metrics = TrainMetrics(train_seconds=1.0, embeddings_load_seconds=0.0, sizes={}, rejection={}, sets={},
                           rejection_method="margin")
    assert "networks trained from seeds" not in render_card("fbm3", replace(cfg, training=replace(
        cfg.training, members=1)), metrics, "")
    card = render_card("fbm3", replace(cfg, training=replace(cfg.training, members=3)), metrics, "")
    assert "3 networks trained from seeds 1, 1001, 2001 on the same data, their outputs averaged" in card


def test_a_config_stored_before_the_joint_heads_reads_as_the_separate_family():
    # What a bundle's config held then: no family, no encoder, no transformer.
    config = json.loads((models_dir() / "gpsr-separate" / "config.json").read_text())
    for key in ("family", "transformer"):
        del config["train_config"][key]
    del config["train_config"]["models"]["encoder"]
    cfg = TrainConfig.from_dict(config["train_config"])
    assert cfg.family == "separate" and cfg.models["encoder"] == TrainConfig().models["encoder"]


def test_a_config_names_its_family_or_the_older_settings_that_meant_it(tmp_path):
    path = tmp_path / "c.yaml"
    for text, family in (("family: minilm\n", "minilm"), ("architecture: joint\nencoder: minilm\n", "minilm"),
                         ("architecture: joint\n", "joint"), ("{}\n", "separate")):
        path.write_text(text)
        assert TrainConfig.load(path).family == family
    for text, says in (("family: bert\n", "'family' must be an encoder family"),
                       ("architecture: separate\nencoder: minilm\n", "names no encoder family"),
                       ("family: joint\ncrf: true\n", "family joint: the joint heads have one slot head"),
                       ("family: separate\ntraining: {members: 3}\n",
                        "family separate: training.members 3: this family trains one set of networks"),
                       ("family: minilm\ntraining: {members: 2}\n", "family minilm: training.members 2")):
        path.write_text(text)
        with pytest.raises(ConfigError, match=says):
            TrainConfig.load(path)
