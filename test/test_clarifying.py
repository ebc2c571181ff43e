"""The clarification dialogue without ROS: what the robot asks about a command it cannot run as
it is, and how a person's short answer completes it."""
import pytest

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.executive.clarifying import (DROP, Answer, Dialogue, Question, apply_answer, fragment_value,
                                            load_dialogue_rules, next_step, question_for, with_answer, yes_or_no)
from robot_nlu.executive.dispatching import load_dispatch_rules
from robot_nlu.nlu.grounding import Grounder

GPSR = load_domain("gpsr")
RULES, DISPATCH = load_dialogue_rules(GPSR), load_dispatch_rules()
GROUNDER = Grounder(load_arena("default"), GPSR)


def cmd(action, phrase, confidence=1.0, **slots):
    return Command(action, [Slot(k, *v) if isinstance(v, tuple) else Slot(k, v) for k, v in slots.items()],
                   phrase, confidence)


def ask(command, grounder=GROUNDER):
    return question_for(command, DISPATCH, RULES, GPSR, grounder)


def test_a_pronoun_with_nothing_before_it_asks_for_the_slot():
    q = ask(cmd("take", "bring it to me", object="it", person="me"))
    assert (q.kind, q.slot, q.text) == ("slot", "object", "What should I bring?")
    assert '"it"' in q.reason
    q = ask(cmd("guide", "guide him to the exit", person="him", destination="exit"))
    assert (q.slot, q.text) == ("person", "Whom should I guide?")


def test_a_missing_required_slot_is_asked_for_with_what_is_known():
    q = ask(cmd("motion", "go"))
    assert (q.slot, q.text) == ("destination", "Where should I go?")
    q = ask(cmd("place", "put the coke there", object="coke", destination="there"))
    assert q.text == "Where should I put the coke?"


def test_a_place_not_in_the_arena_is_asked_about():
    q = ask(cmd("motion", "go to the blorp", destination="blorp"))
    assert q.text == "I do not know the blorp. Where should I go?" and q.options == ()
    q = ask(cmd("motion", "go to the gara", destination="gara"))
    assert q.options[:2] == ("garage", "garden") and "garage, garden or" in q.text
    q = ask(cmd("motion", "go to the kitch", destination="kitch"))
    assert q.options[0] == "kitchen" and q.text.startswith("I do not know the kitch. Which one do you mean, kitchen,")
    # without an arena nothing is known to be missing
    assert ask(cmd("motion", "go to the blorp", destination="blorp"), grounder=None) is None


def test_clear_commands_and_out_of_domain_ones_ask_nothing():
    assert ask(cmd("take", "bring it to me", object=("it", "coke"), person="me")) is None
    assert ask(cmd("motion", "go to the kitchn", destination="kitchn")) is None  # grounds to the kitchen
    assert ask(cmd("other", "open the window")) is None


def test_an_unsure_command_is_confirmed_in_the_listeners_words():
    q = ask(cmd("take", "bring me my coke", confidence=0.4, object="coke", person="me"))
    assert (q.kind, q.text) == ("confirm", "Do you want me to bring you your coke?")


def test_a_command_near_the_other_checks_boundary_is_confirmed_before_it_runs():
    near = Command("take", [Slot("object", "remote control")], "grab the remote control", 0.97, closest="take")
    q = ask(near)
    assert (q.kind, q.text) == ("confirm", "Do you want me to grab the remote control?")
    assert apply_answer("yes", q, near, GPSR).closest == ""
    assert ask(Command("take", [Slot("object", "coke"), Slot("person", "me")], "bring me a coke", 0.97)) is None


def test_a_refusal_near_the_boundary_offers_its_closest_action_and_a_yes_makes_it_one():
    heard = Command("other", [], "add cereal to my shopping list", 0.55, closest="place")
    q = ask(heard)
    assert (q.kind, q.text) == ("confirm", "Do you want me to add cereal to your shopping list?")
    tagged = lambda c: Command(c.closest, [Slot("object", "cereal"), Slot("destination", "shopping list")],  # noqa: E731
                               c.phrase, 1.0)
    done = apply_answer("yes please", q, heard, GPSR, as_closest=tagged)
    assert (done.action, done.slot_values(), done.closest) == (
        "place", {"object": "cereal", "destination": "shopping list"}, "")
    assert apply_answer("no", q, heard, GPSR, as_closest=tagged) == DROP
    # a sure refusal asks nothing: it is said, with what was heard
    sure = Command("other", [], "send this content via email", 0.99)
    assert ask(sure) is None
    assert DISPATCH.clarification(sure, GPSR) == 'Sorry, I cannot do that: I heard "send this content via email"'


@pytest.mark.parametrize("answer, value", [
    ("the milk", "milk"), ("um, the milk please", "milk"), ("to the kitchen", "kitchen"),
    ("it is the apple", "apple"), ("no, the living room", "living room"), ("hmm", ""), ("what?", "")])
def test_a_short_answer_gives_the_value(answer, value):
    assert fragment_value(answer, Question("slot", "?", "object")) == value


def test_an_offered_option_is_chosen_by_name_or_place():
    q = Question("slot", "?", "destination", ("garage", "garden", "gazebo"))
    assert [fragment_value(a, q) for a in ("the second one", "the last one", "garden please", "the first")] == [
        "garden", "gazebo", "garden", "garage"]
    assert fragment_value("yes", Question("slot", "?", "destination", ("kitchen",))) == "kitchen"


def test_an_answer_completes_the_command_or_drops_it():
    take = cmd("take", "bring it to me", object="it", person="me")
    q = ask(take)
    done = apply_answer("the milk", q, take, GPSR)
    assert done.slot_values() == {"object": "milk", "person": "me"} and done.confidence == 1.0
    assert apply_answer("no", q, take, GPSR) == DROP
    assert apply_answer("hmm", q, take, GPSR) is None
    confirm = Question("confirm", "Do you want me to ...?")
    assert apply_answer("yes please", confirm, take, GPSR).confidence == 1.0
    assert apply_answer("nope", confirm, take, GPSR) == DROP


def test_an_answer_that_is_a_whole_command_gives_its_slot():
    take = cmd("take", "bring it to me", object="it", person="me")
    parse = lambda text: [cmd("take", text, object="banana", person="me")]  # noqa: E731
    assert apply_answer("bring me the banana please", ask(take), take, GPSR, parse).slot_values()["object"] == "banana"


def test_later_pronouns_follow_the_answer():
    pending = [cmd("grasp", "take it", object="it"), cmd("take", "bring it to me", object="it", person="me")]
    completed = apply_answer("the book", ask(pending[0]), pending[0], GPSR)
    out = with_answer(pending, 0, completed, GPSR, GROUNDER)
    assert out[1].referents() == {"object": "book"} and out[1].slots[0].grounded == "object:book"


def test_the_whole_instruction_can_be_said_back_first():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER, confirm_plan=True)
    plan = [cmd("motion", "go to the kitchen", destination="kitchen"), cmd("take", "bring me a coke",
                                                                              object="coke", person="me")]
    q = d.plan(plan)
    assert q.text == "I will go to the kitchen and bring you a coke. Shall I?"
    assert d.answer(q, plan, "yes") == Answer(plan)
    assert d.answer(q, plan, "no") == Answer([], ("go to the kitchen", "bring me a coke"))
    assert d.answer(q, plan, "hmm") == Answer()
    assert d.plan([cmd("other", "open the window")]) is None  # nothing to say back


def test_stop_calls_everything_off_and_no_leaves_the_command_out():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    pending = [cmd("take", "bring it to me", object="it", person="me"), cmd("motion", "go to the exit",
                                                                            destination="exit")]
    q = d.question(pending[0])
    assert d.answer(q, pending, "stop") == Answer([], ("bring it to me", "go to the exit"))
    assert d.answer(q, pending, "no") == Answer(pending[1:], ("bring it to me",))


def test_a_no_to_an_offered_option_asks_the_open_question():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    go = [cmd("motion", "go to the gazeb", destination="gazeb")]
    q = d.question(go[0])
    assert q.options and q.text.endswith("?")
    again = d.answer(q, go, "no").ask
    assert again.text == "Where should I go?" and again.options == ()
    assert d.answer(again, go, "the garage").pending[0].slot_values() == {"destination": "garage"}
    assert d.answer(q, go, "no, the garage").pending[0].slot_values() == {"destination": "garage"}


@pytest.mark.parametrize("answer", ["i don't know", "what do you mean", "repeat please", "say that again", "hmm"])
def test_an_answer_that_says_nothing_is_asked_again(answer):
    take = cmd("take", "bring it to me", object="it", person="me")
    assert apply_answer(answer, ask(take), take, GPSR) is None


def test_an_option_is_matched_by_its_whole_words():
    q = Question("slot", "?", "destination", ("bed", "bedside table"))
    assert fragment_value("the bedside table", q) == "bedside table" and fragment_value("the bed", q) == "bed"


def test_a_corrected_place_is_what_a_later_there_points_at():
    pending = [cmd("motion", "go to the blorp", destination="blorp"),
               cmd("find", "find mary there", person="mary", destination=("there", "blorp"))]
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    out = d.answer(d.question(pending[0]), pending, "the kitchen").pending
    assert out[1].referents() == {"destination": "kitchen"} and d.question(out[1]) is None


def test_next_step_asks_before_it_stops():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    step = next_step(cmd("take", "bring it", object="it"), DISPATCH, GPSR, d)
    assert step.kind == "ask" and step.question.slot == "object"
    assert next_step(cmd("take", "bring it", object="it"), DISPATCH, GPSR).kind == "stop"
    assert next_step(cmd("other", "open the window"), DISPATCH, GPSR, d).kind == "skip"


def test_a_statement_a_later_command_points_back_at_is_context_not_a_refusal():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    statement = cmd("other", "i lost my wallet")
    find = cmd("find", "find it in the bedroom", object=("it", "wallet"), destination="bedroom")
    assert next_step(statement, DISPATCH, GPSR, d, [find]).kind == "context"
    # A refusal stays a refusal where nothing later names what it said.
    assert next_step(cmd("other", "play some music"), DISPATCH, GPSR, d, [find]).kind == "skip"
    assert next_step(statement, DISPATCH, GPSR, d).kind == "skip"


def test_a_statement_is_context_for_a_command_that_names_its_thing_again():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    statement = cmd("other", "i lost my wallet")
    assert next_step(statement, DISPATCH, GPSR, d, [cmd("find", "find my wallet", object="my wallet")]).kind == \
        "context"
    there = cmd("other", "there is someone in the bedroom")
    assert next_step(there, DISPATCH, GPSR, d, [cmd("motion", "go to the bedroom", destination="bedroom")]).kind == \
        "context"
    # A word that only points, or the speaker, names nothing the statement could have said.
    for later in (cmd("find", "find it", object="it"), cmd("take", "bring a coke to me", object="coke", person="me")):
        assert next_step(cmd("other", "it is late for me"), DISPATCH, GPSR, d, [later]).kind == "skip"


@pytest.mark.parametrize("request_", ["wash the dishes", "i need you to wash the dishes",
                                      "i'd like you to wash the dishes", "we'd like you to wash the dishes",
                                      "i really need you to wash the dishes", "it's time to wash the dishes"])
def test_a_request_the_robot_cannot_do_is_refused_aloud_even_when_pointed_back_at(request_):
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    put_away = cmd("place", "put them in the cupboard", object=("them", "dishes"), destination="cupboard")
    assert next_step(cmd("other", request_), DISPATCH, GPSR, d, [put_away]).kind == "skip"


@pytest.mark.parametrize("wish, later", [
    ("i want the kitchen cleaned", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("the living room needs vacuuming", cmd("take", "bring the coke to the living room", object="coke",
                                            destination="living room")),
    ("we need the table wiped", cmd("place", "put the cup on the table", object="cup", destination="table")),
    ("my phone has to be charged", cmd("find", "find my phone", object="my phone")),
    ("it would be great if the kitchen were clean", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("i'd like mary to get a haircut", cmd("meet", "meet mary", person="mary")),
    ("the kitchen should be cleaned", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("the kitchen ought to be tidy", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("i hope the kitchen gets cleaned", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("the kitchen is to be cleaned", cmd("motion", "go to the kitchen", destination="kitchen")),
    ("the kitchen could use a wipe", cmd("motion", "go to the kitchen", destination="kitchen"))])
def test_a_wish_sharing_a_word_with_a_later_command_is_still_refused_aloud(wish, later):
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    assert next_step(cmd("other", wish), DISPATCH, GPSR, d, [later]).kind == "skip"


@pytest.mark.parametrize("statement", ["i can't find my keys", "my keys must be in the bedroom",
                                       "i must have dropped my keys", "the keys should be in the bedroom",
                                       "i feel like my keys are gone", "i would usually keep my keys here",
                                       "i got to bed late and lost my keys"])
def test_a_statement_of_where_things_may_be_is_context(statement):
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    look = cmd("find", "look for them in the bedroom", object=("them", "keys"), destination="bedroom")
    assert next_step(cmd("other", statement), DISPATCH, GPSR, d, [look]).kind == "context"


def test_what_an_earlier_command_named_makes_no_context_of_a_later_phrase():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    grab = cmd("grasp", "grab the milk", object="milk")
    aside = cmd("other", "the milk is cold")
    put = cmd("place", "put it in the fridge", object=("it", "milk"), destination="fridge")
    assert next_step(aside, DISPATCH, GPSR, d, [put], [grab]).kind == "skip"


def test_a_doubted_phrase_is_asked_about_before_a_later_pronoun_makes_it_context():
    d = Dialogue(RULES, DISPATCH, GPSR, GROUNDER)
    doubted = Command("other", [], "the cup from the shelf", 0.6, closest="grasp")
    put = cmd("place", "put it on the table", object=("it", "cup"), destination="table")
    assert next_step(doubted, DISPATCH, GPSR, d, [put]).kind == "ask"


def test_yes_and_no_in_their_common_forms():
    assert [yes_or_no(a) for a in ("yes", "yeah sure", "ok", "no", "no thanks", "nope", "the kitchen")] == [
        True, True, True, False, False, False, None]


def test_a_question_for_a_slot_the_domain_lacks_names_its_line(tmp_path):
    bad = tmp_path / "dialogue.yaml"
    text = (load_dialogue_rules.__globals__["default_dialogue_file"]("gpsr")).read_text()
    bad.write_text(text.replace("  what_to_tell:", "  what_to_say:"))
    line = bad.read_text().splitlines().index(next(x for x in bad.read_text().splitlines() if "what_to_say" in x)) + 1
    with pytest.raises(ConfigError, match=rf"dialogue.yaml:{line}: 'what_to_say' is not a slot of gpsr"):
        load_dialogue_rules(GPSR, bad)


def test_fbm3_has_its_own_questions():
    fbm3 = load_domain("fbm3")
    rules = load_dialogue_rules(fbm3)
    grounder, fbm3_rules = Grounder(load_arena("default"), fbm3), load_dispatch_rules(domain="fbm3")
    bring = Command("BRINGING", [Slot("theme", "it"), Slot("goal", "to the kitchen")], "bring it to the kitchen")
    q = question_for(bring, fbm3_rules, rules, fbm3, grounder)
    assert (q.slot, q.text) == ("theme", "What should I bring?")
    # the benchmark has no map: a place it does not know is no question
    table = Command("BRINGING", [Slot("theme", "the mug"), Slot("goal", "to the table")], "bring the mug to the table")
    assert question_for(table, fbm3_rules, rules, fbm3, grounder) is None


def test_through_the_stages_an_unsure_refusal_is_offered_and_a_yes_tags_it_for_its_closest_action():
    import robot_nlu
    from robot_nlu.nlu.stages import LocalStages, as_closest, parse_through
    from robot_nlu.paths import models_dir
    parser = robot_nlu.open(models_dir() / "gpsr")
    stages = LocalStages({"gpsr": parser}, "gpsr")
    parser.rejector.band = (-1e5, 1e5)  # every decision in doubt
    heard = parse_through(stages, "open the window and bring me the newspaper")
    assert all(c.closest for c in heard) and heard[-1].action == heard[-1].closest == "take"
    dialogue = Dialogue(RULES, DISPATCH, GPSR, as_closest=lambda c: as_closest(stages, c))
    refused = next(c for c in heard if c.action == "other")
    q = dialogue.question(refused)
    assert q.kind == "confirm" and q.text == "Do you want me to open the window?"
    done = dialogue.answer(q, [refused], "yes").pending[0]
    assert done.action == refused.closest and done.closest == "" and done.phrase == "open the window"
    parser.rejector.band = (0.0, 0.0)  # sure again: nothing asked
    assert all(c.closest == "" for c in parse_through(stages, "open the window and bring me the newspaper"))
