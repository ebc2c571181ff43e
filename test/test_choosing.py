"""Choosing between a recogniser's readings by what the parser makes of them."""
from robot_nlu.data.records import Command, Slot
from robot_nlu.speech.choosing import choose, reading_score

PARSES = {
    "find the coke": [Command("find", [Slot("object", "coke", grounded="object:coke")], confidence=0.99)],
    "find the cloak": [Command("find", [Slot("object", "cloak")], confidence=0.99)],
    "fine the cook": [Command("other", [], confidence=0.9)],
}


def test_the_reading_whose_values_name_the_arena_wins():
    assert choose(["find the cloak", "find the coke"], PARSES.get)[0] == "find the coke"


def test_an_out_of_domain_reading_loses_to_a_command():
    assert choose(["fine the cook", "find the cloak"], PARSES.get)[0] == "find the cloak"


def test_on_a_tie_the_recognisers_own_best_stays():
    assert choose(["find the coke", "find the coke"], PARSES.get)[0] == "find the coke"
    assert choose(["", "  "], PARSES.get) == ("", [])


def test_nothing_understood_scores_lowest():
    assert reading_score([], "other") < reading_score(PARSES["fine the cook"], "other")
