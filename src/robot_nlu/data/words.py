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
# Words that only point: "here" never takes an antecedent, yet a skill cannot go to "here"
# unless something says where that is.
POINTING = {**PRONOUNS, "place": PRONOUNS["place"] | {"here"}}
