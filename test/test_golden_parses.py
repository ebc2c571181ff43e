"""The shipped bundles parse a fixed set of instructions exactly as recorded: real dev sets,
SLURP requests and held-out generated lines (test/data/golden/, written by the parse CLI).
A change to the code that moves one byte of one parse shows here; a retrained bundle comes
with its outputs recorded again (see test/data/golden/README.md)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

import robot_nlu
from robot_nlu.nlu.lines import json_line, parse_line
from robot_nlu.nlu.stages import LocalStages, parse_through
from robot_nlu.paths import models_dir

GOLDEN = Path(__file__).parent / "data" / "golden"
BUNDLES = ("gpsr", "gpsr-separate", "fbm3", "fbm3-separate")


def recorded(bundle: str) -> tuple[list[str], list[str]]:
    domain = bundle.split("-")[0]
    texts = (GOLDEN / f"{domain}_instructions.txt").read_text(encoding="utf-8").splitlines()
    return texts, (GOLDEN / f"{bundle}.jsonl").read_text(encoding="utf-8").splitlines()


# The outputs were recorded with the main venv's pinned libraries (requirements.txt). ROS
# Noetic's Python 3.8 has other builds of numpy and ONNX Runtime (requirements-noetic.txt),
# whose kernels moved a MiniLM bundle's confidences by up to 0.12 and, on 2 of 502
# instructions, a decision: there the commands are compared without their confidences, and
# at most 1 in 100 may differ.
RECORDED_WITH_MAIN_VENV = sys.version_info >= (3, 11)


def without_confidences(obj):
    if isinstance(obj, dict):
        return {k: without_confidences(v) for k, v in obj.items() if k != "confidence"}
    if isinstance(obj, list):
        return [without_confidences(v) for v in obj]
    return obj


@pytest.mark.parametrize("bundle", BUNDLES)
def test_shipped_bundle_parses_as_recorded(bundle):
    texts, lines = recorded(bundle)
    assert len(texts) >= 500 and len(lines) == len(texts)
    parser = robot_nlu.open(models_dir() / bundle, arena="")  # as `parse` does: the model's arena
    if RECORDED_WITH_MAIN_VENV:  # byte for byte
        changed = [(text, line) for text, line in zip(texts, lines) if json_line(parse_line(parser, text)[1]) != line]
        assert not changed, f"{len(changed)} parses changed, first: {changed[0]}"
    else:
        changed = [(text, line) for text, line in zip(texts, lines) if without_confidences(
            parse_line(parser, text)[1]) != without_confidences(json.loads(line))]
        assert len(changed) <= len(texts) // 100, f"{len(changed)} parses changed, first: {changed[0]}"


@pytest.mark.parametrize("bundle", ("gpsr", "fbm3-separate"))
def test_the_four_stages_give_the_one_shot_parse(bundle):
    texts, _ = recorded(bundle)
    parser = robot_nlu.open(models_dir() / bundle, arena="")
    stages = LocalStages({parser.domain.name: parser}, parser.domain.name)
    for text in texts[:150]:
        assert parse_through(stages, text) == parser.parse(text), text
