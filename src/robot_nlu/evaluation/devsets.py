"""The real development sets, never trained on: what training scores a bundle on by default,
and what ``evaluate`` scores it on beside the bundle's held-out templates
(training.heldout)."""
from __future__ import annotations

from robot_nlu.data.domain import Domain
from robot_nlu.data.huric import load_huric
from robot_nlu.data.records import Instruction, read_jsonl
from robot_nlu.paths import data_dir


def real_dev_sets(domain: Domain) -> dict[str, list[Instruction]]:
    """gpsr_dev (GPSR, hand-written) and HuRIC's RoCKIn-1 commands: for FBM3 the shipped gold,
    for GPSR through the frame mapping of data/huric.py. Never trained on."""
    data = data_dir()
    if domain.name == "gpsr":
        return {"gpsr_dev": read_jsonl(data / "gpsr_dev.jsonl"),
                "huric_rockin1": load_huric(data / "huric" / "rockin1_dev.jsonl", domain)}
    if domain.name == "fbm3":
        return {"huric_rockin1": read_jsonl(data / "fbm3_huric_rockin1.jsonl")}
    return {}
