"""robot_nlu: natural language commands for service robots.

The core library (everything outside ``robot_nlu.ros``) never imports rospy, so it runs and
tests without a ROS master.
"""

import os
import sys

__version__ = "0.1.0"

# ONNX Runtime's Linux builds send usage events to a telemetry host and write a device id
# under ~/.cache unless this is set before onnxruntime is first imported (its native module
# reads it then; disable_telemetry_events() afterwards stops neither). A robot's NLU sends
# nothing anywhere, so it is set here, before any of our modules can import onnxruntime, and
# for every process started from this one.
# Where onnxruntime was imported before us without it, its telemetry is on for good:
# ``nlu.runtime.onnxruntime`` then refuses to use it.
ORT_TELEMETRY_ON = "onnxruntime" in sys.modules and os.environ.get("ORT_DISABLE_TELEMETRY") != "1"
os.environ["ORT_DISABLE_TELEMETRY"] = "1"


def open(path, arena=None, backend="auto", threads=1):  # noqa: A001 - robot_nlu.open(path), as the docs say
    """The parser of the model bundle at ``path`` (``nlu.opening.open_bundle``)::

        parser = robot_nlu.open("models/gpsr", arena="")   # grounded in the model's arena
        parser.parse("go to the kitchen and find a coke")
    """
    from robot_nlu.nlu.opening import open_bundle
    return open_bundle(path, arena=arena, backend=backend, threads=threads)
