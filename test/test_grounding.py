"""Slot values grounded in the arena (the robot's semantic map), as a skill would want them."""
import json

import pytest

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.nlu.grounding import Grounder
from robot_nlu.nlu.opening import arena_for

DATA = __import__("pathlib").Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def gpsr():
    return Grounder(load_arena("default"), load_domain("gpsr"))


@pytest.mark.parametrize("slot, value, entity, how", [
    ("destination", "kitchen", "room:kitchen", "exact"),
    ("source", "the kitchen table", "placement:kitchen table", "exact"),
    ("source", "kitchen tabel", "placement:kitchen table", "fuzzy"),        # ASR-style misspelling
    ("source", "bed side table", "placement:bedside table", "spacing"),
    ("destination", "the kitchen tables", "placement:kitchen table", "lemma"),
    ("object", "a drink", "category:drink", "category"),                    # a category stays one
    ("object", "drinks", "category:drink", "category"),
    ("object", "cokes", "object:coke", "lemma"),
    ("object", "red cup", "object:cup", "within"),
    ("person", "mary", "name:mary", "exact"),
    ("person", "elizabteh", "name:elizabeth", "fuzzy"),
    ("object", "coke can", "object:coke", "within"),
])
def test_values_ground_to_the_arena(gpsr, slot, value, entity, how):
    g = gpsr.ground_value(slot, value)
    assert (g.entity, g.how) == (entity, how)
    assert 0.85 <= g.score <= 1.0


@pytest.mark.parametrize("slot, value", [
    ("object", "thing next to the pear"),   # a description of something else
    ("object", "heaviest object"),
    ("destination", "there"), ("destination", "here"), ("person", "me"),
    ("person", "waving person"), ("what_to_tell", "the time"),
])
def test_what_names_no_entity_stays_ungrounded(gpsr, slot, value):
    assert gpsr.ground_value(slot, value).entity == ""


def test_an_unknown_or_ambiguous_word_keeps_its_closest_entities_for_a_question(gpsr):
    g = gpsr.ground_value("person", "marry")  # one letter from mary and from harry
    assert g.entity == "" and set(g.alternatives) == {"name:mary", "name:harry"}
    g = gpsr.ground_value("destination", "gara")  # too short to call a typo
    assert g.entity == "" and g.alternatives[:2] == ("room:garage", "room:garden")
    assert gpsr.ground_value("destination", "hall").entity == ""  # not the wall
    assert gpsr.ground_value("object", "zzzzqq").alternatives == ()


def test_the_robots_own_places_are_not_asked_about(gpsr):
    for place in ("home", "here", "there"):
        g = gpsr.ground_value("destination", place)
        assert g.entity == "" and g.alternatives == ()


def test_a_pronoun_grounds_what_it_points_at(gpsr):
    (cmd,) = gpsr.ground([Command("take", [Slot("object", "it", "coke"), Slot("person", "me")])])
    assert [(s.grounded, s.grounded_score) for s in cmd.slots] == [("object:coke", 1.0), ("", 0.0)]


def test_fbm3_spans_ground_without_their_prepositions():
    g = Grounder(load_arena("default"), load_domain("fbm3"))
    assert g.ground_value("goal", "to the living room").entity == "room:living room"
    assert g.ground_value("theme", "my wallet").entity == "object:wallet"


def test_a_competition_template_folder_is_a_semantic_map():
    g = Grounder(load_arena(DATA / "competition_template"), load_domain("gpsr"))
    assert g.ground_value("object", "tropical juice").entity == "object:tropical juice"
    assert g.ground_value("object", "cleaning supplies").entity == "category:cleaning supply"
    assert g.ground_value("person", "jules").entity == "name:jules"


def test_the_parser_grounds_what_it_parses(tiny):
    _, _, parser = tiny
    try:
        parser.ground_in(load_arena("default"))
        commands = parser.parse("go to the kitchen")
        places = [s for c in commands for s in c.slots if s.name == "destination"]
        assert places and all(s.grounded == "room:kitchen" and s.grounded_score == 1.0 for s in places)
        assert '"grounded": "room:kitchen"' in json.dumps([c.to_json() for c in commands])
    finally:
        parser.ground_in(None)
    assert all(not s.grounded for c in parser.parse("go to the kitchen") for s in c.slots)


def test_the_arena_to_ground_in_is_the_models_unless_named(tiny, tmp_path):
    out, _, _ = tiny
    arena, note = arena_for("", str(out))
    assert arena is not None and "the model's" in note
    assert arena_for("none", str(out))[0] is None
    assert arena_for(str(DATA / "competition_template"), str(out))[0].name == "competition_template"


def test_parse_cli_prints_the_grounding(tiny, tmp_path, capsys, monkeypatch):
    import io

    from robot_nlu import cli
    out, _, _ = tiny
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"go to the kitchen\n")))
    assert cli.main(["parse", "--model", str(out)]) == 0
    line = json.loads(capsys.readouterr().out)
    slots = [s for c in line["commands"] for s in c["slots"] if s["name"] == "destination"]
    assert slots and slots[0]["grounded"] == "room:kitchen"
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"go to the kitchen\n")))
    assert cli.main(["parse", "--model", str(out), "--arena", "none"]) == 0
    line = json.loads(capsys.readouterr().out)
    assert all(s["grounded"] == "" for c in line["commands"] for s in c["slots"])
