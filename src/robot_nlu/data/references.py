"""Resolving pronouns and "there" against earlier commands of the same instruction.

An object pronoun resolves to an object, a person pronoun to a person, "there" to a place;
the domain says which slots hold which kind. "me" is the speaker and gets no referent. It
stands beside the records, below the parser, because the gold readers fill referents the
same way (data/huric.py).
"""
from __future__ import annotations

from typing import Sequence

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.words import POINTING, REFERRING, SPEAKER

# "meet jane ... and follow the woman": a definite description repeating an earlier person.
GENERIC_PERSON = {"person", "man", "woman", "guy", "girl", "boy", "lady", "gentleman", "child", "kid",
                  "visitor", "guest", "people", "someone"}


def _bare(value: str) -> str:
    # FBM3 spans carry prepositions: "to it", "for it" resolve like "it".
    words = value.split()
    return words[-1] if words else ""


def _only_points(value: str, words) -> bool:
    """"it", "to it", "for them": a short value whose last word is one of ``words``."""
    return len(value.split()) <= 2 and _bare(value) in words


def unresolved(command: Command, domain: Domain) -> list[Slot]:
    """The command's slots that only point back ("it", "him", "there", "here") and found nothing
    to point at: a skill given "it" as its object would search for an object named "it"."""
    kind_of = domain.slot_kinds()
    return [s for s in command.slots
            if not s.referent and s.name in kind_of and _only_points(s.value, POINTING[kind_of[s.name]])]


def resolve(commands: Sequence[Command], domain: Domain,
            mentions: Sequence[Sequence[Slot]] = ()) -> list[Command]:
    """Commands with referents filled in. ``mentions[i]`` are things named in phrase i that are
    not slots of its command (e.g. the wallet of "i lost my wallet"), also possible antecedents."""
    kind_of = domain.slot_kinds()
    latest: dict[str, str] = {}
    out = []
    for i, cmd in enumerate(commands):
        slots = []
        for s in cmd.slots:
            kind = kind_of.get(s.name)
            ref = s.referent
            if kind and not ref and _only_points(s.value, REFERRING[kind]):
                ref = latest.get(kind, "")
            elif (kind == "person" and not ref and s.value in GENERIC_PERSON
                  and f" the {s.value} " in f" {cmd.phrase} " and latest.get(kind, s.value) != s.value):
                ref = latest[kind]
            slots.append(Slot(s.name, s.value, ref))
        for s in list(slots) + list(mentions[i] if i < len(mentions) else ()):
            kind = kind_of.get(s.name)
            if not kind:
                continue
            if s.referent:
                latest[kind] = s.referent
            elif _bare(s.value) not in REFERRING[kind] and s.value not in SPEAKER:
                latest[kind] = s.value
        out.append(Command(cmd.action, slots, cmd.phrase, cmd.confidence, cmd.closest))
    return out
