"""HuRIC 2.1 commands converted to our training records (robot_nlu.data.huric)."""
import json

import pytest

from robot_nlu.data.domain import load_domain
from robot_nlu.data.huric import align, convert, load_huric, load_mapping
from robot_nlu.data.iob import runs
from robot_nlu.data.records import Instruction, read_jsonl
from robot_nlu.data.text import normalize, tokenize
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.paths import package_root

DATA = package_root() / "data"
FILES = {"train": DATA / "huric" / "train.jsonl", "rockin1": DATA / "huric" / "rockin1_dev.jsonl"}


@pytest.fixture(scope="module")
def gpsr():
    return load_domain("gpsr"), load_mapping("gpsr")


@pytest.fixture(scope="module", params=[(d, f) for d in ("gpsr", "fbm3") for f in FILES])
def converted(request):
    name, which = request.param
    domain = load_domain(name)
    return domain, load_huric(FILES[which], domain)


def _record(text, frames, pos=None):
    """A HuRIC record: ``frames`` are (name, lexical unit ids, {element: ids}), ids 1-based."""
    words = text.split()
    return {"id": "test", "text": text,
            "tokens": [{"id": i, "surface": w, "lemma": w, "pos": (pos or {}).get(w, "NN")}
                       for i, w in enumerate(words, 1)],
            "frames": [{"name": n, "lexical_unit": lu,
                        "elements": [{"type": t, "tokens": ids, "head": ids[-1]} for t, ids in els.items()]}
                       for n, lu, els in frames]}


def _summary(ins: Instruction):
    return [(c.action, {s.name: (s.value, s.referent) if s.referent else s.value for s in c.slots})
            for c in ins.commands]


# ---- FBM3: the existing gold file, reproduced ---------------------------------------------
def test_fbm3_reproduces_the_rockin1_gold():
    domain = load_domain("fbm3")
    ours = load_huric(FILES["rockin1"], domain)
    gold = read_jsonl(DATA / "fbm3_huric_rockin1.jsonl")
    assert len(ours) == len(gold) == 116
    for mine, theirs in zip(ours, gold):
        assert mine.id == theirs.id and mine.text == theirs.text
        got = [(c.action, c.slot_values()) for c in mine.commands if c.action != "OTHER"]
        # Our values are our tokens ("a red t-shirt" is "a red t shirt"): compared normalised.
        want = [(c.action, {k: normalize(v) for k, v in c.slot_values().items()})
                for c in theirs.commands if c.action != "OTHER"]
        assert got == want, mine.text


def test_fbm3_keeps_spans_with_prepositions():
    domain = load_domain("fbm3")
    rec = _record("can you go to the kitchen find a glass and bring it to me",
                  [("Motion", [3], {"Theme": [2], "Goal": [4, 5, 6]}),
                   ("Locating", [7], {"Sought_entity": [8, 9]}),
                   ("Bringing", [11], {"Theme": [12], "Beneficiary": [13, 14]})])
    ins = convert(rec, domain, load_mapping("fbm3"))
    assert _summary(ins) == [("MOTION", {"goal": "to the kitchen"}), ("SEARCHING", {"theme": "a glass"}),
                             ("BRINGING", {"theme": ("it", "a glass"), "beneficiary": "to me"})]
    assert ins.spans == [(0, 6), (6, 9), (10, 14)]   # "can you" joins the first; "and" stays out


# ---- GPSR: hand-picked conversions --------------------------------------------------------
def test_bringing_with_beneficiary_me_and_goal_kitchen(gpsr):
    domain, mapping = gpsr
    rec = _record("could you bring me the red cup to the kitchen please",
                  [("Bringing", [3], {"Agent": [2], "Beneficiary": [4], "Theme": [5, 6, 7],
                                      "Goal": [8, 9, 10]})])
    ins = convert(rec, domain, mapping)
    assert ins.tokens == tokenize(ins.text)
    assert _summary(ins) == [("take", {"person": "me", "object": "red cup", "destination": "kitchen"})]
    assert ins.tags == ["O", "O", "O", "B-person", "O", "B-object", "I-object", "O", "O",
                        "B-destination", "O"]
    assert ins.spans == [(0, 11)]   # "could you" before and "please" after belong to the phrase


def test_cotheme_is_follow(gpsr):
    domain, mapping = gpsr
    rec = _record("can you follow my mother to the garden",
                  [("Cotheme", [3], {"Theme": [2], "Cotheme": [4, 5], "Goal": [6, 7, 8]})])
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("follow", {"person": "mother", "destination": "garden"})]
    assert ins.tags == ["O", "O", "O", "O", "B-person", "O", "O", "B-destination"]


def test_locating_a_person_is_find_person(gpsr):
    domain, mapping = gpsr
    ins = convert(_record("look for daniel", [("Locating", [1], {"Sought_entity": [2, 3]})]), domain, mapping)
    assert _summary(ins) == [("find", {"person": "daniel"})]
    ins = convert(_record("look for the soap", [("Locating", [1], {"Sought_entity": [2, 3, 4]})]), domain, mapping)
    assert _summary(ins) == [("find", {"object": "soap"})]


def test_being_located_statement_is_other_and_names_the_referent(gpsr):
    domain, mapping = gpsr
    rec = _record("there are some napkins on the kitchen table can you bring them here",
                  [("Being_located", [1, 2], {"Theme": [3, 4], "Location": [5, 6, 7, 8]}),
                   ("Bringing", [11], {"Agent": [10], "Theme": [12], "Goal": [13]})])
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("other", {}), ("take", {"object": ("them", "napkins"), "destination": "here"})]
    assert ins.spans == [(0, 8), (8, 13)]
    assert ins.tags[:8] == ["O"] * 8                  # other phrases carry no slot tags...
    assert ins.mentions == [(3, 4, "object")]         # ...but what "them" points at is a mention


def test_a_frame_inside_an_element_is_part_of_it(gpsr):
    domain, mapping = gpsr
    rec = _record("take the coke that is near the sink",
                  [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8]}),
                   ("Being_located", [5], {"Theme": [4], "Location": [6, 7, 8]})])
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("grasp", {"object": "coke that is near the sink"})]
    assert ins.spans == [(0, 8)]


def _with_head(rec, frame, element, head):
    for el in rec["frames"][frame]["elements"]:
        if el["type"] == element:
            el["head"] = head
    return rec


def test_where_an_object_lies_is_its_source_in_gpsr(gpsr):
    domain, mapping = gpsr
    rec = _with_head(_record("take the coke that is in the kitchen",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8]})]), 0, "Theme", 3)
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("grasp", {"object": "coke", "source": "kitchen"})]
    assert ins.tags == ["O", "O", "B-object", "O", "O", "O", "O", "B-source"]
    rec = _with_head(_record("bring me the bottle of water on the table",
                             [("Bringing", [1], {"Beneficiary": [2], "Theme": [3, 4, 5, 6, 7, 8, 9]})]),
                     0, "Theme", 4)
    assert _summary(convert(rec, domain, mapping)) == [
        ("take", {"person": "me", "object": "bottle of water", "source": "table"})]


def test_an_object_keeps_its_place_when_the_frame_names_the_source_or_it_is_a_relation(gpsr):
    domain, mapping = gpsr
    rec = _with_head(_record("take the cup on the tray from the table",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6], "Source": [7, 8, 9]})]), 0, "Theme", 3)
    assert _summary(convert(rec, domain, mapping)) == [("grasp", {"object": "cup on the tray", "source": "table"})]
    rec = _with_head(_record("grab the beer pack near the kitchen door",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8]})]), 0, "Theme", 4)
    assert _summary(convert(rec, domain, mapping)) == [("grasp", {"object": "beer pack near the kitchen door"})]
    rec = _with_head(_record("take the cup in front of the tv",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8]})]), 0, "Theme", 3)
    assert _summary(convert(rec, domain, mapping)) == [("grasp", {"object": "cup in front of the tv"})]


def test_only_a_place_of_the_arena_after_the_object_is_the_commands_place(gpsr):
    domain, mapping = gpsr
    rec = _with_head(_record("take the knife on the cutting board",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7]})]), 0, "Theme", 3)
    assert _summary(convert(rec, domain, mapping)) == [("grasp", {"object": "knife on the cutting board"})]
    rec = _with_head(_record("take the knife on the tray on the table",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8, 9]})]), 0, "Theme", 3)
    assert _summary(convert(rec, domain, mapping)) == [("grasp", {"object": "knife on the tray", "source": "table"})]


def test_the_place_of_an_object_ends_where_a_room_begins(gpsr):
    domain, mapping = gpsr
    rec = _with_head(_record("grab the cover on the bed in the bedroom",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8, 9]})]), 0, "Theme", 3)
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("grasp", {"object": "cover", "source": "bed"})]
    assert ins.tags == ["O", "O", "B-object", "O", "O", "B-source", "O", "O", "O"]


def test_fbm3_keeps_where_an_object_lies_in_its_theme():
    rec = _with_head(_record("take the coke that is in the kitchen",
                             [("Taking", [1], {"Theme": [2, 3, 4, 5, 6, 7, 8]})]), 0, "Theme", 3)
    ins = convert(rec, load_domain("fbm3"), load_mapping("fbm3"))
    assert _summary(ins) == [("TAKING", {"theme": "the coke that is in the kitchen"})]


def test_a_relative_clause_joins_the_phrase_it_modifies(gpsr):
    domain, mapping = gpsr
    rec = _record("please turn on the tv that is on the table",
                  [("Change_operational_state", [2], {"Operational_state": [3], "Device": [4, 5]}),
                   ("Being_located", [7], {"Theme": [6], "Location": [8, 9, 10]})])
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("other", {})] and ins.spans == [(0, 10)]


def test_a_gapped_verb_gives_two_commands(gpsr):
    domain, mapping = gpsr
    # One Motion frame with two Goals (HuRIC Release1/3507).
    rec = _record("go to the kitchen and then in the bathroom",
                  [("Motion", [1], {"Goal": [2, 3, 4]})])
    rec["frames"][0]["elements"].append({"type": "Goal", "tokens": [7, 8, 9], "head": 9})
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("motion", {"destination": "kitchen"}), ("motion", {"destination": "bathroom"})]
    assert ins.spans == [(0, 4), (6, 9)]


def test_unannotated_context_is_other_with_its_mention(gpsr):
    domain, mapping = gpsr
    rec = _record("i need my watch find it please", [("Locating", [5], {"Sought_entity": [6]})],
                  pos={"i": "PRP", "need": "VB", "my": "PRP$", "find": "VB", "it": "PRP", "please": "VB"})
    ins = convert(rec, domain, mapping)
    assert _summary(ins) == [("other", {}), ("find", {"object": ("it", "watch")})]
    assert ins.spans == [(0, 4), (4, 7)] and ins.mentions == [(3, 4, "object")]


def test_surfaces_that_differ_from_our_tokens_are_aligned_by_characters():
    assert align("turn by 60 degrees", ["turn", "by", "60", "degrees"]) == \
        (["turn", "by", "sixty", "degrees"], [(0, 1), (1, 2), (2, 3), (3, 4)])
    # "can't" is one token of ours, two of HuRIC's; "," is none.
    assert align("i can't , go", ["i", "ca", "n't", ",", "go"]) == \
        (["i", "can't", "go"], [(0, 1), (1, 2), (1, 2), (2, 2), (2, 3)])


# ---- every converted record, both domains --------------------------------------------------
def test_tokens_tags_and_spans_are_well_formed(converted):
    domain, data = converted
    tagset = set(domain.iob_tags())
    for ins in data:
        assert ins.tokens == tokenize(ins.text)
        assert len(ins.tags) == len(ins.tokens) and set(ins.tags) <= tagset
        for prev, tag in zip(["O"] + ins.tags, ins.tags):
            if tag.startswith("I-"):
                assert prev[2:] == tag[2:], (ins.text, ins.tags)
        assert len(ins.spans) == len(ins.commands) >= 1
        end = 0
        for a, b in ins.spans:                      # in order, non-overlapping, non-empty
            assert end <= a < b <= len(ins.tokens), (ins.text, ins.spans)
            end = b
        inside = {i for a, b in ins.spans for i in range(a, b)}
        assert all(ins.tags[i] == "O" for i in range(len(ins.tokens)) if i not in inside)
        for a, b, name in ins.mentions:
            assert name in domain.slots and any(s <= a < b <= e for s, e in ins.spans)


def test_tags_agree_with_the_commands(converted):
    domain, data = converted
    for ins in data:
        for (a, b), cmd in zip(ins.spans, ins.commands):
            assert cmd.phrase == " ".join(ins.tokens[a:b])
            tagged = [(r.name, " ".join(ins.tokens[a + r.start:a + r.end])) for r in runs(ins.tags[a:b])]
            assert tagged == [(s.name, s.value) for s in cmd.slots], (ins.text, cmd)
            assert len({s.name for s in cmd.slots}) == len(cmd.slots)
            assert all(domain.allows(cmd.action, s.name) for s in cmd.slots)
            assert cmd.action in domain.labels
            if cmd.action == domain.other_action:
                assert not cmd.slots


def test_referents_point_at_an_earlier_phrase(converted):
    _, data = converted
    refs = 0
    for ins in data:
        for k, cmd in enumerate(ins.commands):
            earlier = [s.value for c in ins.commands[:k] for s in c.slots]
            earlier += [" ".join(ins.tokens[a:b]) for a, b, _ in ins.mentions if b <= ins.spans[k][0]]
            for slot in cmd.slots:
                if slot.referent:
                    refs += 1
                    assert slot.referent in earlier, (ins.text, cmd)
    assert refs > 5


def test_round_trip_through_jsonl(converted):
    _, data = converted
    for ins in data[:50]:
        back = Instruction.from_json(json.loads(json.dumps(ins.to_json())))
        assert back.to_json() == ins.to_json()


def test_gpsr_values_follow_the_keyword_convention():
    domain = load_domain("gpsr")
    data = load_huric(FILES["train"], domain)
    heads = {"the", "a", "an", "my", "your", "to", "in", "into", "on", "from", "for", "near"}
    values = [s.value for ins in data for c in ins.commands for s in c.slots]
    assert values and not [v for v in values if v.split()[0] in heads and len(v.split()) > 1]


# ---- the mapping file ----------------------------------------------------------------------
def test_a_bad_mapping_names_file_and_line(tmp_path):
    bad = tmp_path / "gpsr.yaml"
    bad.write_text("domain: gpsr\nframes:\n  Motion:\n    action: motion\n"
                   "    elements: {Goal: destination}\n  Taking:\n    action: grasp\n"
                   "    elements:\n      Theme: object\n      Goal: destination\n")
    with pytest.raises(ConfigError) as err:
        load_mapping("gpsr", bad)
    assert err.value.line == 10 and "grasp may not carry" in err.value.problem
    assert str(err.value).startswith(f"{bad}:10:")
    bad.write_text("domain: gpsr\nframes:\n  Motion:\n    action: fly\n    elements: {}\n")
    with pytest.raises(ConfigError) as err:
        load_mapping("gpsr", bad)
    assert err.value.line == 4 and "not an action of gpsr" in err.value.problem


def test_a_bad_record_names_file_and_line(tmp_path):
    bad = tmp_path / "h.jsonl"
    bad.write_text(json.dumps(_record("go home", [("Motion", [1], {"Goal": [2]})])) + "\n{\"text\": 1}\n")
    with pytest.raises(ValueError, match=r"h\.jsonl:2:"):
        load_huric(bad, load_domain("gpsr"))
