"""Introspection for smach_viewer without its remote-code door (issue 15): what arrives on
container_init is never unpickled, and sets the initial state only when the node allows it."""
import time

import pytest
import rospy
from roshelpers import send_container_init

from robot_nlu.ros.introspection import IntrospectionServer, smach_msgs_classes
from robot_nlu.ros.smach_compat import import_smach


def _machine():
    smach = import_smach()
    sm = smach.StateMachine(outcomes=["end"])
    sm.userdata.note = "hello"
    with sm:
        smach.StateMachine.add("ONE", smach.CBState(lambda ud: "next", outcomes=["next"]), transitions={"next": "TWO"})
        smach.StateMachine.add("TWO", smach.CBState(lambda ud: "end", outcomes=["end"]))
    return sm


@pytest.mark.parametrize("accept", [False, True])
def test_a_malicious_container_init_runs_nothing(ros_node, tmp_path, accept):
    sm, marker = _machine(), tmp_path / "pwned"
    name = f"/intro_{int(accept)}"
    server = IntrospectionServer(name, sm, "/SM", accept_initial_states=accept)
    server.start()
    try:
        send_container_init(name, "/SM", ["TWO"], marker)
        assert not marker.exists()
        assert sm.get_initial_states() == (["TWO"] if accept else ["ONE"])
    finally:
        server.stop()


def test_initial_states_must_be_the_containers_own(ros_node, tmp_path):
    sm = _machine()
    server = IntrospectionServer("/intro_unknown", sm, "/SM", accept_initial_states=True)
    server.start()
    try:
        send_container_init("/intro_unknown", "/SM", ["EVIL"], tmp_path / "m")
        assert sm.get_initial_states() == ["ONE"]
    finally:
        server.stop()


def test_status_says_why_it_was_sent_as_smach_ros_does(ros_node):
    msgs = smach_msgs_classes()
    sm = _machine()
    got = []
    sub = rospy.Subscriber("/intro_info/smach/container_status", msgs["SmachContainerStatus"],
                           lambda m: got.append(m.info))
    server = IntrospectionServer("/intro_info", sm, "/SM", period=0.2)
    server.start()
    try:
        time.sleep(0.3)
        sm.execute()
        time.sleep(0.6)
    finally:
        server.stop()
        sub.unregister()
    assert "HEARTBEAT" in got
    assert any("TWO" in info or "ONE" in info for info in got if info not in ("HEARTBEAT", "Initial state"))
