"""Parsing runs the trained networks in numpy or ONNX Runtime, not in torch: both give torch's
outputs, for every encoder variant of the paper, on batches of phrases of unequal length; several
joint networks of one bundle answer as one."""
import json
import shutil

import numpy as np
import pytest
import torch

import robot_nlu
from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import read_jsonl
from robot_nlu.evaluation.harness import evaluate_parser
from robot_nlu.nlu.bundle import MANIFEST, BundleError, sha256
from robot_nlu.nlu import onnx_recurrent
from robot_nlu.nlu.decoding import best_paths, span_paths
from robot_nlu.nlu.embeddings import Vocabulary, char_vocabulary
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.inference import (InferenceDetector, InferenceEncoder, InferenceEnsemble, InferenceTagger,
                                     joint_from_module, mean_probabilities, network_state)
from robot_nlu.nlu.models import ActionDetector, Batch, Encoder, EncoderConfig, JointModel, Tagger, frozen_table
from robot_nlu.nlu.networks import SPLIT_TAGS, JointNetworks
from robot_nlu.nlu.stages import LocalStages, parse_through, phrases_request
from robot_nlu.paths import config_dir, data_dir
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.examples import make_splits
from robot_nlu.training.train import train

WORDS = "go to the kitchen find a coke and bring it to mary <referred-later>".split()
PHRASES = [["go", "to", "the", "kitchen"], ["find", "a", "zzyzx"], ["bring", "it", "to", "mary", "now", "please"], ["go"]]
VARIANTS = {
    "DBLSTM (the default)": dict(cell="lstm", layers=2, bidirectional=True),
    "LSTM": dict(cell="lstm", layers=1, bidirectional=False),
    "BGRU": dict(cell="gru", layers=1, bidirectional=True),
    "DRNN": dict(cell="rnn", layers=2, bidirectional=False),
}
BACKENDS = ["numpy"] + (["onnx"] if onnx_recurrent.available() else [])


def _parts(variant, seed=0):
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    pretrained = Vocabulary(["<pad>"] + WORDS[:8])
    vectors = np.vstack([np.zeros((1, 6)), rng.normal(size=(8, 6))]).astype(np.float32)
    feat = Featurizer(Vocabulary.build(WORDS), pretrained, char_vocabulary())
    cfg = EncoderConfig(hidden=12, word_dim=5, char_dim=4, char_filters=7, **VARIANTS[variant])

    def encoder():
        return Encoder(cfg, len(feat.words), len(feat.chars), frozen_table(vectors))
    return feat, vectors, encoder


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("variant", list(VARIANTS))
def test_detector_scores_and_tag_emissions_equal_torchs(variant, backend):
    feat, vectors, encoder = _parts(variant)
    detector = ActionDetector(encoder(), 5).eval()
    tagger = Tagger(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"]).eval()
    for m in (detector, tagger):  # trained weights are not near zero
        for p in m.parameters():
            if p.requires_grad:
                p.data.normal_(0, 0.5)
    batch, f = Batch.of(feat, PHRASES), feat.features(PHRASES)

    def fast(module):
        state = network_state(module)
        return InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend=backend), state
    with torch.inference_mode():
        want_scores, want_em = detector(batch).numpy(), tagger.emissions(batch).numpy()
    got_scores = InferenceDetector(*fast(detector))(f)
    fast_tagger = InferenceTagger(*fast(tagger), tagger.tags)
    got_em = fast_tagger.emissions(f)
    np.testing.assert_allclose(got_scores, want_scores, rtol=1e-5, atol=1e-5)
    valid = f.lengths[:, None] > np.arange(f.words.shape[1])[None, :]
    np.testing.assert_allclose(got_em[valid], want_em[valid], rtol=1e-5, atol=1e-5)
    assert fast_tagger.decode(f, one_run_per_slot=True) == tagger.decode(batch, one_run_per_slot=True)
    # The second call reads known words' inputs from the encoder's rows: the same outputs.
    np.testing.assert_allclose(fast_tagger.emissions(f), got_em, rtol=0, atol=0)


def test_a_crf_taggers_paths_equal_torchs():
    feat, vectors, encoder = _parts("DBLSTM (the default)", seed=3)
    tagger = Tagger(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"], crf=True).eval()
    for p in tagger.parameters():
        if p.requires_grad:
            p.data.normal_(0, 0.5)
    state = network_state(tagger)
    fast = InferenceTagger(InferenceEncoder(tagger.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy"),
                           state, tagger.tags, crf=True)
    assert fast.decode(feat.features(PHRASES), True) == tagger.decode(Batch.of(feat, PHRASES), True)


def test_unknown_words_are_not_kept_so_random_text_does_not_grow_the_server():
    feat, vectors, encoder = _parts("LSTM")
    module = Tagger(encoder(), ["O", "B-x", "I-x"]).eval()
    state = network_state(module)
    fast = InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy")
    fast.outputs(feat.features([["go", "to", "the", "kitchen"]]))
    kept = len(fast._rows)
    for i in range(50):
        fast.outputs(feat.features([[f"qx{i}", f"zv{i}"]]))
    assert len(fast._rows) == kept


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_joint_networks_heads_equal_torchs(backend):
    feat, vectors, encoder = _parts("DBLSTM (the default)", seed=5)
    model = JointModel(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"], 4, SPLIT_TAGS).eval()
    for p in model.parameters():
        if p.requires_grad:
            p.data.normal_(0, 0.5)
    words = "go to the kitchen and find a zzyzx".split()
    spans = [(0, 4), (5, 8), (2, 3)]
    with torch.inference_mode():
        out = model(Batch.of(feat, [words]))
        boundary, slots, actions = model.heads(out, [(0, a, b) for a, b in spans])
    fast = joint_from_module(model, vectors, feat.unknown_word, backend=backend)
    states = fast.encode(feat.features([words]))[0]
    np.testing.assert_allclose(states, out[0].numpy(), rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(fast.action_scores(states, spans), actions.numpy(), rtol=1e-5, atol=1e-5)
    assert fast.slot_tags_of(states, spans) == [
        best_paths(torch.log_softmax(slots, -1).numpy()[:, a:b], [b - a], *fast.slot_path, fast.slot_tags, True)[0]
        for a, b in spans]


def test_a_joint_bundle_parses_through_the_same_stages(tiny_joint):
    folder, metrics, parser = tiny_joint
    assert isinstance(parser.networks, JointNetworks) and metrics.sets["test_iid"].action_accuracy > 0.5
    text = "go to the kitchen and find the milk then bring it to me"
    again = robot_nlu.open(folder)
    assert [c.to_json() for c in again.parse(text)] == [c.to_json() for c in parser.parse(text)]
    # The executive's stages, one after the other, give what parse gives.
    stages = LocalStages({"gpsr": parser}, "gpsr")
    assert parse_through(stages, text) == parser.parse(text)
    # Another request in between changes nothing: the answer is the request's.
    _, offsets = stages.split(text)
    scores = stages.classify(text, offsets)[1]
    parser.parse("bring me the coke from the kitchen and go to the bedroom")
    np.testing.assert_array_equal(stages.classify(text, offsets)[1], scores)
    # The older request of phrases alone: read as the instruction their words make.
    alone = stages.classify(*phrases_request([["go", "to", "the", "bedroom"]]))[1]
    np.testing.assert_array_equal(alone, stages.classify("go to the bedroom", [(0, 4)])[1])
    np.testing.assert_array_equal(alone, LocalStages({"gpsr": again}, "gpsr").classify("go to the bedroom", [(0, 4)])[1])


def test_kept_rows_are_copies_and_their_number_is_bounded(monkeypatch):
    from robot_nlu.nlu import inference
    monkeypatch.setattr(inference, "MAX_KEPT_ROWS", 3)
    feat, vectors, encoder = _parts("LSTM")
    module = Tagger(encoder(), ["O", "B-x", "I-x"]).eval()
    state = network_state(module)
    fast = InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy")
    fast.outputs(feat.features([["go", "to", "the", "kitchen", "find", "a"]]))
    assert len(fast._rows) == 3 and all(row.base is None for row in fast._rows.values())


@pytest.mark.parametrize("name", ["gpsr", "fbm3"])
def test_the_shipped_defaults_parse_without_torch_or_transformers(name):
    """Nothing of training is imported to parse, and the recurrent layers run in ONNX Runtime."""
    pytest.importorskip("onnxruntime")
    pytest.importorskip("tokenizers")
    import subprocess
    import sys
    code = ("import sys, robot_nlu; p = robot_nlu.open(sys.argv[1]); "
            "print(p.backend, len(p.parse('go to the kitchen and find the milk')), "
            "sorted(m for m in ('torch', 'transformers') if m in sys.modules))")
    from robot_nlu.paths import models_dir
    out = subprocess.run([sys.executable, "-c", code, str(models_dir() / name)], capture_output=True, text=True,
                         timeout=120, check=True).stdout.split()
    assert out == ["onnx", "2", "[]"]


def test_an_ensemble_of_one_network_twice_answers_as_that_network(tiny_joint):
    _, _, parser = tiny_joint
    one = parser.networks.joint
    twice = InferenceEnsemble([one, one])
    words = "go to the kitchen and find the milk then bring it to me".split()
    f = parser.featurizer.features([words])
    states, both = one.encode(f)[0], twice.encode(f)[0]
    spans = [(0, 4), (5, 8), (9, 13)]
    assert both.shape == (2,) + states.shape
    assert twice.boundaries(both, len(words)) == one.boundaries(states, len(words))
    np.testing.assert_allclose(twice.action_scores(both, spans), one.action_scores(states, spans), rtol=1e-6)
    assert twice.slot_tags_of(both, spans) == one.slot_tags_of(states, spans)


def test_the_ensemble_averages_probabilities_so_one_sure_member_is_not_vetoed():
    # Two members: one sure of tag 0, the other leaning to tag 1 but not ruling 0 out.
    sure, leaning = np.log([[0.98, 0.01, 0.01]]), np.log([[0.30, 0.60, 0.10]])
    mean = np.exp(mean_probabilities([sure, leaning]))
    np.testing.assert_allclose(mean, [[0.64, 0.305, 0.055]], rtol=1e-6)
    assert mean.argmax() == 0
    with pytest.raises(ValueError, match="at least two"):
        InferenceEnsemble([None])


@pytest.fixture(scope="module")
def three(tmp_path_factory):
    """A tiny joint bundle of three networks: its folder, config, metrics and parser."""
    cfg = TrainConfig.load(config_dir() / "train" / "tiny-joint.yaml", domain="gpsr")
    cfg.data.train, cfg.training.threads, cfg.training.epochs, cfg.training.members = 300, 1, 2, 3
    folder = tmp_path_factory.mktemp("three") / "gpsr"
    metrics = train(cfg, folder, progress=False, command="test")
    return folder, cfg, metrics, robot_nlu.open(folder)


def test_a_bundle_of_three_networks_saves_loads_and_scores_as_trained(three):
    folder, cfg, metrics, again = three
    assert isinstance(again.networks.joint, InferenceEnsemble) and len(again.networks.joint.members) == 3
    assert json.loads((folder / "config.json").read_text())["members"] == 3
    assert sorted(json.loads((folder / "curves.json").read_text())) == ["joint", "joint.1", "joint.2"]
    assert "3 networks trained from seeds 3, 1003, 2003" in (folder / "METRICS.md").read_text()
    # Read back (float16 weights), it scores as the networks did when trained.
    splits = make_splits(cfg, load_domain("gpsr"), load_arena("default"))
    for name in ("test_real", "test_iid"):
        trained, read = metrics.sets[name], evaluate_parser(again, splits[name])
        assert abs(read.instruction_exact_match - trained.instruction_exact_match) <= 0.02
        assert abs(read.action_accuracy - trained.action_accuracy) <= 0.02


def test_the_three_networks_differ_and_the_parser_reads_their_average(three):
    _, _, _, parser = three
    ensemble = parser.networks.joint
    first, second, _ = ensemble.members
    assert not np.array_equal(first.state["action.weight"], second.state["action.weight"])
    differs = 0
    for ins in read_jsonl(data_dir() / "gpsr_dev.jsonl") + read_jsonl(data_dir() / "fbm3_huric_rockin1.jsonl"):
        words = parser.tokens(ins.text)
        out = ensemble.encode(parser.featurizer.features([words]))[0]
        spans = [(0, len(words))]
        np.testing.assert_allclose(ensemble.action_scores(out, spans),
                                   np.mean([m.action_scores(o, spans) for m, o in zip(ensemble.members, out)], 0),
                                   rtol=1e-6)
        average = mean_probabilities([m.slot_logprobs(o) for m, o in zip(ensemble.members, out)])
        assert ensemble.slot_tags_of(out, spans) == span_paths(average, spans, ensemble.slot_path, ensemble.slot_tags)
        differs += ensemble.slot_tags_of(out, spans) != first.slot_tags_of(out[0], spans)
        differs += ensemble.boundaries(out, len(words)) != first.boundaries(out[0], len(words))
    # Not the first member's answer under another name.
    assert differs


@pytest.mark.parametrize("members, says", [(5, "the weights hold no joint.1 network"),
                                           (0, "members 0 is not a whole number from 1 to 9"),
                                           ("3", "members '3' is not a whole number")])
def test_a_bundle_whose_config_claims_other_members_is_refused(tiny_joint, tmp_path, members, says):
    _claim(tiny_joint[0], tmp_path, members, says)


def test_a_bundle_of_three_whose_config_claims_one_is_refused(three, tmp_path):
    # Two networks' weights would go unused under a rejector calibrated on all three.
    _claim(three[0], tmp_path, 1, "members 1, but the weights hold 3 joint networks")


def _claim(bundle, tmp_path, members, says):
    folder = tmp_path / "b"
    shutil.copytree(bundle, folder)
    config = json.loads((folder / "config.json").read_text())
    (folder / "config.json").write_text(json.dumps({**config, "members": members}))
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"]["config.json"] = sha256(folder / "config.json")
    (folder / MANIFEST).write_text(json.dumps(manifest))
    with pytest.raises(BundleError, match=says):
        robot_nlu.open(folder)


def test_a_family_of_one_set_of_networks_is_not_trained_as_several(tmp_path):
    cfg = TrainConfig.load(config_dir() / "train" / "tiny.yaml", domain="gpsr")
    cfg.training.members = 2
    with pytest.raises(ValueError, match="family separate: training.members 2: this family trains one set"):
        train(cfg, tmp_path / "b", progress=False, command="test")
    assert not (tmp_path / "b").exists()
