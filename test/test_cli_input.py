"""What users feed the command line: each bad input gets one clear error naming its file (and
line), never a traceback; `parse` writes one valid UTF-8 JSON line per input line, always."""
import io
import json
import os
import subprocess
import sys

import pytest

from robot_nlu import cli
from robot_nlu.data.arena import load_arena
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.evaluation.hostile import check_parse_output
from robot_nlu.experiments.hostile import STRICT_ENV, UTF8_ENV, bench_hostile
from robot_nlu.nlu.lines import parse_line
from robot_nlu.paths import config_dir, models_dir
from robot_nlu.training.config import TrainConfig

GPSR = str(models_dir() / "gpsr")
ARENA_REQUIRED_ONLY = ("names: [ann, bob]\nrooms: [kitchen]\nplacements: [table]\n"
                       "objects:\n  drinks: {singular: drink, items: [coke]}\n")


def _parse_file(tmp_path, capsys, data: bytes, *extra):
    src = tmp_path / "in.txt"
    src.write_bytes(data)
    assert cli.main(["parse", "--model", GPSR, "--input", str(src), *extra]) == 0
    return capsys.readouterr().out


def _error_of(capsys, argv) -> str:
    """The one stderr line of a command that must fail with exit code 2."""
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith("robot_nlu: error: ")
    return err.strip()


def test_a_bare_carriage_return_does_not_split_a_line(tmp_path, capsys):
    out = _parse_file(tmp_path, capsys, b"go to the kitchen\rfind the milk\nbring me a coke\r\n\r\n")
    rows = [json.loads(line) for line in out.split("\n")[:-1]]
    assert len(rows) == 3
    assert rows[0]["text"] == "go to the kitchen\rfind the milk" and rows[0]["commands"]
    assert rows[1]["text"] == "bring me a coke"  # the \r of \r\n is the line ending's
    assert rows[2]["text"] == "" and "empty" in rows[2]["error"]


def test_invalid_utf8_becomes_replacement_characters_and_parsing_goes_on(tmp_path, capsys):
    out = _parse_file(tmp_path, capsys, b"go to the \xff kitchen\n\xc3\x28\xed\xa0\x80\nfind the milk")
    rows = [json.loads(line) for line in out.splitlines()]
    assert [r["text"] for r in rows] == ["go to the \ufffd kitchen", "\ufffd(\ufffd\ufffd\ufffd", "find the milk"]
    assert rows[0]["commands"] and rows[2]["commands"]


def test_line_breaks_other_readers_see_are_escaped(tmp_path, capsys):
    # Python's splitlines (and JavaScript) end lines at U+2028, U+2029 and U+0085 too.
    out = _parse_file(tmp_path, capsys, "go to the kitchen\u2028find the milk\x85\u2029\x0b\x1c\n".encode())
    assert len(out.splitlines()) == 1
    assert json.loads(out)["text"] == "go to the kitchen\u2028find the milk\x85\u2029\x0b\x1c"


def test_cfr_output_keeps_one_line_per_input_line(tmp_path, capsys):
    out = _parse_file(tmp_path, capsys, b"go to the kitchen\n\n\xff\x00\ngo\rto the kitchen\n", "--format", "cfr")
    assert out.split("\n")[:-1] == ["motion(destination:\"kitchen\")", "", "", "motion(destination:\"kitchen\")"]


def test_a_line_the_parser_fails_on_keeps_its_line(monkeypatch, capsys):
    class Flaky:
        def parse(self, text):
            if text == "boom":
                raise RuntimeError("a bug")
            return []
    assert parse_line(Flaky(), "boom")[1] == {"text": "boom", "commands": [],
                                                  "error": "internal error: RuntimeError: a bug"}
    assert parse_line(Flaky(), "fine")[1] == {"text": "fine", "commands": []}


@pytest.mark.parametrize("env", [STRICT_ENV, UTF8_ENV], ids=["strict", "c_utf8"])
def test_output_is_utf8_json_whatever_the_locale(env, tmp_path):
    data = b"go to the k\xc3\xbcche\n\xff\xfe\nbring me a \xe2\x98\x95 coke\n" * 2
    src = tmp_path / "in.txt"
    src.write_bytes(data)
    for how in ({"args": ["--input", str(src)], "input": b""}, {"args": [], "input": data}):
        run = subprocess.run([sys.executable, "-m", "robot_nlu", "parse", "--model", GPSR, *how["args"]],
                             input=how["input"], capture_output=True, timeout=120,
                             env={**os.environ, **env})
        assert run.returncode == 0 and b"Traceback" not in run.stderr, run.stderr
        check = check_parse_output(data.split(b"\n")[:-1], run.stdout)
        assert check["one_line_per_input"] and check["invalid_utf8"] == check["text_mismatch"] == 0, check
        assert "k\u00fcche" in run.stdout.decode("utf-8") and "\u2615" in run.stdout.decode("utf-8")


def test_stdin_is_read_as_bytes_too(monkeypatch, capsys):
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"go to the kitchen\rnow\n\xff\n")))
    assert cli.main(["parse", "--model", GPSR]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["text"] for r in rows] == ["go to the kitchen\rnow", "\ufffd"]


def test_input_that_is_a_directory_or_missing(tmp_path, capsys):
    assert _error_of(capsys, ["parse", "--model", GPSR, "--input", str(tmp_path)]) == \
        f"robot_nlu: error: {tmp_path}: Is a directory"
    assert _error_of(capsys, ["parse", "--model", GPSR, "--input", str(tmp_path / "nope.txt")]) == \
        f"robot_nlu: error: {tmp_path / 'nope.txt'}: No such file or directory"


def test_manifest_that_is_a_list(tmp_path, capsys):
    (tmp_path / "manifest.json").write_text("[]")
    assert _error_of(capsys, ["parse", "--model", str(tmp_path), "--input", "/dev/null"]) == \
        f"robot_nlu: error: {tmp_path / 'manifest.json'}: a manifest is a JSON object, this is a list"


def test_arena_with_only_the_required_lists_loads_and_generates(tmp_path, capsys):
    path = tmp_path / "arena.yaml"
    path.write_text(ARENA_REQUIRED_ONLY)
    arena = load_arena(path)
    assert arena.names == ("ann", "bob") and arena.locations == ()
    # Gestures, poses, clothes and sentences are general English: the default arena's.
    default = load_arena("default")
    assert arena.gestures == default.gestures and arena.questions == default.questions
    assert cli.main(["generate", "--arena", str(path), "--count", "200", "--seed", "1"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(rows) == 200


@pytest.mark.parametrize("names, line", [('["!!!", "..."]', 1), ("\n  - ann\n  - '?!'", 3)])
def test_arena_names_that_are_all_punctuation(tmp_path, capsys, names, line):
    path = tmp_path / "arena.yaml"
    path.write_text(ARENA_REQUIRED_ONLY.replace("[ann, bob]", names))
    with pytest.raises(ConfigError) as err:
        load_arena(path)
    assert err.value.line == line and "no words once punctuation is removed" in err.value.problem
    assert _error_of(capsys, ["generate", "--arena", str(path), "--count", "5"]).startswith(
        f"robot_nlu: error: {path}:{line}: ")


def test_arena_category_that_is_all_punctuation(tmp_path):
    path = tmp_path / "arena.yaml"
    path.write_text(ARENA_REQUIRED_ONLY.replace("drinks:", "'--':"))
    with pytest.raises(ConfigError, match=r"arena.yaml:5: '--' has no words"):
        load_arena(path)


def test_competition_template_name_that_is_all_punctuation(tmp_path):
    import shutil
    from pathlib import Path
    folder = tmp_path / "arena"
    shutil.copytree(Path(__file__).parent / "data" / "competition_arena", folder)
    names = folder / "names" / "names.md"
    lines = names.read_text().splitlines()
    row = next(i for i, text in enumerate(lines) if "adel" in text.lower())
    lines[row] = lines[row].lower().replace("adel", "***")
    names.write_text("\n".join(lines) + "\n")
    with pytest.raises(ConfigError, match=rf"names.md:{row + 1}: '\*\*\*' has no words"):
        load_arena(folder)


def test_arena_file_that_is_not_utf8(tmp_path, capsys):
    path = tmp_path / "arena.yaml"
    path.write_bytes(ARENA_REQUIRED_ONLY.replace("bob", "b\xf6b").encode("latin-1"))
    with pytest.raises(ConfigError) as err:
        load_arena(path)
    assert err.value.line == 1 and "not UTF-8" in err.value.problem and "0xf6" in err.value.problem
    assert _error_of(capsys, ["generate", "--arena", str(path)]) == \
        f"robot_nlu: error: {path}:1: not UTF-8 text (byte 0xf6); save the file as UTF-8"


BAD_TRAINING = {
    "epochs: ten": ("training:\n  epochs: ten\n", 2, "'training.epochs' must be a whole number, at least 1, got 'ten'"),
    "lr: fast": ("training:\n  lr: fast\n", 2, "'training.lr' must be a number above 0, got 'fast'"),
    "hidden: big": ("models:\n  detector:\n    hidden: big\n", 3,
                    "'models.detector.hidden' must be a whole number, at least 1, got 'big'"),
    "train: -5": ("data: {train: -5, dev: 10}\n", 1, "'data.train' must be a whole number, at least 1, got -5"),
    "batch_size: 0": ("training: {epochs: 1, batch_size: 0}\n", 1,
                      "'training.batch_size' must be a whole number, at least 1, got 0"),
    "epochs: true": ("training: {epochs: true}\n", 1, "'training.epochs' must be a whole number, at least 1, got True"),
    "word_dropout: 1.5": ("training: {word_dropout: 1.5}\n", 1, "'training.word_dropout' must be a number from 0"),
    "members: 10": ("training: {members: 10}\n", 1, "'training.members' must be a whole number from 1 to 9, got 10"),
    "unknown key": ("training: {epoch: 3}\n", 1, "unknown training setting 'training.epoch' (known: epochs,"),
    "rejection": ("rejection: svn\n", 1, "'rejection' must be one of svm, svm_scores, class, margin, auto, got 'svn'"),
}


@pytest.mark.parametrize("case", list(BAD_TRAINING))
def test_training_config_with_a_wrong_value(case, tmp_path, capsys):
    text, line, problem = BAD_TRAINING[case]
    path = tmp_path / "train.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        TrainConfig.load(path)
    assert err.value.line == line and err.value.problem.startswith(problem)
    err_line = _error_of(capsys, ["train", "--config", str(path), "--out", str(tmp_path / "out"), "--quiet"])
    assert err_line.startswith(f"robot_nlu: error: {path}:{line}: {problem}")
    assert not (tmp_path / "out").exists()


def test_shipped_training_configs_still_load():
    for name in ("gpsr", "fbm3", "gpsr-separate", "fbm3-separate", "tiny", "tiny-joint"):
        cfg = TrainConfig.load(config_dir() / "train" / f"{name}.yaml")
        assert cfg.training.epochs >= 1 and cfg.models["tagger"].hidden >= 1
    path = config_dir() / "train" / "tiny.yaml"
    assert TrainConfig.load(path).training.lr == 0.005


def test_yaml_exponent_without_a_dot_is_still_a_learning_rate(tmp_path):
    path = tmp_path / "train.yaml"
    path.write_text("training: {lr: 1e-3}\n")  # YAML 1.1 reads this as a string
    assert TrainConfig.load(path).training.lr == 0.001


def test_train_overrides_on_the_command_line_are_checked_too(capsys):
    with pytest.raises(SystemExit):
        cli.main(["train", "--epochs", "0", "--out", "x"])
    assert "--epochs: must be at least 1, got 0" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli.main(["train", "--heldout-templates", "1", "--out", "x"])
    assert "--heldout-templates: must be from 0 up to (not including) 1, got 1.0" in capsys.readouterr().err


def test_hostile_lines_through_parse_file_and_stdin():
    # The `bench hostile` run, smaller: the same checks on 400 lines of a fixed seed.
    result = bench_hostile(GPSR, count=400, seed=7)
    assert sum(result["kinds"].values()) == 400 and all(result["kinds"].values())
    for how in ("input_file", "stdin"):
        r = result[how]
        assert r["exit_code"] == 0 and r["tracebacks"] == 0, r
        assert r["one_line_per_input"] and r["output_lines"] == 400, r
        assert r["invalid_utf8"] == r["invalid_json"] == r["text_mismatch"] == r["internal_errors"] == 0, r
        assert r["per_line_ms"]["p99_ms"] > 0
