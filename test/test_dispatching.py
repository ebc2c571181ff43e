import pytest

from robot_nlu.dispatching import load_dispatch_rules
from robot_nlu.types import Command, Slot
from robot_nlu.yamlfile import ConfigError


def test_shipped_rules_cover_every_gpsr_action():
    from robot_nlu.domain import load_domain
    rules = load_dispatch_rules()
    assert set(rules.targets) == set(load_domain("gpsr").actions)
    assert rules.targets["motion"].type == "action" and rules.targets["motion"].requires == ("destination",)


def test_clarification_for_other_and_missing_required_slots():
    rules = load_dispatch_rules()
    assert rules.clarification(Command("motion", [Slot("destination", "kitchen")], "go to the kitchen"), "other") is None
    assert "destination" in rules.clarification(Command("motion", [], "go"), "other")
    assert "cannot" in rules.clarification(Command("other", [], "open the window"), "other")


def test_bad_dispatch_file(tmp_path):
    bad = tmp_path / "d.yaml"
    bad.write_text("actions:\n  motion: {type: teleport, name: /x}\n")
    with pytest.raises(ConfigError, match="type must be one of"):
        load_dispatch_rules(bad)
