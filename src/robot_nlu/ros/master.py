"""A private rosmaster on a free port with its own ROS_HOME, for tests and the demo.

Two runs never collide and nothing is left running: the master and every process started
through ``env`` die with the context.
"""
from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import tempfile
import time
import xmlrpc.client


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_master(uri: str, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while True:
        try:
            xmlrpc.client.ServerProxy(uri).getPid("/robot_nlu_probe")
            return
        except OSError:
            if time.monotonic() > deadline:
                raise RuntimeError(f"rosmaster did not come up at {uri} within {timeout} s")
            time.sleep(0.05)


@contextlib.contextmanager
def private_master(timeout: float = 10.0):
    """Starts ``rosmaster --core`` and yields the environment that points at it."""
    if not shutil.which("rosmaster"):
        raise RuntimeError("rosmaster not found: run `make setup` (Debian's python3-rosmaster)")
    home = tempfile.mkdtemp(prefix="robot_nlu_ros_")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}/", ROS_HOSTNAME="localhost",
               ROS_HOME=home, ROS_LOG_DIR=os.path.join(home, "log"))
    env.pop("ROS_IP", None)
    proc = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        _wait_for_master(env["ROS_MASTER_URI"], timeout)
        yield env
    finally:
        proc.terminate()
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            proc.kill()
        shutil.rmtree(home, ignore_errors=True)


@contextlib.contextmanager
def private_node(name: str):
    """A private master with this process a node on it; yields the environment that points
    there (for the processes the caller starts). rospy allows one node per process."""
    import rospy
    with private_master() as env:
        os.environ.update(env)
        rospy.init_node(name, anonymous=True, disable_signals=True)
        try:
            yield env
        finally:
            rospy.signal_shutdown(f"{name} done")


def start_nlu_server(env: dict, model, *args: str) -> subprocess.Popen:
    """``nlu_server`` with ``model`` as a child process on ``env``'s master."""
    import sys

    from robot_nlu.paths import package_root
    return subprocess.Popen([sys.executable, str(package_root() / "scripts" / "nlu_server"), f"_model:={model}", *args],
                            env=env)
