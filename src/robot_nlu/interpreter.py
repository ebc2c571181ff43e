"""Which Python runs the nodes, whoever starts them.

``rosrun`` and ``roslaunch`` start a node with its script's shebang (``/usr/bin/env python3``
for the scripts in the checkout, the build's interpreter for catkin's relays), whatever the
caller's PATH or venv. The library's third-party packages live in the interpreter the package
was built with (``make setup``'s venv, or the system Python where a team installed them),
so a script that finds them missing starts again under that interpreter: the one the build
recorded (``share/robot_nlu/interpreter`` in the devel or install space), then the
checkout's ``.venv``. Standard library only: it runs before any of those packages can be
imported.
"""
from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from typing import Iterable, Iterator, Sequence

# What a node imports when it starts, by module, with the requirement that provides it.
NODE_MODULES = {"rospy": "rospy (ROS 1)", "actionlib": "actionlib (ROS 1)", "numpy": "numpy", "yaml": "PyYAML",
                "onnxruntime": "onnxruntime", "tokenizers": "tokenizers", "rapidfuzz": "RapidFuzz",
                "simplemma": "simplemma", "num2words": "num2words", "smach": "smach"}
RECORD = Path("share") / "robot_nlu" / "interpreter"
TRIED = "ROBOT_NLU_INTERPRETERS_TRIED"


def missing_modules(modules: Iterable[str] = NODE_MODULES) -> list[str]:
    """The modules this interpreter cannot import (found without importing them)."""
    out = []
    for name in modules:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):
            found = False
        if not found:
            out.append(name)
    return out


def _recorded(prefix: Path) -> Iterator[str]:
    try:
        text = (prefix / RECORD).read_text(encoding="utf-8").strip()
    except OSError:
        return
    if text:
        yield text


def candidates(started: str, source: str, environ=os.environ) -> list[str]:
    """Interpreters to try, best first: the build's record beside the program that was
    started (a catkin relay or an installed script lives in PREFIX/lib/robot_nlu/), in the
    workspaces the caller sourced, then the venv of the checkout that holds the source."""
    found: list[str] = []
    prefixes = [Path(started).absolute().parent.parent.parent]
    prefixes += [Path(p) for p in environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep) if p]
    for prefix in prefixes:
        found.extend(_recorded(prefix))
    found.append(str(_checkout(source) / ".venv" / "bin" / "python"))
    unique = []
    for path in found:
        if path not in unique:
            unique.append(path)
    return unique


def _checkout(source: str) -> Path:
    """The package folder of a script in its scripts/ folder."""
    return Path(os.path.realpath(source)).parent.parent


def install_hint(source: str) -> str:
    checkout = _checkout(source)
    if (checkout / "Makefile").is_file():
        return f"run `make setup` in {checkout}"
    return "install the packages of the robot_nlu requirements.txt into the Python the package was built with"


def use_package_interpreter(source: str, argv: Sequence[str] | None = None,
                            modules: Iterable[str] = NODE_MODULES) -> None:
    """Returns when this interpreter has what a node needs; otherwise starts the program
    again (``argv``, default ``sys.argv``) under the first candidate not tried yet, or prints
    one line saying what to install and exits 1. ``source``: the node script's ``__file__``
    (a catkin relay sets it to the script in the checkout)."""
    missing = missing_modules(modules)
    if not missing:
        return
    argv = list(sys.argv if argv is None else argv)
    script = argv[0]
    tried = [p for p in os.environ.get(TRIED, "").split(os.pathsep) if p]
    tried.append(sys.executable)
    for candidate in candidates(script, source):
        if candidate in tried or os.path.abspath(candidate) == os.path.abspath(sys.executable):
            continue
        if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            os.environ[TRIED] = os.pathsep.join(tried)
            os.execv(candidate, [candidate, *argv])
    names = ", ".join(NODE_MODULES.get(m, m) for m in missing)
    others = [p for p in tried if p != sys.executable]
    also = f" (so do {', '.join(others)})" if others else ""
    sys.stderr.write(f"robot_nlu: {sys.executable} lacks {names}{also}: {install_hint(source)}\n")
    sys.exit(1)
