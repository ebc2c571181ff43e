"""An encoder's recurrent layers as one ONNX Runtime session: the same arithmetic as the
numpy step loop of ``inference``, in MLAS kernels, about three times faster on the robot's
CPU for an instruction's dozen words (measured with `bench latency`).

The graph is built from the bundle's arrays when the parser is loaded (onnx's helpers), so a
bundle holds its weights once and nothing but arrays; where onnx or onnxruntime is not
installed (ROS Noetic's Python) parsing keeps the numpy loop.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

OPSET = 17


def available() -> bool:
    from importlib.util import find_spec
    return find_spec("onnx") is not None and find_spec("onnxruntime") is not None


def _blocks(a: np.ndarray, order: Sequence[int], n: int) -> np.ndarray:
    parts = np.split(a, n, axis=0)
    return np.concatenate([parts[i] for i in order], axis=0)


# torch's gate blocks -> ONNX's: LSTM i f g o -> i o f c; GRU r z n -> z r h.
_ORDER = {"lstm": ((0, 3, 1, 2), 4), "gru": ((1, 0, 2), 3), "rnn": ((0,), 1)}


def onnx_weights(cell: str, directions: Sequence[dict]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(W, R, B) of an ONNX recurrent op from torch's per-direction weight_ih, weight_hh,
    bias_ih, bias_hh."""
    order, n = _ORDER[cell]

    def stack(name):
        return np.stack([_blocks(np.asarray(d[name], np.float32), order, n) for d in directions])
    bias = np.concatenate([stack("bias_ih"), stack("bias_hh")], axis=1)
    return stack("weight_ih"), stack("weight_hh"), bias


class OnnxRecurrent:
    """``(x (B, T, D), lengths) -> (outputs (B, T, hidden * directions), final (B, hidden * directions))``"""

    def __init__(self, cell: str, hidden: int, bidirectional: bool, layers: Sequence[Sequence[dict]],
                 threads: int = 1):
        from onnx import TensorProto, helper, numpy_helper

        from robot_nlu.nlu.runtime import onnxruntime, session
        onnxruntime()  # ImportError here, where onnxruntime is missing: the numpy loop
        op = {"lstm": "LSTM", "gru": "GRU", "rnn": "RNN"}[cell]
        n_dir = 2 if bidirectional else 1
        extra = {"linear_before_reset": 1} if cell == "gru" else {}   # torch's GRU
        nodes, inits, x = [], [numpy_helper.from_array(np.array([0, 0, -1], np.int64), "flat")], "x"
        for i, directions in enumerate(layers):
            for name, a in zip("WRB", onnx_weights(cell, directions)):
                inits.append(numpy_helper.from_array(a, f"{name}{i}"))
            outs = [f"y{i}", f"h{i}"] + ([f"c{i}"] if cell == "lstm" else [])
            nodes.append(helper.make_node(op, [x, f"W{i}", f"R{i}", f"B{i}", "lengths"], outs, hidden_size=hidden,
                                          direction="bidirectional" if bidirectional else "forward", **extra))
            # (T, dirs, B, H) -> (T, B, dirs * H): the next layer's input, torch's output layout
            nodes.append(helper.make_node("Transpose", [f"y{i}"], [f"yt{i}"], perm=[0, 2, 1, 3]))
            nodes.append(helper.make_node("Reshape", [f"yt{i}", "flat"], [f"x{i + 1}"]))
            x = f"x{i + 1}"
        last = len(layers) - 1
        nodes.append(helper.make_node("Transpose", [f"h{last}"], ["ht"], perm=[1, 0, 2]))
        nodes.append(helper.make_node("Reshape", ["ht", "flat2"], ["final"]))
        inits.append(numpy_helper.from_array(np.array([0, -1], np.int64), "flat2"))
        nodes.append(helper.make_node("Identity", [x], ["outputs"]))
        graph = helper.make_graph(
            nodes, "encoder",
            [helper.make_tensor_value_info("x", TensorProto.FLOAT, ["T", "B", None]),
             helper.make_tensor_value_info("lengths", TensorProto.INT32, ["B"])],
            [helper.make_tensor_value_info("outputs", TensorProto.FLOAT, ["T", "B", hidden * n_dir]),
             helper.make_tensor_value_info("final", TensorProto.FLOAT, ["B", hidden * n_dir])], inits)
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)])
        # ONNX Runtime's errors are its own classes, and weights of the wrong shape show only
        # when the graph runs: both here, at load time, as the ValueError a bundle's loader reports.
        try:
            self.session = session(model.SerializeToString(), threads, threads)
            self(np.zeros((1, 1, np.shape(layers[0][0]["weight_ih"])[1]), np.float32), np.ones(1, np.int64))
        except Exception as exc:  # noqa: BLE001 - onnxruntime raises Fail, InvalidArgument, ...
            raise ValueError(f"ONNX Runtime refuses the recurrent layers ({type(exc).__name__}: {exc})") from None

    def __call__(self, x: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out, final = self.session.run(None, {"x": np.ascontiguousarray(x.transpose(1, 0, 2)),
                                             "lengths": lengths.astype(np.int32)})
        return out.transpose(1, 0, 2), final
