"""Information recall on the official GPSR command types: does every word of the referee's
generator (a name, a place, an object, a gesture, a colour and garment, a comparison, a thing
to say) reach a slot, so that the robot's skills are told all it was asked?"""
from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass
from typing import Optional, Sequence

from robot_nlu.data.generator.competition import CompetitionCommand
from robot_nlu.data.records import Command
from robot_nlu.data.words import ARTICLES
from robot_nlu.evaluation.metrics import evaluate, scoring_for

# The seed `bench competition` uses unless told otherwise; the tests use others.
BENCH_SEED = 2027


def slot_runs(tokens: Sequence[str], spans: Sequence[tuple[int, int]],
              commands: Sequence[Command]) -> list[tuple[int, int]]:
    """Token ranges of the slot values, each found inside its own command's phrase (so that
    a place said in two commands counts once for each, and "kitchen" is not in "kitchen
    table")."""
    out = []
    for (a, b), c in zip(spans, commands):
        phrase = list(tokens[a:b])
        for s in c.slots:
            want = s.value.split()
            n = len(want)
            out += [(a + i, a + i + n) for i in range(len(phrase) - n + 1) if n and phrase[i:i + n] == want]
    return out


def in_a_slot(first: int, end: int, tokens: Sequence[str], runs: Sequence[tuple[int, int]]) -> bool:
    """Whether the mention's tokens stand inside one slot value; articles before it are not
    counted (the GPSR slots drop them: "the time" is what_to_tell=time)."""
    while first < end and tokens[first] in ARTICLES:
        first += 1
    return first == end or any(a <= first and end <= b for a, b in runs)


def slot_twice(commands: Sequence[Command]) -> int:
    """Commands that carry one slot name more than once."""
    return sum(1 for c in commands if len({s.name for s in c.slots}) < len(c.slots))


@dataclass(frozen=True)
class CompetitionResult:
    commands: int
    mentions: int
    mentions_in_slots: int
    commands_complete: int          # every mention of the command in a slot
    instruction_exact_match: float  # against our annotation
    commands_with_slot_twice: int   # predicted commands (phrases) with a slot name twice
    per_type: dict                  # command type -> {commands, recall, complete, exact}
    per_list: dict                  # list name -> {mentions, recall}
    misses: list                    # {type, text, lost, predicted}

    @property
    def recall(self) -> float:
        return self.mentions_in_slots / max(1, self.mentions)

    @property
    def complete(self) -> float:
        return self.commands_complete / max(1, self.commands)

    def to_json(self, misses: Optional[int] = None) -> dict:
        return {"commands": self.commands, "mentions": self.mentions,
                "information_recall": round(self.recall, 4),
                "commands_with_every_mention": round(self.complete, 4),
                "instruction_exact_match": round(self.instruction_exact_match, 4),
                "commands_with_a_slot_twice": self.commands_with_slot_twice,
                "per_type": self.per_type, "per_list": self.per_list,
                "misses": self.misses[:misses], "misses_total": len(self.misses)}


def score_competition(sampled: Sequence[CompetitionCommand], predicted: Sequence[Sequence[Command]],
                      spans: Sequence[Sequence[tuple[int, int]]], domain) -> CompetitionResult:
    """``predicted`` and its phrase ``spans`` (one per command) for each sampled command."""
    found = total = complete = twice = 0
    by_type: dict = defaultdict(Counter)
    by_list: dict = defaultdict(Counter)
    misses = []
    metrics = evaluate([s.instruction for s in sampled], predicted, scoring_for(domain))
    wrong = {f.id for f in metrics.failures}
    for s, pred, sp in zip(sampled, predicted, spans):
        toks = s.instruction.tokens
        runs = slot_runs(toks, sp, pred)
        checked = [(name, " ".join(toks[a:b]), in_a_slot(a, b, toks, runs)) for a, b, name in s.mentions]
        lost = [(name, words) for name, words, ok in checked if not ok]
        n = len(checked)
        found += n - len(lost)
        total += n
        complete += not lost
        twice += slot_twice(pred)
        t = by_type[s.type]
        t["commands"] += 1
        t["mentions"] += n
        t["found"] += n - len(lost)
        t["complete"] += not lost
        t["exact"] += s.instruction.id not in wrong
        for name, _, ok in checked:
            by_list[name]["mentions"] += 1
            by_list[name]["found"] += ok
        if lost or s.instruction.id in wrong:
            misses.append({"type": s.type, "text": s.instruction.text,
                           "lost": [f"{name}: {words}" for name, words in lost],
                           "gold": [c.to_gold() for c in s.instruction.commands],
                           "predicted": [c.to_gold() for c in pred]})
    per_type = {k: {"commands": v["commands"], "recall": round(v["found"] / max(1, v["mentions"]), 4),
                    "complete": round(v["complete"] / v["commands"], 4),
                    "exact": round(v["exact"] / v["commands"], 4)} for k, v in sorted(by_type.items())}
    per_list = {k: {"mentions": v["mentions"], "recall": round(v["found"] / v["mentions"], 4)}
                for k, v in sorted(by_list.items())}
    return CompetitionResult(len(sampled), total, found, complete, metrics.instruction_exact_match, twice,
                             per_type, per_list, misses)
