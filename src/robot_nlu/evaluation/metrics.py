"""The metrics of docs/annotation.md (the annotation conventions), on gold instructions and predicted commands."""
from __future__ import annotations

import re
from collections import Counter
from dataclasses import asdict, dataclass
from typing import Optional, Sequence

from robot_nlu.data.records import Command, Instruction
from robot_nlu.data.words import ARTICLES

PREPOSITIONS = ("to", "into", "in", "on", "onto", "at", "from", "for", "of", "with", "near",
                "next", "by", "inside", "towards", "toward", "off", "out", "under", "behind",
                "beside", "in front of", "on top of", "close to", "next to", "out of", "away from")


def normalize_value(value: str, strict: bool = False, drop_prepositions: bool = False) -> str:
    v = re.sub(r"[^\w' ]+", " ", value.lower())
    v = " ".join(v.split())
    if strict:
        return v
    changed = True
    while changed:
        changed = False
        heads = ARTICLES + (PREPOSITIONS if drop_prepositions else ())
        for h in sorted(heads, key=len, reverse=True):
            if v.startswith(h + " "):
                v, changed = v[len(h) + 1:], True
                break
    return v


@dataclass(frozen=True)
class Scoring:
    other_action: str = "other"
    strict: bool = False
    drop_prepositions: bool = False   # FBM3 lenient score

    def key(self, cmd: Command):
        return (cmd.action.lower(), frozenset((s.name, normalize_value(s.value, self.strict, self.drop_prepositions))
                                              for s in cmd.slots))

    def actionable(self, commands: Sequence[Command]) -> list:
        return [self.key(c) for c in commands if c.action.lower() != self.other_action.lower()]


def align(gold: Sequence[Command], pred: Sequence[Command]) -> list[tuple[int, int]]:
    """Order-preserving alignment of commands (edit distance, same action costs nothing)."""
    n, m = len(gold), len(pred)
    cost = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(1, n + 1):
        cost[i][0] = i
    for j in range(1, m + 1):
        cost[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            sub = 0 if gold[i - 1].action.lower() == pred[j - 1].action.lower() else 1
            cost[i][j] = min(cost[i - 1][j - 1] + sub, cost[i - 1][j] + 1, cost[i][j - 1] + 1)
    pairs, i, j = [], n, m
    while i > 0 and j > 0:
        sub = 0 if gold[i - 1].action.lower() == pred[j - 1].action.lower() else 1
        if cost[i][j] == cost[i - 1][j - 1] + sub:
            pairs.append((i - 1, j - 1))
            i, j = i - 1, j - 1
        elif cost[i][j] == cost[i - 1][j] + 1:
            i -= 1
        else:
            j -= 1
    return pairs[::-1]


def _share(k: int, n: int, empty: Optional[float]) -> Optional[float]:
    return k / n if n else empty


def _precision_recall(tp: int, fp: int, fn: int) -> tuple[float, float]:
    # Nothing predicted (or nothing to find) is no error: a perfect score, not a division by zero.
    return _share(tp, tp + fp, 1.0), _share(tp, tp + fn, 1.0)


def _f1(precision: float, recall: float) -> float:
    return 2 * precision * recall / (precision + recall) if precision + recall else 0.0


@dataclass(frozen=True)
class SlotScore:
    precision: float
    recall: float
    support: int          # gold values of this slot

    @property
    def f1(self) -> float:
        return _f1(self.precision, self.recall)


@dataclass(frozen=True)
class Failure:
    """An instruction not matched exactly; both command lists as in the gold JSONL."""
    id: str
    text: str
    gold: list
    predicted: list


@dataclass(frozen=True)
class InstructionScore:
    """What one instruction adds to the totals that ``aggregate`` turns into scores."""
    exact: bool
    out_of_domain: bool       # its gold has nothing actionable
    rejected: bool            # nothing actionable was predicted
    commands: int             # gold commands
    actions_right: int
    command_right: tuple      # per gold command: matched by a predicted command exactly
    referents: int            # gold slots with a referent
    referents_right: int
    split_right: bool
    confusion: Counter        # (gold action, aligned predicted action or "(none)") -> count
    rejection: Counter        # "inside", "inside_rejected", "outside", "outside_accepted" -> gold commands
    slot_tp: Counter          # slot name -> count
    slot_fp: Counter
    slot_fn: Counter
    failure: Optional[Failure]


@dataclass(frozen=True)
class Metrics:
    instructions: int
    instruction_exact_match: float
    action_accuracy: float
    command_exact_match: float
    slot_precision: float
    slot_recall: float
    slot_f1: float
    ood_rejection: Optional[float]        # None: no out-of-domain instruction to reject
    ood_instructions: int
    referent_accuracy: Optional[float]    # None: no referent to resolve
    referents: int
    split_accuracy: float
    per_slot: dict[str, SlotScore]
    confusion: dict[tuple[str, str], int]  # (gold action, predicted action) -> commands
    failures: list[Failure]
    # Of the gold in-domain commands, the share called out of domain; of the gold
    # out-of-domain ones, the share given an action. None: no such gold command.
    false_rejection: Optional[float]
    false_acceptance: Optional[float]

    def headline(self) -> tuple:
        """A results table's columns: instruction EM, action accuracy, command EM, slot F1,
        OOD rejection, referent accuracy, split accuracy."""
        return (self.instruction_exact_match, self.action_accuracy, self.command_exact_match, self.slot_f1,
                self.ood_rejection, self.referent_accuracy, self.split_accuracy)

    def summary(self, digits: int = 4) -> dict:
        """The end-to-end scores the report and the speech bench put side by side."""
        return {"instruction_exact_match": round(self.instruction_exact_match, digits),
                "action_accuracy": round(self.action_accuracy, digits), "slot_f1": round(self.slot_f1, digits)}

    def to_json(self, failures: Optional[int] = None) -> dict:
        """As metrics.json and ``evaluate --json`` write it, with at most ``failures`` failures;
        JSON keys are strings, so a confusion pair is written "gold -> predicted"."""
        out = asdict(self)
        out["confusion"] = {f"{g} -> {p}": c for (g, p), c in self.confusion.items()}
        out["failures"] = out["failures"][:failures]
        return out


def score_instruction(ins: Instruction, pred: Sequence[Command], scoring: Scoring = Scoring(),
                      spans: Optional[Sequence] = None) -> InstructionScore:
    """One instruction against its predicted commands (and predicted phrase spans, if known)."""
    norm = lambda v: normalize_value(v, scoring.strict, scoring.drop_prepositions)  # noqa: E731
    g_act, p_act = scoring.actionable(ins.commands), scoring.actionable(pred)
    pairs = align(ins.commands, pred)
    matched = dict(pairs)
    confusion: Counter = Counter()
    actions_right = referents = referents_right = 0
    command_right = []
    for gi, gc in enumerate(ins.commands):
        pj = matched.get(gi)
        pc = pred[pj] if pj is not None else None
        confusion[(gc.action, pc.action if pc else "(none)")] += 1
        same_action = pc is not None and pc.action.lower() == gc.action.lower()
        actions_right += same_action
        command_right.append(same_action and scoring.key(pc) == scoring.key(gc))
        for s in gc.slots:
            if s.referent:
                referents += 1
                ps = next((x for x in (pc.slots if pc else []) if x.name == s.name), None)
                referents_right += bool(ps and norm(ps.referent) == norm(s.referent))
    # slot triples: (aligned gold command index or unaligned prediction, name, value)
    g_trip = Counter((gi, s.name, norm(s.value)) for gi, c in enumerate(ins.commands) for s in c.slots)
    inv = {pj: gi for gi, pj in pairs}
    p_trip = Counter((inv.get(pj, ("extra", pj)), s.name, norm(s.value))
                     for pj, c in enumerate(pred) for s in c.slots)
    if ins.spans is not None and spans is not None:
        split_right = list(map(tuple, ins.spans)) == list(map(tuple, spans))
    else:
        split_right = len(ins.commands) == len(pred)
    other = scoring.other_action.lower()
    rejection: Counter = Counter()
    for (g, p), count in confusion.items():
        side = "outside" if g.lower() == other else "inside"
        rejection[side] += count
        if side == "inside" and p.lower() == other:
            rejection["inside_rejected"] += count
        elif side == "outside" and p.lower() not in (other, "(none)"):
            rejection["outside_accepted"] += count
    exact = g_act == p_act
    failure = None if exact else Failure(ins.id, ins.text, [c.to_gold() for c in ins.commands],
                                         [c.to_gold() for c in pred])
    return InstructionScore(
        exact=exact, out_of_domain=not g_act, rejected=not p_act, commands=len(ins.commands),
        actions_right=actions_right, command_right=tuple(command_right), referents=referents,
        referents_right=referents_right, split_right=split_right, confusion=confusion, rejection=rejection,
        slot_tp=_names(g_trip & p_trip), slot_fp=_names(p_trip - g_trip), slot_fn=_names(g_trip - p_trip),
        failure=failure)


def _names(triples: Counter) -> Counter:
    out: Counter = Counter()
    for (_, name, _), count in triples.items():
        out[name] += count
    return out


def _total(counters) -> Counter:
    return sum(counters, Counter())


def aggregate(scores: Sequence[InstructionScore]) -> Metrics:
    n = len(scores)
    commands = sum(s.commands for s in scores)
    rejection = _total(s.rejection for s in scores)
    ood = [s for s in scores if s.out_of_domain]
    referents = sum(s.referents for s in scores)
    tp, fp, fn = (_total(s.slot_tp for s in scores), _total(s.slot_fp for s in scores),
                  _total(s.slot_fn for s in scores))
    precision, recall = _precision_recall(sum(tp.values()), sum(fp.values()), sum(fn.values()))
    per_slot = {name: SlotScore(*_precision_recall(tp[name], fp[name], fn[name]), support=tp[name] + fn[name])
                for name in sorted(set(tp) | set(fp) | set(fn))}
    return Metrics(
        instructions=n,
        instruction_exact_match=_share(sum(s.exact for s in scores), n, 0.0),
        action_accuracy=_share(sum(s.actions_right for s in scores), commands, 0.0),
        command_exact_match=_share(sum(sum(s.command_right) for s in scores), commands, 0.0),
        slot_precision=precision, slot_recall=recall, slot_f1=_f1(precision, recall),
        ood_rejection=_share(sum(s.rejected for s in ood), len(ood), None), ood_instructions=len(ood),
        referent_accuracy=_share(sum(s.referents_right for s in scores), referents, None), referents=referents,
        split_accuracy=_share(sum(s.split_right for s in scores), n, 0.0),
        per_slot=per_slot,
        confusion=dict(sorted(_total(s.confusion for s in scores).items())),
        failures=[s.failure for s in scores if s.failure is not None],
        false_rejection=_share(rejection["inside_rejected"], rejection["inside"], None),
        false_acceptance=_share(rejection["outside_accepted"], rejection["outside"], None))


def score_all(gold: Sequence[Instruction], predicted: Sequence[Sequence[Command]],
              scoring: Scoring = Scoring(), predicted_spans: Sequence = ()) -> list[InstructionScore]:
    """``score_instruction`` of each gold instruction and its predicted commands (and predicted
    phrase spans, where given)."""
    if len(gold) != len(predicted):
        raise ValueError(f"{len(gold)} gold instructions but {len(predicted)} predictions")
    return [score_instruction(ins, pred, scoring, predicted_spans[k] if k < len(predicted_spans) else None)
            for k, (ins, pred) in enumerate(zip(gold, predicted))]


def evaluate(gold: Sequence[Instruction], predicted: Sequence[Sequence[Command]],
             scoring: Scoring = Scoring(), predicted_spans: Sequence = ()) -> Metrics:
    """Scores predicted commands against gold instructions; ``predicted_spans`` (the phrase
    spans a parser cut, per instruction) makes the split accuracy exact where gold has spans."""
    return aggregate(score_all(gold, predicted, scoring, predicted_spans))


def command_match_by_label(scores: Sequence[InstructionScore], labels: Sequence[Sequence[str]]
                           ) -> dict[str, tuple[int, int]]:
    """(commands right, commands) per label, with one label per gold command: the template a
    generated command was said from, so that a held-out-template score names the templates a
    model does not carry over to. Right as ``command_exact_match`` counts it."""
    right: Counter = Counter()
    total: Counter = Counter()
    for score, names in zip(scores, labels):
        for ok, name in zip(score.command_right, names):
            right[name] += ok
            total[name] += 1
    return {name: (right[name], n) for name, n in total.items()}


def scoring_for(domain, strict: bool = False) -> Scoring:
    return Scoring(other_action=domain.other_action, strict=strict,
                   drop_prepositions=domain.span_style == "span" and not strict)
