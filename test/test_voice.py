"""What the robot says: short sentences from the voice file, never a traceback."""
import pytest

from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.executive.outcomes import Outcome
from robot_nlu.executive.voice import NLU_DOWN, Throttle, ending, load_voice_lines


@pytest.fixture(scope="module")
def gpsr():
    domain = load_domain("gpsr")
    return load_voice_lines("gpsr", actions=[a for a in domain.allowed_slots if a != domain.other_action])


def test_the_robot_says_what_it_will_do_with_the_values_it_has(gpsr):
    assert gpsr.will_do(Command("motion", [Slot("destination", "kitchen")])) == "I will go to the kitchen."
    assert gpsr.will_do(Command("find", [Slot("object", "coke")])) == "I will look for the coke."
    assert gpsr.will_do(Command("find", [Slot("person", "mary")])) == "I will look for mary."
    bring = Command("take", [Slot("object", "it", referent="coke"), Slot("person", "me")])
    assert gpsr.will_do(bring) == "I will bring the coke to you."


def test_what_it_could_not_do_is_said_in_plain_words(gpsr):
    find = Command("find", [Slot("object", "coke")])
    assert gpsr.could_not(find) == "I could not find the coke."
    assert gpsr.could_not(find, "timed_out") == "I could not find the coke. It took too long."
    assert gpsr.could_not(Command("guide", [])) == "Sorry, something went wrong."


def test_fbm3_says_its_spans_as_they_were_said():
    domain = load_domain("fbm3")
    fbm3 = load_voice_lines("fbm3", actions=list(domain.allowed_slots)[:5], keyword_values=False)
    assert fbm3.will_do(Command("MOTION", [Slot("goal", "to the kitchen")])) == "I will go to the kitchen."
    assert fbm3.could_not(Command("SEARCHING", [Slot("theme", "the red mug")])) == "I could not find the red mug."


def test_how_an_instruction_ends_is_said(gpsr):
    assert ending(gpsr, Outcome.CLARIFY, 'I cannot do that: "open the window"; no answer in 10 s') == \
        'I cannot do that: "open the window".'
    assert ending(gpsr, Outcome.NOT_UNDERSTOOD, "empty instruction") == "Sorry, I did not understand that."
    down = ending(gpsr, Outcome.NOT_UNDERSTOOD, NLU_DOWN + " (ROSException: timeout)")
    assert "not answering" in down and "ROSException" not in down
    assert ending(gpsr, Outcome.PREEMPTED, "cancelled") == "Stopped."
    assert ending(gpsr, Outcome.FAILED, "find failed: find timed out after 60 s") == ""


def test_a_voice_file_needs_every_action_and_sentence(tmp_path):
    bad = tmp_path / "voice.yaml"
    bad.write_text("will: {motion: ['I will go to the {destination}.']}\ncould_not: {motion: ['No.']}\n")
    with pytest.raises(ConfigError, match="'will' has no lines for find"):
        load_voice_lines("gpsr", bad, actions=["motion", "find"])
    with pytest.raises(ConfigError, match="'not_understood' must be a sentence"):
        load_voice_lines("gpsr", bad, actions=["motion"])


def test_a_sentence_may_name_only_its_own_values(tmp_path):
    good = load_voice_lines("gpsr")
    text = (tmp_path / "v.yaml")
    import yaml
    data = {"will": dict(good.will), "could_not": dict(good.failed), **dict(good.sentences)}
    data = {k: ({a: list(v) for a, v in t.items()} if isinstance(t, dict) else t) for k, t in data.items()}
    data["busy"] = "I am busy with {object}."
    text.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="'busy' may name only no values"):
        load_voice_lines("gpsr", text)


def test_a_burst_gets_one_sentence_a_second():
    now = [0.0]
    throttle = Throttle(1.0, clock=lambda: now[0])
    said = []
    for i in range(100):
        now[0] = i * 0.02  # 100 instructions in 2 s
        said.append(throttle.allow("busy"))
    assert sum(said) == 2
    assert throttle.allow("queue_full")  # another sentence has its own second
    assert throttle.recent("queue_full") and not throttle.recent("went_wrong")


@pytest.mark.parametrize("line", ["I am busy {", "I am busy {}", "I am busy {0}", "I am {self.busy}", "I am {x[0]}"])
def test_a_line_that_cannot_be_said_is_refused_at_load(tmp_path, line):
    import yaml
    good = load_voice_lines("gpsr")
    data = {"will": {a: list(v) for a, v in good.will.items()},
            "could_not": {a: list(v) for a, v in good.failed.items()}, **dict(good.sentences)}
    data["busy"] = line
    bad = tmp_path / "v.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="'busy': cannot say"):
        load_voice_lines("gpsr", bad)
    data["busy"], data["will"]["motion"] = "I am busy.", ["I will go to the {destination"]
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="'will.motion': cannot say"):
        load_voice_lines("gpsr", bad)
