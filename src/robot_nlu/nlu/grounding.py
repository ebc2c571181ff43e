"""Slot values grounded in the arena, the robot's semantic map: "the kitchen tabel" is the
arena's placement *kitchen table*, "a drink" its category *drink*, "mary" its person *mary*.

Which entities a slot may name follows from the kind of pronoun that may point back to it
(the domain's ``antecedents``): places name rooms, placements and locations; objects name
categories and objects; persons name people. Matches are tried from the surest down:

- exact: the value is an entity's name (articles, leading prepositions and possessives aside);
- category: the value is a category's plural or singular, and stays a category;
- lemma: the same, word by word lemmatised ("cokes", "the kitchen tables");
- spacing: the same letters spaced otherwise ("bed side table", "livingroom");
- within: the longest entity name inside a short value of plain words ("red cup", "coke can");
- fuzzy: the one name within a typo's reach (Damerau-Levenshtein: one edit per five letters,
  a swap counting one), else RapidFuzz similarity above a threshold, so that ASR-style
  misspellings ("kitchen tabel") still ground, and an ambiguous or short one ("hall": wall?)
  does not.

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
# Places every robot knows without a map entry ("go back home"); "here" and "there" are
# pointing words (words.POINTING) and never ground anyway.
OWN_PLACES = frozenset(("home", "back", "start", "starting point", "charging station"))
# Words that make a value a description of something else ("the thing next to the pear").
RELATIONAL = frozenset(("of", "next", "to", "near", "on", "in", "at", "behind", "under", "beside",
                        "with", "between", "from", "for", "left", "right", "front"))


@dataclass(frozen=True)
class Grounding:
    entity: str = ""                   # "placement:kitchen table"; "" when nothing matches
    score: float = 0.0
    how: str = ""                      # exact, category, lemma, spacing, within, fuzzy
    alternatives: tuple[str, ...] = ()  # the closest entities, when nothing was close enough


# Lemmas kept, the most recently asked: simplemma's module-level function keeps up to a
# million, so a server grounding endless distinct words would grow by megabytes an hour.
KEPT_LEMMAS = 4096
_LEMMATIZER = simplemma.Lemmatizer(cache_max_size=KEPT_LEMMAS)


def _lemmas(words: Sequence[str]) -> str:
    return " ".join(_LEMMATIZER.lemmatize(w, "en") for w in words)


def core(value: str) -> str:
    """The value as a name: "to the living room" -> "living room", "my wallet" -> "wallet"."""
    return " ".join(_core(value))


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
        self._names = {k: list(names) for k, names in self.entities.items()}  # what RapidFuzz searches

    def ground_value(self, slot: str, value: str) -> Grounding:
        """The arena entity ``value`` names as the slot's kind, or an empty Grounding."""
        pkind = self.kinds.get(slot)
        words = _core(value)
        text = " ".join(words)
        if pkind not in self.entities or not words or text in POINTING.get(pkind, ()) or text in SPEAKER \
                or (pkind == "place" and text in OWN_PLACES):
            return Grounding()
        names = self.entities[pkind]
        if text in names:
            e = names[text]
            return Grounding(e, 1.0, "category" if e.startswith("category:") else "exact")
        lemma = self.lemmas[pkind].get(_lemmas(words))
        if lemma:
            return Grounding(lemma, SCORES["lemma"], "lemma")
        spaced = self._squashed[pkind].get(text.replace(" ", ""))
        if spaced:  # "bed side table", "livingroom": the words of a name, spaced otherwise
            return Grounding(spaced, SCORES["spacing"], "spacing")
        typo = self._typo(pkind, text)
        if typo.entity or typo.alternatives:
            return typo
        within = self._within(pkind, words)
        if within:
            return Grounding(within, SCORES["within"], "within")
        return self._fuzzy(pkind, text)

    def _within(self, pkind: str, words: list[str]) -> Optional[str]:
        """The longest entity name inside a short value of plain words ("red cup" -> cup,
        "coke can" -> coke, "exit door" -> exit: the first of two equally long)."""
        if RELATIONAL.intersection(words) or len(words) > 4:
            return None
        names = self.entities[pkind]
        for n in range(len(words) - 1, 0, -1):
            for start in range(len(words) - n + 1):
                found = names.get(" ".join(words[start:start + n]))
                if found:
                    return found
        return None

    def _typo(self, pkind: str, text: str) -> Grounding:
        """A typo is an edit per five letters (a swap counts one): the closest name within that
        many edits, if no other name is as close (then both, as alternatives); shorter words
        are too easily another word."""
        allowed = len(text) // 5
        if not allowed:
            return Grounding()
        near = process.extract(text, self._names[pkind], scorer=DamerauLevenshtein.distance,
                               limit=2, score_cutoff=allowed)
        if not near:
            return Grounding()
        if len(near) > 1 and near[1][1] == near[0][1]:
            return Grounding(alternatives=tuple(self.entities[pkind][n] for n, _, _ in near))
        name, edits = near[0][0], near[0][1]
        return Grounding(self.entities[pkind][name], round(1 - edits / max(len(text), len(name)), 3), "fuzzy")

    def _fuzzy(self, pkind: str, text: str) -> Grounding:
        names = self._names[pkind]
        best = process.extract(text, names, scorer=fuzz.ratio, limit=2, score_cutoff=100 * self.threshold)
        if best and (len(best) == 1 or best[1][1] < best[0][1]):
            return Grounding(self.entities[pkind][best[0][0]], round(best[0][1] / 100, 3), "fuzzy")
        # Offered in a question: what resembles the value at all (WRatio also sees a part of a
        # name), ranked by that and by likeness as a whole together.
        close = process.extract(text, names, scorer=fuzz.WRatio, limit=10, score_cutoff=60)
        close = sorted(close, key=lambda c: -(c[1] + fuzz.ratio(text, c[0])))[:3]
        return Grounding(alternatives=tuple(dict.fromkeys(self.entities[pkind][n] for n, _, _ in close)))

    def ground_slot(self, slot: Slot) -> Slot:
        """The slot with its grounding; a pronoun grounds what it refers to."""
        g = self.ground_value(slot.name, slot.referent or slot.value)
        return replace(slot, grounded=g.entity, grounded_score=g.score)

    def ground(self, commands: Sequence[Command]) -> list[Command]:
        return [replace(c, slots=[self.ground_slot(s) for s in c.slots]) for c in commands]

