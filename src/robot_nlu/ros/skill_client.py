"""Hands commands to the robot's skills as config/dispatch/DOMAIN.yaml says.

Every wait (for a skill server to appear, for a result) is a ``waits.wait_sliced``, so that a
cancel stops it at once, and every skill has its timeout: a service call runs in a worker
thread, since rospy's call cannot be interrupted, and a hung one is given up (its connection
closed, a late answer logged and dropped; waits.BoundedCalls) so that the executive goes on."""
from __future__ import annotations

import time
from typing import Callable, NamedTuple

import actionlib
import rospy

from robot_nlu.data.records import Command
from robot_nlu.executive.dispatching import DispatchRules, Target
from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import ExecuteAction, ExecuteGoal
from robot_nlu.ros.convert import command_to_msg
from robot_nlu.ros.waits import BoundedCalls, Cancelled, CallTimeout, StillBusy, service_up, wait_sliced
from robot_nlu.srv import Execute


class SkillResult(NamedTuple):
    outcome: str   # 'succeeded' | 'failed' | 'preempted'
    message: str   # for ~result and the log
    why: str = ""  # for the robot's voice: '' (the skill said), 'timed_out', 'unavailable' or 'skill_busy'


POLL = 0.005  # seconds between looks at a goal's state: a skill's result waits at most this


def _done(goal) -> Callable[[float], bool]:
    """``ready`` for ``wait_sliced``: whether the goal is done within the slice (its handle's
    state, which actionlib updates whoever listens)."""
    def ready(seconds: float) -> bool:
        deadline = time.monotonic() + seconds
        while goal.get_comm_state() != actionlib.CommState.DONE:
            if time.monotonic() >= deadline:
                return False
            time.sleep(POLL)
        return True
    return ready


class Dispatcher:
    def __init__(self, rules: DispatchRules):
        self.rules = rules
        self._publishers = {}
        self._clients = {}
        self._calls = BoundedCalls()
        if rules.announce:
            self._publishers[rules.announce] = rospy.Publisher(rules.announce, CommandMsg, queue_size=10)

    def announce(self, command: Command):
        if self.rules.announce:
            self._publishers[self.rules.announce].publish(command_to_msg(command))

    def execute(self, command: Command, cancelled) -> SkillResult:
        """What came of one command: a skill that is
        missing, dies, times out or answers something unreadable is a failed command."""
        target = self.rules.targets[command.action]
        timeout = self.rules.timeout_of(command.action)
        msg = command_to_msg(command)
        try:
            if target.type == "topic":
                return self._topic(target, msg)
            if target.type == "service":
                return self._service(command.action, target, msg, cancelled, timeout)
            return self._action(command.action, target, msg, cancelled, timeout)
        except Exception as exc:  # noqa: BLE001 - whatever a skill does, the executive goes on
            rospy.logwarn("skill %s (%s): %r", command.action, target.name, exc)
            return SkillResult("failed", f"{command.action}: the skill failed ({type(exc).__name__})")

    def _topic(self, target: Target, msg):
        if target.name not in self._publishers:
            self._publishers[target.name] = rospy.Publisher(target.name, CommandMsg, queue_size=10)
        self._publishers[target.name].publish(msg)
        return SkillResult("succeeded", f"published on {target.name}")

    def _service(self, action: str, target: Target, msg, cancelled, timeout: float):
        deadline = time.monotonic() + timeout
        waited = wait_sliced(service_up(target.name), timeout, cancelled)
        if waited == "preempted":
            return SkillResult("preempted", f"{action}: cancelled")
        if waited == "timeout":
            return SkillResult("failed", f"{action}: no skill at {target.name} after {timeout:g} s", "unavailable")
        try:
            resp = self._calls.call(target.name, Execute, max(0.0, deadline - time.monotonic()), cancelled, command=msg)
        except Cancelled:
            return SkillResult("preempted", f"{action}: cancelled")
        except StillBusy as exc:
            return SkillResult("failed", f"{action}: {exc}", "skill_busy")
        except CallTimeout:
            return SkillResult("failed", f"{action} timed out after {timeout:g} s", "timed_out")
        return SkillResult("succeeded" if resp.success else "failed", resp.message)

    def _action(self, action: str, target: Target, msg, cancelled, timeout: float):
        # actionlib's ActionClient and the goal's own handle, not SimpleActionClient: that one
        # assigns the handle after send_goal returns, and a skill that answers before then has
        # its result dropped ("a goal handle that we're not tracking"), so that
        # wait_for_result never returns (seen with sim_skills once parsing took 1 ms).
        client = self._clients.get(target.name)
        if client is None:
            client = self._clients[target.name] = actionlib.ActionClient(target.name, ExecuteAction)
        deadline = time.monotonic() + timeout
        waited = wait_sliced(lambda s: client.wait_for_server(rospy.Duration(s)), timeout, cancelled)
        if waited == "preempted":
            return SkillResult("preempted", f"{action}: cancelled")
        if waited == "timeout":
            return SkillResult("failed", f"{action}: no skill at {target.name} after {timeout:g} s", "unavailable")
        goal = client.send_goal(ExecuteGoal(command=msg))
        waited = wait_sliced(_done(goal), max(0.0, deadline - time.monotonic()), cancelled)
        if waited != "ready":
            goal.cancel()
            if waited == "preempted":
                return SkillResult("preempted", f"{action}: cancelled")
            return SkillResult("failed", f"{action} timed out after {timeout:g} s", "timed_out")
        result = goal.get_result()
        if result is None:
            return SkillResult("failed", f"{action}: the skill gave up")
        return SkillResult("succeeded" if result.success else "failed", result.message)
