"""``bench refusal``: how a bundle refuses real requests and keeps real commands.

Real requests to a voice assistant (SLURP devel) by scenario, each marked by the role its
scenario had in the bundle's training: ``train``, ``calibrate`` (left out of training, where the
other-check was calibrated) or ``test`` (left out of both: the honest number). Beside them the
real command sets (gpsr_dev, HuRIC RoCKIn-1, the people's words): how often a robot command is
called ``other``, and how often the robot would ask first (the band of doubt). And plain
commands in the arena's words (config/refusal/plain.yaml), which should be neither.
"""
from __future__ import annotations

import json
import re
from collections import defaultdict
from pathlib import Path
from typing import Optional, Sequence

from robot_nlu.data.records import Command, Instruction

_LIST = re.compile(r"\{([a-z_]+)\}")


def _is_other(commands: Sequence[Command], other: str) -> bool:
    return all(c.action == other for c in commands)


def _asked(commands: Sequence[Command]) -> bool:
    return any(c.closest for c in commands)


def scenario_roles(train_config: dict) -> dict[str, str]:
    data = train_config.get("data", {})
    roles = {s: "calibrate" for s in data.get("slurp_calibrate", [])}
    roles.update({s: "test" for s in data.get("slurp_test", [])})
    return roles


def _share(rows: Sequence, test) -> Optional[float]:
    return round(sum(map(test, rows)) / len(rows), 4) if rows else None


def refusal_table(gold: Sequence[Instruction], predicted: Sequence[Sequence[Command]], other: str) -> dict:
    """Over instructions: out of domain ones given an action (false acceptance), robot ones
    given none (false rejection), and those the robot would ask about first."""
    outside = [p for g, p in zip(gold, predicted) if _is_other(g.commands, other)]
    inside = [p for g, p in zip(gold, predicted) if not _is_other(g.commands, other)]
    return {"instructions": len(gold), "out_of_domain": len(outside),
            "false_acceptance": _share(outside, lambda p: not _is_other(p, other)),
            "false_rejection": _share(inside, lambda p: _is_other(p, other)),
            "asked": _share(list(predicted), _asked)}


def plain_commands(forms: Sequence[str], lists: dict) -> dict[str, list[str]]:
    """Each form said with every word of its first list, the others cycled alongside:
    "put the {object} on the {placement}" -> "put the cup on the table", "put the coke on the
    shelf", ...; a form one of whose lists the arena leaves empty is not said."""
    out = {}
    for form in forms:
        names = _LIST.findall(form)
        unknown = [n for n in names if n not in lists]
        if not names or unknown:
            raise ValueError(f"plain command {form!r}: " + (f"no arena list {unknown[0]!r}" if unknown
                                                            else "names no arena list"))
        if not all(lists[n] for n in names):
            continue
        out[form] = [_LIST.sub(lambda m: lists[m.group(1)][i % len(lists[m.group(1)])], form)
                     for i in range(len(lists[names[0]]))]
    return out


def load_plain_forms(domain: str, path: Optional[Path] = None) -> list[str]:
    from robot_nlu.data.yamlfile import load_mapping
    from robot_nlu.paths import config_dir
    data, check = load_mapping(path or config_dir() / "refusal" / "plain.yaml", "a plain-commands file")
    return check.strings(data, domain, required=False)


def plain_table(predicted: Sequence[Sequence[Command]], other: str) -> dict:
    return {"commands": len(predicted), "refused": _share(predicted, lambda p: _is_other(p, other)),
            "asked": _share(predicted, _asked)}


def bench_refusal(model: str, gold_files: Sequence[str] = ()) -> dict:
    import robot_nlu
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.records import read_jsonl
    from robot_nlu.data.slurp import load_slurp
    from robot_nlu.evaluation.devsets import real_dev_sets
    from robot_nlu.evaluation.harness import parse_each
    from robot_nlu.evaluation.metrics import evaluate, scoring_for
    from robot_nlu.nlu.opening import arena_for
    from robot_nlu.paths import data_dir
    parser = robot_nlu.open(model)
    domain, other = parser.domain, parser.domain.other_action
    train_config = json.loads((Path(model) / "config.json").read_text()).get("train_config", {})
    roles = scenario_roles(train_config)
    lines = load_slurp(domain)
    predicted, _ = parse_each(parser, [line.instruction.text for line in lines])
    by_scenario, by_role = defaultdict(list), defaultdict(list)
    for line, pred in zip(lines, predicted):
        role = roles.get(line.scenario, "train" if train_config.get("data", {}).get("slurp_repeat") else "unseen")
        by_scenario[(role, line.scenario)].append((line.instruction, pred))
        by_role[role].append((line.instruction, pred))
    out = {"model": str(model), "slurp": {}, "slurp_by_role": {}, "commands": {}, "plain": {}}
    for (role, scenario), rows in sorted(by_scenario.items()):
        out["slurp"][scenario] = {"role": role, **refusal_table(*zip(*rows), other)}
    for role, rows in sorted(by_role.items()):
        out["slurp_by_role"][role] = refusal_table(*zip(*rows), other)
    sets = dict(real_dev_sets(domain))
    people = data_dir() / "people" / f"{domain.name}_people.jsonl"
    if people.exists():
        sets["people"] = read_jsonl(people)
    for f in gold_files:
        sets[Path(f).stem] = read_jsonl(f)
    for name, gold in sets.items():
        preds, spans = parse_each(parser, [g.text for g in gold])
        m = evaluate(gold, preds, scoring_for(domain), spans)
        # as the evaluator counts them: commands, not instructions
        out["commands"][name] = {**refusal_table(gold, preds, other), "false_rejection": m.false_rejection,
                                 "false_acceptance": m.false_acceptance,
                                 "instruction_exact_match": round(m.instruction_exact_match, 4)}
    arena = arena_for("", model)[0] or load_arena("default")
    everything = []
    for form, texts in plain_commands(load_plain_forms(domain.name), arena.lists()).items():
        preds, _ = parse_each(parser, texts)
        out["plain"][form] = plain_table(preds, other)
        everything += preds
    out["plain"]["all"] = plain_table(everything, other)
    return out


def refusal_markdown(result: dict) -> str:
    def cell(v):
        return "" if v is None else f"{v:.3f}" if isinstance(v, float) else str(v)
    lines = [f"Model: `{result['model']}`", "", "| SLURP scenario | role | lines | out of domain | false acceptance "
             "| false rejection | asked first |", "|---|---|---|---|---|---|---|"]
    for scenario, r in result["slurp"].items():
        lines.append(f"| {scenario} | {r['role']} | {r['instructions']} | {r['out_of_domain']} | "
                     f"{cell(r['false_acceptance'])} | {cell(r['false_rejection'])} | {cell(r['asked'])} |")
    for role, r in result["slurp_by_role"].items():
        lines.append(f"| **all {role}** | | {r['instructions']} | {r['out_of_domain']} | "
                     f"{cell(r['false_acceptance'])} | {cell(r['false_rejection'])} | {cell(r['asked'])} |")
    lines += ["", "| real commands | instructions | instruction EM | false rejection (commands) | "
              "false acceptance (commands) | asked first |", "|---|---|---|---|---|---|"]
    for name, r in result["commands"].items():
        lines.append(f"| {name} | {r['instructions']} | {cell(r['instruction_exact_match'])} | "
                     f"{cell(r['false_rejection'])} | {cell(r['false_acceptance'])} | {cell(r['asked'])} |")
    lines += ["", "| plain command, in the arena's words | commands | refused | asked first |", "|---|---|---|---|"]
    for form, r in result.get("plain", {}).items():
        name = "**all**" if form == "all" else f"`{form}`"
        lines.append(f"| {name} | {r['commands']} | {cell(r['refused'])} | {cell(r['asked'])} |")
    return "\n".join(lines)
