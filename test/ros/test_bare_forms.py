"""The forms a ROS user types in a new terminal, with nothing activated: a stock PATH, no venv,
only a workspace's setup.bash sourced. From this repository's own build, from a user's
catkin workspace that holds the package, and from that workspace's install space."""
import os
import shutil
import subprocess
import time

import pytest
import rospy
import yaml
from roshelpers import Executive
from test_user_forms import _end

from robot_nlu.paths import package_root
from robot_nlu.srv import Parse

ROOT = package_root()
KEEP = ("ROS_MASTER_URI", "ROS_HOSTNAME", "ROS_HOME", "ROS_LOG_DIR")


def _bare_env(ros_env):
    """What a new terminal has: a stock PATH and HOME, and where the master is."""
    return {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root"), **{k: ros_env[k] for k in KEEP}}


def _bare(ros_env, setup, command, **kw):
    return subprocess.Popen(["bash", "-c", f"set +u; source {setup} && exec {command}"], env=_bare_env(ros_env),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True,
                            **kw)


def _run_bare(ros_env, setup, command, timeout=120, cwd=None):
    return subprocess.run(["bash", "-c", f"set +u; source {setup} && {command}"], env=_bare_env(ros_env),
                          capture_output=True, text=True, timeout=timeout, cwd=cwd)


def _parse_answers(ros_env, setup, service):
    rospy.wait_for_service(service, timeout=90)
    out = _run_bare(ros_env, setup, f"rosservice call {service} \"text: 'go to the kitchen'\"")
    assert out.returncode == 0, out.stdout + out.stderr
    commands = yaml.safe_load(out.stdout)["commands"]
    assert [c["action"] for c in commands] == ["motion"], out.stdout


def _nodes_from(ros_env, setup, ns):
    """rosrun nlu_server and gpsr_executive, and what rostest echo shows of the machine."""
    procs = [_bare(ros_env, setup, f"rosrun robot_nlu nlu_server __ns:={ns}"),
             _bare(ros_env, setup, f"rosrun robot_nlu gpsr_executive __ns:={ns} _dispatch:=")]
    try:
        _parse_answers(ros_env, setup, f"{ns}/robot_nlu/parse")
        Executive(f"{ns}/gpsr_executive").wait_until_up(procs, timeout=120)
        out = _run_bare(ros_env, setup, f"rostopic echo -n 1 {ns}/gpsr_executive/smach/container_structure")
        assert out.returncode == 0, out.stdout + out.stderr
        structure = yaml.safe_load(out.stdout.split("\n---")[0])
        assert {"Listen", "Split", "Classify", "CheckOther", "FillSlots", "Dispatch"} <= set(structure["children"])
    finally:
        outs = [_end(p) for p in procs]
    assert not any("No module named" in o for o in outs), outs


def test_rosrun_from_this_build_with_nothing_activated(ros_env, ros_node):
    _nodes_from(ros_env, ROOT / "build" / "devel" / "setup.bash", "/bare")


@pytest.mark.parametrize("launch_file,service", [("nlu.launch", "/bare_nlu/robot_nlu/parse"),
                                                 ("demo.launch", "/bare_demo/robot_nlu/parse")])
def test_roslaunch_from_this_build_with_nothing_activated(ros_env, ros_node, launch_file, service):
    ns = service.split("/")[1]
    proc = _bare(ros_env, ROOT / "build" / "devel" / "setup.bash",
                 f"env ROS_NAMESPACE=/{ns} roslaunch robot_nlu {launch_file}")
    try:
        _parse_answers(ros_env, ROOT / "build" / "devel" / "setup.bash", service)
    finally:
        out = _end(proc)
    assert "No module named" not in out and "multiple files named" not in out, out[-3000:]


def test_a_missing_dependency_is_one_line_that_says_what_to_install(tmp_path):
    script = tmp_path / "scripts" / "node"
    script.parent.mkdir()
    script.write_text("from robot_nlu.interpreter import use_package_interpreter\n"
                      "use_package_interpreter(__file__, modules=['numpy', 'no_such_module_here'])\n"
                      "print('started')\n")
    out = subprocess.run(["/usr/bin/python3", str(script)], capture_output=True, text=True, timeout=60,
                         env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(ROOT / "src")})
    assert out.returncode == 1 and "started" not in out.stdout
    line, = out.stderr.splitlines()
    assert "lacks numpy, no_such_module_here" in line and "install" in line


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    """A user's catkin workspace with the package linked into its src/, built with catkin_make."""
    if not shutil.which("catkin_make"):
        pytest.fail("catkin_make is missing: make setup installs it (Debian's catkin)")
    ws = tmp_path_factory.mktemp("catkin_ws")
    (ws / "src").mkdir()
    (ws / "src" / "robot_nlu").symlink_to(ROOT)
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root")}
    out = subprocess.run(["catkin_make"], cwd=ws, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return ws


def test_rosrun_from_a_users_workspace(workspace, ros_env, ros_node):
    _nodes_from(ros_env, workspace / "devel" / "setup.bash", "/ws")


def test_roslaunch_from_a_users_workspace(workspace, ros_env, ros_node):
    proc = _bare(ros_env, workspace / "devel" / "setup.bash", "env ROS_NAMESPACE=/ws_launch roslaunch robot_nlu nlu.launch")
    try:
        _parse_answers(ros_env, workspace / "devel" / "setup.bash", "/ws_launch/robot_nlu/parse")
    finally:
        out = _end(proc)
    assert "No module named" not in out, out[-3000:]


def test_catkin_make_run_tests_passes_in_a_users_workspace(workspace, tmp_path):
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root"), "ROS_HOME": str(tmp_path),
           "ROS_HOSTNAME": "localhost"}
    t0 = time.monotonic()
    out = subprocess.run(["bash", "-c", "set +u; source devel/setup.bash && catkin_make run_tests && "
                          "catkin_test_results build/test_results"], cwd=workspace, env=env,
                         capture_output=True, text=True, timeout=900)
    print(f"catkin_make run_tests in a user's workspace: {time.monotonic() - t0:.0f} s")
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]
    assert "0 errors, 0 failures" in out.stdout, out.stdout[-2000:]


def test_rosrun_from_a_users_install_space(workspace, ros_env, ros_node):
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root")}
    out = subprocess.run(["catkin_make", "install"], cwd=workspace, env=env, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    setup = workspace / "install" / "setup.bash"
    proc = _bare(ros_env, setup, "rosrun robot_nlu nlu_server __ns:=/installed")
    try:
        _parse_answers(ros_env, setup, "/installed/robot_nlu/parse")
    finally:
        out = _end(proc)
    assert "/install/share/robot_nlu/models/gpsr" in out, out[-3000:]
