"""Waits and calls that a cancel can stop: for a skill server, a skill's result, a restarting
or a hung NLU.

rospy's and actionlib's waits block for their whole timeout; polled in short slices, a
person's "stop" ends them at once."""
from __future__ import annotations

import threading
import time
from typing import Callable

import rospy

SLICE = 0.1


def wait_sliced(ready: Callable[[float], bool], timeout: float, cancelled: Callable[[], bool]) -> str:
    """'ready', 'preempted' or 'timeout': polls ``ready(slice_seconds)`` until it is true."""
    deadline = time.monotonic() + timeout
    while not ready(SLICE):
        if cancelled():
            return "preempted"
        if time.monotonic() > deadline or rospy.is_shutdown():
            return "timeout"
    return "ready"


def service_up(name: str) -> Callable[[float], bool]:
    """``ready`` for ``wait_sliced``: whether service ``name`` answers within the slice."""
    def ready(seconds: float) -> bool:
        try:
            rospy.wait_for_service(name, timeout=seconds)
            return True
        except rospy.ROSException:
            return False
    return ready


class Cancelled(Exception):
    """A person's "stop" came while a call or a wait was under way."""


class CallTimeout(rospy.ROSException):
    """A service did not answer within its deadline."""


class StillBusy(CallTimeout):
    """A service whose given-up call still hangs: not called again meanwhile."""


class _Call:
    """One service call in a worker thread, so that waiting for it can be given up: rospy's
    call cannot be interrupted. A persistent proxy of its own, so that giving it up closes the
    connection, and a late answer finds nobody listening (it is logged and dropped)."""

    def __init__(self, name: str, service_class, request: dict):
        self.name, self.response, self.error = name, None, None
        self.abandoned = False
        self._done = threading.Event()
        self._proxy = rospy.ServiceProxy(name, service_class, persistent=True)
        threading.Thread(target=self._run, args=(request,), name=f"call {name}", daemon=True).start()

    def _run(self, request):
        try:
            self.response = self._proxy(**request)
        except BaseException as exc:  # noqa: BLE001 - handed to the waiting side, not raised here
            self.error = exc
        finally:
            if self.abandoned and self.error is None:
                rospy.loginfo("%s answered after it was given up; the answer is dropped", self.name)
            self._proxy.close()
            self._done.set()

    def finished(self, seconds: float) -> bool:
        return self._done.wait(seconds)

    def abandon(self):
        self.abandoned = True
        self._proxy.close()


class BoundedCalls:
    """Service calls that a deadline or a cancel gives up, at most one in flight per service.

    A server that accepted the connection and froze keeps a given-up call's thread blocked
    (rospy keeps its socket out of reach until the server's header comes), so a service whose
    given-up call still hangs is refused at once ("still busy") instead of being called again:
    threads and sockets stay one per service, and a skill is never sent a second command while
    it may still be doing the first."""

    def __init__(self):
        self._hanging: dict = {}
        self._lock = threading.Lock()

    def call(self, name: str, service_class, timeout: float, cancelled: Callable[[], bool], **request):
        with self._lock:
            old = self._hanging.get(name)
            if old is not None and not old.finished(0):
                raise StillBusy(f"{name} is still busy with a call that was given up")
            self._hanging.pop(name, None)
        call = _Call(name, service_class, request)
        waited = wait_sliced(call.finished, timeout, cancelled)
        if waited != "ready":
            call.abandon()
            with self._lock:
                self._hanging[name] = call
            if waited == "preempted":
                raise Cancelled(f"cancelled during {name}")
            raise CallTimeout(f"{name} did not answer within {timeout:g} s")
        if call.error is not None:
            raise call.error
        return call.response
