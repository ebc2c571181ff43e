"""gpsr_executive: Listen -> Split -> Classify -> CheckOther -> FillSlots -> Dispatch, as a
SMACH state machine whose userdata carries each stage's real result (so smach_viewer shows
them), looping for the next instruction."""
from __future__ import annotations

import json
import queue

import rospy
from std_msgs.msg import Empty, String

from ..dispatching import load_dispatch_rules
from ..types import Command, Slot
from .dispatch import Dispatcher
from .master_watch import watch_master
from .introspection import make_introspection
from .smach_compat import import_smach

smach = import_smach()

STATES = ("Listen", "Split", "Classify", "CheckOther", "FillSlots", "Dispatch")


def _cmd_dicts(commands):
    return [c.to_json() for c in commands]


def _commands(dicts):
    return [Command(d["action"], [Slot(s["name"], s["value"], s["referent"]) for s in d["slots"]],
                    d["phrase"], d["confidence"]) for d in dicts]


class Listen(smach.State):
    """Waits for an instruction: ``~instruction`` (std_msgs/String), or speech with ``~asr``
    (``~audio_file`` WAV paths, ``~audio`` WAV bytes; see audio.py)."""

    def __init__(self, inbox: "queue.Queue[str]"):
        super().__init__(outcomes=["heard", "preempted"], output_keys=["instruction"])
        self.inbox = inbox

    def execute(self, ud):
        while not rospy.is_shutdown():
            if self.preempt_requested():
                self.service_preempt()
                return "preempted"
            try:
                ud.instruction = self.inbox.get(timeout=0.1)
                return "heard"
            except queue.Empty:
                continue
        return "preempted"


class _Stage(smach.State):
    """A parser stage: its result goes to userdata; a ValueError (a bad instruction, or the NLU
    server saying so) becomes ``not_understood`` with the message in ``error``."""

    def __init__(self, stages, domain, outcome, input_keys, output_keys):
        super().__init__(outcomes=[outcome, "not_understood"], input_keys=input_keys,
                         output_keys=output_keys + ["error"])
        self.stages, self.domain = stages, domain

    def execute(self, ud):
        try:
            return self.run(ud)
        except ValueError as exc:
            ud.error = str(exc)
            return "not_understood"


class Split(_Stage):
    def __init__(self, stages, domain):
        super().__init__(stages, domain, "split", ["instruction"], ["tokens", "phrases"])

    def run(self, ud):
        ud.tokens, ud.phrases = self.stages.split(ud.instruction, self.domain)
        return "split"


class Classify(_Stage):
    def __init__(self, stages, domain):
        super().__init__(stages, domain, "classified", ["phrases"], ["labels", "scores"])

    def run(self, ud):
        labels, scores = self.stages.classify(ud.phrases, self.domain)
        ud.labels, ud.scores = labels, [[round(float(x), 4) for x in row] for row in scores]
        return "classified"


class CheckOther(_Stage):
    def __init__(self, stages, domain):
        super().__init__(stages, domain, "checked", ["scores"], ["actions", "confidences", "rejected"])

    def run(self, ud):
        d = self.stages.check_other(ud.scores, self.domain)
        ud.actions, ud.confidences, ud.rejected = d.actions, d.confidences, d.rejected
        return "checked"


class FillSlots(_Stage):
    def __init__(self, stages, domain):
        super().__init__(stages, domain, "filled", ["phrases", "actions", "confidences"], ["commands"])

    def run(self, ud):
        ud.commands = _cmd_dicts(self.stages.fill_slots(ud.phrases, ud.actions, ud.confidences, self.domain))
        return "filled"


class Dispatch(smach.State):
    """Executes the commands in order. An out-of-domain command is not executed but reported;
    a command missing a slot its skill needs stops the instruction for clarification."""

    def __init__(self, dispatcher: Dispatcher, other_action: str, say):
        super().__init__(outcomes=["succeeded", "failed", "clarify", "preempted"],
                         input_keys=["commands", "instruction"], output_keys=["done", "error"])
        self.dispatcher, self.other, self.say = dispatcher, other_action, say

    def execute(self, ud):
        done, unclear = [], []
        for cmd in _commands(ud.commands):
            if self.preempt_requested():
                self.service_preempt()
                ud.done, ud.error = done, "preempted"
                return "preempted"
            reason = self.dispatcher.rules.clarification(cmd, self.other)
            if reason and cmd.action == self.other:
                unclear.append(reason)
                continue
            if reason:
                unclear.append(reason)
                break
            self.dispatcher.announce(cmd)
            outcome, message = self.dispatcher.execute(cmd, self.preempt_requested)
            done.append({"action": cmd.action, "outcome": outcome, "message": message})
            if outcome == "preempted":
                self.service_preempt()
                ud.done, ud.error = done, "preempted"
                return "preempted"
            if outcome == "failed":
                ud.done, ud.error = done, f"{cmd.action} failed: {message}"
                self.say(f"Sorry, I could not {cmd.action}: {message}")
                return "failed"
        ud.done = done
        if unclear:
            ud.error = "; ".join(unclear)
            return "clarify"
        ud.error = ""
        return "succeeded"


def build_state_machine(stages, dispatcher: Dispatcher, inbox, domain: str, other_action: str,
                        publish_result, say):
    sm = smach.StateMachine(outcomes=["preempted"])
    for key, value in (("instruction", ""), ("tokens", []), ("phrases", []), ("labels", []), ("scores", []),
                       ("actions", []), ("confidences", []), ("rejected", []), ("commands", []),
                       ("done", []), ("error", "")):
        sm.userdata[key] = value

    def finish(outcome):
        def cb(ud):
            publish_result(outcome, ud)
            if outcome == "clarify":
                say(ud.error)
            elif outcome == "not_understood":
                say(f"Sorry, I did not understand: {ud.error}")
            return "done"
        return cb

    with sm:
        smach.StateMachine.add("Listen", Listen(inbox), transitions={"heard": "Split", "preempted": "preempted"})
        smach.StateMachine.add("Split", Split(stages, domain),
                               transitions={"split": "Classify", "not_understood": "NotUnderstood"})
        smach.StateMachine.add("Classify", Classify(stages, domain),
                               transitions={"classified": "CheckOther", "not_understood": "NotUnderstood"})
        smach.StateMachine.add("CheckOther", CheckOther(stages, domain),
                               transitions={"checked": "FillSlots", "not_understood": "NotUnderstood"})
        smach.StateMachine.add("FillSlots", FillSlots(stages, domain),
                               transitions={"filled": "Dispatch", "not_understood": "NotUnderstood"})
        smach.StateMachine.add("Dispatch", Dispatch(dispatcher, other_action, say),
                               transitions={"succeeded": "Succeeded", "failed": "Failed",
                                            "clarify": "Clarify", "preempted": "Preempted"})
        for name, outcome in (("Succeeded", "succeeded"), ("Failed", "failed"), ("Clarify", "clarify"),
                              ("NotUnderstood", "not_understood"), ("Preempted", "preempted")):
            smach.StateMachine.add(name, smach.CBState(finish(outcome), outcomes=["done"],
                                                       input_keys=["error", "done", "commands", "instruction"]),
                                   transitions={"done": "Listen"})
    return sm


def main():
    rospy.init_node("gpsr_executive")
    domain = rospy.get_param("~domain", "gpsr")
    mode = rospy.get_param("~mode", "remote")          # remote: nlu_server's stage services
    nlu_ns = rospy.get_param("~nlu", "/robot_nlu")
    rules = load_dispatch_rules(rospy.get_param("~dispatch", "") or None)
    if mode == "in_process":
        from ..bundle import BundleError
        from ..paths import models_dir
        from ..pipeline import Parser
        from ..runtime import tune_for_parsing
        from .stages import LocalStages
        tune_for_parsing(rospy.get_param("~threads", 1))
        try:
            parser = Parser.load(rospy.get_param("~model", "") or str(models_dir() / domain))
        except BundleError as exc:
            rospy.logfatal("gpsr_executive cannot start: %s", exc)
            raise SystemExit(1)
        stages = LocalStages({domain: parser}, domain)
        other = parser.domain.other_action
    else:
        from ..domain import load_domain
        from .stages import RemoteStages
        rospy.loginfo("gpsr_executive: waiting for %s stage services", nlu_ns)
        stages = RemoteStages(nlu_ns, timeout=rospy.get_param("~wait", 120.0))
        other = load_domain(domain).other_action

    inbox: "queue.Queue[str]" = queue.Queue()
    rospy.Subscriber("~instruction", String, lambda m: inbox.put(m.data), queue_size=10)
    if rospy.get_param("~asr", False):
        from .audio import listen_for_speech
        listen_for_speech(inbox.put, rospy.get_param("~arena", "default"), rospy.get_param("~asr_engine", "whisper"))
    result_pub = rospy.Publisher("~result", String, queue_size=10)
    say_pub = rospy.Publisher("~say", String, queue_size=10)

    def publish_result(outcome, ud):
        result_pub.publish(String(data=json.dumps({
            "outcome": outcome, "instruction": ud.instruction, "commands": list(ud.commands),
            "done": list(ud.done), "error": ud.error})))

    sm = build_state_machine(stages, Dispatcher(rules), inbox, domain, other, publish_result,
                             lambda text: say_pub.publish(String(data=text)))
    rospy.Subscriber("~cancel", Empty, lambda _: sm.request_preempt() if sm.get_active_states() != ["Listen"] else None)
    intro = make_introspection(rospy.get_name(), sm, "/GPSR")
    intro.start()
    rospy.on_shutdown(sm.request_preempt)
    watch_master()
    rospy.loginfo("gpsr_executive ready (%s NLU): send instructions on %s", mode, rospy.resolve_name("~instruction"))
    sm.execute()
    intro.stop()
