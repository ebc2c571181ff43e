"""Hands commands to the robot's skills as config/dispatch/DOMAIN.yaml says.

Every wait (for a skill server to appear, for a result) is a ``waits.wait_sliced``, so that a
cancel stops it at once instead of after the dispatch timeout."""
from __future__ import annotations

import time
from typing import Callable

import actionlib
import rospy

from robot_nlu.data.records import Command
from robot_nlu.executive.dispatching import DispatchRules, Target
from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import ExecuteAction, ExecuteGoal
from robot_nlu.ros.convert import command_to_msg
from robot_nlu.ros.waits import service_up, wait_sliced
from robot_nlu.srv import Execute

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
        self._proxies = {}
        if rules.announce:
            self._publishers[rules.announce] = rospy.Publisher(rules.announce, CommandMsg, queue_size=10)

    def announce(self, command: Command):
        if self.rules.announce:
            self._publishers[self.rules.announce].publish(command_to_msg(command))

    def execute(self, command: Command, cancelled) -> tuple[str, str]:
        """('succeeded' | 'failed' | 'preempted', message) for one command."""
        target = self.rules.targets[command.action]
        msg = command_to_msg(command)
        try:
            if target.type == "topic":
                return self._topic(target, msg)
            if target.type == "service":
                return self._service(target, msg, cancelled)
            return self._action(target, msg, cancelled)
        except (rospy.ROSException, rospy.ServiceException) as exc:
            return "failed", f"{target.name}: {exc}"

    def _topic(self, target: Target, msg):
        if target.name not in self._publishers:
            self._publishers[target.name] = rospy.Publisher(target.name, CommandMsg, queue_size=10)
        self._publishers[target.name].publish(msg)
        return "succeeded", f"published on {target.name}"

    def _service(self, target: Target, msg, cancelled):
        waited = wait_sliced(service_up(target.name), self.rules.timeout, cancelled)
        if waited == "preempted":
            return "preempted", f"{target.name}: cancelled"
        if waited == "timeout":
            return "failed", f"{target.name}: no such service within {self.rules.timeout} s"
        if target.name not in self._proxies:
            self._proxies[target.name] = rospy.ServiceProxy(target.name, Execute, persistent=False)
        resp = self._proxies[target.name](command=msg)
        return ("succeeded" if resp.success else "failed"), resp.message

    def _action(self, target: Target, msg, cancelled):
        # actionlib's ActionClient and the goal's own handle, not SimpleActionClient: that one
        # assigns the handle after send_goal returns, and a skill that answers before then has
        # its result dropped ("a goal handle that we're not tracking"), so that
        # wait_for_result never returns (seen with sim_skills once parsing took 1 ms).
        client = self._clients.get(target.name)
        if client is None:
            client = self._clients[target.name] = actionlib.ActionClient(target.name, ExecuteAction)
        waited = wait_sliced(lambda s: client.wait_for_server(rospy.Duration(s)), self.rules.timeout, cancelled)
        if waited == "preempted":
            return "preempted", f"{target.name}: cancelled"
        if waited == "timeout":
            return "failed", f"{target.name}: no action server within {self.rules.timeout} s"
        goal = client.send_goal(ExecuteGoal(command=msg))
        waited = wait_sliced(_done(goal), self.rules.timeout, cancelled)
        if waited != "ready":
            goal.cancel()
            if waited == "preempted":
                return "preempted", f"{target.name}: cancelled"
            return "failed", f"{target.name}: no result within {self.rules.timeout} s"
        result = goal.get_result()
        if result is None:
            return "failed", f"{target.name}: aborted"
        return ("succeeded" if result.success else "failed"), result.message
