"""Train/dev/test splits from the generator, with held-out vocabulary and held-out templates.

The test split measures generalisation, not memory: besides instructions like the training
ones (``iid``) it holds instructions over arena words never seen in training (``vocab``) and
instructions built only from templates never used in training (``templates``).
"""
from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from robot_nlu.data.arena import Arena
from robot_nlu.data.generator.grammar import Grammar
from robot_nlu.data.generator.sampler import Sampler, SamplerConfig
from robot_nlu.data.records import Instruction, write_jsonl


# The share of each action's plain templates a split holds out of training, unless told.
HELDOUT_TEMPLATES = 0.12


@dataclass(frozen=True)
class DatasetConfig:
    train: int = 20000
    dev: int = 2000
    test: int = 3000            # split evenly over iid / vocab / templates
    seed: int = 13
    heldout_vocab: float = 0.2
    heldout_templates: float = HELDOUT_TEMPLATES
    sampler: SamplerConfig = SamplerConfig()


def heldout_template_ids(grammar: Grammar, fraction: float, seed: int) -> frozenset:
    """Some plain (pronoun-free) templates of every action and of ``other``, never trained on
    (none for a ``fraction`` of 0)."""
    if fraction <= 0:
        return frozenset()
    rng = random.Random(seed)
    out = set()
    groups = list(grammar.commands.values()) + [grammar.other]
    for templates in groups:
        plain = [t.id for t in templates if not t.needs]
        if len(plain) >= 3:
            out.update(rng.sample(plain, max(1, round(len(plain) * fraction))))
    return frozenset(out)


def generate(grammar: Grammar, arena: Arena, count: int, seed: int,
             config: SamplerConfig = SamplerConfig(), prefix: str = "gen",
             template_filter=None) -> list[Instruction]:
    return [ins for ins, _ in generate_traced(grammar, arena, count, seed, config, prefix, template_filter)]


def generate_traced(grammar: Grammar, arena: Arena, count: int, seed: int,
                    config: SamplerConfig = SamplerConfig(), prefix: str = "gen",
                    template_filter=None) -> list[tuple[Instruction, list[str]]]:
    """``generate``, each instruction with the template id of each of its commands."""
    sampler = Sampler(grammar, arena, seed=seed, config=config, template_filter=template_filter)
    return [sampler.traced_instruction(f"{prefix}/{i:06d}") for i in range(count)]


def build_splits(grammar: Grammar, arena: Arena, config: DatasetConfig = DatasetConfig()
                 ) -> dict[str, list[Instruction]]:
    train_arena, heldout_arena = arena.split(config.heldout_vocab, config.seed)
    held = heldout_template_ids(grammar, config.heldout_templates, config.seed)
    seen = lambda t: t.id not in held  # noqa: E731
    s, part = config.seed, config.test // 3
    d = grammar.domain.name
    splits = {
        "train": generate(grammar, train_arena, config.train, s * 7 + 1, config.sampler, f"{d}/train", seen),
        "dev": generate(grammar, train_arena, config.dev, s * 7 + 2, config.sampler, f"{d}/dev", seen),
        "test_iid": generate(grammar, train_arena, part, s * 7 + 3, config.sampler, f"{d}/test/iid", seen),
        "test_vocab": generate(grammar, heldout_arena, part, s * 7 + 4, config.sampler, f"{d}/test/vocab", seen),
        "test_templates": heldout_templates_split(grammar, arena, config),
    }
    splits["test"] = splits["test_iid"] + splits["test_vocab"] + splits["test_templates"]
    return splits


def heldout_templates_split(grammar: Grammar, arena: Arena, config: DatasetConfig) -> list[Instruction]:
    """The test split of templates never trained on, as ``build_splits`` makes it (and
    ``evaluate`` makes it again for a bundle, from the config the bundle records)."""
    return [ins for ins, _ in heldout_templates_traced(grammar, arena, config)]


def heldout_templates_traced(grammar: Grammar, arena: Arena, config: DatasetConfig
                             ) -> list[tuple[Instruction, list[str]]]:
    """``heldout_templates_split`` with the template id of every command."""
    held = heldout_template_ids(grammar, config.heldout_templates, config.seed)
    if not held:
        return []
    train_arena, _ = arena.split(config.heldout_vocab, config.seed)
    count = config.test - 2 * (config.test // 3)
    return generate_traced(grammar, train_arena, count, config.seed * 7 + 5, config.sampler,
                           f"{grammar.domain.name}/test/templates", lambda t: t.id in held)


def write_splits(splits: dict[str, list[Instruction]], out_dir: str | Path) -> None:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, instructions in splits.items():
        write_jsonl(out_dir / f"{name}.jsonl", instructions)


def statistics(instructions: list[Instruction]) -> dict:
    actions, slots, ncmd = Counter(), Counter(), Counter()
    lengths = [len(i.tokens or i.text.split()) for i in instructions]
    refs = 0
    for ins in instructions:
        ncmd[len(ins.commands)] += 1
        for c in ins.commands:
            actions[c.action] += 1
            for s in c.slots:
                slots[s.name] += 1
                refs += bool(s.referent)
    n = max(1, len(instructions))
    return {"instructions": len(instructions),
            "unique_texts": len({i.text for i in instructions}),
            "unique_share": len({i.text for i in instructions}) / n,
            "tokens_mean": sum(lengths) / n, "tokens_max": max(lengths, default=0),
            "commands_per_instruction": dict(sorted(ncmd.items())),
            "actions": dict(actions.most_common()), "slots": dict(slots.most_common()),
            "referents": refs}


def format_statistics(stats: dict) -> str:
    lines = [f"instructions {stats['instructions']}, unique texts {stats['unique_texts']} "
             f"({stats['unique_share']:.1%}), tokens mean {stats['tokens_mean']:.1f} max {stats['tokens_max']}, "
             f"referents {stats['referents']}",
             "commands per instruction: " + ", ".join(f"{k}: {v}" for k, v in stats["commands_per_instruction"].items()),
             "actions: " + ", ".join(f"{k} {v}" for k, v in stats["actions"].items()),
             "slots:   " + ", ".join(f"{k} {v}" for k, v in stats["slots"].items())]
    return "\n".join(lines)
