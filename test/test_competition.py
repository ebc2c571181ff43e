"""The official GPSR command types: every one annotated so that all its information is in
slots, and `bench competition` measuring how much of it a parser keeps."""
import re

import pytest

import robot_nlu
from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.generator.competition import CompetitionSampler, load_competition
from robot_nlu.data.generator.template import TemplateError, parse
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.evaluation.competition import in_a_slot, score_competition, slot_runs, slot_twice

GPSR = load_domain("gpsr")
OFFICIAL_TYPES = {
    "goToLoc", "takeObjFromPlcmt", "findPrsInRoom", "findObjInRoom", "meetPrsAtBeac", "countObjOnPlcmt",
    "countPrsInRoom", "tellPrsInfoInLoc", "tellObjPropOnPlcmt", "talkInfoToGestPrsInRoom",
    "answerToGestPrsInRoom", "followNameFromBeacToRoom", "guideNameFromBeacToBeac", "guidePrsFromBeacToBeac",
    "guideClothPrsFromBeacToBeac", "bringMeObjFromPlcmt", "tellCatPropOnPlcmt", "greetClothDscInRm",
    "greetNameInRm", "meetNameAtLocThenFindInRm", "countClothPrsInRoom", "tellPrsInfoAtLocToPrsAtLoc",
    "followPrsAtLoc"}
OFFICIAL_FOLLOW_UPS = {
    "findObj", "findPrs", "meetName", "placeObjOnPlcmt", "deliverObjToMe", "deliverObjToPrsInRoom",
    "deliverObjToNameAtBeac", "talkInfo", "answerQuestion", "followPrs", "followPrsToRoom",
    "guidePrsToBeacon", "takeObj", "putObjInTrash"}

# The official generator's templates as it publishes them (RoboCupAtHome/CommandGenerator,
# gpsr_commands.py), to check that our grammar says exactly what it says.
OFFICIAL = {
    "goToLoc": "{goVerb} {toLocPrep} the {loc_room} then {FOLLOWUP:atLoc}",
    "takeObjFromPlcmt": "{takeVerb} {art} {obj_singCat} {fromLocPrep} the {plcmtLoc} and {FOLLOWUP:hasObj}",
    "findPrsInRoom": "{findVerb} a {gestPers_posePers} {inLocPrep} the {room} and {FOLLOWUP:foundPers}",
    "findObjInRoom": "{findVerb} {art} {obj_singCat} {inLocPrep} the {room} then {FOLLOWUP:foundObj}",
    "meetPrsAtBeac": "{meetVerb} {name} {inLocPrep} the {room} and {FOLLOWUP:foundPers}",
    "countObjOnPlcmt": "{countVerb} {plurCat} there are {onLocPrep} the {plcmtLoc}",
    "countPrsInRoom": "{countVerb} {gestPersPlur_posePersPlur} are {inLocPrep} the {room}",
    "tellPrsInfoInLoc": "{tellVerb} me the {persInfo} of the person {inRoom_atLoc}",
    "tellObjPropOnPlcmt": "{tellVerb} me what is the {objComp} object {onLocPrep} the {plcmtLoc}",
    "talkInfoToGestPrsInRoom": "{talkVerb} {talk} {talkPrep} the {gestPers} {inLocPrep} the {room}",
    "answerToGestPrsInRoom": "{answerVerb} the {question} {ofPrsPrep} the {gestPers} {inLocPrep} the {room}",
    "followNameFromBeacToRoom": "{followVerb} {name} {fromLocPrep} the {loc} {toLocPrep} the {room}",
    "guideNameFromBeacToBeac": "{guideVerb} {name} {fromLocPrep} the {loc} {toLocPrep} the {loc_room}",
    "guidePrsFromBeacToBeac": "{guideVerb} the {gestPers_posePers} {fromLocPrep} the {loc} {toLocPrep} the {loc_room}",
    "guideClothPrsFromBeacToBeac": "{guideVerb} the person wearing {art} {colorClothe} {fromLocPrep} the {loc} "
                                   "{toLocPrep} the {loc_room}",
    "bringMeObjFromPlcmt": "{bringVerb} me {art} {obj} {fromLocPrep} the {plcmtLoc}",
    "tellCatPropOnPlcmt": "{tellVerb} me what is the {objComp} {singCat} {onLocPrep} the {plcmtLoc}",
    "greetClothDscInRm": "{greetVerb} the person wearing {art} {colorClothe} {inLocPrep} the {room} and "
                         "{FOLLOWUP:foundPers}",
    "greetNameInRm": "{greetVerb} {name} {inLocPrep} the {room} and {FOLLOWUP:foundPers}",
    "meetNameAtLocThenFindInRm": "{meetVerb} {name} {atLocPrep} the {loc} then {findVerb} them {inLocPrep} the {room}",
    "countClothPrsInRoom": "{countVerb} people {inLocPrep} the {room} are wearing {colorClothes}",
    "tellPrsInfoAtLocToPrsAtLoc": "{tellVerb} the {persInfo} of the person {atLocPrep} the {loc} to the person "
                                  "{atLocPrep} the {loc2}",
    "followPrsAtLoc": "{followVerb} the {gestPers_posePers} {inRoom_atLoc}",
}
OFFICIAL_FOLLOW_UP_TEMPLATES = {
    "findObj": "{findVerb} {art} {obj_singCat} and {FOLLOWUP:foundObj}",
    "findPrs": "{findVerb} the {gestPers_posePers} and {FOLLOWUP:foundPers}",
    "meetName": "{meetVerb} {name} and {FOLLOWUP:foundPers}",
    "placeObjOnPlcmt": "{placeVerb} it {onLocPrep} the {plcmtLoc2}",
    "putObjInTrash": "throw it in the trash",
    "deliverObjToMe": "{deliverVerb} it to me",
    "deliverObjToPrsInRoom": "{deliverVerb} it {deliverPrep} the {gestPers_posePers} {inLocPrep} the {room}",
    "deliverObjToNameAtBeac": "{deliverVerb} it {deliverPrep} {name} {inLocPrep} the {room}",
    "talkInfo": "{talkVerb} {talk}",
    "answerQuestion": "{answerVerb} a {question}",
    "followPrs": "{followVerb} them",
    "followPrsToRoom": "{followVerb} them {toLocPrep} the {loc2_room2}",
    "guidePrsToBeacon": "{guideVerb} them {toLocPrep} the {loc2_room2}",
    "takeObj": "{takeVerb} it and {FOLLOWUP:hasObj}",
}
OFFICIAL_ROUTING = {"atLoc": {"findPrs", "meetName", "findObj"},
                    "foundPers": {"talkInfo", "answerQuestion", "followPrs", "followPrsToRoom", "guidePrsToBeacon"},
                    "foundObj": {"takeObj"},
                    "hasObj": {"putObjInTrash", "placeObjOnPlcmt", "deliverObjToMe", "deliverObjToPrsInRoom",
                               "deliverObjToNameAtBeac"}}
OFFICIAL_WEIGHTS = {
    "people": {"goToLoc": 8, "findPrsInRoom": 4, "meetPrsAtBeac": 4, "countPrsInRoom": 1, "tellPrsInfoInLoc": 1,
               "talkInfoToGestPrsInRoom": 6, "answerToGestPrsInRoom": 1, "followNameFromBeacToRoom": 1,
               "guideNameFromBeacToBeac": 1, "guidePrsFromBeacToBeac": 1, "guideClothPrsFromBeacToBeac": 1,
               "greetClothDscInRm": 1, "greetNameInRm": 4, "meetNameAtLocThenFindInRm": 1,
               "countClothPrsInRoom": 1, "tellPrsInfoAtLocToPrsAtLoc": 1, "followPrsAtLoc": 1},
    "objects": {"goToLoc": 4, "takeObjFromPlcmt": 2, "findObjInRoom": 2, "countObjOnPlcmt": 1,
                "tellObjPropOnPlcmt": 1, "bringMeObjFromPlcmt": 1, "tellCatPropOnPlcmt": 1}}
_COLOURS, _GESTURES = "blue yellow black white red orange gray".split(), [
    "person raising their left arm", "person raising their right arm", "person pointing to the left",
    "person pointing to the right"]
OFFICIAL_WORDS = {
    "takeVerb": ["take", "get", "grasp", "fetch"], "placeVerb": ["put", "place"],
    "deliverVerb": ["bring", "give", "deliver"], "bringVerb": ["bring", "give"], "goVerb": ["go", "navigate"],
    "findVerb": ["find", "locate", "look for"], "talkVerb": ["tell", "say"], "answerVerb": ["answer"],
    "meetVerb": ["meet"], "tellVerb": ["tell"], "greetVerb": ["greet", "salute", "say hello to", "introduce yourself to"],
    "countVerb": ["tell me how many"], "followVerb": ["follow"], "guideVerb": ["guide", "escort", "take", "lead"],
    "deliverPrep": ["to"], "inLocPrep": ["in"], "fromLocPrep": ["from"], "toLocPrep": ["to"], "atLocPrep": ["at"],
    "talkPrep": ["to"], "onLocPrep": ["on"], "ofPrsPrep": ["of"], "art": ["a", "an"],
    "gestPers": ["waving person"] + _GESTURES, "posePers": ["sitting person", "standing person", "lying person"],
    "gestPersPlur": ["waving persons"] + [g.replace("person ", "persons ") for g in _GESTURES],
    "posePersPlur": ["sitting persons", "standing persons", "lying persons"],
    "persInfo": ["name", "pose", "gesture"],
    "objComp": ["biggest", "largest", "smallest", "heaviest", "lightest", "thinnest"],
    "talk": ["something about yourself", "the time", "what day is today", "what day is tomorrow",
             "your teams name", "your teams country", "your teams affiliation", "the day of the week",
             "the day of the month"],
    "question": ["question", "quiz"],
    "colorClothe": [f"{c} {g}" for c in _COLOURS for g in "t shirt|shirt|blouse|sweater|coat|jacket".split("|")],
    "colorClothes": [f"{c} {g}" for c in _COLOURS for g in "t shirts|shirts|blouses|sweaters|coats|jackets".split("|")],
}


@pytest.fixture(scope="module")
def competition():
    return load_competition(GPSR)


def _sample(competition, n, seed=5, **kw):
    sampler = CompetitionSampler(competition, load_arena("default"), seed=seed)
    return [sampler.command(f"c/{i}", **kw) for i in range(n)]


def test_every_official_command_type_and_follow_up_is_in_the_grammar(competition):
    assert set(competition.commands) == OFFICIAL_TYPES == set(OFFICIAL)
    assert set(competition.follow_ups) == OFFICIAL_FOLLOW_UPS == set(OFFICIAL_FOLLOW_UP_TEMPLATES)
    assert {g: set(m) for g, m in competition.groups.items()} == OFFICIAL_ROUTING
    assert competition.categories == OFFICIAL_WEIGHTS


def _official_regex(arena) -> dict:
    """Each official command type as a regular expression over the arena's words."""
    places = {"name": arena.names, "room": arena.rooms, "room2": arena.rooms,
              "loc": arena.placements + arena.locations, "loc2": arena.placements + arena.locations,
              "plcmtLoc": arena.placements, "plcmtLoc2": arena.placements, "obj": arena.objects,
              "singCat": [c.singular for c in arena.categories], "plurCat": [c.name for c in arena.categories]}
    words = {**OFFICIAL_WORDS, **places}
    alt = lambda items: "(?:" + "|".join(map(re.escape, sorted(items, key=len, reverse=True))) + ")"  # noqa: E731
    memo: dict = {}

    def follow(key):
        if key not in memo:
            memo[key] = "(?:" + "|".join(expand(OFFICIAL_FOLLOW_UP_TEMPLATES[f]) for f in sorted(OFFICIAL_ROUTING[key])) + ")"
        return memo[key]

    def one(ph):
        if ph.startswith("FOLLOWUP:"):
            return follow(ph.split(":")[1])
        if ph == "inRoom":
            return "in the " + alt(arena.rooms)
        if ph == "atLoc":
            return "at the " + alt(places["loc"])
        return alt(words[ph])

    def expand(template):
        parts = re.split(r"\{([\w:]+)\}", template)
        out = []
        for i, part in enumerate(parts):
            out.append(re.escape(part) if i % 2 == 0 else
                       "(?:" + "|".join(one(p) for p in part.split("_")) + ")" if not part.startswith("FOLLOWUP")
                       else one(part))
        return "".join(out)

    return {t: re.compile(expand(text)) for t, text in OFFICIAL.items()}


@pytest.mark.parametrize("arena_name", ["default", str(__import__("pathlib").Path(__file__).parent / "data"
                                                           / "competition_template")])
def test_every_sampled_command_is_a_sentence_of_the_official_generator(competition, arena_name):
    arena = load_arena(arena_name)
    official = _official_regex(arena)
    sampler = CompetitionSampler(competition, arena, seed=21)
    sampled = [sampler.command() for _ in range(1500)]
    wrong = [f"{c.type}: {c.instruction.text}" for c in sampled if not official[c.type].fullmatch(c.instruction.text)]
    assert not wrong, "\n".join(wrong[:10])
    assert {c.type for c in sampled} == OFFICIAL_TYPES


def test_no_place_is_said_twice_in_a_command(competition):
    for c in _sample(competition, 600, seed=8):
        places = [c.instruction.tokens[a:b] for a, b, name in c.mentions if name in ("room", "placement", "location")]
        assert len(places) == len({tuple(p) for p in places}), c.instruction.text


def test_the_annotation_puts_every_mention_in_a_slot_and_no_slot_twice(competition):
    # The gold itself scores perfectly: if a template forgot a slot, this fails.
    sampled = _sample(competition, 800)
    gold = [c.instruction.commands for c in sampled]
    result = score_competition(sampled, gold, [c.instruction.spans for c in sampled], GPSR)
    assert result.recall == 1.0 and result.complete == 1.0 and result.instruction_exact_match == 1.0
    assert result.commands_with_slot_twice == 0
    for c in sampled:
        for cmd in c.instruction.commands:
            assert all(GPSR.allows(cmd.action, s.name) for s in cmd.slots)


def _one(competition, command_type, text_has, seed=0):
    for c in _sample(competition, 400, seed=seed, command_type=command_type):
        if text_has in c.instruction.text:
            return c
    raise AssertionError(f"no {command_type} with {text_has!r}")


def test_counting_people_by_clothes_follows_the_annotation(competition):
    c = _one(competition, "countClothPrsInRoom", "tell me how many people in the")
    (cmd,) = c.instruction.commands
    slots = cmd.slot_values()
    assert cmd.action == "tell" and slots["what_to_tell"] == "how many people" and slots["person"] == "me"
    assert c.instruction.text.endswith(slots["object"]) and slots["destination"] in c.instruction.text


def test_counting_described_persons_keeps_the_description(competition):
    c = _one(competition, "countPrsInRoom", "sitting persons")
    assert c.instruction.commands[0].slot_values()["object"] == "sitting persons"


def test_meeting_then_finding_them_is_a_person_with_a_referent(competition):
    c = _sample(competition, 1, command_type="meetNameAtLocThenFindInRm")[0]
    meet, find = c.instruction.commands
    assert (meet.action, find.action) == ("meet", "find")
    them = next(s for s in find.slots if s.name == "person")
    assert (them.value, them.referent) == ("them", meet.slot_values()["person"])
    assert find.slot_values()["destination"] in c.instruction.text


def test_following_someone_where_they_are_is_the_source(competition):
    c = _one(competition, "followPrsAtLoc", "waving person")
    assert set(c.instruction.commands[0].slot_values()) == {"person", "source"}


def test_articles_agree_as_written(competition):
    for c in _sample(competition, 400):
        toks = c.instruction.tokens
        for art, word in zip(toks, toks[1:]):
            if art in ("a", "an"):
                assert (art == "an") == (word[0] in "aeiou"), c.instruction.text


def test_the_same_seed_gives_the_same_commands(competition):
    a = [c.instruction.text for c in _sample(competition, 50, seed=9)]
    b = [c.instruction.text for c in _sample(competition, 50, seed=9)]
    assert a == b and len(set(a)) > 30


def test_a_lost_mention_and_a_slot_twice_are_counted_and_listed(competition):
    sampled = _sample(competition, 40, command_type="bringMeObjFromPlcmt")
    pred = []
    for c in sampled:
        (cmd,) = c.instruction.commands
        kept = [s for s in cmd.slots if s.name != "source"] + [Slot("person", "me")]
        pred.append([Command(cmd.action, kept)])
    result = score_competition(sampled, pred, [c.instruction.spans for c in sampled], GPSR)
    assert result.mentions == 80 and result.mentions_in_slots == 40 and result.complete == 0.0
    assert result.commands_with_slot_twice == 40 and result.instruction_exact_match == 0.0
    assert result.per_list["placement"]["recall"] == 0.0 and result.per_list["object"]["recall"] == 1.0
    assert result.misses[0]["lost"][0].startswith("placement: ")


def test_a_mention_counts_where_it_stands():
    tokens = "tell the gesture of the person at the lamp to the person at the kitchen table".split()
    cmds = [Command("tell", [Slot("what_to_tell", "gesture of the person at the lamp"), Slot("person", "person"),
                             Slot("destination", "kitchen table")])]
    runs = slot_runs(tokens, [(0, len(tokens))], cmds)
    assert in_a_slot(8, 9, tokens, runs)          # "lamp", inside what_to_tell
    assert in_a_slot(1, 3, tokens, runs)          # "the gesture": the article is not counted
    assert in_a_slot(14, 16, tokens, runs)        # "kitchen table"
    assert not in_a_slot(5, 9, tokens, runs[1:])  # "person at the lamp" is not in "person"
    # "kitchen" said alone in another command is not found inside "kitchen table"
    tokens2 = tokens + "and go to the kitchen".split()
    spans = [(0, 16), (17, 21)]
    runs = slot_runs(tokens2, spans, cmds + [Command("motion", [])])
    assert in_a_slot(14, 15, tokens2, runs) and not in_a_slot(20, 21, tokens2, runs)
    assert slot_twice([Command("take", [Slot("person", "me"), Slot("person", "anna")])]) == 1


def test_a_pronoun_can_be_fixed_to_one_word():
    assert parse("follow {person @person=them}").items[1].inner.said == "them"
    with pytest.raises(TemplateError, match="'it' is not a pronoun of kind person"):
        parse("follow {person @person=it}")


def test_a_broken_competition_grammar_names_its_line(tmp_path):
    from robot_nlu.data.generator.competition import default_path
    text = default_path(GPSR).read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("- follow_up: hasObj", "- follow_up: hasObject", 1))
    line = bad.read_text().splitlines().index("    - follow_up: hasObject") + 1
    with pytest.raises(ConfigError, match=r"unknown group 'hasObject'") as err:
        load_competition(GPSR, bad)
    assert err.value.line == line
    bad.write_text(text.replace("    - motion: $go_verb", "    - fly: $go_verb", 1))
    with pytest.raises(ConfigError, match="'fly' is neither an action of gpsr nor 'follow_up'"):
        load_competition(GPSR, bad)


def test_bench_competition_reports_recall_and_misses(tiny, capsys):
    from robot_nlu import cli
    out, _, _ = tiny
    assert cli.main(["bench", "competition", "--model", str(out), "--count", "60", "--seed", "4"]) == 0
    import json
    result = json.loads(capsys.readouterr().out)
    assert result["commands"] == 60 and result["seed"] == 4 and 0 < result["information_recall"] <= 1
    assert set(result["per_type"]) <= OFFICIAL_TYPES
    assert len(result["misses"]) == result["misses_total"]  # every miss is printed


def test_bench_competition_refuses_a_model_of_another_domain(tmp_path, capsys):
    from robot_nlu import cli
    from robot_nlu.paths import models_dir
    assert cli.main(["bench", "competition", "--model", str(models_dir() / "fbm3"), "--count", "5"]) != 0
    assert "official command types are GPSR's" in capsys.readouterr().err


@pytest.mark.golden
def test_the_shipped_gpsr_model_keeps_the_official_commands_information(competition):
    # Issue #18's targets, on other commands than the bench's (seed 2027).
    from robot_nlu.evaluation.harness import parse_each
    from robot_nlu.paths import models_dir
    parser = robot_nlu.open(models_dir() / "gpsr")
    sampled = _sample(competition, 300, seed=77)
    result = score_competition(sampled, *parse_each(parser, [c.instruction.text for c in sampled]), GPSR)
    assert result.recall >= 0.995 and result.complete >= 0.98
    assert result.instruction_exact_match >= 0.95 and result.commands_with_slot_twice == 0
