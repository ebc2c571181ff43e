"""The forms a user types, found through ROS_PACKAGE_PATH as on a robot: `rosrun robot_nlu
nlu_server`, `roslaunch robot_nlu demo.launch domain:=fbm3`, `rostest robot_nlu ...`."""
import os
import subprocess
import time

import pytest
import rospy
import yaml
from roshelpers import Executive

from robot_nlu.srv import Parse


def _launch(ros_env, *args):
    return subprocess.Popen(list(args), env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)


def _end(proc):
    os.killpg(proc.pid, 2)
    try:
        out, _ = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, 9)
        out, _ = proc.communicate()
    return out


def test_rosrun_finds_the_node_without_walking_a_loop(ros_env, ros_node):
    t0 = time.monotonic()
    found = subprocess.run(["rosrun", "--debug", "robot_nlu", "no_such_node"], env=ros_env,
                           capture_output=True, text=True, timeout=60)
    assert time.monotonic() - t0 < 5, "rosrun took too long to search the package"
    assert "loop" not in found.stderr + found.stdout
    proc = _launch(ros_env, "rosrun", "robot_nlu", "nlu_server", "__name:=nlu_rosrun")
    try:
        rospy.wait_for_service("/nlu_rosrun/parse", timeout=60)
        resp = rospy.ServiceProxy("/nlu_rosrun/parse", Parse)(text="go to the kitchen", domain="")
        assert resp.ok and [c.action for c in resp.commands] == ["motion"]
        # grounded in the model's arena, misspelling and all (issue 21)
        out = subprocess.run(["rosservice", "call", "/nlu_rosrun/parse",
                              "text: 'bring me a cola from the kitchen tabel'"],
                             env=ros_env, capture_output=True, text=True, timeout=60)
        source = [s for s in yaml.safe_load(out.stdout)["commands"][0]["slots"] if s["name"] == "source"]
        assert source and source[0]["grounded"] == "placement:kitchen table", out.stdout
    finally:
        out = _end(proc)
    assert "loop detected" not in out and "non-unique" not in out, out


def test_rosrun_serves_another_bundle_by_its_name(ros_env, ros_node):
    proc = _launch(ros_env, "rosrun", "robot_nlu", "nlu_server", "__name:=nlu_separate", "_model:=gpsr-separate")
    try:
        rospy.wait_for_service("/nlu_separate/parse", timeout=60)
        resp = rospy.ServiceProxy("/nlu_separate/parse", Parse)(text="go to the kitchen, find a coke and bring it to mary",
                                                            domain="")
        assert resp.ok and [c.action for c in resp.commands] == ["motion", "find", "take"]
    finally:
        out = _end(proc)
    assert "models/gpsr-separate" in out, out


@pytest.mark.golden
def test_roslaunch_demo_for_fbm3_dispatches_frames(ros_env, ros_node):
    proc = _launch(ros_env, "roslaunch", "robot_nlu", "demo.launch", "domain:=fbm3")
    ex = Executive()
    try:
        ex.wait_until_up([proc], timeout=120)
        rospy.wait_for_service("/skills/find", timeout=60)
        # (a table of the arena: "the table" alone, with several in the arena, is asked about)
        result = ex.say("go to the kitchen and bring the mug to the dining table", timeout=90)
        assert result["outcome"] == "succeeded", result
        assert [c["action"] for c in result["commands"]] == ["MOTION", "BRINGING"]
        time.sleep(0.5)
        assert [s["action"] for s in ex.drain()["skills"]] == ["MOTION", "BRINGING"]
    finally:
        ex.close()
        out = _end(proc)
    assert "multiple files named" not in out, out


@pytest.mark.parametrize("test_file", ["nlu_server.test"])
def test_rostest_by_package_name(ros_env, test_file, tmp_path):
    # rostest starts its own master; keep it off the session's.
    env = dict(ros_env, ROS_HOME=str(tmp_path))
    env.pop("ROS_MASTER_URI")
    out = subprocess.run(["rostest", "robot_nlu", test_file], env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    assert "SUCCESS" in out.stdout


def test_a_namespaced_executive_finds_its_own_nlu(ros_env, ros_node):
    procs = [_launch(ros_env, "rosrun", "robot_nlu", "nlu_server", "__ns:=/robot1"),
             _launch(ros_env, "rosrun", "robot_nlu", "gpsr_executive", "__ns:=/robot1", "_dispatch:=",
                     "_queue_size:=1")]
    ex = Executive("/robot1/gpsr_executive")
    try:
        ex.wait_until_up(procs, timeout=120)
        rospy.wait_for_service("/robot1/robot_nlu/fill_slots", timeout=60)
        result = ex.say("what is the capital of france", timeout=60)  # no skill needed: it is `other`
        assert result["outcome"] == "clarify" and result["commands"][0]["action"] == "other", result
    finally:
        ex.close()
        for p in procs:
            _end(p)
