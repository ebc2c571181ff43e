"""Tiny models on tiny generated data: they must learn, round-trip and stay well-formed."""
import io
import itertools
import json
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import robot_nlu
from robot_nlu import cli
from robot_nlu.data.domain import load_domain
from robot_nlu.nlu.bundle import FILES, FORMAT, BundleError
from robot_nlu.nlu.decoding import iob_transitions, viterbi, viterbi_one_run_per_slot
from robot_nlu.nlu.networks import slots_from_tags
from robot_nlu.nlu.stages import LocalStages, phrases_request
from robot_nlu.nlu.utterance import Utterance
from robot_nlu.paths import data_dir
from robot_nlu.training.heldout import default_sets


def test_tiny_model_learns_well_above_chance(tiny):
    _, metrics, _ = tiny
    test = metrics.sets["test_iid"]
    assert test.action_accuracy > 0.6      # chance is 1/11
    assert test.slot_f1 > 0.5
    assert test.split_accuracy > 0.5


def test_bundle_round_trips(tiny, tmp_path):
    folder, _, parser = tiny
    text = "go to the kitchen and bring me a coke"
    again = robot_nlu.open(folder)
    assert [c.to_json() for c in again.parse(text)] == [c.to_json() for c in parser.parse(text)]
    card = (folder / "METRICS.md").read_text()
    assert "instruction EM" in card and "Trained by: `test`" in card
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["format"] == FORMAT and "torch" in manifest["versions"]
    # What training writes is what the loader accepts: no pickle, nothing unlisted.
    # (a recurrent bundle: the files of every bundle, none of the minilm family's own)
    assert sorted(p.name for p in folder.iterdir()) == sorted(FILES + ("manifest.json",))


def tagged(parser, words, action) -> Utterance:
    """One phrase read as the command ``action``: slots filled and references resolved."""
    utt = Utterance.of(" ".join(words), words, [(0, len(words))])
    utt.spans[0].action = action
    return parser.run(utt, "fill_slots", "resolve")


def phrase_scores(parser, phrases):
    """Raw detector scores of ``phrases`` asked as one instruction, as an older Classify request."""
    return LocalStages({"gpsr": parser}, "gpsr").classify(*phrases_request(phrases))[1]


def test_approach_one_drops_slots_the_action_may_not_carry(tiny):
    _, _, parser = tiny
    phrase = "grasp the cup from the kitchen table".split()
    as_grasp = tagged(parser, phrase, "grasp").spans[0].slots
    as_motion, mentions = tagged(parser, phrase, "motion").spans[0].slots, tagged(parser, phrase, "motion").spans[0].mentions
    assert all(s.name in ("object", "source") for s in as_grasp)
    assert "object" not in {s.name for s in as_motion}
    assert {s.name for s in as_grasp} - {s.name for s in as_motion} <= {s.name for s in mentions} | {"source"}


def test_a_command_never_carries_the_same_slot_twice(tiny):
    # The tiny model is weak, so its plain decoding often proposes a slot twice; the parser's
    # decoding may not.
    _, _, parser = tiny
    phrases = [ph for text in ["bring the cup the plate the fork to the kitchen the bedroom",
                               "find mary john and anna in the kitchen in the office",
                               "put the apple on the table on the shelf on the bed"] * 3
               for ph in [text.split()]]
    plain = parser.networks.taggers["*"].decode(parser.featurizer.features(phrases))
    for commands in ([tagged(parser, ph, a).commands[0] for ph in phrases]
                     for a in parser.domain.actions):
        for c in commands:
            names = [s.name for s in c.slots]
            assert len(names) == len(set(names)), c
    begins = [[t for t in path if parser.networks.taggers["*"].tags[t].startswith("B-")] for path in plain]
    assert any(len(b) != len(set(b)) for b in begins)  # the test would be idle otherwise


def test_clearly_out_of_domain_phrases_are_rejected(tiny):
    _, _, parser = tiny
    # (A question about the world, unlike one about the house, needs more than a tiny model.)
    commands = parser.parse("turn off the lights")
    assert [c.action for c in commands] == ["other"] and commands[0].slots == []


def test_a_phrase_of_words_the_model_never_saw_is_out_of_domain(tiny):
    _, _, parser = tiny
    for text in ["\u00e9\u00e8\u00ea \u4f60\u597d", "zxqv blorp quux"]:
        toks = parser.tokens(text)
        assert not any(parser.featurizer.knows(w) for w in toks)
        for method in ("svm", "class"):
            assert parser.rejector.reject(phrase_scores(parser, [toks]), method).tolist() == [True]


@pytest.mark.golden
@pytest.mark.parametrize("method", ["svm", "class"])
def test_shipped_model_rejects_out_of_domain_and_keeps_commands(method):
    from robot_nlu.paths import models_dir
    parser = robot_nlu.open(models_dir() / "gpsr")
    # the last two: no word the model knows, no evidence for any action
    other = [p.split() for p in ["what is the capital of france", "turn on the lights", "sing a song for me",
                                 "i am hungry", "wash the dishes", "éèê 你好", "zxqv blorp"]]
    inside = [p.split() for p in ["go to the kitchen", "bring me a coke", "follow me", "find the milk"]]
    rejected = parser.rejector.reject(phrase_scores(parser, other + inside), method)
    assert rejected.tolist() == [True] * len(other) + [False] * len(inside)


def test_bad_input_is_a_clear_error_not_a_crash(tiny):
    _, _, parser = tiny
    for bad, message in [("", "empty"), ("  \t ", "empty"), ("!!!", "empty"), ("x" * 5000, "too long"),
                         (" ".join(["go"] * 400), "too long"), (None, "must be text")]:
        with pytest.raises(ValueError, match=message):
            parser.parse(bad)
    # Other scripts: parsed (each word a token), not a crash.
    commands = parser.parse("日本語のテキスト")
    assert commands and " ".join(c.phrase for c in commands).split() == parser.tokens("日本語のテキスト")


def test_parse_cli_keeps_one_line_per_input_line(tiny, tmp_path, monkeypatch, capsys):
    folder, _, _ = tiny
    src = tmp_path / "in.txt"
    src.write_text("go to the kitchen\n\nfind the milk and bring it to me\n\x00\x01\n")
    assert cli.main(["parse", "--model", str(folder), "--input", str(src)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 4
    rows = [json.loads(line) for line in lines]
    assert rows[1]["commands"] == [] and "empty" in rows[1]["error"]
    assert rows[0]["text"] == "go to the kitchen" and rows[0]["commands"]
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"go to the kitchen\n")))
    assert cli.main(["parse", "--model", str(folder), "--format", "cfr"]) == 0
    from robot_nlu.speech.fbm3 import cfr
    assert capsys.readouterr().out == cfr(tiny[2].parse("go to the kitchen")) + "\n"


def test_evaluate_measures_generalisation_and_lists_every_failure(tiny, tmp_path, capsys):
    folder, _, _ = tiny
    failures = tmp_path / "failures.jsonl"
    scores = tmp_path / "scores.json"
    assert cli.main(["evaluate", "--model", str(folder), "--failures", str(failures), "--json", str(scores)]) == 0
    out = capsys.readouterr().out
    table = out.split("\n\n")[0]
    # Real commands and generated ones from templates the bundle never trained on, in one run.
    assert [line.split()[0] for line in table.splitlines()[1:]] == ["gpsr_dev", "huric_rockin1", "test_templates"]
    assert "false rejection" in out and "false acceptance" in out
    rows = [json.loads(line) for line in failures.read_text(encoding="utf-8").splitlines()]
    assert rows, "a tiny model fails somewhere"
    assert {r["set"] for r in rows} <= {"gpsr_dev", "huric_rockin1", "test_templates"}
    assert all(r["text"] and "gold_commands" in r and "predicted_commands" in r for r in rows)
    # A generated failure names the template each of its commands was said from, and the
    # report scores every held-out template: which phrasings the model does not carry over to.
    generated = [r for r in rows if r["set"] == "test_templates"]
    assert generated and all(len(r["templates"]) == len(r["gold_commands"]) for r in generated)
    per_template = out.split("command EM per held-out template")[1].split("== ")[0].splitlines()[1:]
    assert {r["templates"][0] for r in generated} <= {line.split()[0] for line in per_template}
    # Every command of the split is counted under its template, and every wrong one is in a
    # failing instruction.
    by_template = json.loads(scores.read_text())["test_templates"]["by_template"]
    sets, _ = default_sets(folder, load_domain("gpsr"))
    assert sum(t["commands"] for t in by_template.values()) == sum(len(i.commands) for i in sets["test_templates"])
    assert 0 < sum(t["commands"] - t["right"] for t in by_template.values()) <= sum(
        len(r["gold_commands"]) for r in generated)
    # Gold files carry no templates.
    assert cli.main(["evaluate", "--model", str(folder), "--gold", str(data_dir() / "gpsr_dev.jsonl"),
                     "--failures", str(failures)]) == 0
    assert "per held-out template" not in capsys.readouterr().out
    assert all("templates" not in json.loads(line) for line in failures.read_text(encoding="utf-8").splitlines())


def test_broken_bundles_are_refused_clearly(tiny, tmp_path):
    folder, _, _ = tiny
    with pytest.raises(BundleError, match="not a directory"):
        robot_nlu.open(tmp_path / "nothing")
    copy = tmp_path / "copy"
    shutil.copytree(folder, copy)
    (copy / "weights.npz").write_bytes((copy / "weights.npz").read_bytes()[:100])
    with pytest.raises(BundleError, match="weights.npz: corrupt or truncated"):
        robot_nlu.open(copy)
    (copy / "weights.npz").unlink()
    with pytest.raises(BundleError, match="weights.npz: missing"):
        robot_nlu.open(copy)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["format"] = 99
    (copy / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(BundleError, match="format 99"):
        robot_nlu.open(copy)


def test_constrained_decoding_never_outputs_invalid_iob():
    tags = ["O", "B-object", "I-object", "B-person", "I-person"]
    trans, start = iob_transitions(tags)
    rng = np.random.default_rng(0)
    em = rng.normal(size=(200, 9, len(tags))).astype(np.float32) * 5
    lengths = rng.integers(1, 10, 200)
    for path, n in zip(viterbi(em, lengths, trans, start, np.zeros(len(tags), np.float32)), lengths.tolist()):
        assert len(path) == n
        names = [tags[i] for i in path]
        for prev, cur in zip(["O"] + names, names):
            if cur.startswith("I-"):
                assert prev[2:] == cur[2:]


def test_no_slot_is_decoded_twice_and_the_path_is_the_best_such_path():
    # "fetch the newspaper for me": a plain decoder may give theme twice ("the newspaper",
    # "for"); the constrained one finds the best path with at most one run per slot name,
    # checked against every path of a short sequence.
    tags = ["O", "B-theme", "I-theme", "B-goal", "I-goal"]
    trans, start = iob_transitions(tags)
    end = np.zeros(len(tags), np.float32)
    rng = np.random.default_rng(1)

    def score(path, em):
        return em[0, path[0]] + start[path[0]] + sum(trans[a, b] + em[i + 1, b]
                                                      for i, (a, b) in enumerate(zip(path, path[1:])))
    for _ in range(40):
        em = rng.normal(size=(5, len(tags))).astype(np.float32) * 3
        path = viterbi_one_run_per_slot(em, trans, start, end, tags)
        begins = [tags[t] for t in path if tags[t].startswith("B-")]
        assert len(begins) == len(set(begins))
        allowed = [p for p in itertools.product(range(len(tags)), repeat=5)
                   if score(p, em) > -1e3 and len([t for t in p if tags[t].startswith("B-")])
                   == len({tags[t] for t in p if tags[t].startswith("B-")})]
        assert score(path, em) == pytest.approx(max(score(p, em) for p in allowed), abs=1e-3)


def test_slots_from_tags_reads_runs():
    toks = "deliver a coke to peter at the living room".split()
    tags = ["O", "O", "B-object", "O", "B-person", "O", "O", "B-destination", "I-destination"]
    assert [(s.name, s.value) for s in slots_from_tags(toks, tags)] == [
        ("object", "coke"), ("person", "peter"), ("destination", "living room")]


def test_a_bundle_trained_on_every_template_is_scored_on_the_real_sets(tmp_path, capsys):
    from robot_nlu.paths import config_dir
    out = tmp_path / "every_template"
    assert cli.main(["train", "--config", str(config_dir() / "train" / "tiny.yaml"), "--domain", "gpsr",
                     "--heldout-templates", "0", "--epochs", "1", "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "test_iid" in printed and "test_templates" not in printed
    assert "test_templates" not in json.loads((out / "metrics.json").read_text())["sets"]
    assert "Held-out templates: none; this bundle learns every template" in (out / "METRICS.md").read_text()
    # evaluate's default sets: the real ones only, no generated split to draw again
    assert cli.main(["evaluate", "--model", str(out)]) == 0
    table = capsys.readouterr().out.split("\n\n")[0]
    assert [line.split()[0] for line in table.splitlines()[1:]] == ["gpsr_dev", "huric_rockin1"]


def test_one_command_trains_a_bundle_for_a_teams_arena(tmp_path, capsys):
    # A CompetitionTemplate checkout as published (objects in objects/test.md and gpsr.md).
    from robot_nlu.paths import config_dir
    arena = Path(__file__).parent / "data" / "competition_template"
    out = tmp_path / "arena_model"
    assert cli.main(["train", "--config", str(config_dir() / "train" / "tiny.yaml"), "--domain", "gpsr",
                     "--arena", str(arena), "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "test_vocab" in printed and "instr EM" in printed
    assert "gpsr_dev" in printed and "huric_rockin1" in printed  # the dev scores
    manifest = json.loads((out / "manifest.json").read_text())
    assert "--arena" in manifest["command"]
    config = json.loads((out / "config.json").read_text())
    assert config["train_config"]["arena"] == str(arena)


def test_approach_two_taggers_get_the_shared_taggers_update_budget():
    from robot_nlu.paths import config_dir
    from robot_nlu.training.config import DataConfig, TrainConfig
    from robot_nlu.training.trainer import Trainer
    cfg = TrainConfig.load(config_dir() / "train" / "tiny.yaml", domain="gpsr")
    cfg.data = DataConfig(train=200, dev=40, test=20, noise=0.0)
    cfg.training = replace(cfg.training, epochs=1, patience=1, threads=1)
    trainer = Trainer(cfg, progress=False)
    taggers, curves = trainer.train_taggers(2, False, {"hidden": 8, "char_dim": 0})
    # Each action has about a tenth of the phrases, so a tenth of an epoch's updates per epoch:
    # one epoch of the shared tagger is several of a per-action one (at most ten).
    epochs_run = [len(c) for c in curves.values()]
    assert set(taggers) <= set(trainer.domain.labels) and len(taggers) > 5
    assert max(epochs_run) > 1 and max(epochs_run) <= 10


def test_bench_draws_trains_once_per_seed_and_reports_the_spread(tmp_path, capsys):
    # Each seed holds out other templates, so the held-out-template score is read as a spread;
    # a config that learns every template is drawn with the usual share.
    config = tmp_path / "draws.yaml"
    config.write_text("seed: 1\narchitecture: joint\n"
                      "data: {train: 300, dev: 60, test: 60, noise: 0.0, heldout_templates: 0}\n"
                      "embeddings: {kind: onehot, cap: 0}\n"
                      "models:\n  encoder: {hidden: 16, word_dim: 16, char_filters: 8, layers: 1}\n"
                      "training: {epochs: 1, batch_size: 32, min_count: 1, threads: 1}\n")
    keep, out = tmp_path / "bundles", tmp_path / "draws.json"
    assert cli.main(["bench", "draws", "--config", str(config), "--seeds", "1", "2",
                     "--keep", str(keep), "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    runs = result["runs"]
    assert set(runs) == {"1", "2"} and runs["1"]["held_out"] != runs["2"]["held_out"]
    spread = result["instruction_exact_match"]["test_templates"]
    scores = [runs[s]["sets"]["test_templates"]["instruction_exact_match"] for s in ("1", "2")]
    assert spread["min"] == min(scores) and spread["max"] == max(scores)
    assert abs(spread["mean"] - sum(scores) / 2) < 1e-3
    assert "huric_rockin1" in result["instruction_exact_match"]   # the real dev sets, every run
    assert (keep / "seed2" / "manifest.json").exists()
    manifest = json.loads((keep / "seed2" / "manifest.json").read_text())
    assert manifest["seed"] == 2
    assert manifest["command"].endswith(f"--seed 2 --heldout-templates 0.12 --out {keep / 'seed2'}")
    assert runs["2"]["heldout_share"] == 0.12
