"""HuRIC 2.1 commands (``data/huric/*.jsonl``, every FrameNet frame kept) as our training records.

A frame mapping (``config/huric/DOMAIN.yaml``) says which frame becomes which action and which of
its frame elements become which slot; :func:`convert` turns one HuRIC record into an
:class:`~robot_nlu.data.records.Instruction` with the token-level fields that generated
instructions have (``tokens``, ``tags``, ``spans``, ``mentions``), so the trainer cannot tell the two
apart (see ``training/examples.py``).

The rules, in the order they apply:

1. Tokens are ``text.tokenize(text)``. Each HuRIC token is mapped to the tokens it became
   ("60" -> "sixty", "bath-tub" -> "bath tub", "'s" -> "s"); where the HuRIC surfaces do not
   tokenize to exactly our tokens, characters are aligned instead (difflib), so a HuRIC token
   maps to every token its characters landed in.
2. Frame elements that only name the robot ("you", "yourself": Agent, Perceiver, the mover of
   Motion) are ignored, so that one "could you" is not shared by two commands.
3. A frame lying inside an element of another frame ("the book that is on the table", a
   Being_located inside a Theme) is part of that element, not a command.
4. A command's phrase covers its lexical unit and its elements (first to last token). Frames
   sharing a lexical unit (a gapped verb: "go to the kitchen and then in the bathroom") take
   their own elements only after the first. A frame inside another's phrase is absorbed by it;
   a frame overlapping the previous phrase is merged into it when one of the two is ``other``,
   else starts after it. A relative clause ("that is on the table") right after a phrase joins it.
5. Phrases grow over adjacent request words of the mapping ("could you please", trailing
   "please"); connectives and anything else between phrases stay outside.
6. Mapped elements become slots (one value per slot and command, the first); in keyword style
   (GPSR) leading articles, possessives, demonstratives and prepositions are dropped from the
   value (tagged O), never its last word. An ``object`` element whose head word names a person
   becomes ``person`` where the action allows it (mapping ``person``). Where the mapping has
   ``object_place``, an object element that goes on after its head word with where the object
   lies ("the coke on the kitchen table") is two slots, the object and its place ("source" of
   grasp), unless the frame names that place itself, or (with the rule's ``arena``) the words
   after the preposition name no place of the arena ("the knife on the cutting board", a dish,
   stays one object): GPSR's convention (docs/annotation.md), as the generator says it.
7. Unmapped frames are ``other`` phrases without slots; their elements listed under ``mentions``
   are kept as ``Instruction.mentions`` where a later pronoun resolves to them. Text outside
   every frame that holds a verb besides the mapping's ``glue`` words ("i lost my ring in the
   living room", "and clean the mirror") is an ``other`` phrase too; its noun groups (by HuRIC's
   POS tags; a place after a preposition) are its mention candidates (``context_mentions``).
8. Referents of pronouns ("it", "them", "there", ...) are filled by ``data.references.resolve``,
   the parser's own resolution, over earlier slots and mentions.
"""
from __future__ import annotations

import difflib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from robot_nlu.data import yamlfile
from robot_nlu.data.domain import Domain, load_domain
from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.data.references import resolve
from robot_nlu.data.text import normalize, tokenize
from robot_nlu.paths import config_dir

# Elements made only of these words name the robot itself.
ADDRESSEE = frozenset({"you", "yourself", "robot"})
# First word of a clause that modifies what the previous phrase ends with.
RELATIVE = frozenset({"that", "which", "who", "whom", "where"})
# Actions that hand on what an earlier command took (GPSR take and place, FBM3 BRINGING and PLACING).
DELIVERING = frozenset({"take", "place", "BRINGING", "PLACING"})
CONTEXT_KINDS = ("thing", "place")
_NOUN_GROUP = ("JJ", "JJR", "JJS", "NN", "NNS", "NNP", "NNPS")


@dataclass(frozen=True)
class FrameRule:
    action: str
    elements: dict[str, str]    # frame element -> slot
    # The lexical unit's verb -> the action it makes the frame instead ("get the book from the
    # shelf" is a take), unless a later command delivers what it names ("get the phone and take
    # it to the bathroom": grasp, then take).
    verbs: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class PersonRule:
    """An element mapped to ``replaces`` whose head is one of ``words`` becomes ``slot``."""
    slot: str
    replaces: str
    words: frozenset[str]


@dataclass(frozen=True)
class PlaceRule:
    """An element of ``slot`` that says, after its head word, where the thing lies is two slots:
    the thing, and the place as ``into[action]``; ``between`` words ("that is") belong to neither.
    A ``relations`` phrase ("in front of", "on the left of") describes the thing: no split there.
    With an arena, only a phrase naming one of its places (a room, placement or location, by
    its name or the head noun of one, and not one of its objects) is the place: "the knife on
    the cutting board" stays one object, a cutting board being a dish (docs/annotation.md)."""
    slot: str
    prepositions: tuple[tuple[str, ...], ...]   # longest first
    between: tuple[tuple[str, ...], ...]
    relations: tuple[tuple[str, ...], ...]
    into: dict[str, str]                        # action -> slot of the place
    places: frozenset = frozenset()             # token tuples of the arena's place names
    heads: frozenset = frozenset()              # their head (last) words
    things: frozenset = frozenset()             # token tuples of the arena's object names

    def names_place(self, words: list[str]) -> bool:
        if not self.places:
            return True   # no arena: the preposition alone decides
        while len(words) > 1 and words[0] in _DETERMINERS:
            words = words[1:]
        # the longest start of the phrase that names something decides ("table near the wine
        # glass" is the table, "glass cabinet" a placement, "cutting board" a dish)
        for k in range(len(words), 0, -1):
            key = tuple(words[:k])
            if key in self.places:
                return True
            if key in self.things:
                return False
            if words[k - 1] in self.heads:
                return True
        return False


_DETERMINERS = frozenset({"the", "a", "an", "some", "my", "your", "his", "her", "their", "our",
                          "its", "this", "that", "these", "those"})


@dataclass(frozen=True)
class FrameMapping:
    domain: str
    frames: dict[str, FrameRule]
    mentions: dict[str, dict[str, str]] = field(default_factory=dict)  # other frame -> element -> slot
    person: Optional[PersonRule] = None
    strip_leading: tuple[tuple[str, ...], ...] = ()   # word sequences, longest first
    phrase_before: frozenset[str] = frozenset()
    phrase_after: frozenset[str] = frozenset()
    # Unannotated text with a verb ("i lost my ring in the living room") is an `other` phrase;
    # `glue` words around it are not ("robot listen", "thank you"), and its noun groups are
    # mentions of kind thing/place -> `context` slot.
    glue: frozenset[str] = frozenset()
    context: dict[str, str] = field(default_factory=dict)
    object_place: Optional[PlaceRule] = None


# ---- the mapping file -------------------------------------------------------------------
def load_mapping(domain_name: str, path: str | Path | None = None) -> FrameMapping:
    """``config/huric/DOMAIN.yaml`` (or ``path``), checked against the domain: a bad entry is a
    ConfigError naming file and line."""
    path = Path(path) if path is not None else config_dir() / "huric" / f"{domain_name}.yaml"
    data, check = yamlfile.load_mapping(path, "a HuRIC frame mapping")
    if data.get("domain") != domain_name:
        check.fail(data, "domain" if "domain" in data else None,
                   f"'domain' must be {domain_name!r}, got {data.get('domain')!r}")
    domain = load_domain(domain_name)

    frames = {}
    table = check.mapping(data, "frames")
    for name, entry in table.items():
        if not isinstance(entry, dict):
            check.fail(table, name, f"frame '{name}' must be a mapping with 'action' and 'elements'")
        action = entry.get("action")
        if action not in domain.actions:
            check.fail(entry, "action" if "action" in entry else None,
                       f"frame '{name}': action {action!r} is not an action of {domain.name}"
                       f" ({', '.join(domain.actions)})")
        elements = check.mapping(entry, "elements")
        for element, slot in elements.items():
            if not domain.allows(action, slot):
                check.fail(elements, element, f"frame '{name}': element '{element}' -> slot {slot!r},"
                                              f" which {action} may not carry ({', '.join(domain.allowed_slots[action])})")
        verbs = check.mapping(entry, "verbs", required=False)
        for verb, instead in verbs.items():
            if instead not in domain.actions or not all(domain.allows(instead, s) for s in elements.values()):
                check.fail(verbs, verb, f"frame '{name}': verb '{verb}' -> {instead!r}, which is no action of "
                                        f"{domain.name} carrying all of {', '.join(elements.values())}")
        frames[str(name)] = FrameRule(action, {str(e): s for e, s in elements.items()},
                                      {str(v).lower(): str(a) for v, a in verbs.items()})

    mentions = {}
    table = check.mapping(data, "mentions", required=False)
    for name, elements in table.items():
        if name in frames:
            check.fail(table, name, f"frame '{name}' is mapped to a command; its elements are slots")
        if not isinstance(elements, dict):
            check.fail(table, name, f"mentions of '{name}' must map elements to slots")
        for element, slot in elements.items():
            if slot not in domain.slots:
                check.fail(elements, element, f"mention '{name}.{element}': unknown slot {slot!r}")
        mentions[str(name)] = {str(e): s for e, s in elements.items()}

    person = None
    entry = check.mapping(data, "person", required=False)
    if entry:
        for key in ("slot", "replaces"):
            if entry.get(key) not in domain.slots:
                check.fail(entry, key if key in entry else None, f"person.{key} must be a slot of {domain.name}")
        words = set(check.strings(entry, "words"))
        if entry.get("arena"):
            from robot_nlu.data.arena import load_arena
            words |= {n for n in load_arena(entry["arena"]).names if " " not in n}
        person = PersonRule(entry["slot"], entry["replaces"], frozenset(w.lower() for w in words))

    context = check.mapping(data, "context_mentions", required=False)
    for kind, slot in context.items():
        if kind not in CONTEXT_KINDS or slot not in domain.slots:
            check.fail(context, kind, f"context_mentions: '{kind}: {slot}' must map one of"
                                      f" {', '.join(CONTEXT_KINDS)} to a slot of {domain.name}")
    strip = [tuple(tokenize(s)) for s in check.strings(data, "strip_leading", required=False)]
    return FrameMapping(object_place=_place_rule(check, data, domain),
        domain=domain_name, frames=frames, mentions=mentions, person=person,
        strip_leading=tuple(sorted(set(strip), key=len, reverse=True)),
        phrase_before=frozenset(check.strings(data, "phrase_before", required=False)),
        phrase_after=frozenset(check.strings(data, "phrase_after", required=False)),
        glue=frozenset(check.strings(data, "glue", required=False)),
        context={str(k): v for k, v in context.items()})


def _place_rule(check, data: dict, domain: Domain) -> Optional[PlaceRule]:
    entry = check.mapping(data, "object_place", required=False)
    if not entry:
        return None
    if entry.get("slot") not in domain.slots:
        check.fail(entry, "slot" if "slot" in entry else None, f"object_place.slot must be a slot of {domain.name}")
    into = check.mapping(entry, "into")
    for action, slot in into.items():
        if action not in domain.actions or not domain.allows(action, entry["slot"]) or not domain.allows(action, slot):
            check.fail(into, action, f"object_place.into: '{action}: {slot}' must name an action of"
                                     f" {domain.name} that carries both {entry['slot']!r} and {slot!r}")

    def phrases(key, required):
        return tuple(sorted({tuple(tokenize(s)) for s in check.strings(entry, key, required=required)},
                            key=len, reverse=True))
    places = heads = things = frozenset()
    if entry.get("arena"):
        from robot_nlu.data.arena import load_arena
        lists = load_arena(entry["arena"]).lists()
        places = frozenset(tuple(tokenize(n)) for k in ("room", "placement", "location") for n in lists.get(k, ()))
        heads = frozenset(p[-1] for p in places if p)
        things = frozenset(tuple(tokenize(n)) for n in lists.get("object", ()))
    return PlaceRule(entry["slot"], phrases("prepositions", True), phrases("between", False),
                     phrases("relations", False), {str(a): s for a, s in into.items()},
                     places, heads, things)


# ---- token alignment --------------------------------------------------------------------
def align(text: str, surfaces: list[str]) -> tuple[list[str], list[tuple[int, int]]]:
    """Our tokens of ``text`` and, per HuRIC surface, the token range [a, b) it became
    ((k, k) when it became nothing, e.g. punctuation)."""
    ours = tokenize(text)
    pieces = [tokenize(s) for s in surfaces]
    if [w for p in pieces for w in p] == ours:
        out, k = [], 0
        for p in pieces:
            out.append((k, k + len(p)))
            k += len(p)
        return ours, out
    # Characters of our tokens vs characters of the surfaces, both without spaces.
    our_chars = "".join(ours)
    owner = [i for i, w in enumerate(ours) for _ in w]
    their_chars = "".join(normalize(s).replace(" ", "") for s in surfaces)
    their_owner = [j for j, s in enumerate(surfaces) for _ in normalize(s).replace(" ", "")]
    hits: dict[int, list[int]] = {}
    matcher = difflib.SequenceMatcher(None, their_chars, our_chars, autojunk=False)
    for a, b, n in matcher.get_matching_blocks():
        for d in range(n):
            hits.setdefault(their_owner[a + d], []).append(owner[b + d])
    out, k = [], 0
    for j in range(len(surfaces)):
        if j in hits:
            out.append((min(hits[j]), max(hits[j]) + 1))
            k = out[-1][1]
        else:
            out.append((k, k))
    return ours, out


# ---- conversion -------------------------------------------------------------------------
@dataclass
class _Frame:
    name: str
    lu: tuple[int, int]                     # token range of the lexical unit
    elements: list[tuple[str, int, int, int]]  # (type, start, end, head token)
    index: int                              # order in the record
    start: int = 0
    end: int = 0
    absorbed: bool = False


def _span(ids, ranges) -> Optional[tuple[int, int]]:
    parts = [ranges[i] for i in ids if i in ranges and ranges[i][0] < ranges[i][1]]
    if not parts:
        return None
    return min(p[0] for p in parts), max(p[1] for p in parts)


def _frames(record: dict, tokens: list[str], ranges: dict, mapping: FrameMapping) -> list[_Frame]:
    out = []
    for k, fr in enumerate(record.get("frames") or []):
        lu = _span(fr["lexical_unit"], ranges)
        elements = []
        for el in fr.get("elements") or []:
            span = _span(el["tokens"], ranges)
            if span is None or all(t in ADDRESSEE for t in tokens[span[0]:span[1]]):
                continue
            head = ranges.get(el.get("head"))
            head_tok = head[1] - 1 if head and span[0] <= head[0] < head[1] <= span[1] else span[1] - 1
            elements.append((el["type"], span[0], span[1], head_tok))
        if lu is None and not elements:
            continue
        lu = lu or (elements[0][1], elements[0][1])
        # The same element twice ("go to the kitchen and then in the bathroom": two Goals of
        # one Motion) is two commands: the second shares the lexical unit, as a gapped verb.
        pieces, seen = [[]], set()
        for el in sorted(elements, key=lambda e: e[1]):
            if el[0] in seen and fr["name"] in mapping.frames:
                pieces.append([])
                seen = set()
            seen.add(el[0])
            pieces[-1].append(el)
        for piece in pieces:
            out.append(_Frame(fr["name"], lu, piece, k))
    return out


def _layout(frames: list[_Frame], tokens: list[str], mapping: FrameMapping) -> list[_Frame]:
    """The frames that are phrases, in order, with non-overlapping [start, end)."""
    # Rule 3: inside another frame's element -> part of it.
    live = []
    for f in frames:
        lo = min([f.lu[0]] + [e[1] for e in f.elements])
        hi = max([f.lu[1]] + [e[2] for e in f.elements])
        if any(g is not f and any(e[1] <= lo and hi <= e[2] for e in g.elements) for g in frames):
            continue
        live.append(f)
    # Rule 4: extents; a shared lexical unit counts for its first frame only.
    seen_lu = set()
    for f in live:
        parts = [(e[1], e[2]) for e in f.elements]
        if f.lu not in seen_lu or not parts:
            parts.append(f.lu)
        seen_lu.add(f.lu)
        f.start, f.end = min(p[0] for p in parts), max(p[1] for p in parts)
    live.sort(key=lambda f: (f.start, -f.end, f.index))
    out: list[_Frame] = []
    for f in live:
        if out and f.end <= out[-1].end:            # inside the previous phrase: absorbed
            continue
        if out and f.start < out[-1].end:           # overlapping
            prev = out[-1]
            if f.name not in mapping.frames or prev.name not in mapping.frames:
                if prev.name not in mapping.frames and f.name in mapping.frames:
                    prev.name, prev.elements = f.name, f.elements
                prev.end = f.end
                continue
            f.start = prev.end
        if (out and f.name not in mapping.frames and out[-1].end == f.start
                and tokens[f.start] in RELATIVE):   # a relative clause joins its noun's phrase
            out[-1].end = f.end
            continue
        out.append(f)
    # Rule 5: request words around each phrase.
    for i, f in enumerate(out):
        floor = out[i - 1].end if i else 0
        while f.start > floor and tokens[f.start - 1] in mapping.phrase_before:
            f.start -= 1
        ceil = out[i + 1].start if i + 1 < len(out) else len(tokens)
        while f.end < ceil and tokens[f.end] in mapping.phrase_after:
            f.end += 1
    return out


def _context_phrases(phrases: list[_Frame], tokens: list[str], pos: list[str],
                     mapping: FrameMapping, whole_spans: bool) -> list[_Frame]:
    """Rule 7, unannotated text: runs outside every phrase that hold a verb besides glue words are `other`
    phrases; their noun groups are mention candidates (after a preposition: a place)."""
    inside = {i for f in phrases for i in range(f.start, f.end)}
    out, i = [], 0
    while i < len(tokens):
        if i in inside:
            i += 1
            continue
        a = i
        while i < len(tokens) and i not in inside:
            i += 1
        b = i
        while a < b and tokens[a] in mapping.glue:
            a += 1
        while b > a and tokens[b - 1] in mapping.glue:
            b -= 1
        if not any(pos[k].startswith("VB") and tokens[k] not in mapping.glue for k in range(a, b)):
            continue
        elements, k = [], a
        while k < b:
            if pos[k] in _NOUN_GROUP:
                s = k
                while k < b and pos[k] in _NOUN_GROUP:
                    k += 1
                e = k
                while e > s and not pos[e - 1].startswith("NN"):
                    e -= 1
                if e > s:
                    d = s - 1
                    while d >= a and pos[d] in ("DT", "PDT", "PRP$", "CD"):
                        d -= 1
                    kind = "place" if d >= a and pos[d] in ("IN", "TO") else "thing"
                    # Span style keeps the determiners ("my ring"); keyword style drops them.
                    elements.append((kind, d + 1 if whole_spans else s, e, e - 1))
            else:
                k += 1
        out.append(_Frame("", (a, a), elements, -1, a, b))
    return out


def _phrase_at(tokens: list[str], i: int, phrases, end: Optional[int] = None) -> int:
    """The length of the first of ``phrases`` (word tuples, longest first) said at token ``i``
    and, with ``end``, ending before it; 0 if none is."""
    return next((len(w) for w in phrases
                 if (end is None or i + len(w) < end) and tuple(tokens[i:i + len(w)]) == w), 0)


def _value_range(a: int, b: int, tokens: list[str], domain: Domain, mapping: FrameMapping) -> int:
    """Where a keyword-style value starts once its leading function words are dropped."""
    if domain.span_style != "keyword":
        return a
    while n := _phrase_at(tokens, a, mapping.strip_leading, end=b):
        a += n
    return a


def _slot_name(slot: str, head: int, tokens, action: Optional[str], domain: Domain,
               mapping: FrameMapping) -> str:
    rule = mapping.person
    if rule and slot == rule.replaces and tokens[head] in rule.words:
        if action is None or domain.allows(action, rule.slot):
            return rule.slot
    return slot


def _place_split(slot: str, a: int, b: int, head: int, tokens: list[str], action: Optional[str],
                 named: set, rule: Optional[PlaceRule]) -> list[tuple[str, int, int]]:
    """The element [a, b) of ``slot`` as (slot, start, end) pieces: itself, or the thing and
    where it lies (rule 6). ``named``: the slots the frame's own elements give. The place ends
    where a second one begins ("the bed in the bedroom" -> "bed"), as the generator's
    "{source $furniture} in the $room" says it."""
    place = rule.into.get(action) if rule and slot == rule.slot else None
    if place is None or place in named:
        return [(slot, a, b)]
    for p in range(max(head + 1, a + 1), b - 1):
        q = p + _phrase_at(tokens, p, rule.between)
        n = 0 if _phrase_at(tokens, q, rule.relations) else _phrase_at(tokens, q, rule.prepositions)
        if n and q + n < b:
            end = next((i for i in range(q + n + 1, b) if _phrase_at(tokens, i, rule.prepositions)), b)
            if rule.names_place(tokens[q + n:end]):
                return [(slot, a, p), (place, q + n, end)]
    return [(slot, a, b)]


def convert(record: dict, domain: Domain, mapping: FrameMapping) -> Instruction:
    """One HuRIC record (a line of ``data/huric/*.jsonl``) as an annotated Instruction."""
    if mapping.domain != domain.name:
        raise ValueError(f"mapping is for {mapping.domain}, domain is {domain.name}")
    text = record["text"]
    tokens, ranges_list = align(text, [t["surface"] for t in record["tokens"]])
    ranges = {t["id"]: r for t, r in zip(record["tokens"], ranges_list)}
    pos = [""] * len(tokens)
    for t, (a, b) in zip(record["tokens"], ranges_list):
        pos[a:b] = [t.get("pos") or ""] * (b - a)
    phrases = _layout(_frames(record, tokens, ranges, mapping), tokens, mapping)
    phrases = sorted(phrases + _context_phrases(phrases, tokens, pos, mapping,
                                                        domain.span_style == "span"), key=lambda f: f.start)

    tags = ["O"] * len(tokens)
    commands, spans, mention_slots, candidates = [], [], [], []
    delivering = {a for r in mapping.frames.values() for a in r.verbs.values()} | \
        {r.action for r in mapping.frames.values() if r.action in DELIVERING}
    for k, f in enumerate(phrases):
        rule = mapping.frames.get(f.name)
        action = rule.action if rule else domain.other_action
        if rule and rule.verbs and f.lu[1] > f.lu[0] and tokens[f.lu[0]] in rule.verbs and not any(
                mapping.frames.get(g.name) and mapping.frames[g.name].action in delivering for g in phrases[k + 1:]):
            action = rule.verbs[tokens[f.lu[0]]]
        table = rule.elements if rule else mapping.mentions.get(f.name, {}) if f.name else mapping.context
        used, slots, found = set(), [], []
        named = {table.get(e[0]) for e in f.elements}
        for etype, a0, b0, head in sorted(f.elements, key=lambda e: e[1]):
            slot = table.get(etype)
            if slot is None or a0 < f.start or b0 > f.end:
                continue
            slot = _slot_name(slot, head, tokens, rule and action, domain, mapping)
            # Mention frames (action other) carry no place slot: their elements stay whole.
            for slot, a, b in _place_split(slot, a0, b0, head, tokens, action, named, mapping.object_place):
                a = _value_range(a, b, tokens, domain, mapping)
                if slot in used or (rule and any(t != "O" for t in tags[a:b])):
                    continue
                used.add(slot)
                found.append((slot, a, b))
                if rule:
                    tags[a:b] = [f"B-{slot}"] + [f"I-{slot}"] * (b - a - 1)
        values = [Slot(s, " ".join(tokens[a:b])) for s, a, b in found]
        slots = values if rule else []
        commands.append(Command(action, slots, phrase=" ".join(tokens[f.start:f.end])))
        mention_slots.append([] if rule else values)
        candidates.append([] if rule else found)
        spans.append((f.start, f.end))

    commands = resolve(commands, domain, mention_slots)
    # Keep a mention only where a later command's pronoun points at it.
    mentions = []
    kinds = domain.slot_kinds()
    for i, found in enumerate(candidates):
        for slot, a, b in found:
            value = " ".join(tokens[a:b])
            if any(s.referent == value and kinds.get(s.name) == kinds.get(slot)
                   for c in commands[i + 1:] for s in c.slots):
                mentions.append((a, b, slot))
    return Instruction(text=text, commands=commands, id=record.get("id", ""), tokens=tokens,
                       tags=tags, spans=spans, mentions=mentions)


def load_huric(path: str | Path, domain: Domain, mapping: Optional[FrameMapping] = None) -> list[Instruction]:
    """Every line of a HuRIC JSONL file, converted; a bad line is an error naming file and line."""
    mapping = mapping or load_mapping(domain.name)
    out = []
    with open(path, encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                out.append(convert(json.loads(line), domain, mapping))
            except (ValueError, KeyError, TypeError, IndexError) as exc:
                raise ValueError(f"{path}:{lineno}: not a HuRIC record: {exc!r}") from exc
    return out
