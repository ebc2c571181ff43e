"""Hands commands to the robot's skills as config/dispatch.yaml says."""
from __future__ import annotations

import time

import actionlib
import rospy

from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import ExecuteAction, ExecuteGoal
from robot_nlu.srv import Execute

from ..dispatching import DispatchRules, Target
from ..types import Command
from .convert import command_to_msg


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

    def execute(self, command: Command, preempted) -> tuple[str, str]:
        """('succeeded' | 'failed' | 'preempted', message) for one command."""
        target = self.rules.targets[command.action]
        msg = command_to_msg(command)
        try:
            if target.type == "topic":
                return self._topic(target, msg)
            if target.type == "service":
                return self._service(target, msg)
            return self._action(target, msg, preempted)
        except (rospy.ROSException, rospy.ServiceException) as exc:
            return "failed", f"{target.name}: {exc}"

    def _topic(self, target: Target, msg):
        if target.name not in self._publishers:
            self._publishers[target.name] = rospy.Publisher(target.name, CommandMsg, queue_size=10)
        self._publishers[target.name].publish(msg)
        return "succeeded", f"published on {target.name}"

    def _service(self, target: Target, msg):
        if target.name not in self._proxies:
            rospy.wait_for_service(target.name, timeout=self.rules.timeout)
            self._proxies[target.name] = rospy.ServiceProxy(target.name, Execute, persistent=False)
        resp = self._proxies[target.name](command=msg)
        return ("succeeded" if resp.success else "failed"), resp.message

    def _action(self, target: Target, msg, preempted):
        client = self._clients.get(target.name)
        if client is None:
            client = actionlib.SimpleActionClient(target.name, ExecuteAction)
            if not client.wait_for_server(rospy.Duration(self.rules.timeout)):
                return "failed", f"{target.name}: no action server"
            self._clients[target.name] = client
        client.send_goal(ExecuteGoal(command=msg))
        deadline = time.monotonic() + self.rules.timeout
        while not client.wait_for_result(rospy.Duration(0.05)):
            if preempted():
                client.cancel_goal()
                return "preempted", f"{target.name}: cancelled"
            if time.monotonic() > deadline or rospy.is_shutdown():
                client.cancel_goal()
                return "failed", f"{target.name}: no result within {self.rules.timeout} s"
        result = client.get_result()
        if result is None:
            return "failed", f"{target.name}: aborted"
        return ("succeeded" if result.success else "failed"), result.message
