"""Splitting into commands and resolving references between them."""
import pytest

import robot_nlu
from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.references import resolve
from robot_nlu.nlu.splitting import DependencySplitter


@pytest.fixture(scope="module")
def dependency():
    pytest.importorskip("spacy", reason="the dependency splitter needs spaCy (Python >= 3.9)")
    return DependencySplitter()


def phrases(splitter, text):
    tokens = text.split()
    return [" ".join(tokens[a:b]) for a, b in splitter.split(tokens)]


@pytest.mark.parametrize("text, expected", [
    ("go to the kitchen and find a coke", ["go to the kitchen", "find a coke"]),
    ("go to the kitchen find the milk and bring it to me", ["go to the kitchen", "find the milk", "bring it to me"]),
    ("go to the kitchen then find a coke then grasp it and bring it to mary",
     ["go to the kitchen", "find a coke", "grasp it", "bring it to mary"]),
    ("bring me the salt and pepper", ["bring me the salt and pepper"]),
    ("i need you to bring me a coke and follow me", ["i need you to bring me a coke", "follow me"]),
])
def test_dependency_splitter(dependency, text, expected):
    assert phrases(dependency, text) == expected


@pytest.mark.golden
def test_shipped_learned_splitter_handles_commas_connectives_and_run_ons():
    from robot_nlu.paths import models_dir
    parser = robot_nlu.open(models_dir() / "gpsr")
    for text, n in [("go to the kitchen and find a coke", 2),
                    ("go to the kitchen then find the milk and bring it to me", 3),
                    ("go to the office find a pen and give it to anna", 3),
                    ("go to the kitchen then find a coke then grasp it and bring it to mary", 4),
                    ("bring me the salt and pepper", 1),
                    ("i lost my wallet, find it in the bedroom", 2),
                    ("i am thirsty could you bring me a coke", 2),
                    # the separate networks' splitter read these two as two commands (README)
                    ("go to the kitchen, find the milk and bring it to me", 3),
                    ("go to the kitchen find the milk bring it to me", 3)]:
        tokens = parser.tokens(text)
        assert len(parser.split(tokens)) == n, text


GPSR = load_domain("gpsr")


def test_pronouns_resolve_to_the_right_kind():
    cmds = resolve([Command("meet", [Slot("person", "jane"), Slot("destination", "door")]),
                    Command("find", [Slot("object", "coke")]),
                    Command("take", [Slot("object", "it"), Slot("person", "her")]),
                    Command("answer", [Slot("person", "person"), Slot("destination", "there")])], GPSR)
    assert cmds[2].referents() == {"object": "coke", "person": "jane"}
    assert cmds[3].referents() == {"destination": "door"}


def test_me_is_the_speaker_and_gets_no_referent():
    cmds = resolve([Command("find", [Slot("object", "milk")]),
                    Command("take", [Slot("object", "it"), Slot("person", "me")])], GPSR)
    assert cmds[1].slots == [Slot("object", "it", "milk"), Slot("person", "me", "")]


def test_pronoun_chains_and_mentions_in_out_of_domain_phrases():
    cmds = resolve([Command("other"), Command("find", [Slot("object", "it"), Slot("destination", "bedroom")]),
                    Command("grasp", [Slot("object", "it")])], GPSR,
                   mentions=[[Slot("object", "wallet")], [], []])
    assert cmds[1].referents() == {"object": "wallet"} and cmds[2].referents() == {"object": "wallet"}


def test_no_antecedent_no_referent():
    cmds = resolve([Command("take", [Slot("object", "it"), Slot("person", "me")])], GPSR)
    assert cmds[0].referents() == {}


def test_definite_description_refers_to_an_earlier_person():
    cmds = resolve([Command("meet", [Slot("person", "jane")], "meet jane at the door"),
                    Command("follow", [Slot("person", "woman")], "follow the woman")], GPSR)
    assert cmds[1].referents() == {"person": "jane"}
    alone = resolve([Command("tell", [Slot("person", "person")], "tell the time to the person at the bed")], GPSR)
    assert alone[0].referents() == {}
