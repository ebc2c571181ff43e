"""What the networks learn from: generated instruction splits, cut into one example per
phrase (detector and slot tagger) or per instruction (splitter)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from robot_nlu.data.domain import Domain
from robot_nlu.data.generator.dataset import DatasetConfig, build_splits
from robot_nlu.data.generator.grammar import load_grammar
from robot_nlu.data.generator.sampler import SamplerConfig
from robot_nlu.data.records import Instruction
from robot_nlu.training.config import TrainConfig


@dataclass(frozen=True)
class PhraseExample:
    """One command's phrase: its tokens, its action's label id and one slot-tag id per token."""
    tokens: Sequence[str]
    label: int
    tags: Sequence[int]


@dataclass(frozen=True)
class SplitExample:
    """One instruction's tokens and one phrase-boundary tag id per token (0 outside, 1 begin, 2 inside)."""
    tokens: Sequence[str]
    tags: Sequence[int]


def make_splits(cfg: TrainConfig, domain: Domain, arena) -> dict:
    d = cfg.data
    return build_splits(load_grammar(domain), arena, DatasetConfig(
        train=d.train, dev=d.dev, test=d.test, seed=cfg.seed, sampler=SamplerConfig(noise_rate=d.noise)))


def phrase_examples(instructions: Sequence[Instruction], domain: Domain, tag_index: dict) -> list[PhraseExample]:
    """Every command's phrase; a mention of another command's slot stays tagged, so that the
    tagger learns it as a slot wherever it stands."""
    labels = {a: i for i, a in enumerate(domain.labels)}
    out = []
    for ins in instructions:
        tags = list(ins.tags)
        for a, b, name in ins.mentions:
            tags[a:b] = [f"B-{name}"] + [f"I-{name}"] * (b - a - 1)
        for (a, b), cmd in zip(ins.spans, ins.commands):
            out.append(PhraseExample(ins.tokens[a:b], labels[cmd.action], [tag_index[t] for t in tags[a:b]]))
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
