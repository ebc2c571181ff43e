"""The parser's stages as the executive sees them: in-process (the library) or remote
(nlu_server's stage services). Both are ``Stages``: they take and return the same plain
values (phrases as token lists), so the state machine does not care where the NLU runs."""
from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import Callable, List, Protocol, Sequence, Tuple

import numpy as np
import rospy

from robot_nlu.data.records import Command
from robot_nlu.nlu.limits import (STOPPING, check_confidences, check_phrases, check_scores, check_text, check_tokens,
                                  preview)
from robot_nlu.nlu.parser import Parser
from robot_nlu.ros.convert import bounded, command_to_msg, msg_to_command, too_big
from robot_nlu.ros.waits import BoundedCalls, Cancelled, service_up, wait_sliced  # noqa: F401 - Cancelled for callers
from robot_nlu.srv import CheckOther, Classify, FillSlots, Split


@dataclass
class Decisions:
    actions: list[str]
    confidences: list[float]
    rejected: list[bool]


Phrases = List[List[str]]


class Stages(Protocol):
    def split(self, text: str, domain: str = "") -> Tuple[List[str], Phrases]:
        """The instruction's tokens, and its phrases (one per command) as token lists."""

    def classify(self, phrases: Phrases, domain: str = "") -> Tuple[List[str], np.ndarray]:
        """The labels, and one row of raw detector scores per phrase."""

    def check_other(self, scores, domain: str = "") -> "Decisions":
        """Each phrase's action, or the out-of-domain label, from its raw scores."""

    def fill_slots(self, phrases: Phrases, actions: Sequence[str], confidences: Sequence[float],
                   domain: str = "") -> List[Command]:
        """The commands, slots tagged and references resolved."""


class LocalStages:
    def __init__(self, parsers: dict[str, Parser], default_domain: str):
        self.parsers, self.default = parsers, default_domain
        self.lock = threading.Lock()  # torch modules are shared between service threads

    def parser(self, domain: str = "") -> Parser:
        domain = (domain or self.default).strip().lower()
        if domain not in self.parsers:
            raise ValueError(f"unknown domain {domain!r} (this server has: {', '.join(sorted(self.parsers))})")
        return self.parsers[domain]

    def split(self, text: str, domain: str = "") -> tuple[list[str], Phrases]:
        p = self.parser(domain)
        with self.lock:
            tokens = p.tokens(text)
            return tokens, [tokens[a:b] for a, b in p.split(tokens)]

    def classify(self, phrases: Phrases, domain: str = "") -> tuple[list[str], np.ndarray]:
        p = self.parser(domain)
        tokens = check_tokens(phrases)  # before the lock: a huge request must not stall others
        with self.lock:
            return list(p.domain.labels), p.classify(tokens)

    def check_other(self, scores, domain: str = "") -> Decisions:
        """``scores``: one row of raw detector scores per phrase (or the rows flattened)."""
        p = self.parser(domain)
        n = len(p.domain.labels)
        flat = np.asarray(scores, np.float64).ravel()
        check_scores(flat.tolist(), len(flat) // n if n else 0, n)
        scores = flat.astype(np.float32).reshape(-1, n)
        with self.lock:
            d = p.check_other(scores)
        return Decisions([x.action for x in d], [x.confidence for x in d], [x.rejected for x in d])

    def fill_slots(self, phrases: Phrases, actions: Sequence[str], confidences: Sequence[float],
                   domain: str = "") -> list[Command]:
        tokens = check_tokens(phrases)
        check_confidences(confidences)
        if not (len(phrases) == len(actions) == len(confidences)):
            raise ValueError(f"{len(phrases)} phrases, {len(actions)} actions and {len(confidences)} "
                             "confidences: one of each per phrase")
        p = self.parser(domain)
        with self.lock:
            return p.build_commands(tokens, actions, confidences)

    def parse(self, text: str, domain: str = "") -> list[Command]:
        p = self.parser(domain)
        with self.lock:
            return p.parse(text)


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
        return list(r.tokens), [p.split() for p in r.phrases]

    def classify(self, phrases, domain=""):
        r = self._call("classify", phrases=[" ".join(p) for p in phrases], domain=domain)
        return list(r.labels), np.asarray(r.scores, np.float32).reshape(len(phrases), len(r.labels))

    def check_other(self, scores, domain=""):
        scores = np.asarray(scores, np.float32)
        r = self._call("check_other", scores=scores.ravel().tolist(), phrases=len(scores), domain=domain)
        return Decisions(list(r.actions), list(r.confidences), list(r.rejected))

    def fill_slots(self, phrases, actions, confidences, domain=""):
        r = self._call("fill_slots", phrases=[" ".join(p) for p in phrases], actions=list(actions),
                       confidences=list(confidences), domain=domain)
        return [msg_to_command(c) for c in r.commands]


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
        tokens, phrases = stages.split(req.text, req.domain)
        return {"tokens": tokens, "phrases": [" ".join(p) for p in phrases]}

    def classify(req):
        labels, scores = stages.classify(check_phrases(req.phrases), req.domain)
        return {"labels": labels, "scores": scores.ravel().tolist()}

    def check_other(req):
        n = len(stages.parser(req.domain).domain.labels)
        check_scores(req.scores, req.phrases, n)
        d = stages.check_other(req.scores, req.domain)
        return {"actions": d.actions, "confidences": d.confidences, "rejected": d.rejected}

    def fill_slots(req):
        cmds = stages.fill_slots(check_phrases(req.phrases), list(req.actions), list(req.confidences), req.domain)
        return {"commands": [command_to_msg(c) for c in cmds]}

    return [
        rospy.Service("~split", bounded(Split), guarded(split, SplitResponse, {"tokens": [], "phrases": []})),
        rospy.Service("~classify", bounded(Classify), guarded(classify, ClassifyResponse, {"labels": [], "scores": []})),
        rospy.Service("~check_other", bounded(CheckOther), guarded(check_other, CheckOtherResponse,
                                                          {"actions": [], "confidences": [], "rejected": []})),
        rospy.Service("~fill_slots", bounded(FillSlots), guarded(fill_slots, FillSlotsResponse, {"commands": []})),
    ]
