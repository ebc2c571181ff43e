"""robot_nlu: natural language commands for service robots.

The core library (everything outside ``robot_nlu.ros``) never imports rospy, so it runs and
tests without a ROS master.
"""

# Imported first: it turns ONNX Runtime's telemetry off before any of our modules can load it.
from robot_nlu import process  # noqa: F401  isort: skip
from robot_nlu.version import __version__  # noqa: F401


def open(path, arena=None, backend="auto", threads=1):  # noqa: A001 - robot_nlu.open(path), as the docs say
    """The parser of the model bundle at ``path`` (``nlu.opening.open_bundle``)::

        parser = robot_nlu.open("models/gpsr", arena="")   # grounded in the model's arena
        parser.parse("go to the kitchen and find a coke")
    """
    from robot_nlu.nlu.opening import open_bundle
    return open_bundle(path, arena=arena, backend=backend, threads=threads)
