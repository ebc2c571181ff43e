"""The generator annotates what it generates; these check that the annotation is right."""
import pytest

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.generator.dataset import DatasetConfig, build_splits, generate, heldout_template_ids, statistics
from robot_nlu.data.generator.grammar import load_grammar
from robot_nlu.data.generator.sampler import Sampler, SamplerConfig
from robot_nlu.data.generator.template import POSSESSIVE_PRONOUNS
from robot_nlu.data.text import tokenize
from robot_nlu.data.words import POINTING, slot_value
from robot_nlu.data.yamlfile import ConfigError

POINTING_WORDS = frozenset().union(*POINTING.values(), *POSSESSIVE_PRONOUNS.values())


@pytest.fixture(scope="module", params=["gpsr", "fbm3"])
def sample(request):
    domain = load_domain(request.param)
    grammar = load_grammar(domain)
    return domain, grammar, generate(grammar, load_arena("default"), 1500, seed=5)


def test_tags_line_up_with_tokens_and_are_valid_iob(sample):
    domain, _, data = sample
    tagset = set(domain.iob_tags())
    for ins in data:
        assert len(ins.tokens) == len(ins.tags)
        assert ins.tokens == tokenize(ins.text)
        for prev, tag in zip(["O"] + ins.tags, ins.tags):
            assert tag in tagset
            if tag.startswith("I-"):
                assert prev[2:] == tag[2:], (ins.text, ins.tags)


def test_slot_tags_allowed_for_their_phrase_action_and_match_the_commands(sample):
    domain, _, data = sample
    for ins in data:
        assert len(ins.spans) == len(ins.commands)
        for (a, b), cmd in zip(ins.spans, ins.commands):
            names = {t[2:] for t in ins.tags[a:b] if t != "O"}
            assert names <= set(domain.allowed_slots.get(cmd.action, ())), (ins.text, cmd)
            values = {}
            for i in range(a, b):
                tag = ins.tags[i]
                if tag.startswith("B-"):
                    values[tag[2:]] = [ins.tokens[i]]
                elif tag.startswith("I-"):
                    values[tag[2:]].append(ins.tokens[i])
            keyword = domain.span_style == "keyword"
            assert {k: slot_value(k, v, keyword) for k, v in values.items()} == cmd.slot_values()


def test_referents_point_at_an_earlier_phrase(sample):
    _, _, data = sample
    with_refs = 0
    for ins in data:
        for k, cmd in enumerate(ins.commands):
            for slot in cmd.slots:
                if slot.referent:
                    with_refs += 1
                    earlier = [s.value for c in ins.commands[:k] for s in c.slots]
                    earlier += [" ".join(ins.tokens[a:b]) for a, b, _ in ins.mentions if b <= ins.spans[k][0]]
                    earlier += [s.referent for c in ins.commands[:k] for s in c.slots]
                    assert slot.referent in earlier, (ins.text, cmd)
    assert with_refs > 100


def test_phrases_concatenate_back_to_the_text_minus_connectives(sample):
    _, grammar, data = sample
    glue = grammar.glue_words()
    for ins in data:
        inside = [i for a, b in ins.spans for i in range(a, b)]
        assert inside == sorted(inside)
        outside = [ins.tokens[i] for i in range(len(ins.tokens)) if i not in set(inside)]
        assert set(outside) <= glue, (ins.text, outside)
        assert all(ins.tags[i] == "O" for i in range(len(ins.tokens)) if i not in set(inside))


def test_generation_is_reproducible_from_a_seed():
    domain = load_domain("gpsr")
    grammar, arena = load_grammar(domain), load_arena("default")
    one = [i.to_json() for i in generate(grammar, arena, 50, seed=3)]
    assert one == [i.to_json() for i in generate(grammar, arena, 50, seed=3)]
    assert one != [i.to_json() for i in generate(grammar, arena, 50, seed=4)]


def test_breadth_unique_texts_and_every_action_and_slot(sample):
    domain, _, data = sample
    stats = statistics(data)
    assert stats["unique_share"] > 0.9
    assert set(stats["actions"]) == set(domain.labels)
    assert set(stats["slots"]) == set(domain.slots)
    assert set(stats["commands_per_instruction"]) == {1, 2, 3, 4}


def test_asr_noise_keeps_annotation_aligned():
    domain = load_domain("gpsr")
    sampler = Sampler(load_grammar(domain), load_arena("default"), seed=1,
                      config=SamplerConfig(noise_rate=0.3))
    for _ in range(300):
        ins = sampler.instruction()
        assert len(ins.tokens) == len(ins.tags)
        for (a, b), cmd in zip(ins.spans, ins.commands):
            tagged = {t[2:] for t in ins.tags[a:b] if t != "O"}
            assert tagged == set(cmd.slot_values())


def test_noise_never_leaves_a_command_without_words(tmp_path):
    # "ok": an out-of-domain phrase of one short word, which the noise may drop
    grammar = tmp_path / "g.yaml"
    actions = load_domain("gpsr").actions
    grammar.write_text("domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n"
                       + "".join(f"  {a}:\n    - {a} now\n" for a in actions) + "other: [ok]\n")
    sampler = Sampler(load_grammar(load_domain("gpsr"), grammar), load_arena("default"), seed=3,
                      config=SamplerConfig(noise_rate=1.0, other_rate=0.5))
    instructions = [sampler.instruction() for _ in range(300)]
    assert any(ins.commands[-1].action == "other" for ins in instructions)
    assert all(b > a for ins in instructions for a, b in ins.spans)


def test_typos_are_one_slip_of_the_keyboard():
    import random

    from robot_nlu.data.generator.sampler import typo
    rng = random.Random(0)
    for word in ["kitchen", "banana", "mary", "bedroom"] * 50:
        slip = typo(word, rng)
        assert slip != word or len(set(word)) < len(word)  # swapping two equal letters changes nothing
        assert slip[0] == word[0] and abs(len(slip) - len(word)) <= 1


def test_typos_keep_the_annotation_aligned_and_slot_values_are_the_words_as_typed():
    domain = load_domain("gpsr")
    sampler = Sampler(load_grammar(domain), load_arena("default"), seed=4, config=SamplerConfig(typo_rate=0.3))
    for _ in range(300):
        ins = sampler.instruction()
        assert ins.tokens == tokenize(ins.text) and len(ins.tokens) == len(ins.tags)
        for (a, b), cmd in zip(ins.spans, ins.commands):
            values = {}
            for i in range(a, b):
                if ins.tags[i].startswith("B-"):
                    values[ins.tags[i][2:]] = [ins.tokens[i]]
                elif ins.tags[i].startswith("I-"):
                    values[ins.tags[i][2:]].append(ins.tokens[i])
            assert {k: slot_value(k, v, True) for k, v in values.items()} == cmd.slot_values()
            for slot in cmd.slots:  # pointing words keep their spelling, so referents stay right
                if slot.referent:
                    assert slot.value in POINTING_WORDS, slot


def test_a_grammar_draws_on_shared_lexicon_files(tmp_path, monkeypatch):
    import shutil

    from robot_nlu import paths
    root = tmp_path / "pkg"
    shutil.copytree(paths.config_dir(), root / "config")
    (root / "config" / "lexicons").mkdir(exist_ok=True)
    (root / "config" / "lexicons" / "guests.yaml").write_text("visitor_name: [zebulon, quilla]\n")
    grammar = root / "g.yaml"
    grammar.write_text("domain: gpsr\nlexicon_files: [guests]\nlexicon:\n  go: [go]\ncommands:\n"
                       + "".join(f"  {a}:\n    - {a}\n" for a in load_domain("gpsr").actions
                                 if a != "follow")
                       + "  follow:\n    - follow {person $visitor_name}\nother: [dance]\n")
    monkeypatch.setenv("ROBOT_NLU_ROOT", str(root))
    loaded = load_grammar(load_domain("gpsr"), grammar)
    people = {s.value for i in generate(loaded, load_arena("default"), 200, seed=1)
              for c in i.commands for s in c.slots}
    assert people == {"zebulon", "quilla"}
    (root / "config" / "lexicons" / "guests.yaml").write_text("visitor_name: []\n")
    with pytest.raises(ConfigError) as err:
        load_grammar(load_domain("gpsr"), grammar)
    assert err.value.line == 1 and "non-empty list" in err.value.problem


def pairs_referring_back(grammar, seed: int) -> Sampler:
    """A sampler of a toy GPSR grammar's two-command instructions, the second referring back."""
    return Sampler(load_grammar(load_domain("gpsr"), grammar), load_arena("default"), seed=seed,
                   config=SamplerConfig(min_commands=2, max_commands=2, command_weights=(1.0,), other_rate=0.0,
                                        reference_rate=1.0, typo_rate=0.0))


def test_a_wish_is_a_request_alone_and_context_when_a_later_command_refers_to_it(tmp_path):
    grammar = tmp_path / "g.yaml"
    actions = [a for a in load_domain("gpsr").actions if a not in ("take", "find")]
    grammar.write_text("domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n"
                       + "".join(f"  {a}:\n    - {a}\n" for a in actions)
                       + "  take:\n    - ~ i need my {object $object}\n"
                       + "  find:\n    - find {object @object}\n    - find the {object $object}\nother: [dance]\n")
    sampler = pairs_referring_back(grammar, seed=2)
    seen = set()
    for _ in range(400):
        ins = sampler.instruction()
        first, second = ins.commands
        if not ins.text.startswith("i need"):
            continue
        if second.action == "find" and second.referents():
            assert first.action == "other" and first.slots == []
            a, b, name = ins.mentions[0]
            assert name == "object" and " ".join(ins.tokens[a:b]) == second.referents()["object"]
            assert set(ins.tags[ins.spans[0][0]:ins.spans[0][1]]) == {"O"}
            seen.add("context")
        else:
            assert first.action == "take" and first.slot_values().keys() == {"object"}
            seen.add("request")
    assert seen == {"context", "request"}


def test_splits_hold_out_vocabulary_and_templates():
    domain = load_domain("gpsr")
    splits = build_splits(load_grammar(domain), load_arena("default"),
                          DatasetConfig(train=400, dev=50, test=150, seed=2))
    assert len(splits["test"]) == 150 and len(splits["train"]) == 400
    train_persons = {s.value for i in splits["train"] for c in i.commands for s in c.slots if s.name == "person"}
    vocab_persons = {s.value for i in splits["test_vocab"] for c in i.commands for s in c.slots if s.name == "person"}
    arena_train, arena_held = load_arena("default").split(0.2, 2)
    assert not (vocab_persons & set(arena_train.names))
    assert vocab_persons & set(arena_held.names)
    assert not (train_persons & set(arena_held.names))


def test_splits_that_hold_out_no_template_have_no_held_out_template_set():
    # heldout_templates 0 trains on every template; bench draws measures the held-out ones.
    domain = load_domain("fbm3")
    grammar, arena = load_grammar(domain), load_arena("default")
    whole = DatasetConfig(train=10, dev=10, test=30, seed=1, heldout_templates=0.0)
    assert heldout_template_ids(grammar, DatasetConfig().heldout_templates, 1)
    assert not heldout_template_ids(grammar, 0.0, 1)
    splits = build_splits(grammar, arena, whole)
    assert splits["test_templates"] == [] and len(splits["test"]) == 20


def test_a_traced_instruction_names_the_template_of_each_command():
    domain = load_domain("gpsr")
    grammar, arena = load_grammar(domain), load_arena("default")
    sampler = Sampler(grammar, arena, seed=4)
    ids = {t.id: t for t in grammar.templates()}
    for _ in range(50):
        ins, templates = sampler.traced_instruction()
        assert len(templates) == len(ins.commands)
        for t, c in zip(templates, ins.commands):
            # a wish said as context for a later command is `other`
            assert c.action == ids[t].action or (ids[t].wish and c.action == domain.other_action)


def test_grammar_errors_name_file_and_line(tmp_path):
    bad = tmp_path / "g.yaml"
    bad.write_text("domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n  motion:\n"
                   "    - $go to the {object $room}\nother: [dance]\n")
    with pytest.raises(ConfigError) as err:
        load_grammar(load_domain("gpsr"), bad)
    assert err.value.line == 6 and "may not carry slot 'object'" in err.value.problem


def _actions_at(grammar, count, position, **config):
    sampler = Sampler(grammar, load_arena("default"), seed=3, config=SamplerConfig(**config))
    return [sampler.instruction().commands[position].action for _ in range(count)]


def test_a_lead_action_begins_chains_more_often_and_nothing_else_changes():
    grammar = load_grammar(load_domain("gpsr"))
    assert grammar.leads == {"motion": 0.25}
    chains = dict(min_commands=2, max_commands=2, command_weights=(1.0,))
    alone = dict(min_commands=1, max_commands=1, command_weights=(1.0,))
    # 0.25 + 0.75 * 0.88 / 10 of chains begin with a motion; 0.88 / 10 of other commands are one
    assert 0.26 < _actions_at(grammar, 600, 0, **chains).count("motion") / 600 < 0.38
    assert _actions_at(grammar, 600, 1, **chains).count("motion") / 600 < 0.14
    assert _actions_at(grammar, 600, 0, **alone).count("motion") / 600 < 0.14


def test_lead_rates_are_checked(tmp_path):
    bad = tmp_path / "g.yaml"
    base = "domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n" + "".join(
        f"  {a}:\n    - {a}\n" for a in load_domain("gpsr").actions) + "other: [dance]\nleads:\n  find: 0.5\n"
    key_line = base.count("\n") + 1
    for leads, problem, line in (("  motion: 1.5\n", "between 0 and 1", key_line),
                                 ("  fly: 0.2\n", "not an action", key_line),
                                 ("  motion: 0.6\n", "together must be at most 1", key_line - 2)):
        bad.write_text(base + leads)
        with pytest.raises(ConfigError) as err:
            load_grammar(load_domain("gpsr"), bad)
        assert problem in err.value.problem and err.value.line == line


def test_a_chain_is_said_whole_its_joining_words_in_no_command(tmp_path):
    grammar = tmp_path / "g.yaml"
    actions = load_domain("gpsr").actions
    grammar.write_text("domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n"
                       + "".join(f"  {a}:\n    - {a}\n" for a in actions) + "other: [dance]\nchains:\n"
                       + "  - - motion: go to the {destination $room}\n    - (to|so you can)\n"
                       + "    - take: get {person me} a {object $object}\n"
                       + "  - - other: i lost my {object $object}\n    - find: look for {object @object}\n")
    loaded = load_grammar(load_domain("gpsr"), grammar)
    assert {"to", "so", "you", "can"} <= loaded.glue_words()
    sampler = Sampler(loaded, load_arena("default"), seed=1,
                      config=SamplerConfig(min_commands=2, max_commands=2, command_weights=(1.0,),
                                           chain_rate=1.0, other_rate=0.0))
    seen = set()
    for _ in range(60):
        ins = sampler.instruction()
        actions_said = [c.action for c in ins.commands]
        if actions_said == ["motion", "take"]:
            (a, _), (c, _) = ins.spans
            between = ins.tokens[ins.spans[0][1]:c]
            assert between in (["to"], ["so", "you", "can"]) and ins.commands[1].slot_values()["person"] == "me"
            seen.add("purpose")
        else:
            assert actions_said == ["other", "find"]
            find = ins.commands[1]
            assert find.slots[0].value == "it" or find.slots[0].value == "them"
            assert find.referents()["object"] == " ".join(ins.tokens[ins.mentions[0][0]:ins.mentions[0][1]])
            seen.add("statement")
    assert seen == {"purpose", "statement"}
    grammar.write_text(grammar.read_text() + "  - - find: look for {object @object}\n    - other: dance\n")
    with pytest.raises(ConfigError) as err:
        load_grammar(load_domain("gpsr"), grammar)
    assert "earlier command of the chain" in err.value.problem


def test_a_fetch_is_a_take_alone_and_a_grasp_when_a_later_command_delivers_it(tmp_path):
    grammar = tmp_path / "g.yaml"
    actions = [a for a in load_domain("gpsr").actions if a not in ("take", "place")]
    text = ("domain: gpsr\nlexicon:\n  go: [go]\ncommands:\n"
            + "".join(f"  {a}:\n    - {a}\n" for a in actions)
            + "  take:\n    - ^ get the {object $object}\n"
            + "  place:\n    - put {object @object} on the {destination $placement}\n    - put down\nother: [dance]\n")
    grammar.write_text(text + "delivered: {becomes: {take: grasp}, by: [place]}\n")
    sampler = pairs_referring_back(grammar, seed=3)
    seen = set()
    for _ in range(400):
        ins = sampler.instruction()
        first, second = ins.commands
        if not ins.text.startswith("get"):
            continue
        if second.action == "place" and second.referents():
            assert first.action == "grasp" and first.slot_values().keys() == {"object"}
            seen.add("grasp")
        else:
            assert first.action == "take"
            seen.add("take")
    assert seen == {"grasp", "take"}
    grammar.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_grammar(load_domain("gpsr"), grammar)
    assert "'^'" in err.value.problem


def test_a_container_with_what_is_in_it_is_one_object(sample):
    domain, _, data = sample
    object_slot = "object" if domain.name == "gpsr" else "theme"
    containers = ("glass", "cup", "bottle", "can", "mug", "box", "bowl", "jar", "plate")
    portions = [s.value for i in data for c in i.commands for s in c.slots
                if s.name == object_slot and any(f"{k} of " in s.value for k in containers)]
    assert len(portions) > 5, "the grammar says few glasses of milk, cups of tea, boxes of cereal"
    # Never the content without its container: "bring me a glass of milk" is not object=milk.
    cut = [(i.text, s.value) for i in data for c in i.commands for s in c.slots
           if s.name == object_slot and any(f" {k} of {s.value} " in f" {i.text} " for k in containers)]
    assert not cut
