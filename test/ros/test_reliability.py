"""The service under concurrency, hostile input, and a dying server."""
import json
import subprocess
import sys
import threading
import time
import xmlrpc.client

import pytest
import rospy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robot_nlu.paths import package_root
from robot_nlu.ros.master import start_nlu_server
from robot_nlu.srv import Parse

TEXTS = ["go to the kitchen", "find the milk and bring it to me", "follow me", "meet jane at the door",
         "turn off the radio", "put the cup on the table", "guide peter to the exit", "answer a question"]


@pytest.fixture(scope="module")
def served(tiny, ros_env, ros_node):
    folder, _, parser = tiny
    proc = start_nlu_server(ros_env, folder, "__name:=nlu_rel")
    rospy.wait_for_service("/nlu_rel/parse", timeout=60)
    yield parser
    proc.terminate()
    proc.wait(10)


def _answer(resp):
    return [(c.action, [(s.name, s.value, s.referent) for s in c.slots]) for c in resp.commands]


def _expected(parser, text):
    return [(c.action, [(s.name, s.value, s.referent) for s in c.slots]) for c in parser.parse(text)]


def test_concurrent_threads_get_their_own_answers(served):
    parser = served
    expected = {t: _expected(parser, t) for t in TEXTS}
    errors = []

    def client(k):
        proxy = rospy.ServiceProxy("/nlu_rel/parse", Parse, persistent=k % 2 == 0)
        for i in range(25):
            text = TEXTS[(k + i) % len(TEXTS)]
            got = _answer(proxy(text=text, domain=""))
            if got != expected[text]:
                errors.append((text, got))
    threads = [threading.Thread(target=client, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


CLIENT = """
import json, sys
import rospy
from robot_nlu.srv import Parse
texts, k = json.loads(sys.argv[1]), int(sys.argv[2])
proxy = rospy.ServiceProxy("/nlu_rel/parse", Parse, persistent=True)
out = []
for i in range(15):
    text = texts[(k * 3 + i) % len(texts)]
    resp = proxy(text=text, domain="")
    out.append([text, [[c.action, [[s.name, s.value, s.referent] for s in c.slots]] for c in resp.commands]])
print(json.dumps(out))
"""


def test_concurrent_processes_get_their_own_answers(served, ros_env):
    parser = served
    procs = [subprocess.Popen([sys.executable, "-c", CLIENT, json.dumps(TEXTS), str(k)], env=ros_env,
                              stdout=subprocess.PIPE, text=True) for k in range(4)]
    for p in procs:
        out, _ = p.communicate(timeout=120)
        assert p.returncode == 0
        for text, got in json.loads(out):
            expected = [[a, [list(s) for s in slots]] for a, slots in _expected(parser, text)]
            assert got == expected, text


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(st.one_of(st.text(max_size=500), st.lists(st.sampled_from(TEXTS + ["\x00", "'", "é"]), max_size=30).map(" ".join)))
def test_hostile_requests_over_the_service(served, text):
    proxy = rospy.ServiceProxy("/nlu_rel/parse", Parse, persistent=True)
    text = text.encode("utf-8", "replace").decode("utf-8")
    resp = proxy(text=text, domain="")
    assert resp.ok or resp.error
    assert all(c.action for c in resp.commands)


def test_nlu_server_respawned_by_roslaunch_and_clients_reconnect(tiny, ros_env, ros_node):
    folder, _, _ = tiny
    launch = subprocess.Popen(["roslaunch", "robot_nlu", "nlu.launch", f"model:={folder}"],
                              env=ros_env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    try:
        rospy.wait_for_service("/robot_nlu/parse", timeout=60)
        proxy = rospy.ServiceProxy("/robot_nlu/parse", Parse)
        assert proxy(text="go to the kitchen", domain="").ok
        master = xmlrpc.client.ServerProxy(ros_env["ROS_MASTER_URI"])
        node_uri = master.lookupNode("/robot_test", "/robot_nlu")[2]
        pid = xmlrpc.client.ServerProxy(node_uri).getPid("/robot_test")[2]
        subprocess.run(["kill", "-9", str(pid)], check=True)
        deadline = time.monotonic() + 60
        while True:
            try:
                if proxy(text="go to the kitchen", domain="").ok:
                    break
            except (rospy.ServiceException, rospy.ROSException):
                pass
            assert time.monotonic() < deadline, "nlu_server did not come back"
            time.sleep(0.3)
        new_pid = xmlrpc.client.ServerProxy(master.lookupNode("/robot_test", "/robot_nlu")[2]).getPid("/robot_test")[2]
        assert new_pid != pid
    finally:
        import os
        os.killpg(launch.pid, 15)
        launch.wait(20)


def test_nodes_register_again_with_a_restarted_master(tiny, tmp_path):
    import os

    from robot_nlu.ros.master import free_port
    folder, _, _ = tiny
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}/", ROS_HOSTNAME="localhost",
               ROS_HOME=str(tmp_path), ROS_LOG_DIR=str(tmp_path / "log"))

    def master():
        return subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def registered():
        try:
            master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
            return all(master.lookupService("/t", name)[0] == 1 for name in ("/robot_nlu/parse", "/skills/meet"))
        except OSError:
            return False

    def wait_for(cond, seconds):
        deadline = time.monotonic() + seconds
        while not cond():
            assert time.monotonic() < deadline
            time.sleep(0.2)

    m = master()
    node = start_nlu_server(env, folder)
    skills = subprocess.Popen([sys.executable, str(package_root() / "scripts" / "sim_skills")], env=env)
    try:
        wait_for(registered, 60)
        m.terminate()
        m.wait(10)
        m = master()
        wait_for(registered, 30)
        out = subprocess.run(["rosservice", "call", "/robot_nlu/parse", "text: 'go to the kitchen'"],
                             env=env, capture_output=True, text=True, timeout=60)
        assert out.returncode == 0 and "ok: True" in out.stdout, out.stderr
    finally:
        for p in (node, skills):
            p.terminate()
            p.wait(10)
        m.terminate()
        m.wait(10)


def test_stage_answers_are_the_requests_own_also_across_a_server_restart(tiny, ros_env, ros_node):
    from robot_nlu.srv import Classify, FillSlots, Split
    folder, _, parser = tiny
    text = "go to the kitchen, find the milk and bring it to me"

    def proxies():
        rospy.wait_for_service("/nlu_restart/fill_slots", timeout=60)
        return {name: rospy.ServiceProxy(f"/nlu_restart/{name}", srv)
                for name, srv in (("split", Split), ("classify", Classify), ("fill_slots", FillSlots))}
    proc = start_nlu_server(ros_env, folder, "__name:=nlu_restart")
    try:
        first = proxies()
        split = first["split"](text=text, domain="")
        spans = {"text": text, "starts": split.starts, "ends": split.ends, "domain": ""}
        scores = first["classify"](**spans).scores
        for other in TEXTS:               # other instructions between the stages change nothing
            first["split"](text=other, domain="")
        assert first["classify"](**spans).scores == scores
    finally:
        proc.terminate()
        proc.wait(10)
    proc = start_nlu_server(ros_env, folder, "__name:=nlu_restart")   # Split asked of the one before
    try:
        again = proxies()
        assert again["classify"](**spans).scores == scores
        actions = [c.action for c in parser.parse(text)]
        filled = again["fill_slots"](actions=actions, confidences=[1.0] * len(actions), **spans)
        assert filled.ok and _answer(filled) == _expected(parser, text)
    finally:
        proc.terminate()
        proc.wait(10)
