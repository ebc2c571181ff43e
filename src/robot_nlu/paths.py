"""Where the package's data lives: a source checkout, a catkin devel space or an install space."""
from __future__ import annotations

import os
from pathlib import Path


def package_root() -> Path:
    """The directory holding config/ and models/.

    ROBOT_NLU_ROOT wins; otherwise the checkout this module was loaded from (src layout), and
    finally a catkin install's share/robot_nlu found through ROS_PACKAGE_PATH.
    """
    env = os.environ.get("ROBOT_NLU_ROOT")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[2]
    if (here / "config" / "domains").is_dir():
        return here
    for entry in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep):
        candidate = Path(entry) / "robot_nlu"
        if (candidate / "config" / "domains").is_dir():
            return candidate
    return here


def config_dir() -> Path:
    return package_root() / "config"


def models_dir() -> Path:
    return package_root() / "models"


def data_dir() -> Path:
    return package_root() / "data"
