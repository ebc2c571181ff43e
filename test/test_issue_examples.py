"""What people said to the shipped models and got wrong before they learned from real commands
and a broader grammar (issue #17), and the official generator's commands that lost information
(issue #18): each must now parse right, as the evaluator scores it."""
import pytest

import robot_nlu
from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.evaluation.metrics import score_instruction, scoring_for
from robot_nlu.paths import models_dir


def cmd(action, **slots):
    return Command(action, [Slot(k, v) for k, v in slots.items()])


GPSR = [
    ("fetch my wallet", [cmd("grasp", object="wallet")]),
    ("search the garage for a hammer", [cmd("find", destination="garage", object="hammer")]),
    ("who is in the garage?", [cmd("tell", what_to_tell="who", destination="garage")]),
    ("what is the lightest thing on the desk?",
     [cmd("tell", what_to_tell="lightest", object="thing", destination="desk")]),
    ("how many chairs are in the office", [cmd("tell", what_to_tell="how many", object="chairs", destination="office")]),
    ("bjorn is at the sofa, bring him a soda", [cmd("other"), cmd("take", person="him", object="soda")]),
    ("from the fridge give me the milk", [cmd("take", source="fridge", person="me", object="milk")]),
    ("could you grab me the thing next to the lamp", [cmd("take", person="me", object="thing next to the lamp")]),
    ("escort the woman in the green dress to the exit",
     [cmd("guide", person="woman in the green dress", destination="exit")]),
    # the official generator's forms (annotation.md: "Questions, descriptions and the 2023+ ...")
    ("tell me how many people in the kitchen are wearing red jackets",
     [cmd("tell", person="me", what_to_tell="how many people", destination="kitchen", object="red jackets")]),
    ("tell me how many sitting persons are in the office",
     [cmd("tell", person="me", what_to_tell="how many", object="sitting persons", destination="office")]),
    ("tell me the pose of the person at the sink",
     [cmd("tell", person="me", what_to_tell="pose of the person", destination="sink")]),
    ("tell the gesture of the person at the desk to the person at the bed",
     [cmd("tell", what_to_tell="gesture of the person at the desk", person="person", destination="bed")]),
    ("tell me what is the smallest object on the shelf",
     [cmd("tell", person="me", what_to_tell="smallest", object="object", destination="shelf")]),
    ("tell me what is the smallest drink on the shelf",
     [cmd("tell", person="me", what_to_tell="smallest", object="drink", destination="shelf")]),
    ("meet ana at the sofa then look for them in the garden",
     [cmd("meet", person="ana", destination="sofa"), cmd("find", person="them", destination="garden")]),
    ("follow the waving person at the door", [cmd("follow", person="waving person", source="door")]),
]
FBM3 = [
    ("take the towel", [cmd("TAKING", theme="the towel")]),
    ("take the keys", [cmd("TAKING", theme="the keys")]),
    ("grab the cup", [cmd("TAKING", theme="the cup")]),
    ("get the remote control", [cmd("TAKING", theme="the remote control")]),
    ("fetch the newspaper for me", [cmd("BRINGING", theme="the newspaper", beneficiary="for me")]),
    ("please carry the box that is on the chair to the kitchen",
     [cmd("BRINGING", theme="the box that is on the chair", goal="to the kitchen")]),
]


# What a shipped bundle still gets wrong, by name: each must still be wrong (strict), so that a
# fix is seen and the entry removed. None now: the MiniLM GPSR model that dropped the object of
# "how many chairs are in the office" was retrained on the broader grammar and keeps it.
KNOWN_MISSES: dict = {}


@pytest.fixture(scope="module", params=["gpsr", "fbm3", "gpsr-lstm", "fbm3-lstm"])
def shipped(request):
    return request.param, robot_nlu.open(models_dir() / request.param)


@pytest.mark.golden
def test_the_issues_sentences_parse_right(shipped):
    name, parser = shipped
    examples = GPSR if parser.domain.name == "gpsr" else FBM3
    scoring = scoring_for(parser.domain)
    wrong, known = [], KNOWN_MISSES.get(name, set())
    for text, gold in examples:
        predicted = parser.parse(text)
        if score_instruction(Instruction(text, gold), predicted, scoring).exact == (text in known):
            wrong.append(f"{text!r}: {[c.to_gold() for c in predicted]}" + (" (a known miss now right)" * (text in known)))
    assert not wrong, "\n".join(wrong)


@pytest.mark.golden
def test_a_context_statement_gives_the_pronoun_its_referent():
    parser = robot_nlu.open(models_dir() / "gpsr")
    take = [c for c in parser.parse("bjorn is at the sofa, bring him a soda") if c.action == "take"]
    assert take and take[0].referents().get("person") == "bjorn"


@pytest.mark.golden
def test_them_after_meeting_someone_is_that_person():
    parser = robot_nlu.open(models_dir() / "gpsr")
    find = parser.parse("meet ana at the sofa then look for them in the garden")[-1]
    assert find.action == "find" and find.referents() == {"person": "ana"}
