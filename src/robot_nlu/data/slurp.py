"""SLURP's requests to a home voice assistant (data/slurp/, CC BY 4.0) as gold instructions of
a domain: out of domain (`other`) unless data/slurp/robot_intents.yaml lists the line as a robot
command with its gold commands (docs/annotation.md, "Requests to a home assistant").

They are real negatives: what people ask a voice assistant is what a robot hears and must
refuse. Scenarios (email, calendar, music, ...) are kept with each line, so that training can
leave whole scenarios out for calibrating and scoring the other-check on requests of a kind it
never saw.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command, Instruction
from robot_nlu.data.text import normalize, tokenize
from robot_nlu.data.yamlfile import load_mapping
from robot_nlu.paths import data_dir


@dataclass(frozen=True)
class SlurpLine:
    instruction: Instruction
    scenario: str
    intent: str


def default_paths() -> tuple[Path, Path]:
    folder = data_dir() / "slurp"
    return folder / "devel.jsonl", folder / "robot_intents.yaml"


def load_slurp(domain: Domain, path: str | Path | None = None,
               intents_path: str | Path | None = None) -> list[SlurpLine]:
    """Every SLURP line as a gold instruction of ``domain``, with token-level fields (tokens,
    tags, one span a command) wherever the gold slots can be found among the words; a robot
    line whose slots cannot be has none, and is left out of training but not of scoring."""
    default_lines, default_intents = default_paths()
    path, intents_path = Path(path or default_lines), Path(intents_path or default_intents)
    data, check = load_mapping(intents_path, "a SLURP intent table")
    intents, listed = check.mapping(data, "intents"), data.get("lines") or {}
    out = []
    with open(path, encoding="utf-8") as fh:
        for lineno, raw in enumerate(fh, 1):
            if not raw.strip():
                continue
            try:
                obj = json.loads(raw)
                sid, text, scenario, intent = int(obj["slurp_id"]), str(obj["text"]), obj["scenario"], obj["intent"]
            except (ValueError, KeyError, TypeError) as exc:
                raise ValueError(f"{path}:{lineno}: not a SLURP line ({exc})") from None
            if intent not in intents:
                raise ValueError(f"{path}:{lineno}: intent {intent!r} is not in {intents_path}")
            gold = (listed.get(sid) or {}).get(domain.name)
            commands = [Command.from_gold(c) for c in gold] if gold else \
                [Command(_intent_action(intents[intent], domain, intents_path))]
            out.append(SlurpLine(_with_tokens(Instruction(normalize(text), commands, id=f"slurp/{sid}"), domain),
                                 str(scenario), str(intent)))
    return out


def _intent_action(entry, domain: Domain, where: Path) -> str:
    action = entry.get(domain.name) if isinstance(entry, dict) else None
    if action not in domain.labels:
        raise ValueError(f"{where}: {action!r} is no {domain.name} action (one of {', '.join(domain.labels)})")
    return action


def _with_tokens(ins: Instruction, domain: Domain) -> Instruction:
    """``ins`` with tokens, IOB tags and spans where that is unambiguous: one command over the
    whole line, each slot value found as words of it."""
    tokens = tokenize(ins.text)
    if len(ins.commands) != 1 or not tokens:
        return ins
    tags = ["O"] * len(tokens)
    for slot in ins.commands[0].slots:
        at = _find(tokens, tokenize(slot.value), tags)
        if at is None:
            return ins
        n = len(tokenize(slot.value))
        tags[at:at + n] = [f"B-{slot.name}"] + [f"I-{slot.name}"] * (n - 1)
    return Instruction(ins.text, ins.commands, ins.id, tokens, tags, [(0, len(tokens))])


def _find(tokens: Sequence[str], words: Sequence[str], tags: Sequence[str]) -> Optional[int]:
    """Where ``words`` stand among ``tokens`` on words no other slot has taken, or None."""
    n = len(words)
    for i in range(len(tokens) - n + 1 if n else 0):
        if list(tokens[i:i + n]) == list(words) and all(t == "O" for t in tags[i:i + n]):
            return i
    return None


def trainable(lines: Sequence[SlurpLine]) -> list[Instruction]:
    """The instructions of ``lines`` that carry tokens, tags and spans."""
    return [line.instruction for line in lines if line.instruction.tokens is not None]


def by_scenarios(lines: Sequence[SlurpLine], scenarios: Sequence[str]) -> list[SlurpLine]:
    wanted = set(scenarios)
    return [line for line in lines if line.scenario in wanted]


def scenarios_of(lines: Sequence[SlurpLine]) -> list[str]:
    return sorted({line.scenario for line in lines})
