"""The parse contract: message classes as generated, and the service over a real master."""
import subprocess

import rospy
import yaml

from robot_nlu.data.records import Command, Slot
from robot_nlu.msg import Command as CommandMsg
from robot_nlu.msg import Slot as SlotMsg
from robot_nlu.ros.convert import command_to_msg, msg_to_command, parse_handler
from robot_nlu.srv import Parse, ParseRequest


def test_the_messages_carry_every_field_of_the_library_records():
    """A field added to Slot or Command must reach ROS clients: the messages and the records
    are written in two places (msg/*.msg, data/records.py) and must not drift apart."""
    import dataclasses
    assert [f.name for f in dataclasses.fields(Slot)] == list(SlotMsg.__slots__)
    assert {f.name for f in dataclasses.fields(Command)} == set(CommandMsg.__slots__)
    assert dict(zip(CommandMsg.__slots__, CommandMsg._slot_types))["slots"] == "robot_nlu/Slot[]"


def test_command_round_trips_through_its_message():
    cmd = Command("take", [Slot("object", "it", "coke"), Slot("person", "me")], phrase="bring it to me",
                  confidence=0.5)
    assert msg_to_command(command_to_msg(cmd)) == cmd


def _fake_parse(text, domain):
    # A stand-in NLU for the transport tests: one command per "and"-separated part.
    if not text.strip():
        raise ValueError("empty instruction")
    if text == "crash":
        raise RuntimeError("boom")
    return [Command("motion", [Slot("destination", part.split()[-1])], phrase=part.strip())
            for part in text.split(" and ")]


def test_service_through_rospy_and_rosservice_cli(ros_env, ros_node):
    service = rospy.Service("/robot_nlu_test/parse", Parse, parse_handler(_fake_parse))
    try:
        rospy.wait_for_service("/robot_nlu_test/parse", timeout=10)
        proxy = rospy.ServiceProxy("/robot_nlu_test/parse", Parse, persistent=True)
        resp = proxy(ParseRequest(text="go to the kitchen and go to the garden"))
        assert resp.ok and resp.error == ""
        assert [(c.action, c.slots[0].value) for c in resp.commands] == [
            ("motion", "kitchen"), ("motion", "garden")]

        bad = proxy(ParseRequest(text="   "))
        assert not bad.ok and "empty" in bad.error and bad.commands == []
        broken = proxy(ParseRequest(text="crash"))
        assert not broken.ok and "internal error" in broken.error
        # still serving after both
        assert proxy(ParseRequest(text="go to the hall")).ok

        out = subprocess.run(["rosservice", "call", "/robot_nlu_test/parse", "text: 'go to the bedroom'"],
                             env=ros_env, capture_output=True, text=True, timeout=60)
        assert out.returncode == 0, out.stderr
        answer = yaml.safe_load(out.stdout)
        assert answer["ok"] is True
        assert answer["commands"][0]["action"] == "motion"
        assert answer["commands"][0]["slots"][0] == {"name": "destination", "value": "bedroom", "referent": "",
                                                     "grounded": "", "grounded_score": 0.0}
    finally:
        service.shutdown()
