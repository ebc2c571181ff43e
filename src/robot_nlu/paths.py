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


def model_folder(model: str, domain: str = "gpsr") -> str:
    """The bundle folder a user means: empty, the domain's default (models/DOMAIN); a name of
    a shipped bundle that is no folder here ("gpsr-minilm"), models/NAME; else the path."""
    if not model:
        return str(models_dir() / domain)
    shipped = models_dir() / model
    if not Path(model).is_dir() and os.sep not in model and shipped.is_dir():
        return str(shipped)
    return model
