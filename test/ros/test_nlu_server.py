"""nlu_server as a real node: service, text topic, bad requests, and a refused bundle."""
import json
import subprocess
import sys
import time

import pytest
import rospy
from roshelpers import parse_service
from std_msgs.msg import String

from robot_nlu.paths import package_root

SCRIPT = str(package_root() / "scripts" / "nlu_server")


@pytest.fixture(scope="module")
def server(tiny, ros_env, ros_node):
    folder, _, _ = tiny
    with parse_service(ros_env, folder, "nlu_test") as proxy:
        yield proxy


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
    # refused, out of domain, or (a tiny model may take garbage for a command) only in doubt:
    # the executive asks before it acts on a command that carries `closest`
    assert (not resp.ok and resp.error) or all(c.action == "other" or c.closest for c in resp.commands)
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


def _stage_proxies():
    from robot_nlu.srv import CheckOther, Classify, FillSlots
    return {name: rospy.ServiceProxy(f"/nlu_test/{name}", srv) for name, srv in
            (("classify", Classify), ("check_other", CheckOther), ("fill_slots", FillSlots))}


@pytest.mark.parametrize("service, request_, message", [
    ("classify", {"phrases": ["find the milk"] * 100_000}, "request too large"),
    ("classify", {"phrases": ["find the milk"] * 40}, "too many phrases"),
    ("classify", {"phrases": ["milk " * 20_000]}, "request too large"),
    ("classify", {"phrases": ["milk " * 160]}, "phrases too long"),
    ("check_other", {"scores": [float("nan")] * 11, "phrases": 1}, "finite"),
    ("check_other", {"scores": [0.0] * 1_100_000, "phrases": 100_000}, "request too large"),
    ("check_other", {"scores": [0.0] * 440, "phrases": 40}, "phrases must be"),
    ("fill_slots", {"phrases": ["find the milk"], "actions": ["find"], "confidences": [float("inf")]}, "finite"),
    ("fill_slots", {"phrases": ["find the milk"], "actions": ["find"], "confidences": [7.0]}, "between 0 and 1"),
    ("classify", {"text": "find the milk", "starts": [0] * 40, "ends": [1] * 40}, "too many phrases"),
    ("classify", {"text": "find the milk", "starts": [0, 1], "ends": [2]}, "one of each per phrase"),
    ("classify", {"text": "find the milk", "starts": [2], "ends": [9]}, "is not a phrase"),
    ("classify", {"text": "milk " * 160, "starts": [0], "ends": [1]}, "too long"),
    ("fill_slots", {"text": "find the milk", "starts": [0, 1], "ends": [2, 3], "actions": ["find", "find"],
                    "confidences": [1.0, 1.0]}, "overlaps"),
])
def test_oversized_and_non_finite_stage_requests_are_refused_before_any_work(server, service, request_, message):
    proxy = _stage_proxies()[service]
    t0 = time.monotonic()
    resp = proxy(domain="", **request_)
    assert not resp.ok and message in resp.error
    assert time.monotonic() - t0 < 5
    assert server(text="go to the kitchen", domain="").ok


def test_hostile_requests_to_every_service_are_all_answered(tiny):
    # Its own private master and node, as `python -m robot_nlu bench hostile --ros` runs it.
    code = ("import json, sys; from robot_nlu.ros.service_bench import bench_hostile_services; "
            "print(json.dumps(bench_hostile_services(sys.argv[1], count=150, seed=7)))")
    out = subprocess.run([sys.executable, "-c", code, str(tiny[0])], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["unanswered"] == 0, result["failures"]
    assert result["server_alive"]
    assert result["server_rss_growth_mb"] < 50
    assert result["classify"]["refused"] > 0 and result["check_other"]["refused"] > 0
