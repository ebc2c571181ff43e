"""Metrics on hand-made cases whose right answer is known."""
import pytest

from robot_nlu.evaluation import Scoring, evaluate, normalize_value
from robot_nlu.types import Command, Instruction, Slot

GOLD = Instruction("find the milk and bring it to me", [
    Command("find", [Slot("object", "milk")]),
    Command("take", [Slot("object", "it", "milk"), Slot("person", "me")])])


def cmd(action, **slots):
    return Command(action, [Slot(k, v) for k, v in slots.items()])


def test_perfect():
    pred = [cmd("find", object="the milk"), Command("take", [Slot("object", "it", "milk"), Slot("person", "me")])]
    m = evaluate([GOLD], [pred])
    assert m["instruction_exact_match"] == 1 and m["action_accuracy"] == 1 and m["slot_f1"] == 1
    assert m["referent_accuracy"] == 1 and m["failures"] == []


def test_one_slot_wrong():
    m = evaluate([GOLD], [[cmd("find", object="milk"), cmd("take", object="it", person="mary")]])
    assert m["instruction_exact_match"] == 0 and m["action_accuracy"] == 1
    assert m["command_exact_match"] == 0.5
    assert m["slot_precision"] == pytest.approx(2 / 3) and m["slot_recall"] == pytest.approx(2 / 3)
    assert m["referent_accuracy"] == 0


def test_one_extra_command():
    pred = [cmd("motion", destination="kitchen"), cmd("find", object="milk"), cmd("take", object="it", person="me")]
    m = evaluate([GOLD], [pred])
    assert m["instruction_exact_match"] == 0
    assert m["action_accuracy"] == 1            # both gold commands aligned and right
    assert m["slot_precision"] == pytest.approx(3 / 4) and m["slot_recall"] == 1
    assert m["split_accuracy"] == 0


def test_one_missing_command():
    m = evaluate([GOLD], [[cmd("take", object="it", person="me")]])
    assert m["instruction_exact_match"] == 0 and m["action_accuracy"] == 0.5
    assert m["confusion"]["find -> (none)"] == 1
    assert m["slot_recall"] == pytest.approx(2 / 3) and m["slot_precision"] == 1


def test_out_of_domain_answered_with_an_action():
    gold = Instruction("what is the capital of france", [Command("other")])
    m = evaluate([gold, gold], [[cmd("tell", what_to_tell="capital")], [Command("other")]])
    assert m["ood_instructions"] == 2 and m["ood_rejection"] == 0.5
    assert m["instruction_exact_match"] == 0.5


def test_fbm3_lenient_and_strict_values():
    assert normalize_value("to the living room", drop_prepositions=True) == "living room"
    assert normalize_value("The Coke!") == "coke"
    assert normalize_value("to the living room", strict=True) == "to the living room"
    gold = Instruction("go to the kitchen", [cmd("MOTION", goal="to the kitchen")])
    pred = [[cmd("MOTION", goal="the kitchen")]]
    assert evaluate([gold], pred, Scoring("OTHER", drop_prepositions=True))["slot_f1"] == 1
    assert evaluate([gold], pred, Scoring("OTHER", strict=True))["slot_f1"] == 0
