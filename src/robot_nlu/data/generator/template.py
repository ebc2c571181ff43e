"""The template language of our grammars, parsed once into a small tree and then sampled.

    word            a literal word, tagged O (or with the enclosing slot)
    (a b|c|)        alternatives; an empty one makes the group optional
    $name           a lexicon entry of the grammar, or an arena list ($room, $object, ...)
    {slot ...}      everything inside is the value of ``slot`` (IOB: B- on the first token)
    @object         a pronoun for an earlier command's object (@person, @place likewise);
                    a template holding one is only used when such an antecedent exists
    @person=them    the same, always said with that word (the official GPSR generator's
                    "find them" is a person however the sampler would say it); a possessive
                    pronoun ("answer {person @person=his} question") is the slot as said

Each construct is one small frozen record: Word, Seq, Alt, Ref, SlotNode, Pro.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterator, Tuple, Union

from robot_nlu.data.domain import PRONOUN_KINDS
from robot_nlu.data.words import POSSESSIVE_PRONOUNS, PRONOUNS


@dataclass(frozen=True, eq=False)  # compared by identity: the same word twice is two nodes
class Word:
    text: str


@dataclass(frozen=True, eq=False)
class Seq:
    items: Tuple["Node", ...]


@dataclass(frozen=True, eq=False)
class Alt:
    options: Tuple["Node", ...]


@dataclass(frozen=True, eq=False)
class Ref:
    name: str             # a lexicon entry or an arena list


@dataclass(frozen=True, eq=False)
class SlotNode:
    name: str
    inner: "Node"


@dataclass(frozen=True, eq=False)
class Pro:
    kind: str             # "object", "person" or "place"
    said: str = ""        # the pronoun's word when the template fixes it


Node = Union[Word, Seq, Alt, Ref, SlotNode, Pro]

_TOKEN = re.compile(r"\s*(\(|\)|\||\{|\}|\$[a-z_][a-z0-9_]*|@[a-z_]+(?:=[a-z]+)?|[^\s(){}|$@]+)")


class TemplateError(ValueError):
    pass


def parse(text: str):
    """Parses one template string into a node tree."""
    tokens = _tokens(text)
    node, pos = _sequence(tokens, 0, text, closers=())
    if pos != len(tokens):
        raise TemplateError(f"unexpected '{tokens[pos]}' in template: {text!r}")
    return node


def _tokens(text: str) -> list[str]:
    out, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise TemplateError(f"cannot read template at '{text[pos:]}': {text!r}")
        out.append(m.group(1))
        pos = m.end()
    return out


def _sequence(tokens, pos, text, closers):
    items = []
    while pos < len(tokens) and tokens[pos] not in closers:
        tok = tokens[pos]
        if tok == "(":
            alternatives, pos = [], pos + 1
            while True:
                alt, pos = _sequence(tokens, pos, text, closers=("|", ")"))
                alternatives.append(alt)
                if pos >= len(tokens):
                    raise TemplateError(f"unclosed '(' in template: {text!r}")
                pos += 1
                if tokens[pos - 1] == ")":
                    break
            items.append(Alt(tuple(alternatives)))
        elif tok == "{":
            if pos + 1 >= len(tokens) or not re.fullmatch(r"[a-z_]+", tokens[pos + 1]):
                raise TemplateError(f"'{{' must be followed by a slot name: {text!r}")
            name = tokens[pos + 1]
            inner, pos = _sequence(tokens, pos + 2, text, closers=("}",))
            if pos >= len(tokens):
                raise TemplateError(f"unclosed '{{' in template: {text!r}")
            items.append(SlotNode(name, inner))
            pos += 1
        elif tok in (")", "|", "}"):
            raise TemplateError(f"unexpected '{tok}' in template: {text!r}")
        elif tok.startswith("$"):
            items.append(Ref(tok[1:]))
            pos += 1
        elif tok.startswith("@"):
            kind, _, said = tok[1:].partition("=")
            if kind not in PRONOUN_KINDS:
                raise TemplateError(f"unknown pronoun kind '@{kind}' (use "
                                    f"{', '.join('@' + k for k in PRONOUN_KINDS)}): {text!r}")
            sayable = PRONOUNS[kind] | POSSESSIVE_PRONOUNS.get(kind, frozenset())
            if said and said not in sayable:
                raise TemplateError(f"'{said}' is not a pronoun of kind {kind} "
                                    f"({', '.join(sorted(sayable))}): {text!r}")
            items.append(Pro(kind, said))
            pos += 1
        else:
            items.append(Word(tok.lower()))
            pos += 1
    return (items[0] if len(items) == 1 else Seq(tuple(items))), pos


def walk(node: Node) -> Iterator[Node]:
    """Yields every node of a tree (for validation: slots used, references, pronouns)."""
    yield node
    if isinstance(node, Seq):
        for child in node.items:
            yield from walk(child)
    elif isinstance(node, Alt):
        for child in node.options:
            yield from walk(child)
    elif isinstance(node, SlotNode):
        yield from walk(node.inner)
