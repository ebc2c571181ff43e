"""The live view in a real browser: headless Chromium opens the page while demo.launch runs,
and the drawn graph's highlighted state follows the executive."""
import os
import re
import shutil
import socket
import subprocess
import time
import urllib.request

import pytest
import rospy
from roshelpers import Executive
from test_user_forms import _end, _launch

from robot_nlu.ros.executive import STATES

NODE = re.compile(r'<g id="state\d+" class="node( active)?">\s*<title>([^<]+)</title>')


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _browser(url, *args):
    chromium = shutil.which("chromium")
    assert chromium, "Chromium is missing: make setup installs it (Debian package chromium)"
    out = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=3000",
                          *args, url], capture_output=True, text=True, timeout=60)
    return out.stdout


def _drawn(url):
    """The states drawn on the page and the highlighted ones."""
    nodes = NODE.findall(_browser(url, "--dump-dom"))
    return {name for _, name in nodes}, [name for active, name in nodes if active]


def _drawn_when(url, active, timeout=30):
    """What the page draws once it highlights ``active`` (the last look, if it never does)."""
    deadline = time.monotonic() + timeout
    while True:
        states, shown = _drawn(url)
        if shown == active or time.monotonic() > deadline:
            return states, shown
        time.sleep(0.3)


@pytest.mark.golden
def test_the_live_view_draws_the_machine_and_follows_the_active_state(ros_env, ros_node, tmp_path):
    port = _free_port()
    url = f"http://localhost:{port}/"
    proc = _launch(ros_env, "roslaunch", "robot_nlu", "demo.launch", "view:=true", f"view_port:={port}")
    ex = Executive()
    try:
        ex.wait_until_up([proc], timeout=120)
        rospy.wait_for_service("/skills/find", timeout=60)
        deadline = time.monotonic() + 30
        while True:
            try:
                urllib.request.urlopen(url + "status.json", timeout=2).read()
                break
            except OSError:
                assert time.monotonic() < deadline, "smach_view did not serve its page"
                time.sleep(0.3)
        states, active = _drawn_when(url, ["Listen"])
        assert set(STATES) <= states and active == ["Listen"], (states, active)

        rospy.set_param("/sim_skills/seconds", 15.0)
        ex.drain()
        ex.publish("go to the kitchen")
        states, active = _drawn_when(url, ["Dispatch"], timeout=12)
        assert active == ["Dispatch"], active
        shot = os.environ.get("ROBOT_NLU_VIEW_SCREENSHOT") or str(tmp_path / "view.png")
        _browser(url, "--window-size=1400,1000", f"--screenshot={shot}")
        assert os.path.getsize(shot) > 10000

        assert ex.results.get(timeout=30)["outcome"] == "succeeded"
        assert _drawn_when(url, ["Listen"])[1] == ["Listen"]
    finally:
        rospy.set_param("/sim_skills/seconds", 0.0)
        ex.close()
        out = _end(proc)
    assert "smach_view: showing /gpsr_executive" in out, out[-3000:]
