"""gpsr_executive: Listen -> Split -> Classify -> CheckOther -> FillSlots -> Dispatch, with
Clarify asking the person what a command lacks, as a SMACH state machine whose userdata
carries each stage's real result (so smach_viewer shows them), looping for the next
instruction."""
from __future__ import annotations

import json
import threading
import time

import numpy as np
import rospy
from std_msgs.msg import Empty, String

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.executive.clarifying import Answer, Dialogue, load_dialogue_rules, next_step
from robot_nlu.executive.dispatching import load_dispatch_rules
from robot_nlu.executive.inbox import Inbox
from robot_nlu.executive.outcomes import Outcome
from robot_nlu.executive.voice import NLU_DOWN, Throttle, VoiceLines, ending, load_voice_lines
from robot_nlu.nlu.limits import MAX_CHARS, check_text, preview
from robot_nlu.ros.convert import bounded_message, too_big
from robot_nlu.ros.introspection import IntrospectionServer
from robot_nlu.ros.master_watch import watch_master
from robot_nlu.ros.skill_client import Dispatcher
from robot_nlu.ros.smach_compat import import_smach
from robot_nlu.ros.speaker import Speaker
from robot_nlu.nlu.stages import LocalStages, as_closest, parse_through
from robot_nlu.ros.stages import Cancelled

smach = import_smach()

STATES = ("Listen", "Split", "Classify", "CheckOther", "FillSlots", "Dispatch", "Clarify")
DISPATCH_OUTCOMES = (Outcome.SUCCEEDED, Outcome.FAILED, Outcome.CLARIFY, Outcome.PREEMPTED)
ASK = "ask"
FINAL_STATES = DISPATCH_OUTCOMES + (Outcome.NOT_UNDERSTOOD,)


# Typed records between the states (Command, Question, token offsets); JSON only where a
# result leaves the executive. ``phrases`` (each span's words) is there for smach_viewer.
USERDATA = (("instruction", ""), ("tokens", []), ("spans", []), ("phrases", []), ("labels", []), ("scores", []),
            ("actions", []), ("confidences", []), ("rejected", []), ("closest", []), ("commands", []), ("done", []),
            ("error", ""), ("pending", []), ("question", None), ("dialogue", []), ("failed_answers", 0),
            ("skipped", []), ("confirmed", False))


class Cancel:
    """A person's "stop": set by ``~cancel``, seen by every state of the instruction in hand.

    Not smach's preempt, which outlives the state it was meant for and would end the machine
    in Listen; smach's preempt is kept for shutting the node down."""

    def __init__(self):
        self._event = threading.Event()

    def request(self):
        self._event.set()

    def clear(self):
        self._event.clear()

    def __call__(self) -> bool:
        return self._event.is_set()


class Listen(smach.State):
    """Waits for an instruction: ``~instruction`` (std_msgs/String), or speech with ``~asr``
    (``~audio_file`` WAV paths, ``~audio`` WAV bytes; see audio.py). Every stage result of the
    previous instruction is cleared, so a result never carries another instruction's data."""

    def __init__(self, inbox: Inbox, cancel: Cancel):
        super().__init__(outcomes=["heard", "preempted"], output_keys=[k for k, _ in USERDATA])
        self.inbox, self.cancel = inbox, cancel

    def execute(self, ud):
        while not rospy.is_shutdown() and not self.preempt_requested():
            # A cancel that came before the instruction was taken had nothing to stop; one that
            # comes after stops it: the queue's lock keeps the two apart.
            text = self.inbox.get(timeout=0.1, on_take=self.cancel.clear)
            if text is not None:
                for key, empty in USERDATA:
                    ud[key] = type(empty)()
                ud.instruction = text
                return "heard"
        self.service_preempt()
        return Outcome.PREEMPTED.value


class _Stage(smach.State):
    """A parser stage: its result goes to userdata. A ValueError (a bad instruction, or the NLU
    server saying so) and an NLU that does not answer (gone, restarting, timing out) both
    become ``not_understood`` with the message in ``error``; a cancel becomes ``preempted``."""

    def __init__(self, stages, domain, cancel, outcome, input_keys, output_keys):
        super().__init__(outcomes=[outcome, Outcome.NOT_UNDERSTOOD.value, Outcome.PREEMPTED.value], input_keys=input_keys,
                         output_keys=output_keys + ["error"])
        self.stages, self.domain, self.cancel = stages, domain, cancel

    def execute(self, ud):
        if self.cancel():
            ud.error = "cancelled"
            return Outcome.PREEMPTED.value
        try:
            return self.run(ud)
        except Cancelled:
            ud.error = "cancelled"
            return Outcome.PREEMPTED.value
        except ValueError as exc:
            ud.error = str(exc)
        except Exception as exc:  # noqa: BLE001 - a dead NLU must not take the executive with it
            rospy.logwarn("%s: the NLU did not answer: %r", type(self).__name__, exc)
            ud.error = f"{NLU_DOWN} ({type(exc).__name__}: {exc})"
        return Outcome.NOT_UNDERSTOOD.value


class Split(_Stage):
    def __init__(self, stages, domain, cancel):
        super().__init__(stages, domain, cancel, "split", ["instruction"], ["tokens", "spans", "phrases"])

    def run(self, ud):
        tokens, spans = self.stages.split(ud.instruction, self.domain)
        ud.tokens, ud.spans, ud.phrases = tokens, spans, [tokens[a:b] for a, b in spans]
        return "split"


class Classify(_Stage):
    def __init__(self, stages, domain, cancel):
        super().__init__(stages, domain, cancel, "classified", ["instruction", "spans"], ["labels", "scores"])

    def run(self, ud):
        labels, scores = self.stages.classify(ud.instruction, ud.spans, self.domain)
        ud.labels, ud.scores = labels, np.asarray(scores, np.float32).tolist()
        return "classified"


class CheckOther(_Stage):
    def __init__(self, stages, domain, cancel):
        super().__init__(stages, domain, cancel, "checked", ["scores"], ["actions", "confidences", "rejected",
                                                                         "closest"])

    def run(self, ud):
        d = self.stages.check_other(ud.scores, self.domain)
        ud.actions, ud.confidences, ud.rejected, ud.closest = d.actions, d.confidences, d.rejected, d.closest
        return "checked"


class FillSlots(_Stage):
    def __init__(self, stages, domain, cancel):
        super().__init__(stages, domain, cancel, "filled", ["instruction", "spans", "actions", "confidences",
                                                            "closest"], ["commands", "pending"])

    def run(self, ud):
        commands = self.stages.fill_slots(ud.instruction, ud.spans, ud.actions, ud.confidences, self.domain,
                                          ud.closest)
        ud.commands, ud.pending = commands, list(commands)  # pending: what Dispatch has still to do
        return "filled"


class Dispatch(smach.State):
    """Executes the commands in order: out-of-domain commands are reported, not executed (a
    statement that a later command refers back to, "i lost my wallet, find it", is context and
    passes in silence); a
    command its skill cannot run as it is (a missing slot, "it" with nothing before it, a place
    not in the arena, an unsure other-check) goes to Clarify with its question when there is a
    dialogue, and otherwise stops the instruction for clarification. The commands left to do
    stay in ``pending``, so that Dispatch goes on after an answer where it stopped."""

    def __init__(self, dispatcher: Dispatcher, domain: Domain, cancel: Cancel, say, voice: VoiceLines,
                 dialogue=None):
        super().__init__(outcomes=[o.value for o in DISPATCH_OUTCOMES] + [ASK],
                         input_keys=["pending", "instruction", "done", "skipped", "confirmed"],
                         output_keys=["done", "error", "pending", "question", "skipped"])
        self.dispatcher, self.domain, self.cancel, self.say = dispatcher, domain, cancel, say
        self.voice, self.dialogue = voice, dialogue

    def execute(self, ud):
        done = list(ud.done)
        ud.done, ud.error = done, ""
        try:
            return self._run(ud, done)
        except Exception as exc:  # noqa: BLE001 - a skill's odd error must not end the executive
            rospy.logerr("Dispatch: %r", exc)
            ud.error = f"dispatch failed ({type(exc).__name__}: {exc})"
            self.say(self.voice.say("went_wrong"))
            return Outcome.FAILED.value

    def _ask(self, ud, question, pending) -> str:
        ud.question = question
        ud.pending = list(pending)
        return ASK

    def _run(self, ud, done):
        commands = list(ud.pending)
        skipped = list(ud.skipped)
        ud.skipped = skipped
        plan = self.dialogue.plan(commands) if self.dialogue and self.dialogue.confirm_plan and not ud.confirmed \
            else None
        if plan is not None:
            return self._ask(ud, plan, commands)
        # What ran before a question was answered is still what came earlier.
        ran = [Command.from_json(d["command"]) for d in done if d.get("command")]
        for i, cmd in enumerate(commands):
            if self.cancel():
                ud.error = "cancelled"
                return Outcome.PREEMPTED.value
            step = next_step(cmd, self.dispatcher.rules, self.domain, self.dialogue, commands[i + 1:],
                             ran + commands[:i])
            if step.kind == "context":
                rospy.loginfo("Dispatch: \"%s\" is context for what follows, not a request", preview(cmd.phrase))
                continue
            if step.kind == "ask":
                return self._ask(ud, step.question, commands[i:])
            if step.kind != "run":
                skipped.append(step.reason)
                if step.kind == "stop":
                    break
                continue
            self.dispatcher.announce(cmd)
            self.say(self.voice.will_do(cmd))
            result = self.dispatcher.execute(cmd, self.cancel)
            done.append({"action": cmd.action, "outcome": result.outcome, "message": result.message,
                         "command": cmd.to_json()})
            if result.outcome == Outcome.PREEMPTED or self.cancel():
                ud.error = "cancelled"
                return Outcome.PREEMPTED.value
            if result.outcome == Outcome.FAILED:
                ud.error = f"{cmd.action} failed: {result.message}"
                self.say(self.voice.could_not(cmd, result.why))
                return Outcome.FAILED.value
        ud.pending = []
        if skipped:
            ud.error = "; ".join(skipped)
            return Outcome.CLARIFY.value
        return Outcome.SUCCEEDED.value


class Clarify(smach.State):
    """Asks the question Dispatch left in ``question`` on ``~say``, listens for the answer (text
    or speech, as Listen does; what was waiting before the question stays an instruction), and
    completes the pending command with it (executive/clarifying.py); back to Dispatch then,
    asked again after an answer it could not use, and given up (the clarify outcome) after
    the dialogue's limits or no answer in time."""

    def __init__(self, inbox: Inbox, cancel: Cancel, say, dialogue, answer_timeout: float):
        super().__init__(outcomes=["answered", "again", Outcome.CLARIFY.value, Outcome.PREEMPTED.value],
                         input_keys=["question", "pending", "failed_answers", "dialogue", "skipped"],
                         output_keys=["pending", "failed_answers", "dialogue", "error", "confirmed", "question",
                                      "skipped"])
        self.inbox, self.cancel, self.say = inbox, cancel, say
        self.dialogue, self.answer_timeout = dialogue, answer_timeout

    def _listen(self, mark: int):
        deadline = time.monotonic() + self.answer_timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if self.cancel() or self.preempt_requested():
                return None
            text = self.inbox.take_newer(mark, timeout=0.1)
            if text is not None:
                return text
        return None

    def execute(self, ud):
        question, pending = ud.question, list(ud.pending)
        failed, rules = int(ud.failed_answers), self.dialogue.rules
        dialogue = list(ud.dialogue)
        ud.dialogue = dialogue
        if sum("robot" in turn for turn in dialogue) >= rules.max_questions:
            ud.error = f"{question.reason}; still unclear after {rules.max_questions} questions"
            return Outcome.CLARIFY.value
        said = question.text if not failed else f"{rules.again} {question.text}"
        mark = len(self.inbox)
        self.say(said)
        dialogue.append({"robot": said})
        answer = self._listen(mark)
        if self.cancel() or self.preempt_requested():
            ud.error = "cancelled"
            return Outcome.PREEMPTED.value
        if answer is None:
            ud.error = f"{question.reason}; no answer in {self.answer_timeout:g} s to: {question.text}"
            return Outcome.CLARIFY.value
        dialogue.append({"person": preview(answer)})
        refused = check_text(answer)
        if refused:  # an answer is held to an instruction's limits: never parsed over them
            rospy.logwarn("Clarify: an answer refused: %s", refused)
            result = Answer()
        else:
            try:
                result = self.dialogue.answer(question, pending, answer)
            except Exception as exc:  # noqa: BLE001 - the NLU gone while reading an answer
                rospy.logwarn("Clarify: could not read the answer %r: %r", preview(answer), exc)
                result = Answer()
        if result.ask is not None:
            ud.question = result.ask
            return "again"
        if result.pending is None:
            ud.failed_answers = failed + 1
            if failed + 1 >= rules.max_failed_answers:
                ud.error = f"{question.reason}; I could not use the answer {preview(answer)!r}"
                return Outcome.CLARIFY.value
            return "again"
        ud.failed_answers = 0
        ud.skipped = list(ud.skipped) + [f'not done, as you said: "{p}"' for p in result.dropped]
        if question.kind == "plan":
            ud.confirmed = True
        ud.pending = list(result.pending)
        return "answered"


def build_state_machine(stages, dispatcher: Dispatcher, inbox: Inbox, cancel: Cancel, domain: Domain,
                        publish_result, say, voice: VoiceLines, dialogue=None, answer_timeout: float = 10.0):
    sm = smach.StateMachine(outcomes=["preempted"])
    for key, value in USERDATA:
        sm.userdata[key] = value

    def finish(outcome: Outcome):
        def cb(ud):
            # Said first, so that a client that has the result has heard the robot too.
            say(ending(voice, outcome, ud.error))
            publish_result(outcome, ud)
            return "done"
        return cb

    with sm:
        smach.StateMachine.add("Listen", Listen(inbox, cancel), transitions={"heard": "Split", "preempted": "preempted"})
        for name, state, done, nxt in (("Split", Split, "split", "Classify"),
                                       ("Classify", Classify, "classified", "CheckOther"),
                                       ("CheckOther", CheckOther, "checked", "FillSlots"),
                                       ("FillSlots", FillSlots, "filled", "Dispatch")):
            smach.StateMachine.add(name, state(stages, domain.name, cancel),
                                   transitions={done: nxt, Outcome.NOT_UNDERSTOOD.value: Outcome.NOT_UNDERSTOOD.state,
                                                Outcome.PREEMPTED.value: Outcome.PREEMPTED.state})
        smach.StateMachine.add("Dispatch", Dispatch(dispatcher, domain, cancel, say, voice, dialogue),
                               transitions={**{o.value: o.state for o in DISPATCH_OUTCOMES}, ASK: "Clarify"})
        smach.StateMachine.add("Clarify", Clarify(inbox, cancel, say, dialogue, answer_timeout),
                               transitions={"answered": "Dispatch", "again": "Clarify",
                                            Outcome.CLARIFY.value: Outcome.CLARIFY.state,
                                            Outcome.PREEMPTED.value: Outcome.PREEMPTED.state})
        for outcome in FINAL_STATES:
            smach.StateMachine.add(outcome.state, smach.CBState(finish(outcome), outcomes=["done"],
                                                                input_keys=["error", "done", "commands", "instruction",
                                                                            "dialogue"]),
                                   transitions={"done": "Listen"})
    return sm


def _grounding_arena(model: str = ""):
    """The arena ``~arena`` names (default: the model's, or the default arena without one)."""
    from robot_nlu.nlu.opening import arena_for
    arena, note = arena_for(rospy.get_param("~arena", "") or ("" if model else "default"), model)
    rospy.loginfo("gpsr_executive: %s", note)
    return arena


def _dialogue(stages, domain: Domain, rules, grounder=None):
    """The clarification dialogue (``~dialogue``, on by default), or None to stop at what is
    unclear. ``grounder``: the in-process parser's; remote, the executive grounds in ``~arena``."""
    if not rospy.get_param("~dialogue", True):
        return None
    from robot_nlu.nlu.grounding import Grounder
    try:
        wording = load_dialogue_rules(domain, rospy.get_param("~dialogue_file", "") or None)
        if grounder is None:
            arena = _grounding_arena()
            grounder = Grounder(arena, domain) if arena is not None else None
    except ConfigError as exc:
        rospy.logfatal("gpsr_executive cannot start: %s", exc)
        raise SystemExit(1)
    return Dialogue(wording, rules, domain, grounder, lambda text: parse_through(stages, text, domain.name),
                    bool(rospy.get_param("~confirm", False)), lambda command: as_closest(stages, command, domain.name))


def _stages(mode: str, domain: str, cancel: Cancel):
    """The NLU stages, the domain they parse and the in-process parser's grounder (None
    remote): nlu_server's services or the library."""
    if mode == "in_process":
        import robot_nlu
        from robot_nlu.nlu.bundle import BundleError
        from robot_nlu.nlu.runtime import tune_for_parsing
        from robot_nlu.paths import model_folder
        threads = rospy.get_param("~threads", 1)
        tune_for_parsing(threads)
        model = model_folder(rospy.get_param("~model", ""), domain)
        try:
            parser = robot_nlu.open(model, arena=_grounding_arena(model), threads=threads)
        except (BundleError, ConfigError) as exc:
            rospy.logfatal("gpsr_executive cannot start: %s", exc)
            raise SystemExit(1)
        return LocalStages({domain: parser}, domain), parser.domain, parser.grounder
    if mode != "remote":
        rospy.logfatal("gpsr_executive: ~mode must be remote or in_process, not %r", mode)
        raise SystemExit(1)
    from robot_nlu.data.domain import load_domain
    from robot_nlu.ros.stages import RemoteStages

    # Relative by default, so an executive launched in a robot's namespace finds that
    # namespace's nlu_server.
    nlu_ns = rospy.get_param("~nlu", "robot_nlu")
    rospy.loginfo("gpsr_executive: waiting for %s stage services", rospy.resolve_name(nlu_ns))
    stages = RemoteStages(nlu_ns, timeout=rospy.get_param("~wait", 60.0),
                          call_wait=rospy.get_param("~call_wait", 15.0), cancelled=cancel,
                          call_timeout=rospy.get_param("~call_timeout", 10.0))
    return stages, load_domain(domain), None


def main():
    rospy.init_node("gpsr_executive")
    mode = rospy.get_param("~mode", "remote")          # remote: nlu_server's stage services
    cancel = Cancel()
    stages, domain, grounder = _stages(mode, rospy.get_param("~domain", "gpsr"), cancel)
    rules = load_dispatch_rules(rospy.get_param("~dispatch", "") or None, domain.name)
    try:
        voice = load_voice_lines(domain.name, rospy.get_param("~voice_file", "") or None, list(rules.targets),
                                 keyword_values=domain.span_style != "span")
    except ConfigError as exc:
        rospy.logfatal("gpsr_executive cannot start: %s", exc)
        raise SystemExit(1)
    inbox = Inbox(int(rospy.get_param("~queue_size", 3)))
    result_pub = rospy.Publisher("~result", String, queue_size=10)
    say = Speaker()
    throttle = Throttle(1.0)

    def publish(outcome: Outcome, instruction, error, commands=(), done=(), dialogue=()):
        # An accepted instruction is within MAX_CHARS, so it goes whole; anything else, a prefix.
        result_pub.publish(String(data=json.dumps({
            "outcome": outcome.value, "instruction": preview(instruction, MAX_CHARS),
            "commands": [c.to_json(digits=None) for c in commands],
            "done": list(done), "error": preview(error, MAX_CHARS), "dialogue": list(dialogue)})))

    def refuse(instruction: str, reason: str):
        """Input refused before any work: a not_understood result, except while a question is
        asked (then it is no instruction's end), and the robot's word once a second at most."""
        rospy.logwarn("gpsr_executive: refused %r: %s", preview(instruction), reason)
        if not clarifying():
            publish(Outcome.NOT_UNDERSTOOD, instruction, reason)
        if throttle.allow("not_understood"):
            say(voice.say("not_understood"))

    def hear(text):
        refused = check_text(text)
        if refused and not clarifying():
            # Refused before any work; an answer to a question is refused where it is read.
            refuse(text, refused)
            return
        dropped = inbox.put(text)
        if dropped is not None:
            rospy.logwarn("gpsr_executive: %d instructions waiting, dropped %r", inbox.limit, preview(dropped))
            publish(Outcome.DROPPED, dropped, f"{inbox.limit} instructions were already waiting")
            if throttle.allow("queue_full"):
                say(voice.say("queue_full"))
        # Not "I will do that next" for a second after "my queue is full": the next one may be dropped.
        elif busy() and not throttle.recent("queue_full") and throttle.allow("busy"):
            say(voice.say("busy"))

    def busy() -> bool:
        # Listening, it takes the instruction at once; asking, what comes is the answer.
        active = set(sm.get_active_states())
        return bool(active) and not active & {"Listen", "Clarify"}

    def clarifying() -> bool:
        return "Clarify" in sm.get_active_states()

    def on_instruction(msg):
        big = too_big(msg)
        if big:  # not unpacked: a 100 MB message is never a 100 MB string here
            refuse("", big)
            return
        hear(msg.data)

    def on_cancel(_):
        # The referee's "stop" also drops what was said meanwhile, so nothing runs twice.
        for text in inbox.clear(on_clear=cancel.request):
            publish(Outcome.PREEMPTED, text, "cancelled before it started")

    sm = build_state_machine(stages, Dispatcher(rules), inbox, cancel, domain,
                             lambda outcome, ud: publish(outcome, ud.instruction, ud.error, ud.commands, ud.done,
                                                         ud.dialogue),
                             say, voice, _dialogue(stages, domain, rules, grounder),
                             float(rospy.get_param("~answer_timeout", 10.0)))
    rospy.Subscriber("~instruction", bounded_message(String), on_instruction, queue_size=10)
    if rospy.get_param("~asr", False):
        from robot_nlu.ros.audio import listen_for_speech
        words = rospy.get_param("~arena", "") or "default"
        listen_for_speech(hear, "default" if words == "none" else words, rospy.get_param("~asr_engine", "whisper"),
                          on_error=lambda reason: refuse("", reason))
    rospy.Subscriber("~cancel", Empty, on_cancel)
    intro = IntrospectionServer(rospy.get_name(), sm, "/GPSR",
                                accept_initial_states=rospy.get_param("~accept_container_init", False))
    intro.start()

    def shutdown():
        cancel.request()
        sm.request_preempt()
    rospy.on_shutdown(shutdown)
    watch_master()
    rospy.loginfo("gpsr_executive ready (%s NLU, %s): send instructions on %s", mode, domain.name,
                  rospy.resolve_name("~instruction"))
    sm.execute()
    intro.stop()
