import json

from robot_nlu.executive.outcomes import Outcome, spoken


def test_outcomes_are_the_strings_clients_read():
    assert json.dumps({"outcome": Outcome.NOT_UNDERSTOOD}) == '{"outcome": "not_understood"}'
    assert Outcome("clarify") is Outcome.CLARIFY


def test_each_outcome_has_its_state_in_smach_viewer():
    assert [o.state for o in Outcome] == ["Succeeded", "Failed", "Unclear", "NotUnderstood", "Preempted", "Dropped"]


def test_what_the_robot_says_at_the_end():
    assert spoken(Outcome.CLARIFY, 'I do not know what "it" means in "bring it"') == \
        'I do not know what "it" means in "bring it"'
    assert spoken(Outcome.NOT_UNDERSTOOD, "empty instruction").startswith("Sorry, I did not understand")
    assert spoken(Outcome.PREEMPTED, "cancelled") == "Stopped."
    assert spoken(Outcome.SUCCEEDED, "") == ""
