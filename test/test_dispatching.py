import pytest

from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.executive.clarifying import next_step
from robot_nlu.executive.dispatching import load_dispatch_rules

GPSR = load_domain("gpsr")


@pytest.mark.parametrize("domain", ["gpsr", "fbm3"])
def test_shipped_rules_cover_every_action_of_their_domain(domain):
    rules = load_dispatch_rules(domain=domain)
    assert set(rules.targets) == set(load_domain(domain).actions)


def test_gpsr_motion_needs_a_destination():
    rules = load_dispatch_rules()
    assert rules.targets["motion"].type == "action" and rules.targets["motion"].requires == ("destination",)


def test_clarification_for_other_and_missing_required_slots():
    rules = load_dispatch_rules()
    assert rules.clarification(Command("motion", [Slot("destination", "kitchen")], "go to the kitchen"), GPSR) is None
    assert "destination" in rules.clarification(Command("motion", [], "go"), GPSR)
    assert "cannot" in rules.clarification(Command("other", [], "open the window"), GPSR)


@pytest.mark.parametrize("command", [
    Command("take", [Slot("object", "it")], "bring it"),
    Command("motion", [Slot("destination", "there")], "go there"),
    Command("guide", [Slot("person", "him"), Slot("destination", "exit")], "please guide him to the exit"),
    Command("place", [Slot("object", "coke"), Slot("destination", "here")], "put the coke here"),
])
def test_a_pointing_word_without_a_referent_is_not_sent_to_a_skill(command):
    reason = load_dispatch_rules().clarification(command, GPSR)
    assert reason and "do not know what" in reason and command.phrase in reason


def test_a_resolved_pronoun_and_the_speaker_go_ahead():
    rules = load_dispatch_rules()
    take = Command("take", [Slot("object", "it", "coke"), Slot("person", "me")], "bring it to me")
    assert rules.clarification(take, GPSR) is None


def test_fbm3_spans_with_prepositions_count_as_pointing_words():
    fbm3 = load_domain("fbm3")
    cmd = Command("BRINGING", [Slot("theme", "it"), Slot("goal", "to the kitchen")], "bring it to the kitchen")
    assert "do not know" in load_dispatch_rules(domain="fbm3").clarification(cmd, fbm3)


def test_steps_skip_other_and_stop_at_the_first_unclear_command():
    rules = load_dispatch_rules()
    commands = [Command("motion", [Slot("destination", "kitchen")], "go to the kitchen"),
                Command("other", [], "open the window"),
                Command("find", [Slot("object", "coke")], "find a coke"),
                Command("take", [Slot("object", "it")], "bring it")]
    steps = [next_step(c, rules, GPSR) for c in commands]
    assert [s.kind for s in steps] == ["run", "skip", "run", "stop"]
    assert "open the window" in steps[1].reason and '"it"' in steps[3].reason


def test_bad_dispatch_file(tmp_path):
    bad = tmp_path / "d.yaml"
    bad.write_text("actions:\n  motion: {type: teleport, name: /x}\n")
    with pytest.raises(ConfigError, match="type must be one of"):
        load_dispatch_rules(bad)


def test_a_domain_without_dispatch_rules_says_so():
    with pytest.raises(ConfigError, match="no dispatch rules for domain 'kitchen_duty'"):
        load_dispatch_rules(domain="kitchen_duty")


def test_a_skill_may_have_a_timeout_of_its_own(tmp_path):
    rules_file = tmp_path / "d.yaml"
    rules_file.write_text("timeout: 30\nactions:\n  find: {type: service, name: /skills/find, timeout: 2.5}\n"
                          "  motion: {type: action, name: /skills/motion}\n")
    rules = load_dispatch_rules(rules_file)
    assert rules.timeout_of("find") == 2.5 and rules.timeout_of("motion") == 30.0


@pytest.mark.parametrize("value", ["0", "-1", "soon", "true"])
def test_a_skill_timeout_must_be_positive_seconds(tmp_path, value):
    rules_file = tmp_path / "d.yaml"
    rules_file.write_text(f"actions:\n  find: {{type: service, name: /skills/find, timeout: {value}}}\n")
    with pytest.raises(ConfigError, match="'find': timeout must be a positive number"):
        load_dispatch_rules(rules_file)
