"""Slot values grounded in the arena, the robot's semantic map: "the kitchen tabel" is the
arena's placement *kitchen table*, "a drink" its category *drink*, "mary" its person *mary*.

Which entities a slot may name follows from the kind of pronoun that may point back to it
(the domain's ``antecedents``): places name rooms, placements and locations; objects name
categories and objects; persons name people. Matches are tried from the surest down:

- exact: the value is an entity's name (articles, leading prepositions and possessives aside);
- category: the value is a category's plural or singular, and stays a category;
- lemma: the same, word by word lemmatised ("cokes", "the kitchen tables");
- spacing: the same letters spaced otherwise ("bed side table", "livingroom");
- within: an entity's name ends the value after at most two plain modifiers ("red cup");
- fuzzy: the one name within a typo's reach (Damerau-Levenshtein: one edit per five letters,
  a swap counting one), else RapidFuzz similarity above a threshold, so that ASR-style
  misspellings ("kitchen tabel", "mlik") still ground, and an ambiguous one does not.

An entity is written ``kind:name`` ("placement:kitchen table"); a value that grounds to
nothing keeps ``grounded`` empty and carries the closest entities as alternatives, for a
clarification question.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional, Sequence

import simplemma
from rapidfuzz import fuzz, process
from rapidfuzz.distance import DamerauLevenshtein

from robot_nlu.data.arena import Arena
from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.words import ARTICLES, POINTING, SPEAKER

# What each pronoun kind's slots may name in the arena, most specific last (a tie goes to it).
ENTITY_KINDS = {"place": ("room", "location", "placement"), "object": ("object", "category"),
                "person": ("name",)}
SCORES = {"exact": 1.0, "category": 1.0, "lemma": 0.95, "spacing": 0.95, "within": 0.9}
LEADING = frozenset(("to", "into", "in", "on", "onto", "at", "from", "for", "of", "inside", "near",
                     "towards", "toward", "by", "my", "your", "his", "her", "their", "our"))
# Words that make a value a description of something else ("the thing next to the pear").
RELATIONAL = frozenset(("of", "next", "to", "near", "on", "in", "at", "behind", "under", "beside",
                        "with", "between", "from", "for", "left", "right", "front"))


@dataclass(frozen=True)
class Grounding:
    entity: str = ""                   # "placement:kitchen table"; "" when nothing matches
    score: float = 0.0
    how: str = ""                      # exact, category, lemma, spacing, within, fuzzy
    alternatives: tuple[str, ...] = ()  # the closest entities, when nothing was close enough


def _lemmas(words: Sequence[str]) -> str:
    return " ".join(simplemma.lemmatize(w, lang="en") for w in words)


def _core(value: str) -> list[str]:
    """The value's words without leading articles, prepositions and possessives."""
    words = value.lower().split()
    while words and (words[0] in ARTICLES or words[0] in LEADING or words[0].endswith("'s")):
        words = words[1:]
    return words


class Grounder:
    def __init__(self, arena: Arena, domain: Domain, threshold: float = 0.85):
        self.arena, self.domain, self.threshold = arena, domain, threshold
        self.kinds = domain.slot_kinds()  # slot -> pronoun kind
        by_kind = {"room": arena.rooms, "placement": arena.placements, "location": arena.locations,
                   "object": arena.objects, "name": arena.names}
        self.entities: dict[str, dict[str, str]] = {}   # pronoun kind -> name -> entity
        self.lemmas: dict[str, dict[str, str]] = {}     # pronoun kind -> lemmatised name -> entity
        for pkind, kinds in ENTITY_KINDS.items():
            names: dict[str, str] = {}
            for k in kinds:
                if k == "category":
                    for c in arena.categories:
                        names[c.name] = names[c.singular] = f"category:{c.singular}"
                else:
                    for n in by_kind[k]:
                        names[n] = f"{k}:{n}"
            self.entities[pkind] = names
            self.lemmas[pkind] = {_lemmas(n.split()): e for n, e in names.items()}
        self._squashed = {k: {n.replace(" ", ""): e for n, e in names.items()} for k, names in self.entities.items()}

    def ground_value(self, slot: str, value: str) -> Grounding:
        """The arena entity ``value`` names as the slot's kind, or an empty Grounding."""
        pkind = self.kinds.get(slot)
        words = _core(value)
        if pkind not in self.entities or not words or " ".join(words) in POINTING.get(pkind, ()) \
                or " ".join(words) in SPEAKER:
            return Grounding()
        names, text = self.entities[pkind], " ".join(words)
        if text in names:
            e = names[text]
            return Grounding(e, 1.0, "category" if e.startswith("category:") else "exact")
        lemma = self.lemmas[pkind].get(_lemmas(words))
        if lemma:
            return Grounding(lemma, SCORES["lemma"], "lemma")
        spaced = self._squashed[pkind].get(text.replace(" ", ""))
        if spaced:  # "bed side table", "livingroom": the words of a name, spaced otherwise
            return Grounding(spaced, SCORES["spacing"], "spacing")
        within = self._within(pkind, words)
        if within:
            return Grounding(within, SCORES["within"], "within")
        return self._fuzzy(pkind, text)

    def _within(self, pkind: str, words: list[str]) -> Optional[str]:
        for start in range(1, min(3, len(words) - 1) + 1):
            head, modifiers = " ".join(words[start:]), words[:start]
            if head in self.entities[pkind] and not RELATIONAL.intersection(modifiers):
                return self.entities[pkind][head]
        return None

    def _fuzzy(self, pkind: str, text: str) -> Grounding:
        names = list(self.entities[pkind])
        # A typo is an edit or two (a swap counts one): the closest name within that many
        # edits wins, if no other name is as close.
        near = process.extract(text, names, scorer=DamerauLevenshtein.distance, limit=2)
        if near and near[0][1] <= max(1, len(text) // 5) and (len(near) == 1 or near[1][1] > near[0][1]):
            name, edits = near[0][0], near[0][1]
            return Grounding(self.entities[pkind][name], round(1 - edits / max(len(text), len(name)), 3), "fuzzy")
        best = process.extract(text, names, scorer=fuzz.ratio, limit=3)
        if best and best[0][1] >= 100 * self.threshold and (len(best) == 1 or best[1][1] < best[0][1]):
            return Grounding(self.entities[pkind][best[0][0]], round(best[0][1] / 100, 3), "fuzzy")
        close = tuple(dict.fromkeys(self.entities[pkind][n] for n, score, _ in best if score >= 60))
        return Grounding(alternatives=close)

    def ground_slot(self, slot: Slot) -> Slot:
        """The slot with its grounding; a pronoun grounds what it refers to."""
        g = self.ground_value(slot.name, slot.referent or slot.value)
        return replace(slot, grounded=g.entity, grounded_score=g.score)

    def ground(self, commands: Sequence[Command]) -> list[Command]:
        return [replace(c, slots=[self.ground_slot(s) for s in c.slots]) for c in commands]


def arena_for(spec: Optional[str], model: str) -> tuple[Optional[Arena], str]:
    """The arena to ground in and a note on where it came from: ``spec`` (a name, YAML file or
    CompetitionTemplate folder; "none" for no grounding) or, when empty, the arena the bundle
    was trained for, where that can still be read."""
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.yamlfile import ConfigError
    from robot_nlu.nlu.bundle import BundleError, train_config
    if spec and spec.strip().lower() == "none":
        return None, "no grounding (arena: none)"
    if spec:
        return load_arena(spec), f"arena {spec}"
    try:
        trained = str(train_config(model).get("arena", "default"))
        return load_arena(trained), f"arena {trained} (the model's)"
    except (BundleError, ConfigError, OSError) as exc:
        return None, f"no grounding: the model's arena cannot be read ({exc})"
