"""The clarification dialogue of the executive, without ROS: which question a command that
cannot run as it is calls for, and how a person's short answer ("the kitchen", "to mary",
"yes", "the second one") completes it.

A command is asked about when its skill lacks a slot it requires, a pronoun points at nothing,
a place is not in the arena, or the other-check was unsure of it; the question and its
wording come from ``config/dialogue/DOMAIN.yaml``. The answer is read first as a fragment for
the slot asked about, then, failing that, as a whole command of the same action.
"""
from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Optional, Sequence

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.text import normalize
from robot_nlu.data.words import ARTICLES, POINTING, SPEAKER
from robot_nlu.data.yamlfile import load_mapping
from robot_nlu.executive.dispatching import DispatchRules
from robot_nlu.nlu.grounding import core
from robot_nlu.data.references import resolve, unresolved
from robot_nlu.paths import config_dir

YES = frozenset(("yes", "yeah", "yep", "yup", "sure", "correct", "right", "ok", "okay", "please", "do it",
                 "go ahead", "of course", "affirmative", "yes please", "that's right", "exactly"))
NO = frozenset(("no", "nope", "don't", "do not", "cancel", "never mind", "no thanks", "negative", "stop",
                "not that", "wrong"))
# Answers that say nothing about the slot: asked again.
NON_ANSWERS = re.compile(r"^(?:i don't know|i do not know|dunno|no idea|not sure|what do you mean|what|"
                         r"repeat|say (?:it|that) again|again|come again|nothing|anything|whatever|"
                         r"i forgot|never mind that|huh|pardon)(?: (?:please|again|it|that))*$")
# Answers that call the whole instruction off.
CALL_OFF = frozenset(("stop", "cancel", "cancel that", "never mind", "forget it", "forget about it",
                      "nothing", "abort"))
ORDINALS = {"first": 0, "one": 0, "second": 1, "two": 1, "third": 2, "three": 2, "last": -1}
# Said around the value of an answer: "um, i mean the kitchen please".
_AROUND = re.compile(r"^(?:(?:um|uh|er|hmm|huh|what|pardon|excuse me|well|oh|so|okay|ok|please|sorry|"
                     r"i mean|i said|it is|it's|that is|"
                     r"that's|to be honest|i want|i'd like|i would like|i need|i think|maybe|just)\b[ ,]*)+|"
                     r"(?:[ ,]*\b(?:please|thanks|thank you|now|i think)\b)+$")
_LEADING = ("to", "into", "in", "on", "onto", "at", "from", "for", "inside", "near", "towards", "by")


@dataclass(frozen=True)
class DialogueRules:
    questions: dict              # slot -> action (or "default") -> question template
    unknown: str
    options: str
    option: str
    unsure: float
    confirm: str
    plan: str
    again: str
    ask_ungrounded: tuple[str, ...]
    max_failed_answers: int
    max_questions: int


@dataclass(frozen=True)
class Question:
    kind: str                    # "slot": the answer fills ``slot``; "confirm": yes or no for
                                 # the command; "plan": yes or no for the whole instruction
    text: str                    # what the robot says
    slot: str = ""
    options: tuple[str, ...] = ()  # entity names offered, in the order said
    reason: str = ""             # why the command could not run as it was


# What an answer did to the pending command.
DROP = "drop"


def default_dialogue_file(domain: str) -> Path:
    return config_dir() / "dialogue" / f"{domain}.yaml"


def load_dialogue_rules(domain: Domain, path: str | Path | None = None) -> DialogueRules:
    """A dialogue file, or the shipped one for the domain (config/dialogue/DOMAIN.yaml)."""
    path = Path(path) if path else default_dialogue_file(domain.name)
    data, check = load_mapping(path, "a dialogue file")
    questions = check.mapping(data, "questions")
    for slot, table in questions.items():
        if slot not in domain.slots:
            check.fail(questions, slot, f"'{slot}' is not a slot of {domain.name} (slots: {', '.join(domain.slots)})")
        if not isinstance(table, dict) or not isinstance(table.get("default"), str):
            check.fail(questions, slot, f"questions for '{slot}' must be a mapping with a 'default' question")
    texts = {k: data.get(k) for k in ("unknown", "options", "option", "confirm", "plan", "again")}
    for k, v in texts.items():
        if not isinstance(v, str) or not v.strip():
            check.fail(data, k if k in data else None, f"'{k}' must be a sentence")
    unsure, failures, most = data.get("unsure", 0.6), data.get("max_failed_answers", 2), data.get("max_questions", 4)
    if not isinstance(unsure, (int, float)) or isinstance(unsure, bool) or not 0 <= unsure <= 1:
        check.fail(data, "unsure", "'unsure' must be a confidence from 0 to 1")
    for key, n in (("max_failed_answers", failures), ("max_questions", most)):
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            check.fail(data, key, f"'{key}' must be a whole number of at least 1")
    return DialogueRules(questions={str(k): dict(v) for k, v in questions.items()}, unsure=float(unsure),
                         ask_ungrounded=tuple(_names(check, data, "ask_ungrounded")),
                         max_failed_answers=failures, max_questions=most, **texts)


def _names(check, data: dict, key: str) -> list[str]:
    """A list of slot names that may be empty."""
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        check.fail(data, key, f"'{key}' must be a list of slot names")
    return value


def _said(command: Command) -> dict:
    """The command's values as the robot may repeat them ("the coke", not "the it")."""
    out = defaultdict(lambda: "it")
    out["person"] = "them"
    for s in command.slots:
        out[s.name] = core(s.referent or s.value) or s.value
    out["verb"] = command.phrase.split()[0] if command.phrase else "do"
    return out


def _to_listener(text: str) -> str:
    """The speaker's words said back to them: "bring me my coke" -> "bring you your coke"."""
    swap = {"me": "you", "my": "your", "mine": "yours", "i": "you", "myself": "yourself", "us": "you",
            "our": "your"}
    return " ".join(swap.get(w, w) for w in text.split())


def slot_question(rules: DialogueRules, command: Command, slot: str, prefix: str = "") -> str:
    table = rules.questions.get(slot, {"default": f"What is the {slot.replace('_', ' ')}?"})
    text = table.get(command.action, table["default"]).format_map(_said(command))
    return f"{prefix} {text}".strip()


def question_for(command: Command, dispatch: DispatchRules, rules: DialogueRules, domain: Domain,
                 grounder=None) -> Optional[Question]:
    """The question that would let ``command`` run, or None when it can run as it is (or no
    answer could help: out of domain, no skill). A command the other-check was unsure of is
    confirmed first, one it refused as one it accepted, the refused one as its closest action."""
    if command.action == domain.other_action:
        if command.closest in dispatch.targets:
            return Question("confirm", rules.confirm.format(phrase=_to_listener(command.phrase)),
                            reason=f'not sure "{command.phrase}" is for me')
        return None
    if command.action not in dispatch.targets:
        return None
    reason = dispatch.clarification(command, domain) or ""
    have = {s.name for s in command.slots if s.value}
    for slot in dispatch.targets[command.action].requires:
        if slot not in have:
            return Question("slot", slot_question(rules, command, slot), slot, reason=reason)
    for s in unresolved(command, domain):
        return Question("slot", slot_question(rules, command, s.name), s.name, reason=reason)
    if grounder is not None:
        for s in command.slots:
            if s.name in rules.ask_ungrounded and not s.grounded:
                g = grounder.ground_value(s.name, s.referent or s.value)
                if g.entity:
                    continue
                value = core(s.referent or s.value) or s.value
                if g.alternatives:
                    options = tuple(e.split(":", 1)[1] for e in g.alternatives[:3])
                    ask = rules.option.format(option=options[0]) if len(options) == 1 else \
                        rules.options.format(options=_either(options))
                    text = rules.unknown.format(value=value) + " " + ask
                    return Question("slot", text, s.name, options, f'"{value}" is not in the arena')
                return Question("slot", slot_question(rules, command, s.name, rules.unknown.format(value=value)),
                                s.name, reason=f'"{value}" is not in the arena')
    if command.confidence < rules.unsure or command.closest:
        return Question("confirm", rules.confirm.format(phrase=_to_listener(command.phrase)),
                        reason=f'unsure of "{command.phrase}"')
    return None


def plan_question(rules: DialogueRules, commands: Sequence[Command], domain: Domain) -> Optional[Question]:
    """The instruction said back before it runs: "I will go to the kitchen and find a coke.
    Shall I?"; None when nothing of it is for the robot to do."""
    phrases = [_to_listener(c.phrase) for c in commands if c.action != domain.other_action]
    if not phrases:
        return None
    return Question("plan", rules.plan.format(plan=_either(phrases, "and")), reason="not confirmed")


def _either(items: Sequence[str], word: str = "or") -> str:
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {word} " + items[-1]


def yes_or_no(answer: str) -> Optional[bool]:
    """True or False for an answer that begins with a yes or a no ("yeah sure", "no, the
    kitchen"), None for any other."""
    for text in (normalize(answer), _trimmed(answer)):
        first = text.split()[:1]
        if text in YES or (first and first[0] in YES):
            return True
        if text in NO or (first and first[0] in NO):
            return False
    return None


def _trimmed(answer: str) -> str:
    text = normalize(answer)
    prev = None
    while prev != text:
        prev, text = text, _AROUND.sub("", text).strip(" ,")
    return text


def fragment_value(answer: str, question: Question) -> str:
    """The slot value a short answer gives: an offered option by its name or its place in the
    list ("the second one"), or the answer's words without fillers, articles and a leading
    preposition ("to the kitchen" -> "kitchen"); "" when nothing is left."""
    text = _trimmed(answer)
    words = text.split()
    if question.options and len(question.options) == 1 and yes_or_no(text):
        return question.options[0]
    if words and yes_or_no(words[0]) is not None:  # "no, the living room"
        words = words[1:]
    while words and (words[0] in ARTICLES or words[0] in _LEADING):
        words = words[1:]
    if question.options:
        for w in words:
            if w in ORDINALS and ("one" in words or w != "one"):
                i = ORDINALS[w]
                if -len(question.options) <= i < len(question.options):
                    return question.options[i]
        said = f" {' '.join(words)} "
        for option in sorted(question.options, key=len, reverse=True):
            if f" {option} " in said:
                return option
    if words and words[-1] == "one" and len(words) <= 2:
        return ""
    return " ".join(words)


def apply_answer(answer: str, question: Question, command: Command, domain: Domain,
                 parse: Optional[Callable[[str], Sequence[Command]]] = None,
                 as_closest: Optional[Callable[[Command], Command]] = None):
    """``command`` completed by the answer, DROP (the person said no), or None (the answer did
    not help). ``parse`` reads an answer that is a whole command ("bring me the milk");
    ``as_closest`` tags a confirmed refused command's slots for its closest action."""
    if question.kind == "confirm":
        said = yes_or_no(answer)
        if not said:
            return None if said is None else DROP
        if command.action == domain.other_action and command.closest:
            command = as_closest(command) if as_closest else replace(command, action=command.closest)
        return replace(command, confidence=1.0, closest="")
    text = _trimmed(answer) or normalize(answer)
    if text in NO or text in CALL_OFF:
        return DROP
    if NON_ANSWERS.match(text) or NON_ANSWERS.match(normalize(answer)):
        return None
    value = ""
    if parse is not None and len(_trimmed(answer).split()) > 3:
        try:
            parsed = [c for c in parse(answer) if c.action == command.action]
        except ValueError:
            parsed = []
        for c in parsed:
            value = c.slot_values().get(question.slot, "")
            if value:
                break
    value = value or fragment_value(answer, question)
    if not value or (yes_or_no(value) is not None and value not in question.options):
        return None
    slots = [s for s in command.slots if s.name != question.slot] + [Slot(question.slot, value)]
    order = {name: i for i, name in enumerate(domain.allowed_slots.get(command.action, ()))}
    slots.sort(key=lambda s: order.get(s.name, len(order)))
    # A command the person completed themselves needs no more confirming.
    return replace(command, slots=slots, confidence=1.0, closest="")


def with_answer(pending: Sequence[Command], index: int, completed: Command, domain: Domain,
                grounder=None) -> list[Command]:
    """The pending commands with ``completed`` in place of command ``index``, pronouns after it
    resolved again (the "it" or "there" of a later command is now what the answer named) and
    grounded."""
    before = {s.name: s.referent or s.value for s in pending[index].slots}
    after = {s.name: s.value for s in completed.slots}
    changed = {v for k, v in before.items() if after.get(k) != v}
    cmds = list(pending)
    cmds[index] = completed
    # A referent that was the replaced value is found again.
    cmds = [c if i <= index else replace(c, slots=[replace(s, referent="") if s.referent in changed else s
                                                   for s in c.slots]) for i, c in enumerate(cmds)]
    out = resolve(cmds, domain)
    return grounder.ground(out) if grounder is not None else out


@dataclass(frozen=True)
class Answer:
    """What an answer did: the commands still to do (None: it did not help), the phrases the
    person called off, or another question to ask instead (after a "no" to an offered option)."""
    pending: Optional[list] = None
    dropped: tuple[str, ...] = ()
    ask: Optional[Question] = None


@dataclass
class Dialogue:
    """What the executive's Dispatch and Clarify states ask and how they read the answers."""
    rules: DialogueRules
    dispatch: DispatchRules
    domain: Domain
    grounder: object = None       # nlu.grounding.Grounder, or None: places are not checked
    parse: Optional[Callable[[str], Sequence[Command]]] = None
    confirm_plan: bool = False
    as_closest: Optional[Callable[[Command], Command]] = None  # nlu.stages.as_closest over the stages

    def question(self, command: Command) -> Optional[Question]:
        return question_for(command, self.dispatch, self.rules, self.domain, self.grounder)

    def plan(self, commands: Sequence[Command]) -> Optional[Question]:
        return plan_question(self.rules, commands, self.domain)

    def answer(self, question: Question, pending: Sequence[Command], text: str) -> Answer:
        """The pending commands after the person's answer to ``question`` about ``pending[0]``."""
        said = _trimmed(text) or normalize(text)
        if said in CALL_OFF:
            return Answer([], tuple(c.phrase for c in pending))
        if question.kind == "plan":
            yes = yes_or_no(text)
            return Answer() if yes is None else Answer(list(pending)) if yes else \
                Answer([], tuple(c.phrase for c in pending))
        if question.options and said in NO:
            # Not what was offered: the open question instead.
            return Answer(ask=replace(question, options=(), text=slot_question(self.rules, pending[0], question.slot)))
        result = apply_answer(text, question, pending[0], self.domain, self.parse, self.as_closest)
        if result is None:
            return Answer()
        if result == DROP:
            return Answer(list(pending[1:]), (pending[0].phrase,))
        return Answer(with_answer(pending, 0, result, self.domain, self.grounder))


@dataclass(frozen=True)
class Step:
    """What Dispatch does with the next command: ``run`` it; ``ask`` ``question`` about it;
    ``skip`` it (out of domain: said, and the rest goes on); pass over it in silence where it
    is ``context`` for a later command; or ``stop`` there, since the
    commands after an unclear one usually build on it ("find it and bring it to me")."""
    kind: str
    reason: str = ""
    question: Optional[Question] = None


# How a statement about the speaker's world begins ("i lost my wallet", "my keys are in the
# car", "there is a cup on the table"), as against a request ("wash the dishes"), one put as a
# wish or a need ("i'd like you to ...", "i want the kitchen cleaned", "the table needs
# wiping", anything that speaks to the robot) or as a reminder ("it's time to ..."). A
# statement this does not recognise stays a refusal, said aloud, the safe side: a request
# passed over in silence would be lost.
_STATEMENT = re.compile(r"^(?!.*\b(?:you|ya|u|your|yourself)\b)(?!(?:it's|it is) time\b)"
                        r"(?!.*\b(?:want|wants|wanted|wanna|need|needs|needed|wish|wishes|wished|hope|hopes|"
                        r"expect|expects|require|requires|prefer|prefers|please|let's|could use|(?:is|are) to be)\b)"
                        r"(?!.*\b(?:would|\w+'d) (?:like|love|prefer|appreciate|be)\b)"
                        # "the cup should be washed", not "my keys must be in the car" or "must have".
                        r"(?!.*\b(?:should|must|ought to|has to|have to|supposed to)\b(?! (?:have|be (?:in|on|at|"
                        r"under|near|inside|somewhere|there|here|around|by|behind|next|upstairs|downstairs|"
                        r"outside))\b))"
                        r"(?:(?:um|uh|er|hmm|so|okay|ok|well|oh|hey|robot|listen|actually|by the way)(?![\w'])[ ,]*)*"
                        r"(?:i|i'm|i've|i'd|we|we're|we've|we'd|my|our|there|there's|it|it's|this|that|he|she|"
                        r"they|his|her|their|the)(?![\w'])")


# Who has a thing, said before it: "my wallet" names the wallet a statement spoke of.
_OWNERS = ("my", "our", "your", "his", "her", "their")


def _thing_named(slot: Slot, kind: str) -> str:
    """What a later command's slot names, to look for in a statement: its referent ("it",
    the wallet), else its own words less articles and owners ("my wallet": wallet); nothing
    for a word that only points or is the speaker ("it" with nothing before, "me")."""
    if slot.referent:
        return normalize(slot.referent)
    words = normalize(slot.value).split()
    while words and words[0] in ARTICLES + _OWNERS:
        words = words[1:]
    if len(words) == 1 and (words[0] in POINTING.get(kind, ()) or words[0] in SPEAKER):
        return ""
    return " ".join(words)


def gives_context(command: Command, later: Sequence[Command], domain: Domain,
                  earlier: Sequence[Command] = ()) -> bool:
    """Whether an out-of-domain phrase is a statement that only tells what a later command
    speaks of: "i lost my wallet" before "find it" or "find my wallet". Nothing is refused
    there; the robot does what was asked. Not a request the robot cannot do ("wash the dishes
    and put them away"), not a phrase the other-check doubted (that is asked about), and not
    where the thing spoken of was named by an earlier command."""
    if command.action != domain.other_action or command.closest:
        return False
    said = normalize(command.phrase)
    if not _STATEMENT.match(said):
        return False
    kind_of = domain.slot_kinds()
    # Words padded with spaces, so that "cup" is not found inside "cupboard".
    named_before = "".join(f" {normalize(c.phrase)} " for c in earlier if c.action != domain.other_action)
    spoken_of = {f" {thing} " for c in later if c.action != domain.other_action for s in c.slots
                 if s.name in kind_of for thing in [_thing_named(s, kind_of[s.name])] if thing}
    return any(t in f" {said} " and t not in named_before for t in spoken_of)


def next_step(command: Command, dispatch: DispatchRules, domain: Domain,
              dialogue: Optional[Dialogue] = None, later: Sequence[Command] = (),
              earlier: Sequence[Command] = ()) -> Step:
    """``later``, ``earlier``: the instruction's commands after and before this one, which may
    refer back to it or name what it names first."""
    if gives_context(command, later, domain, earlier):
        return Step("context")
    question = dialogue.question(command) if dialogue is not None else None
    if question is not None:
        return Step("ask", question.reason, question)
    reason = dispatch.clarification(command, domain)
    if reason is None:
        return Step("run")
    return Step("skip" if command.action == domain.other_action else "stop", reason)
