#!/usr/bin/env python3
"""rostest node: /robot_nlu/parse as nlu.launch serves it."""
import unittest

import rospy
import rostest

from robot_nlu.srv import Parse


class ParseService(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.wait_for_service("/robot_nlu/parse", timeout=120)
        cls.parse = rospy.ServiceProxy("/robot_nlu/parse", Parse, persistent=True)

    def test_three_commands_with_a_resolved_pronoun(self):
        resp = self.parse(text="go to the kitchen, find a coke and bring it to mary", domain="")
        self.assertTrue(resp.ok, resp.error)
        self.assertEqual([c.action for c in resp.commands], ["motion", "find", "take"])
        take = {s.name: (s.value, s.referent) for s in resp.commands[2].slots}
        self.assertEqual(take["object"], ("it", "coke"))
        self.assertEqual(take["person"], ("mary", ""))

    def test_a_bad_request_is_answered_and_the_service_goes_on(self):
        resp = self.parse(text="", domain="")
        self.assertFalse(resp.ok)
        self.assertIn("empty", resp.error)
        self.assertTrue(self.parse(text="find the milk", domain="").ok)


if __name__ == "__main__":
    rospy.init_node("rostest_parse_service")
    rostest.rosrun("robot_nlu", "parse_service", ParseService)
