"""Fixtures for tests that need a ROS master: one private master per test session.

rospy allows one init_node per process, so the in-process node is also per session; nodes
under test run as subprocesses against the same master.
"""
import os

import pytest

rospy = pytest.importorskip("rospy")
pytest.importorskip("robot_nlu.msg", reason="messages not generated: run `make setup` and source the workspace")

from robot_nlu.ros.master import private_master  # noqa: E402


@pytest.fixture(scope="session")
def ros_env():
    with private_master() as env:
        saved = {k: os.environ.get(k) for k in env}
        os.environ.update(env)
        try:
            yield env
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v


@pytest.fixture(scope="session")
def ros_node(ros_env):
    rospy.init_node("robot_nlu_test", anonymous=True, disable_signals=True)
    yield
    rospy.signal_shutdown("tests done")

