#!/usr/bin/env python3
"""rostest node: an instruction through demo.launch's executive and simulated skills."""
import json
import queue
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String


class Executive(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.results, cls.skills = queue.Queue(), queue.Queue()
        rospy.Subscriber("/gpsr_executive/result", String, lambda m: cls.results.put(json.loads(m.data)))
        rospy.Subscriber("/sim_skills/log", String, lambda m: cls.skills.put(json.loads(m.data)))
        cls.pub = rospy.Publisher("/gpsr_executive/instruction", String, queue_size=10)
        deadline = time.monotonic() + 180
        while cls.pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        rospy.wait_for_service("/robot_nlu/split", timeout=180)
        rospy.wait_for_service("/skills/find", timeout=60)
        time.sleep(0.5)

    def say(self, text):
        self.pub.publish(String(data=text))
        return self.results.get(timeout=120)

    def test_an_instruction_reaches_the_skills(self):
        result = self.say("go to the kitchen, find a coke and bring it to mary")
        self.assertEqual(result["outcome"], "succeeded", result)
        done = [self.skills.get(timeout=10) for _ in range(3)]
        self.assertEqual([d["action"] for d in done], ["motion", "find", "take"])
        self.assertEqual(done[2]["referents"], {"object": "coke"})

    def test_an_unresolved_pronoun_is_asked_about_not_dispatched(self):
        while not self.skills.empty():
            self.skills.get()
        result = self.say("bring it to me")
        self.assertEqual(result["outcome"], "clarify", result)
        self.assertIn('"it"', result["error"])
        time.sleep(0.5)
        self.assertTrue(self.skills.empty())


if __name__ == "__main__":
    rospy.init_node("rostest_executive")
    rostest.rosrun("robot_nlu", "executive", Executive)
