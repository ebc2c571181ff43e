"""The parser's stages as the executive sees them: in-process (``nlu.stages.LocalStages``)
or remote (nlu_server's stage services, ``RemoteStages``). Both take and return the same
plain values (the instruction's text and its phrases as token offsets), so the state machine
does not care where the NLU runs; ``serve_stages`` answers the services with the library's."""
from __future__ import annotations

from typing import Callable, List, Protocol, Sequence, Tuple

import numpy as np
import rospy

from robot_nlu.data.records import Command
from robot_nlu.nlu.limits import STOPPING, check_phrases, check_scores, check_text, preview
from robot_nlu.nlu.stages import Decisions, LocalStages, phrases_request
from robot_nlu.ros.convert import bounded, command_to_msg, msg_to_command, too_big
from robot_nlu.ros.waits import BoundedCalls, Cancelled, service_up, wait_sliced  # noqa: F401 - Cancelled for callers
from robot_nlu.srv import CheckOther, Classify, FillSlots, Split

Offsets = List[Tuple[int, int]]


class Stages(Protocol):
    def split(self, text: str, domain: str = "") -> Tuple[List[str], Offsets]:
        """The instruction's tokens, and its phrases (one per command) as token offsets."""

    def classify(self, text: str, offsets: Offsets, domain: str = "") -> Tuple[List[str], np.ndarray]:
        """The labels, and one row of raw detector scores per phrase."""

    def check_other(self, scores, domain: str = "") -> Decisions:
        """Each phrase's action, or the out-of-domain label, from its raw scores."""

    def fill_slots(self, text: str, offsets: Offsets, actions: Sequence[str], confidences: Sequence[float],
                   domain: str = "", closest: Sequence[str] = ()) -> List[Command]:
        """The commands, slots tagged and references resolved."""


class RemoteStages:
    """The same calls through nlu_server's services (``NS/split``, ``NS/classify``, ...).

    An nlu_server that dies is respawned by roslaunch within seconds: a call that finds no
    server waits for it up to ``call_wait`` seconds and tries once more, so an instruction
    given in that gap is still understood; after that the error goes to the caller."""

    SERVICES = (("split", Split), ("classify", Classify), ("check_other", CheckOther), ("fill_slots", FillSlots))

    def __init__(self, namespace: str = "robot_nlu", timeout: float = 30.0, call_wait: float = 15.0,
                 cancelled: Callable[[], bool] = lambda: False, call_timeout: float = 10.0):
        self.ns = namespace.rstrip("/")
        self.call_wait, self.cancelled, self.call_timeout = call_wait, cancelled, call_timeout
        self._services = dict(self.SERVICES)
        self._calls = BoundedCalls()
        try:
            for name, _ in self.SERVICES:
                rospy.wait_for_service(f"{self.ns}/{name}", timeout=timeout)
        except rospy.ROSException:
            rospy.logwarn("%s/%s is not up after %.0f s; instructions will wait up to %.0f s for it",
                          self.ns, name, timeout, call_wait)

    def _call(self, name, **kwargs):
        """The stage's answer; a server that hangs is given up after ``call_timeout`` and a
        cancel stops the call at once, a server that is gone is waited for (``call_wait``)."""
        resolved = rospy.resolve_name(f"{self.ns}/{name}")

        def once():
            return self._calls.call(resolved, self._services[name], self.call_timeout, self.cancelled, **kwargs)
        try:
            resp = once()
        except rospy.ServiceException:
            if rospy.is_shutdown():
                raise
            self._wait_for(resolved)
            resp = once()
        if not resp.ok:
            raise ValueError(resp.error)
        return resp

    def _wait_for(self, resolved: str):
        """Until the service is back (ROSException after ``call_wait``); Cancelled at once on a cancel."""
        waited = wait_sliced(service_up(resolved), self.call_wait, self.cancelled)
        if waited == "preempted":
            raise Cancelled(f"cancelled while waiting for {resolved}")
        if waited == "timeout":
            raise rospy.ROSException(f"{resolved} did not come back within {self.call_wait} s")

    def split(self, text, domain=""):
        r = self._call("split", text=text, domain=domain)
        return list(r.tokens), list(zip(map(int, r.starts), map(int, r.ends)))

    def classify(self, text, offsets, domain=""):
        r = self._call("classify", text=text, domain=domain, **_offsets(offsets))
        return list(r.labels), np.asarray(r.scores, np.float32).reshape(len(offsets), len(r.labels))

    def check_other(self, scores, domain=""):
        scores = np.asarray(scores, np.float32)
        r = self._call("check_other", scores=scores.ravel().tolist(), phrases=len(scores), domain=domain)
        return Decisions(list(r.actions), list(r.confidences), list(r.rejected), list(r.closest))

    def fill_slots(self, text, offsets, actions, confidences, domain="", closest=()):
        r = self._call("fill_slots", text=text, actions=list(actions), confidences=list(confidences),
                       closest=list(closest), domain=domain, **_offsets(offsets))
        return [msg_to_command(c) for c in r.commands]


def _offsets(offsets: Offsets) -> dict:
    return {"starts": [int(a) for a, _ in offsets], "ends": [int(b) for _, b in offsets]}


def _request_spans(req) -> tuple[str, Offsets]:
    """(text, offsets) a Classify or FillSlots request asks about: its text and spans, or in
    the older form its phrases read as the whole instruction."""
    if not req.text:
        return phrases_request(check_phrases(req.phrases))
    refused = check_text(req.text)
    if refused:
        raise ValueError(refused)
    if len(req.starts) != len(req.ends):
        raise ValueError(f"{len(req.starts)} starts and {len(req.ends)} ends: one of each per phrase")
    return req.text, list(zip(map(int, req.starts), map(int, req.ends)))


def serve_stages(stages: LocalStages):
    """Advertises ``~split``, ``~classify``, ``~check_other`` and ``~fill_slots``."""
    from robot_nlu.srv import CheckOtherResponse, ClassifyResponse, FillSlotsResponse, SplitResponse

    def guarded(fn, response, empty):
        def handle(req):
            if too_big(req):
                return response(ok=False, error=too_big(req), **empty)
            try:
                return response(ok=True, error="", **fn(req))
            except ValueError as exc:
                return response(ok=False, error=str(exc), **empty)
            except STOPPING:
                raise
            # A bug, or native code's BaseException (a Rust panic in the tokenizer): answered.
            except BaseException as exc:  # noqa: B036 - every request gets an answer
                rospy.logerr("stage failed: %s", preview(repr(exc)))
                return response(ok=False, error=f"internal error: {type(exc).__name__}: {preview(str(exc))}",
                                **empty)
        return handle

    def split(req):
        refused = check_text(req.text)
        if refused:
            raise ValueError(refused)
        tokens, offsets = stages.split(req.text, req.domain)
        return {"tokens": tokens, "phrases": [" ".join(tokens[a:b]) for a, b in offsets], **_offsets(offsets)}

    def classify(req):
        labels, scores = stages.classify(*_request_spans(req), req.domain)
        return {"labels": labels, "scores": scores.ravel().tolist()}

    def check_other(req):
        n = len(stages.parser(req.domain).domain.labels)
        check_scores(req.scores, req.phrases, n)
        d = stages.check_other(req.scores, req.domain)
        return {"actions": d.actions, "confidences": d.confidences, "rejected": d.rejected, "closest": d.closest}

    def fill_slots(req):
        cmds = stages.fill_slots(*_request_spans(req), list(req.actions), list(req.confidences), req.domain,
                                 list(req.closest))
        return {"commands": [command_to_msg(c) for c in cmds]}

    return [
        rospy.Service("~split", bounded(Split), guarded(split, SplitResponse, {"tokens": [], "phrases": [], "starts": [], "ends": []})),
        rospy.Service("~classify", bounded(Classify), guarded(classify, ClassifyResponse, {"labels": [], "scores": []})),
        rospy.Service("~check_other", bounded(CheckOther), guarded(check_other, CheckOtherResponse,
                                                          {"actions": [], "confidences": [], "rejected": [], "closest": []})),
        rospy.Service("~fill_slots", bounded(FillSlots), guarded(fill_slots, FillSlotsResponse, {"commands": []})),
    ]
