"""A domain: its actions, slot types, which slots each action may carry, and its span style."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from robot_nlu.data.yamlfile import load_mapping
from robot_nlu.paths import config_dir

SPAN_STYLES = ("keyword", "span")
PRONOUN_KINDS = ("object", "person", "place")


@dataclass(frozen=True)
class Domain:
    name: str
    span_style: str
    other_action: str
    slots: tuple[str, ...]
    allowed_slots: dict[str, tuple[str, ...]]  # action -> slots it may carry
    # pronoun kind ("object", "person", "place") -> slots it may refer back to
    antecedents: dict[str, tuple[str, ...]] = field(default_factory=dict)

    @property
    def actions(self) -> tuple[str, ...]:
        """In-domain actions, in file order (``other`` excluded)."""
        return tuple(self.allowed_slots)

    @property
    def labels(self) -> tuple[str, ...]:
        """Every action a command may have, ``other`` last."""
        return self.actions + (self.other_action,)

    def slot_kinds(self) -> dict[str, str]:
        """Slot -> the pronoun kind that may point back to it (the inverse of ``antecedents``)."""
        return {slot: kind for kind, slots in self.antecedents.items() for slot in slots}

    def allows(self, action: str, slot: str) -> bool:
        return slot in self.allowed_slots.get(action, ())

    def to_dict(self) -> dict:
        return {"name": self.name, "span_style": self.span_style, "other_action": self.other_action,
                "slots": list(self.slots), "allowed_slots": {a: list(s) for a, s in self.allowed_slots.items()},
                "antecedents": {k: list(v) for k, v in self.antecedents.items()}}

    @classmethod
    def from_dict(cls, d: dict) -> "Domain":
        """The inverse of to_dict (a bundle carries its domain, so it loads without config/)."""
        return cls(d["name"], d["span_style"], d["other_action"], tuple(d["slots"]),
                   {a: tuple(s) for a, s in d["allowed_slots"].items()},
                   {k: tuple(v) for k, v in d.get("antecedents", {}).items()})

    def iob_tags(self) -> tuple[str, ...]:
        return ("O",) + tuple(f"{p}-{s}" for s in self.slots for p in ("B", "I"))


def load_domain(path_or_name: str | Path) -> Domain:
    """Loads ``config/domains/NAME.yaml`` by name, or any domain YAML by path."""
    path = Path(path_or_name)
    if not path.suffix:
        path = config_dir() / "domains" / f"{path_or_name}.yaml"
    data, check = load_mapping(path, "a domain file")
    name = data.get("name")
    if not isinstance(name, str) or not name:
        check.fail(data, "name" if "name" in data else None, "'name' must be a non-empty string")
    style = data.get("span_style")
    if style not in SPAN_STYLES:
        check.fail(data, "span_style" if "span_style" in data else None,
                   f"'span_style' must be one of {', '.join(SPAN_STYLES)}, got {style!r}")
    other = data.get("other_action", "other")
    slots = check.strings(data, "slots")
    actions = check.mapping(data, "actions")
    allowed = {}
    for action, action_slots in actions.items():
        if not isinstance(action_slots, list):
            check.fail(actions, action, f"action '{action}' must list its slots")
        for i, slot in enumerate(action_slots):
            if slot not in slots:
                check.fail(action_slots, i, f"action '{action}' names unknown slot {slot!r}"
                                            f" (slots are: {', '.join(slots)})")
        allowed[str(action)] = tuple(action_slots)
    if other in allowed:
        check.fail(actions, other, f"'{other}' is the out-of-domain action and carries no slots")
    antecedents = {}
    ante = check.mapping(data, "antecedents", required=False)
    for kind, kind_slots in ante.items():
        if kind not in PRONOUN_KINDS:
            check.fail(ante, kind, f"unknown pronoun kind '{kind}' (known: {', '.join(PRONOUN_KINDS)})")
        for slot in check.strings(ante, kind):
            if slot not in slots:
                check.fail(ante, kind, f"antecedent slot {slot!r} is not a slot of the domain")
        antecedents[kind] = tuple(ante[kind])
    return Domain(name=name, span_style=style, other_action=other, slots=tuple(slots),
                  allowed_slots=allowed, antecedents=antecedents)
