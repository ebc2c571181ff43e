"""One reading of IOB tags for the parser, the generator and the metric (seqeval's)."""
from hypothesis import given
from hypothesis import strategies as st
from seqeval.metrics.sequence_labeling import get_entities

from robot_nlu.data.iob import Run, runs
from robot_nlu.nlu.networks import slots_from_tags, spans_from_tags

TAGS = st.lists(st.sampled_from(["O", "B-a", "I-a", "B-b", "I-b"]), max_size=12)


def test_runs_of_a_command():
    tags = ["B-object", "I-object", "O", "B-person"]
    assert runs(tags) == [Run("object", 0, 2), Run("person", 3, 4)]
    assert [(s.name, s.value) for s in slots_from_tags(["the", "milk", "for", "mary"], tags)] == [
        ("object", "the milk"), ("person", "mary")]


def test_a_new_label_starts_a_new_run_even_without_b():
    assert runs(["B-b", "I-a"]) == [Run("b", 0, 1), Run("a", 1, 2)]  # the generator once dropped the a
    assert spans_from_tags(["O", "I-cmd", "I-cmd", "B-cmd"]) == [(1, 3), (3, 4)]


@given(TAGS)
def test_parser_slots_are_the_runs_the_metric_scores(tags):
    tokens = [f"w{i}" for i in range(len(tags))]
    expected = [(name, " ".join(tokens[a:b + 1])) for name, a, b in get_entities(tags)]
    assert [(s.name, s.value) for s in slots_from_tags(tokens, tags)] == expected


@given(TAGS)
def test_runs_read_tags_as_seqeval_does(tags):
    assert runs(tags) == [Run(name, a, b + 1) for name, a, b in get_entities(list(tags))]
