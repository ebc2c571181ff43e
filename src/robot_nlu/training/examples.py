"""What the networks learn from: generated instruction splits, cut into one example per
phrase (detector and slot tagger) or per instruction (splitter)."""
from __future__ import annotations

import random
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from robot_nlu.data.domain import Domain
from robot_nlu.data.generator.dataset import DatasetConfig, build_splits
from robot_nlu.data.generator.grammar import load_grammar
from robot_nlu.data.generator.sampler import SamplerConfig
from robot_nlu.data.records import Instruction
from robot_nlu.nlu.networks import detector_phrases
from robot_nlu.paths import data_dir
from robot_nlu.training.config import TrainConfig


@dataclass(frozen=True)
class PhraseExample:
    """One command's phrase: its tokens, its action's label id and one slot-tag id per token;
    ``detector_tokens`` as the action detector reads it within its instruction."""
    tokens: Sequence[str]
    label: int
    tags: Sequence[int]
    detector_tokens: Sequence[str] = ()


@dataclass(frozen=True)
class SplitExample:
    """One instruction's tokens and one phrase-boundary tag id per token (0 outside, 1 begin, 2 inside)."""
    tokens: Sequence[str]
    tags: Sequence[int]


def dataset_config(cfg: TrainConfig) -> DatasetConfig:
    d = cfg.data
    return DatasetConfig(train=d.train, dev=d.dev, test=d.test, seed=cfg.seed, heldout_templates=d.heldout_templates,
                         sampler=SamplerConfig(noise_rate=d.noise, typo_rate=d.typos))


def make_splits(cfg: TrainConfig, domain: Domain, arena) -> dict:
    """Generated splits, with the configured real commands added to train, dev and test_real;
    ``dev_said`` is the part of dev that people said (real commands and requests)."""
    d = cfg.data
    splits = build_splits(load_grammar(domain), arena, dataset_config(cfg))
    said: list[Instruction] = []
    if d.real:
        from robot_nlu.data.huric import load_huric
        real = [ins for source in d.real for ins in load_huric(real_data_path(source), domain)]
        train, held = split_real(real, d.real_dev, cfg.seed)
        splits["train"] = splits["train"] + train * d.real_repeat
        splits["dev"] = splits["dev"] + held
        splits["test_real"] = held
        splits["real_train"] = train  # distinct; only counted, for the model card
        said += held
    if d.competition:
        for name, part in competition_splits(cfg, domain, arena).items():
            splits[name] = splits.get(name, []) + part
    if d.slurp_repeat:
        slurp = slurp_splits(cfg, domain)
        for name, part in slurp.items():
            splits[name] = splits.get(name, []) + part
        said += slurp["dev"]
    splits["dev_said"] = said
    return splits


def slurp_splits(cfg: TrainConfig, domain: Domain) -> dict:
    """SLURP's lines by scenario: those of neither held-out list for train (each
    ``slurp_repeat`` times), the calibration scenarios for dev, the test scenarios as
    test_slurp; a scenario named twice, or one SLURP has not, is refused."""
    from robot_nlu.data.slurp import by_scenarios, load_slurp, scenarios_of, trainable
    d = cfg.data
    lines = load_slurp(domain)
    known = scenarios_of(lines)
    for name in list(d.slurp_calibrate) + list(d.slurp_test):
        if name not in known:
            raise ValueError(f"data.slurp_calibrate/slurp_test: {name!r} is no SLURP scenario "
                             f"(scenarios: {', '.join(known)})")
    twice = set(d.slurp_calibrate) & set(d.slurp_test)
    if twice:
        raise ValueError(f"data.slurp_calibrate and data.slurp_test both name {', '.join(sorted(twice))}")
    held = set(d.slurp_calibrate) | set(d.slurp_test)
    train = [line for line in lines if line.scenario not in held]
    return {"train": trainable(train) * d.slurp_repeat,
            "dev": trainable(by_scenarios(lines, d.slurp_calibrate)),
            "test_slurp": [line.instruction for line in by_scenarios(lines, d.slurp_test)],
            "slurp_train": trainable(train)}  # distinct; only counted, for the model card


def competition_splits(cfg: TrainConfig, domain: Domain, arena) -> dict:
    """Commands of the official generator's types over the training arena (held-out words
    stay unseen): some for train and dev, said with the training noise, and test_competition,
    written as the generator writes them."""
    from robot_nlu.data.generator.competition import COMPETITION_SAMPLING, CompetitionSampler, load_competition
    d, competition = cfg.data, load_competition(domain)
    train_arena, _ = arena.split(dataset_config(cfg).heldout_vocab, cfg.seed)
    noisy = replace(COMPETITION_SAMPLING, noise_rate=d.noise, typo_rate=d.typos)

    def sample(count: int, seed: int, sampling, prefix: str) -> list[Instruction]:
        sampler = CompetitionSampler(competition, train_arena, seed=seed, config=sampling)
        return [sampler.command(f"{domain.name}/{prefix}/{i:06d}").instruction for i in range(count)]

    s = cfg.seed * 7
    return {"train": sample(round(d.train * d.competition), s + 11, noisy, "competition/train"),
            "dev": sample(round(d.dev * d.competition), s + 12, noisy, "competition/dev"),
            "test_competition": sample(d.test // 3, s + 13, COMPETITION_SAMPLING, "competition/test")}


def real_data_path(source: str) -> Path:
    """ "huric": the HuRIC training commands shipped in data/; anything else is a file."""
    return data_dir() / "huric" / "train.jsonl" if source == "huric" else Path(source)


def split_real(real: Sequence[Instruction], held_share: float, seed: int) -> tuple[list, list]:
    """(training part, held-out part) of real commands, the same for the same seed."""
    order = list(range(len(real)))
    random.Random(seed).shuffle(order)
    n_held = round(len(real) * held_share)
    held = set(order[:n_held])
    return ([ins for i, ins in enumerate(real) if i not in held],
            [ins for i, ins in enumerate(real) if i in held])


def tags_with_mentions(ins: Instruction) -> list[str]:
    """The instruction's slot tags, and a mention of another command's slot tagged too, so that
    the tagger learns it as a slot wherever it stands."""
    tags = list(ins.tags)
    for a, b, name in ins.mentions:
        tags[a:b] = [f"B-{name}"] + [f"I-{name}"] * (b - a - 1)
    return tags


def said_by_people(instructions: Sequence[Instruction], said: Sequence[Instruction]) -> np.ndarray:
    """One flag per command of ``instructions``, as phrase_examples and joint_examples list
    them: whether its instruction is one of ``said``. By identity: a generated instruction
    may have the same text, or a real file no ids."""
    people = {id(ins) for ins in said}
    return np.array([id(ins) in people for ins in instructions for _ in ins.commands], bool)


def phrase_examples(instructions: Sequence[Instruction], domain: Domain, tag_index: dict) -> list[PhraseExample]:
    """Every command's phrase, tagged as ``tags_with_mentions`` tags it."""
    labels = {a: i for i, a in enumerate(domain.labels)}
    out = []
    for ins in instructions:
        tags = tags_with_mentions(ins)
        phrases = [ins.tokens[a:b] for a, b in ins.spans]
        for (a, b), cmd, seen in zip(ins.spans, ins.commands, detector_phrases(phrases)):
            out.append(PhraseExample(ins.tokens[a:b], labels[cmd.action], [tag_index[t] for t in tags[a:b]], seen))
    return out


@dataclass(frozen=True)
class JointExample:
    """One instruction for the joint model: its tokens, boundary and slot tag ids per token,
    and each command's token span with its action's label id."""
    tokens: Sequence[str]
    split_tags: Sequence[int]
    slot_tags: Sequence[int]
    spans: Sequence[tuple[int, int]]
    labels: Sequence[int]


def joint_examples(instructions: Sequence[Instruction], domain: Domain, tag_index: dict) -> list[JointExample]:
    labels = {a: i for i, a in enumerate(domain.labels)}
    out = []
    for ins, split in zip(instructions, split_examples(instructions)):
        out.append(JointExample(ins.tokens, split.tags, [tag_index[t] for t in tags_with_mentions(ins)], list(ins.spans),
                                [labels[c.action] for c in ins.commands]))
    return out


def split_examples(instructions: Sequence[Instruction]) -> list[SplitExample]:
    out = []
    for ins in instructions:
        tags = [0] * len(ins.tokens)
        for a, b in ins.spans:
            tags[a] = 1
            for i in range(a + 1, b):
                tags[i] = 2
        out.append(SplitExample(ins.tokens, tags))
    return out
