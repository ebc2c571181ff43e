"""Metrics on hand-made cases whose right answer is known."""
import pytest

from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.evaluation.metrics import (Scoring, aggregate, command_match_by_label, evaluate, normalize_value,
                                          score_all, score_instruction)

GOLD = Instruction("find the milk and bring it to me", [
    Command("find", [Slot("object", "milk")]),
    Command("take", [Slot("object", "it", "milk"), Slot("person", "me")])])


def cmd(action, **slots):
    return Command(action, [Slot(k, v) for k, v in slots.items()])


def test_perfect():
    pred = [cmd("find", object="the milk"), Command("take", [Slot("object", "it", "milk"), Slot("person", "me")])]
    m = evaluate([GOLD], [pred])
    assert m.instruction_exact_match == 1 and m.action_accuracy == 1 and m.slot_f1 == 1
    assert m.referent_accuracy == 1 and m.failures == []


def test_one_slot_wrong():
    m = evaluate([GOLD], [[cmd("find", object="milk"), cmd("take", object="it", person="mary")]])
    assert m.instruction_exact_match == 0 and m.action_accuracy == 1
    assert m.command_exact_match == 0.5
    assert m.slot_precision == pytest.approx(2 / 3) and m.slot_recall == pytest.approx(2 / 3)
    assert m.referent_accuracy == 0


def test_one_extra_command():
    pred = [cmd("motion", destination="kitchen"), cmd("find", object="milk"), cmd("take", object="it", person="me")]
    m = evaluate([GOLD], [pred])
    assert m.instruction_exact_match == 0
    assert m.action_accuracy == 1            # both gold commands aligned and right
    assert m.slot_precision == pytest.approx(3 / 4) and m.slot_recall == 1
    assert m.split_accuracy == 0


def test_one_missing_command():
    m = evaluate([GOLD], [[cmd("take", object="it", person="me")]])
    assert m.instruction_exact_match == 0 and m.action_accuracy == 0.5
    assert m.confusion[("find", "(none)")] == 1
    assert m.slot_recall == pytest.approx(2 / 3) and m.slot_precision == 1


def test_false_rejection_and_false_acceptance_count_gold_commands():
    gold = [GOLD, Instruction("what is the capital of france", [Command("other")])]
    m = evaluate(gold, [[Command("other"), cmd("take", object="it", person="mary")], [cmd("tell", what_to_tell="x")]])
    assert m.false_rejection == 0.5    # find called out of domain, take kept
    assert m.false_acceptance == 1.0   # the question given an action
    assert evaluate([GOLD], [[]]).false_acceptance is None


def test_out_of_domain_answered_with_an_action():
    gold = Instruction("what is the capital of france", [Command("other")])
    m = evaluate([gold, gold], [[cmd("tell", what_to_tell="capital")], [Command("other")]])
    assert m.ood_instructions == 2 and m.ood_rejection == 0.5
    assert m.instruction_exact_match == 0.5


def test_fbm3_lenient_and_strict_values():
    assert normalize_value("to the living room", drop_prepositions=True) == "living room"
    assert normalize_value("The Coke!") == "coke"
    assert normalize_value("to the living room", strict=True) == "to the living room"
    gold = Instruction("go to the kitchen", [cmd("MOTION", goal="to the kitchen")])
    pred = [[cmd("MOTION", goal="the kitchen")]]
    assert evaluate([gold], pred, Scoring("OTHER", drop_prepositions=True)).slot_f1 == 1
    assert evaluate([gold], pred, Scoring("OTHER", strict=True)).slot_f1 == 0


def test_metrics_are_the_sum_of_per_instruction_scores():
    right = [cmd("find", object="milk"), Command("take", [Slot("object", "it", "milk"), Slot("person", "me")])]
    wrong = [cmd("take", object="it", person="me")]
    one, other = score_instruction(GOLD, right), score_instruction(GOLD, wrong)
    assert one.exact and one.failure is None
    assert not other.exact and other.actions_right == 1 and other.slot_fn == {"object": 1}
    m = aggregate([one, other])
    assert m == evaluate([GOLD, GOLD], [right, wrong])
    assert m.instructions == 2 and m.instruction_exact_match == 0.5 and m.action_accuracy == 0.75
    assert [f.text for f in m.failures] == [GOLD.text]


def test_per_slot_scores():
    m = evaluate([GOLD], [[cmd("find", object="milk"), cmd("take", object="it", person="mary")]])
    assert set(m.per_slot) == {"object", "person"}
    person = m.per_slot["person"]
    assert (person.precision, person.recall, person.support, person.f1) == (0, 0, 1, 0)
    assert m.per_slot["object"].f1 == 1


def test_json_form_writes_confusion_pairs_as_strings_and_can_cut_failures():
    gold = Instruction("what is the capital of france", [Command("other")])
    m = evaluate([GOLD, gold], [[cmd("take", object="it", person="me")], [cmd("tell")]])
    assert m.confusion == {("find", "(none)"): 1, ("other", "tell"): 1, ("take", "take"): 1}
    out = m.to_json(failures=1)
    assert out["confusion"] == {"find -> (none)": 1, "other -> tell": 1, "take -> take": 1}
    assert len(out["failures"]) == 1 and out["failures"][0]["gold"] == [c.to_gold() for c in GOLD.commands]
    assert out["per_slot"]["object"] == {"precision": 1.0, "recall": 0.5, "support": 2}
    assert list(out)[:3] == ["instructions", "instruction_exact_match", "action_accuracy"]


def test_commands_right_per_label_such_as_the_template_each_was_said_from():
    gold = [GOLD, Instruction("go to the kitchen", [cmd("motion", destination="kitchen")])]
    predicted = [[cmd("find", object="milk"), cmd("take", object="it", person="us")],
                 [cmd("motion", destination="kitchen")]]
    tally = command_match_by_label(score_all(gold, predicted), [["find/0", "take/3"], ["motion/1"]])
    assert tally == {"find/0": (1, 1), "take/3": (0, 1), "motion/1": (1, 1)}
    # A gold command the parser did not produce is wrong, not left out.
    assert command_match_by_label(score_all(gold[1:], [[]]), [["motion/1"]]) == {"motion/1": (0, 1)}
