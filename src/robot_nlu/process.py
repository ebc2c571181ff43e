"""What every process that imports robot_nlu is set to before any of its modules loads."""
import os
import sys

# ONNX Runtime's Linux builds send usage events to a telemetry host and write a device id
# under ~/.cache unless this is set before onnxruntime is first imported (its native module
# reads it then; disable_telemetry_events() afterwards stops neither). A robot's NLU sends
# nothing anywhere, so it is set here, before any of our modules can import onnxruntime, and
# for every process started from this one.
# Where onnxruntime was imported before us without it, its telemetry is on for good:
# ``nlu.runtime.onnxruntime`` then refuses to use it.
ORT_TELEMETRY_ON = "onnxruntime" in sys.modules and os.environ.get("ORT_DISABLE_TELEMETRY") != "1"
os.environ["ORT_DISABLE_TELEMETRY"] = "1"
