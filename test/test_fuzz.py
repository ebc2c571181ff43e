"""10,000 randomised and hostile inputs through the parser: no exception but a clear
ValueError escapes, and every answer is well-formed."""
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robot_nlu.data.records import Command

WORDS = st.sampled_from(["go", "to", "the", "kitchen", "and", "bring", "me", "it", "coke", "then", "find",
                         "robot", "please", "'", "''", "--", ";", "DROP TABLE", "$(rm -rf /)", "\x00", "é", "日本"])
HOSTILE = st.one_of(
    st.text(max_size=300),                                                     # any unicode, control characters
    st.lists(WORDS, max_size=60).map(" ".join),                                # word salad, SQL/shell-looking
    st.builds(lambda w, n: " ".join([w] * n), WORDS, st.integers(0, 400)),      # repeated words, huge
    st.text(alphabet=st.characters(categories=["So", "Cs", "Co", "Cc"]), max_size=50),  # emoji, surrogates
)


@settings(max_examples=10_000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(HOSTILE)
def test_hostile_inputs_never_crash_the_parser(tiny, text):
    _, _, parser = tiny
    try:
        commands = parser.parse(text)
    except ValueError as exc:
        assert str(exc)
        return
    assert commands, "a parse never silently drops what was said"
    labels = set(parser.domain.labels)
    for c in commands:
        assert isinstance(c, Command) and c.action in labels and c.phrase
        assert 0.0 <= c.confidence <= 1.0
        assert all(s.name in parser.domain.allowed_slots.get(c.action, ()) and s.value for s in c.slots)
