"""How torch should run on a robot's CPU when parsing one instruction at a time."""
from __future__ import annotations

import sys


def tune_for_parsing(threads: int = 1) -> None:
    """Where torch is loaded (training, the peers; parsing itself runs without it): one thread
    (the robot's other nodes keep their cores), and torch's native CPU kernels instead of
    oneDNN's: for the few short phrases of one instruction the oneDNN convolution and RNN
    set-up cost more than the arithmetic (measured with `bench latency`). A parser's own
    threads are ``robot_nlu.open``'s."""
    torch = sys.modules.get("torch")
    if torch is None:
        return
    torch.set_num_threads(max(1, int(threads)))
    torch.backends.mkldnn.enabled = False


def limit_malloc_arenas(arenas: int = 2) -> None:
    """At most ``arenas`` glibc heaps. glibc gives threads their own heap, up to eight per core,
    and rospy serves every connection in a thread of its own: memory freed after a large
    request stays reserved in each. Measured with `bench hostile-ros` (2,000 requests to each
    service): nlu_server grew by 50 MB with glibc's default, 43 MB with two. Call it before
    the node starts its threads; elsewhere than glibc it does nothing."""
    import ctypes
    try:
        # The running process's own symbols: libc's where it is linked (no ldconfig lookup at
        # start-up, as ctypes.util.find_library would do).
        ctypes.CDLL(None).mallopt(-8, int(arenas))  # -8: M_ARENA_MAX in glibc's malloc.h
    except (OSError, AttributeError):
        pass


def onnxruntime():
    """The onnxruntime module with its telemetry off. ``robot_nlu``'s import has set
    ORT_DISABLE_TELEMETRY, which is what stops it on Linux; where onnxruntime was imported
    before robot_nlu (so without it), ImportError, rather than parsing with events sent out."""
    import onnxruntime as ort

    from robot_nlu.process import ORT_TELEMETRY_ON
    if ORT_TELEMETRY_ON:
        raise ImportError("onnxruntime was imported before robot_nlu, with its telemetry on; import "
                          "robot_nlu first, or set ORT_DISABLE_TELEMETRY=1")
    disable = getattr(ort, "disable_telemetry_events", None)  # Windows' ETW events
    if disable is not None:
        disable()
    return ort


def session(model: bytes, intra_threads: int = 1, inter_threads: int = 1):
    """An ONNX Runtime session of a graph given as bytes (never a path: ONNX Runtime then has
    no folder to look for external weight files in), on the CPU, sequential, errors only in
    its log, telemetry off."""
    ort = onnxruntime()
    options = ort.SessionOptions()
    options.intra_op_num_threads = max(1, int(intra_threads))
    options.inter_op_num_threads = max(1, int(inter_threads))
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.log_severity_level = 3  # its warnings are about graph optimisations
    # An ONNX graph only: the ORT flatbuffer format is another parser for a hostile file to reach.
    options.add_session_config_entry("session.load_model_format", "ONNX")
    return ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])
