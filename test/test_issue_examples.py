"""Sentences that the shipped models once got wrong: what people said before the models learned
from real commands and a broader grammar, the official generator's commands that lost
information, and the forms people use that docs/annotation.md decides one by one ("People's own
words"), and requests a robot must refuse. Each must parse right, as the evaluator scores it."""
from __future__ import annotations

import pytest

import robot_nlu
from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.evaluation.metrics import score_instruction, scoring_for
from robot_nlu.paths import models_dir


def cmd(action, **slots):
    return Command(action, [Slot(k, v) for k, v in slots.items()])


GPSR = [
    ("fetch my wallet", [cmd("take", object="wallet")]),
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
# The forms people use, one or more sentences of each (docs/annotation.md, "People's own words").
OTHER = cmd("other")
GPSR_PEOPLE = [
    # quantities
    ("bring me three small objects from the shelf",
     [cmd("take", person="me", object="three small objects", source="shelf")]),
    ("tell me which three objects on the desk are the lightest",
     [cmd("tell", person="me", what_to_tell="lightest", object="three objects", destination="desk")]),
    # clausal answers and direct questions
    ("tell nina what time it is", [cmd("tell", person="nina", what_to_tell="what time it is")]),
    ("tell him what day tomorrow is", [cmd("tell", person="him", what_to_tell="what day tomorrow is")]),
    ("do you know what day of the week it is", [cmd("tell", what_to_tell="what day of the week it is")]),
    ("let the cook know that the guests have arrived",
     [cmd("tell", person="cook", what_to_tell="the guests have arrived")]),
    ("what time is it", [cmd("tell", what_to_tell="time")]),
    # superlatives and relations asked as questions
    ("which object on the counter is the heaviest",
     [cmd("tell", what_to_tell="heaviest", object="object", destination="counter")]),
    ("what is the name of the biggest thing in the drawer",
     [cmd("tell", what_to_tell="name of the biggest", object="thing", destination="drawer")]),
    # possessives and pronoun people
    ("answer max's question", [cmd("answer", person="max")]),
    ("go and answer his question", [cmd("answer", person="his")]),
    # relations to another object stay in the object; a place of the arena after it does not
    ("grab the bottle on the right side of the sink", [cmd("grasp", object="bottle on the right side of the sink")]),
    ("find the item left of the lamp", [cmd("find", object="item left of the lamp")]),
    ("find the plate that is under the fork", [cmd("find", object="plate that is under the fork")]),
    ("bring me the pen that is on the desk", [cmd("take", person="me", object="pen", source="desk")]),
    # fronted descriptions
    ("the person in the kitchen raising their left arm, give them the apple",
     [cmd("take", person="person in the kitchen raising their left arm", object="apple")]),
    # going to a person
    ("go to nina at the sofa", [cmd("meet", person="nina", destination="sofa")]),
    ("go to the waving man", [cmd("find", person="waving man")]),
    # purpose clauses
    ("go to the kitchen to get me a soda",
     [cmd("motion", destination="kitchen"), cmd("take", person="me", object="soda")]),
    ("go to the bedroom and see who is there",
     [cmd("motion", destination="bedroom"), cmd("tell", what_to_tell="who", destination="there")]),
    # fetch, get and move X from L are takes
    ("fetch the book from the shelf", [cmd("take", object="book", source="shelf")]),
    # counting
    ("count the cups in the kitchen and tell me",
     [cmd("find", object="cups", destination="kitchen"), cmd("tell", person="me")]),
    # going with someone
    ("go with nina to the exit", [cmd("guide", person="nina", destination="exit")]),
    ("escort him until you reach the door", [cmd("guide", person="him", destination="door")]),
    # furniture in a room
    ("put it on the table in the living room", [cmd("place", object="it", destination="table")]),
    # statements before commands
    ("nina has a question, go answer it", [OTHER, cmd("answer")]),
    ("i lost my keys, look for them in the bedroom", [OTHER, cmd("find", object="them", destination="bedroom")]),
    # actions the robot does not have, and requests to a voice assistant
    ("pour me some water", [OTHER]),
    ("open the window", [OTHER]),
    ("switch on the tv", [OTHER]),
    ("add cereal to my shopping list", [OTHER]),
    ("send this content via email", [OTHER]),
    ("find an uber driver available for tonight", [OTHER]),
    ("what events are going on in new york city", [OTHER]),
    ("set a reminder for next saturday go to the library at five", [OTHER]),
]
FBM3_PEOPLE = [
    ("bring me three small objects from the shelf",
     [cmd("BRINGING", beneficiary="me", theme="three small objects", source="from the shelf")]),
    ("put it on the table in the living room", [cmd("PLACING", theme="it", goal="on the table in the living room")]),
    ("go to the kitchen to get me a soda",
     [cmd("MOTION", goal="to the kitchen"), cmd("BRINGING", beneficiary="me", theme="a soda")]),
    ("i lost my keys, look for them in the bedroom",
     [cmd("OTHER"), cmd("SEARCHING", theme="for them", ground="in the bedroom")]),
    ("what time is it", [cmd("OTHER")]),
    ("pour me some water", [cmd("OTHER")]),
    ("open the window", [cmd("OTHER")]),
    ("switch on the tv", [cmd("OTHER")]),
    ("add cereal to my shopping list", [cmd("OTHER")]),
    ("send this content via email", [cmd("OTHER")]),
    ("find an uber driver available for tonight", [cmd("OTHER")]),
    ("what events are going on in new york city", [cmd("OTHER")]),
    ("set a reminder for next saturday go to the library at five", [cmd("OTHER")]),
]
FBM3 = [
    ("take the towel", [cmd("TAKING", theme="the towel")]),
    ("take the keys", [cmd("TAKING", theme="the keys")]),
    ("grab the cup", [cmd("TAKING", theme="the cup")]),
    ("get the remote control", [cmd("TAKING", theme="the remote control")]),  # as HuRIC's "go get the book"
    ("fetch the newspaper for me", [cmd("BRINGING", theme="the newspaper", beneficiary="for me")]),
    ("please carry the box that is on the chair to the kitchen",
     [cmd("BRINGING", theme="the box that is on the chair", goal="to the kitchen")]),
]


# What a shipped bundle still gets wrong, by name: each must still be wrong (strict), so that a
# fix is seen and the entry removed. Both defaults parse every one of these right.
KNOWN_MISSES: dict = {}


@pytest.fixture(scope="module", params=["gpsr", "fbm3"])
def shipped(request):
    return request.param, robot_nlu.open(models_dir() / request.param)


@pytest.mark.golden
def test_the_issues_sentences_parse_right(shipped):
    name, parser = shipped
    wrong = surprises(parser, GPSR if parser.domain.name == "gpsr" else FBM3, KNOWN_MISSES.get(name, set()))
    assert not wrong, "\n".join(wrong)


def surprises(parser, examples, known, same_actions: bool = False) -> list[str]:
    """The examples parsed wrong that are not known misses, and the known misses now right;
    ``same_actions``: every action in order counts too, `other` included."""
    scoring = scoring_for(parser.domain)
    wrong = []
    for text, gold in examples:
        predicted = parser.parse(text)
        right = score_instruction(Instruction(text, gold), predicted, scoring).exact and \
            (not same_actions or [c.action for c in predicted] == [c.action for c in gold])
        if right == (text in known):
            wrong.append(f"{text!r}: {[c.to_gold() for c in predicted]}" + (" (a known miss now right)" * (text in known)))
    return wrong


# The forms a shipped bundle still gets wrong, by name, as KNOWN_MISSES.
PEOPLE_MISSES: dict = {
    "gpsr": {"do you know what day of the week it is", "let the cook know that the guests have arrived",
             "put it on the table in the living room"},
}


@pytest.mark.golden
def test_the_forms_people_use_parse_as_their_annotation_says(shipped):
    """Every action in order, `other` included, and the slots of each robot command."""
    name, parser = shipped
    examples = GPSR_PEOPLE if parser.domain.name == "gpsr" else FBM3_PEOPLE
    wrong = surprises(parser, examples, PEOPLE_MISSES.get(name, set()), same_actions=True)
    assert not wrong, f"{len(wrong)} of {len(examples)} wrong:\n" + "\n".join(wrong)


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
