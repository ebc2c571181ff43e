"""Waits that a cancel can stop: for a skill server, a skill's result, a restarting NLU.

rospy's and actionlib's waits block for their whole timeout; polled in short slices, a
person's "stop" ends them at once."""
from __future__ import annotations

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
