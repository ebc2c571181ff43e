"""The fine-tuned transformer at parse time: its int8 ONNX graph in ONNX Runtime, on the
robot's CPU, one thread by default. Gives each word's state (its first piece's) as the
recurrent ``inference.InferenceEncoder`` does, so that the joint heads run unchanged."""
from __future__ import annotations

import numpy as np

from robot_nlu.nlu.encoder_config import TransformerConfig
from robot_nlu.nlu.features import Features
from robot_nlu.nlu.subwords import WordPieces


class TransformerRuntime:
    """``model``: the ONNX graph; ``tokenizer_json``: the WordPiece tokenizer it was trained with.

    The graph is given as bytes, never as a path: ONNX Runtime then has no folder to look for
    external weight files in, so a graph can name no file beside or outside its bundle."""

    backend = "onnx"

    def __init__(self, cfg: TransformerConfig, model: bytes, tokenizer_json: str, threads: int = 1):
        from robot_nlu.nlu.limits import STOPPING
        from robot_nlu.nlu.runtime import onnxruntime, session
        try:
            onnxruntime()
        except ImportError as exc:
            raise ValueError(f"a transformer bundle runs in ONNX Runtime, which does not import ({exc}; "
                             "requirements.txt pins it)") from None
        self.cfg, self.model = cfg, bytes(model)
        try:
            self.pieces = WordPieces(tokenizer_json)
        except STOPPING:
            raise
        except BaseException as exc:  # noqa: B036 - the Rust tokenizer's errors and panics
            raise ValueError(f"tokenizer.json is no WordPiece tokenizer ({_first_line(exc)})") from None
        try:
            self.session = session(self.model, threads, 1)
            names = [i.name for i in self.session.get_inputs()]
            if names != ["ids", "mask"]:
                raise ValueError(f"it takes {names}, not piece ids and mask")
            # One run now: a graph that loads but cannot run is refused here, not on a request.
            probe = self.pieces.batch([["go"], []])
            self.out_dim = int(self.session.run(None, {"ids": probe.ids, "mask": probe.mask})[0].shape[-1])
        except Exception as exc:  # ONNX Runtime raises its own types for a graph it cannot read or run
            raise ValueError(f"ONNX Runtime refuses the transformer graph ({_first_line(exc)})") from None

    def model_bytes(self) -> bytes:
        return self.model

    def outputs(self, f: Features) -> np.ndarray:
        """Per-word states (B, T, out) of the token sequences in ``f``."""
        p = self.pieces.batch(f.tokens)
        states = self.session.run(None, {"ids": p.ids, "mask": p.mask})[0]
        return states[np.arange(len(p.ids))[:, None], p.first]

    @staticmethod
    def span_vector(out: np.ndarray, a: int, e: int) -> np.ndarray:
        """The mean and the max of the words [a, e) (``minilm.TransformerEncoder.span_pool``)."""
        words = out[a:e]
        return np.concatenate([words.mean(axis=0), words.max(axis=0)])


def _first_line(exc: BaseException) -> str:
    return (str(exc).strip().splitlines() or [type(exc).__name__])[0][:300]
