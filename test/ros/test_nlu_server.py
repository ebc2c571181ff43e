"""nlu_server as a real node: service, text topic, bad requests, and a refused bundle."""
import json
import subprocess
import sys
import time

import pytest
import rospy
from std_msgs.msg import String

from robot_nlu.paths import package_root
from robot_nlu.srv import Parse

SCRIPT = str(package_root() / "scripts" / "nlu_server")


@pytest.fixture(scope="module")
def server(tiny, ros_env, ros_node):
    folder, _, _ = tiny
    proc = subprocess.Popen([sys.executable, SCRIPT, f"_model:={folder}", "__name:=nlu_test"], env=ros_env)
    try:
        rospy.wait_for_service("/nlu_test/parse", timeout=60)
        yield rospy.ServiceProxy("/nlu_test/parse", Parse, persistent=True)
    finally:
        proc.terminate()
        proc.wait(10)


def test_parse_service_answers_with_commands(server, tiny):
    _, _, parser = tiny
    text = "go to the kitchen and find the milk"
    resp = server(text=text, domain="")
    assert resp.ok, resp.error
    assert [c.action for c in resp.commands] == [c.action for c in parser.parse(text)]
    assert all(c.phrase for c in resp.commands)


@pytest.mark.parametrize("bad", ["", "   ", "x" * 100_000, "\udcff\x00\x01garbage\x7f", "\u00e9\u00e8\u00ea \u4f60\u597d"])
def test_bad_requests_get_an_answer_and_the_node_keeps_serving(server, bad):
    text = bad.encode("utf-8", "replace").decode("utf-8")
    resp = server(text=text, domain="")
    assert (not resp.ok and resp.error) or all(c.action == "other" for c in resp.commands)
    assert server(text="go to the kitchen", domain="").ok


def test_unknown_domain_is_a_clear_error(server):
    resp = server(text="go to the kitchen", domain="klingon")
    assert not resp.ok and "unknown domain" in resp.error


def test_text_topic_publishes_the_parse(server):
    got = []
    sub = rospy.Subscriber("/nlu_test/commands", String, lambda m: got.append(json.loads(m.data)))
    pub = rospy.Publisher("/nlu_test/text", String, queue_size=1, latch=True)
    deadline = time.monotonic() + 15
    while not got and time.monotonic() < deadline:
        pub.publish(String(data="find the milk"))
        time.sleep(0.3)
    sub.unregister()
    assert got and got[0]["ok"] and got[0]["text"] == "find the milk"


def test_missing_bundle_is_a_fatal_message_not_a_traceback(ros_env, tmp_path):
    out = subprocess.run([sys.executable, SCRIPT, f"_model:={tmp_path}", "__name:=nlu_broken"],
                         env=ros_env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 1
    assert "robot_nlu cannot start" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr
