"""The closed-class words that the generator, the parser's reference resolution and the
metrics must agree on: one table, so "it" cannot be a pronoun to one and a name to another."""
from __future__ import annotations

ARTICLES = ("the", "a", "an", "some")
# A pronoun of each kind points back to an earlier slot of that kind (domain.antecedents).
PRONOUNS = {"object": frozenset({"it", "them", "this", "that", "these", "those", "one"}),
            "person": frozenset({"him", "her", "them", "they"}),
            "place": frozenset({"there"})}
# The speaker: never resolved against earlier commands.
SPEAKER = frozenset({"me", "us", "myself", "here"})
# Possessive pronouns that stand for a person's slot ("answer his question": person=his, its
# referent the person named before).
POSSESSIVE_PRONOUNS = {"person": frozenset({"his", "her", "their"})}
# What points back at an earlier slot of its kind: the pronouns and the possessive ones.
REFERRING = {kind: words | POSSESSIVE_PRONOUNS.get(kind, frozenset()) for kind, words in PRONOUNS.items()}
# Words that only point: "here" never takes an antecedent, yet a skill cannot go to "here"
# unless something says where that is.
POINTING = {**REFERRING, "place": PRONOUNS["place"] | {"here"}}


def slot_value(name: str, words, keyword_style: bool) -> str:
    """A slot's value as its words say it; in keyword-style domains a person named with a
    possessive is the person ("answer max's question": person max), as leading possessives
    are left out of keyword slots."""
    value = " ".join(words)
    if keyword_style and name == "person" and value.endswith("'s") and len(value) > 2 and " " not in value:
        return value[:-2]
    return value
