import threading
import time

import pytest

from robot_nlu.executive.inbox import Inbox


def test_instructions_come_out_oldest_first():
    box = Inbox(3)
    assert box.put("find a coke") is None and box.put("go to the kitchen") is None
    assert box.get(0.01) == "find a coke" and box.get(0.01) == "go to the kitchen"
    assert box.get(0.01) is None


def test_a_full_queue_hands_the_new_instruction_back():
    box = Inbox(2)
    box.put("a"), box.put("b")
    assert box.put("c") == "c"
    assert len(box) == 2 and box.get(0) == "a"


def test_clear_returns_what_was_waiting():
    box = Inbox(5)
    for text in ("bring me a coke", "bring me a coke"):
        box.put(text)
    assert box.clear() == ["bring me a coke", "bring me a coke"]
    assert len(box) == 0 and box.get(0.01) is None


def test_get_wakes_up_when_an_instruction_arrives():
    box = Inbox(1)
    threading.Timer(0.05, box.put, ["follow me"]).start()
    t0 = time.monotonic()
    assert box.get(5.0) == "follow me"
    assert time.monotonic() - t0 < 2.0


def test_the_bound_is_at_least_one():
    with pytest.raises(ValueError, match="at least one"):
        Inbox(0)


def test_take_and_clear_are_atomic_with_their_callbacks():
    # What the executive relies on: a cancel either empties the queue before an instruction is
    # taken, or lands after it was taken (and stops it), never in between.
    box, events = Inbox(3), []
    box.put("find a coke")
    assert box.get(0.01, on_take=lambda: events.append(("taken", len(box)))) == "find a coke"
    box.put("go home")
    assert box.clear(on_clear=lambda: events.append(("cleared", len(box)))) == ["go home"]
    assert events == [("taken", 0), ("cleared", 0)]
    assert box.get(0.01, on_take=lambda: events.append("never")) is None and "never" not in events


def test_an_answer_is_what_came_after_the_question():
    inbox = Inbox(5)
    inbox.put("go to the garage")        # an instruction waiting before the question
    mark = len(inbox)
    assert inbox.take_newer(mark, timeout=0.01) is None
    inbox.put("the milk")
    assert inbox.take_newer(mark, timeout=0.01) == "the milk"
    assert inbox.get(timeout=0.01) == "go to the garage"
