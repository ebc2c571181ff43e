"""The things that flow through the parser: Slot, Command, Instruction, and their JSONL form.

The JSONL form is the gold format of docs/annotation.md; generated instructions add
token-level fields (``tokens``, ``tags``, ``spans``) that the models train on.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Optional


@dataclass(frozen=True)
class Slot:
    name: str
    value: str
    referent: str = ""  # what a pronoun or "there" points at, empty if nothing
    # The arena entity the value (or its referent) names, "placement:kitchen table"; empty
    # when nothing matches or no arena was given (nlu/grounding.py), and how sure that is.
    grounded: str = ""
    grounded_score: float = 0.0


@dataclass
class Command:
    action: str
    slots: list[Slot] = field(default_factory=list)
    phrase: str = ""
    confidence: float = 1.0
    # Where the other-check was unsure (its score in the band of doubt): the in-domain action
    # the phrase is closest to, the command's own when it was accepted; to be confirmed with the
    # person before the robot acts or refuses. Empty where it was sure.
    closest: str = ""

    def slot_values(self) -> dict[str, str]:
        return {s.name: s.value for s in self.slots}

    def referents(self) -> dict[str, str]:
        return {s.name: s.referent for s in self.slots if s.referent}

    def to_json(self, digits: Optional[int] = 4) -> dict:
        """The JSON object of the parse output; ``digits=None`` keeps the confidence as it is
        (the executive's userdata, from which the skills get their commands)."""
        confidence = float(self.confidence)
        out = {"phrase": self.phrase, "action": self.action,
               "confidence": confidence if digits is None else round(confidence, digits),
               "slots": [{"name": s.name, "value": s.value, "referent": s.referent,
                          "grounded": s.grounded, "grounded_score": round(float(s.grounded_score), 3)}
                         for s in self.slots]}
        if self.closest:
            out["closest"] = self.closest
        return out

    @classmethod
    def from_json(cls, obj: dict) -> "Command":
        """The inverse of to_json (the executive's userdata and the parse CLI's output)."""
        return cls(action=obj["action"], phrase=obj.get("phrase", ""),
                   confidence=float(obj.get("confidence", 1.0)), closest=str(obj.get("closest", "")),
                   slots=[Slot(s["name"], s["value"], s.get("referent", ""), s.get("grounded", ""),
                               float(s.get("grounded_score", 0.0))) for s in obj.get("slots", [])])

    def to_gold(self) -> dict:
        return {"action": self.action, "slots": self.slot_values(), "referents": self.referents()}

    @classmethod
    def from_gold(cls, obj: dict) -> "Command":
        referents = obj.get("referents") or {}
        slots = [Slot(name, str(value), str(referents.get(name, "")))
                 for name, value in (obj.get("slots") or {}).items()]
        return cls(action=obj["action"], slots=slots, phrase=obj.get("phrase", ""))


@dataclass
class Instruction:
    """An utterance and its commands; token-level fields are present for generated data."""
    text: str
    commands: list[Command]
    id: str = ""
    tokens: Optional[list[str]] = None
    tags: Optional[list[str]] = None            # one IOB slot tag per token
    spans: Optional[list[tuple[int, int]]] = None  # token [start, end) of each command's phrase
    # Things named inside out-of-domain phrases that a later pronoun may point at
    # ("i lost my wallet, find it"): token [start, end) and slot name; not slots of any command.
    mentions: list[tuple[int, int, str]] = field(default_factory=list)

    def to_json(self) -> dict:
        obj = {"id": self.id, "text": self.text, "commands": [c.to_gold() for c in self.commands]}
        if self.tokens is not None:
            obj["tokens"] = self.tokens
            obj["tags"] = self.tags
            obj["spans"] = [list(s) for s in self.spans]
            obj["mentions"] = [list(m) for m in self.mentions]
        return obj

    @classmethod
    def from_json(cls, obj: dict) -> "Instruction":
        spans = obj.get("spans")
        return cls(text=obj["text"], id=obj.get("id", ""),
                   commands=[Command.from_gold(c) for c in obj.get("commands", [])],
                   tokens=obj.get("tokens"), tags=obj.get("tags"),
                   spans=[tuple(s) for s in spans] if spans is not None else None,
                   mentions=[tuple(m) for m in obj.get("mentions", [])])


def read_jsonl(path: str | Path) -> list[Instruction]:
    """Reads a gold or generated JSONL file; a bad line is an error naming file and line."""
    out = []
    with open(path, "rb") as fh:
        for lineno, raw in enumerate(fh, 1):
            try:
                line = raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                raise ValueError(f"{path}:{lineno}: not UTF-8 ({exc.reason} at byte {exc.start})") from None
            if not line.strip():
                continue
            try:
                out.append(Instruction.from_json(json.loads(line)))
            except (ValueError, KeyError, TypeError) as exc:
                raise ValueError(f"{path}:{lineno}: not a gold instruction: {exc}") from exc
    return out


def write_jsonl(path: str | Path, instructions: Iterable[Instruction]) -> int:
    n = 0
    with open(path, "w", encoding="utf-8") as fh:
        for ins in instructions:
            fh.write(json.dumps(ins.to_json(), ensure_ascii=False) + "\n")
            n += 1
    return n
