"""sim_skills: stands in for the robot's skills so the whole loop runs without a robot.

Serves every dispatch target of the dispatch file (``~dispatch``, default
config/dispatch/``~domain``.yaml), logs each request (``~log``, JSON),
and fails, dawdles or hangs on demand: ``~fail`` (list of actions that fail), ``~seconds``
(how long a skill takes; an action skill can be cancelled meanwhile) and ``~hang`` (list of
service skills that do not answer while they are listed) are read on every request.
"""
from __future__ import annotations

import json
import time

import actionlib
import rospy
from std_msgs.msg import String

from robot_nlu.executive.dispatching import load_dispatch_rules
from robot_nlu.msg import ExecuteAction, ExecuteResult
from robot_nlu.ros.convert import msg_to_command
from robot_nlu.ros.master_watch import watch_master
from robot_nlu.srv import Execute, ExecuteResponse


class ActionSkill:
    """An actionlib skill that takes ``~seconds`` and can be cancelled meanwhile."""

    def __init__(self, name, action, do):
        self.action, self.do = action, do
        self.server = actionlib.SimpleActionServer(name, ExecuteAction, execute_cb=self.run, auto_start=False)
        self.server.start()

    def run(self, goal):
        deadline = time.monotonic() + float(rospy.get_param("~seconds", 0.0))
        while time.monotonic() < deadline:
            if self.server.is_preempt_requested():
                self.server.set_preempted(ExecuteResult(False, "preempted"))
                return
            time.sleep(0.02)
        ok, text = self.do(self.action, goal.command)
        self.server.set_succeeded(ExecuteResult(ok, text))


def main():
    rospy.init_node("sim_skills")
    rules = load_dispatch_rules(rospy.get_param("~dispatch", "") or None, rospy.get_param("~domain", "gpsr"))
    log = rospy.Publisher("~log", String, queue_size=50, latch=False)
    keep = []

    def do(action, msg, wait=False) -> tuple[bool, str]:
        if wait:  # a service skill takes its time in the call (an action skill in ActionSkill.run)
            time.sleep(float(rospy.get_param("~seconds", 0.0)))
            while action in rospy.get_param("~hang", []) and not rospy.is_shutdown():
                time.sleep(0.1)
        cmd = msg_to_command(msg)
        fail = action in rospy.get_param("~fail", [])
        what = ", ".join(f"{s.name}={s.referent or s.value}" for s in cmd.slots)
        text = f"{'FAILED ' if fail else ''}{action}({what})"
        rospy.loginfo("sim_skills: %s", text)
        log.publish(String(data=json.dumps({"action": action, "slots": cmd.slot_values(),
                                            "referents": cmd.referents(), "success": not fail,
                                            "grounded": {s.name: s.grounded for s in cmd.slots if s.grounded}})))
        return not fail, text

    for action, target in rules.targets.items():
        if target.type == "service":
            keep.append(rospy.Service(target.name, Execute,
                                      lambda req, a=action: ExecuteResponse(*do(a, req.command, wait=True))))
        elif target.type == "action":
            keep.append(ActionSkill(target.name, action, do))
        elif target.type == "topic":
            from robot_nlu.msg import Command as CommandMsg
            keep.append(rospy.Subscriber(target.name, CommandMsg, lambda m, a=action: do(a, m)))
    watch_master()
    rospy.loginfo("sim_skills ready: %s", ", ".join(f"{a} ({t.type} {t.name})" for a, t in rules.targets.items()))
    rospy.spin()
