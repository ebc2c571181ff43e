"""The stages as requests: each answer depends on the request alone (the instruction's text
and its spans), never on what was asked before, with or without the encoder-state cache,
and a server restarted between two stages answers as the first would have."""
import numpy as np
import pytest

import robot_nlu
from robot_nlu.nlu.networks import JointNetworks
from robot_nlu.nlu.stages import LocalStages, parse_through
from robot_nlu.paths import models_dir

ASKED = ["go to the kitchen, find a coke and bring it to mary",
         "bring me the apple from the shelf",
         "tell me the name of the person in the bedroom and follow her",
         "what is the weather like tomorrow",
         "navigate to the bathroom then look for the sponge and grasp it"]


def stages_of(bundle: str) -> LocalStages:
    parser = robot_nlu.open(models_dir() / bundle)
    return LocalStages({parser.domain.name: parser}, parser.domain.name)


def answers(stages: LocalStages, text: str):
    tokens, offsets = stages.split(text)
    labels, scores = stages.classify(text, offsets)
    decided = stages.check_other(scores)
    return offsets, scores, decided, stages.fill_slots(text, offsets, decided.actions, decided.confidences)


@pytest.mark.parametrize("bundle", ["gpsr", "gpsr-separate"])
def test_a_stage_answers_the_same_whatever_was_asked_before(bundle):
    first = {text: answers(stages_of(bundle), text) for text in ASKED}   # each on a fresh server
    busy = stages_of(bundle)
    for text in ASKED + ASKED[::-1]:                                     # one server, asked in turn
        offsets, scores, decided, commands = answers(busy, text)
        np.testing.assert_array_equal(scores, first[text][1])
        assert (offsets, decided, commands) == (first[text][0], first[text][2], first[text][3])
    # Classify asked about spans another instruction's Split never gave, then the real ones.
    text = ASKED[0]
    busy.classify(ASKED[1], [(0, 2), (2, 4)])
    np.testing.assert_array_equal(busy.classify(text, first[text][0])[1], first[text][1])


def test_the_encoder_cache_is_a_speed_up_only():
    cached, plain = stages_of("gpsr"), stages_of("gpsr")
    assert isinstance(plain.parser().networks, JointNetworks)
    plain.cache_size = 0
    for text in ASKED + ASKED:
        a, b = answers(cached, text), answers(plain, text)
        np.testing.assert_array_equal(a[1], b[1])
        assert a[3] == b[3]
    assert len(cached._encoded) == len(ASKED) and not plain._encoded


def test_a_server_restarted_between_stages_answers_as_before():
    text = ASKED[2]
    before = stages_of("gpsr")
    tokens, offsets = before.split(text)
    _, scores = before.classify(text, offsets)
    after = stages_of("gpsr")                      # Split answered by one process, the rest by another
    np.testing.assert_array_equal(after.classify(text, offsets)[1], scores)
    decided = after.check_other(scores)
    assert after.fill_slots(text, offsets, decided.actions, decided.confidences) == \
        parse_through(before, text) == before.parser().parse(text)


def test_spans_that_are_no_phrases_of_the_instruction_are_refused():
    stages = stages_of("gpsr")
    text = "find a coke and bring it to me"
    for offsets, says in (([(0, 3), (2, 5)], "overlaps"), ([(0, 99)], "is not a phrase"),
                          ([(3, 3)], "is not a phrase"), ([(0, 1)] * 40, "too many phrases")):
        with pytest.raises(ValueError, match=says):
            stages.classify(text, offsets)
    with pytest.raises(ValueError, match="one of each per phrase"):
        stages.fill_slots(text, [(0, 3)], ["find", "take"], [1.0, 1.0])
