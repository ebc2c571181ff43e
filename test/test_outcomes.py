import json

from robot_nlu.executive.outcomes import Outcome


def test_outcomes_are_the_strings_clients_read():
    assert json.dumps({"outcome": Outcome.NOT_UNDERSTOOD}) == '{"outcome": "not_understood"}'
    assert Outcome("clarify") is Outcome.CLARIFY


def test_each_outcome_has_its_state_in_smach_viewer():
    assert [o.state for o in Outcome] == ["Succeeded", "Failed", "Unclear", "NotUnderstood", "Preempted", "Dropped"]
