"""The metrics of shared/docs/annotation.md, on gold instructions and predicted commands."""
from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass
from typing import Sequence

from .types import Command, Instruction

ARTICLES = ("the", "a", "an", "some")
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


def evaluate(gold: Sequence[Instruction], predicted: Sequence[Sequence[Command]],
             scoring: Scoring = Scoring(), predicted_spans: Sequence = ()) -> dict:
    if len(gold) != len(predicted):
        raise ValueError(f"{len(gold)} gold instructions but {len(predicted)} predictions")
    n_inst = len(gold)
    exact = ood_total = ood_ok = 0
    gold_cmds = act_ok = cmd_ok = 0
    tp = fp = fn = 0
    ref_total = ref_ok = 0
    split_total = split_ok = 0
    confusion: Counter = Counter()
    per_slot: dict = {}
    failures = []
    norm = lambda v: normalize_value(v, scoring.strict, scoring.drop_prepositions)  # noqa: E731
    for k, (ins, pred) in enumerate(zip(gold, predicted)):
        g_act = scoring.actionable(ins.commands)
        p_act = scoring.actionable(pred)
        ok = g_act == p_act
        exact += ok
        if not g_act:
            ood_total += 1
            ood_ok += not p_act
        pairs = align(ins.commands, pred)
        matched = {gi: pj for gi, pj in pairs}
        gold_cmds += len(ins.commands)
        for gi, gc in enumerate(ins.commands):
            pj = matched.get(gi)
            pc = pred[pj] if pj is not None else None
            confusion[(gc.action, pc.action if pc else "(none)")] += 1
            if pc is not None and pc.action.lower() == gc.action.lower():
                act_ok += 1
                cmd_ok += scoring.key(pc) == scoring.key(gc)
            for s in gc.slots:
                if s.referent:
                    ref_total += 1
                    ps = next((x for x in (pc.slots if pc else []) if x.name == s.name), None)
                    ref_ok += bool(ps and norm(ps.referent) == norm(s.referent))
        # slot triples: (aligned gold command index or unaligned prediction, name, value)
        g_trip = Counter((gi, s.name, norm(s.value)) for gi, c in enumerate(ins.commands) for s in c.slots)
        inv = {pj: gi for gi, pj in pairs}
        p_trip = Counter((inv.get(pj, ("extra", pj)), s.name, norm(s.value))
                         for pj, c in enumerate(pred) for s in c.slots)
        common = g_trip & p_trip
        tp += sum(common.values())
        fp += sum((p_trip - g_trip).values())
        fn += sum((g_trip - p_trip).values())
        for (_, name, _), c in common.items():
            per_slot.setdefault(name, Counter())["tp"] += c
        for (_, name, _), c in (p_trip - g_trip).items():
            per_slot.setdefault(name, Counter())["fp"] += c
        for (_, name, _), c in (g_trip - p_trip).items():
            per_slot.setdefault(name, Counter())["fn"] += c
        split_total += 1
        if ins.spans is not None and k < len(predicted_spans):
            split_ok += list(map(tuple, ins.spans)) == list(map(tuple, predicted_spans[k]))
        else:
            split_ok += len(ins.commands) == len(pred)
        if not ok:
            failures.append({"id": ins.id, "text": ins.text, "gold": [c.to_gold() for c in ins.commands],
                             "predicted": [c.to_gold() for c in pred]})
    prec = tp / (tp + fp) if tp + fp else 1.0
    rec = tp / (tp + fn) if tp + fn else 1.0
    f1 = 2 * prec * rec / (prec + rec) if prec + rec else 0.0
    slots = {}
    for name, c in sorted(per_slot.items()):
        p = c["tp"] / (c["tp"] + c["fp"]) if c["tp"] + c["fp"] else 1.0
        r = c["tp"] / (c["tp"] + c["fn"]) if c["tp"] + c["fn"] else 1.0
        slots[name] = {"precision": p, "recall": r, "support": c["tp"] + c["fn"]}
    return {
        "instructions": n_inst,
        "instruction_exact_match": exact / n_inst if n_inst else 0.0,
        "action_accuracy": act_ok / gold_cmds if gold_cmds else 0.0,
        "command_exact_match": cmd_ok / gold_cmds if gold_cmds else 0.0,
        "slot_precision": prec, "slot_recall": rec, "slot_f1": f1,
        "ood_rejection": ood_ok / ood_total if ood_total else None, "ood_instructions": ood_total,
        "referent_accuracy": ref_ok / ref_total if ref_total else None, "referents": ref_total,
        "split_accuracy": split_ok / split_total if split_total else 0.0,
        "per_slot": slots,
        "confusion": {f"{g} -> {p}": c for (g, p), c in sorted(confusion.items())},
        "failures": failures,
    }


def scoring_for(domain, strict: bool = False) -> Scoring:
    return Scoring(other_action=domain.other_action, strict=strict,
                   drop_prepositions=domain.span_style == "span" and not strict)
