"""The sets ``evaluate`` scores a bundle on by default: real commands and generated commands
from templates the bundle never saw, so that one run measures generalisation rather than
memory. The generated ones are the held-out-template split of the training config the
bundle records, generated again."""
from __future__ import annotations

from pathlib import Path

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import Domain
from robot_nlu.data.generator.dataset import heldout_templates_traced
from robot_nlu.data.generator.grammar import load_grammar
from robot_nlu.data.records import Instruction
from robot_nlu.evaluation.devsets import real_dev_sets
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.examples import dataset_config


def heldout_templates(train_config: dict, domain: Domain) -> list[tuple[Instruction, list[str]]]:
    """The held-out-template test split of a bundle's training config, generated again (with
    today's grammar: if the grammar changed since training, so did the held-out templates),
    each instruction with the template id of each of its commands."""
    from robot_nlu.nlu.bundle import BundleError
    try:
        cfg = TrainConfig.from_dict(train_config)
    except (KeyError, TypeError) as exc:
        raise BundleError(f"the bundle's training config cannot be read back ({exc}); score it with --gold") from None
    return heldout_templates_traced(load_grammar(domain), load_arena(cfg.arena), dataset_config(cfg))


def default_sets(model: str | Path, domain: Domain) -> tuple[dict[str, list[Instruction]], dict[str, list]]:
    """The sets ``evaluate`` scores by default, and for the generated one the template ids of
    each instruction's commands (set name -> one list per instruction). A bundle trained on
    every template has no generated set here (``bench draws`` measures held-out templates)."""
    from robot_nlu.nlu.bundle import train_config
    traced = heldout_templates(train_config(model), domain)
    if not traced:
        return real_dev_sets(domain), {}
    return ({**real_dev_sets(domain), "test_templates": [ins for ins, _ in traced]},
            {"test_templates": [ids for _, ids in traced]})
