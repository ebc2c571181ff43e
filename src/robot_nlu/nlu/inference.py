"""The trained networks' forward pass in numpy: what parsing runs.

Training fits the torch modules of ``models``; a parser runs their weights here, so that
parsing imports no deep-learning framework (torch alone costs a process 200 MB) and pays no
per-module dispatch: for the few short phrases of one instruction that overhead was most of
the time (measured with `bench latency`). The results equal torch's to float32 rounding
(tested against the modules).

Each network keeps ``cfg`` and ``state`` (torch's state-dict names, numpy arrays, without
the shared pretrained table), which is what a bundle saves and loads.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from robot_nlu.nlu import onnx_recurrent
from robot_nlu.nlu.decoding import best_paths, iob_path, log_softmax, span_paths
from robot_nlu.nlu.encoder_config import EncoderConfig
from robot_nlu.nlu.features import Features

# Gate blocks of one step, in torch's order: LSTM i f g o, GRU r z n, RNN one.
GATES = {"lstm": 4, "gru": 3, "rnn": 1}
PADDED = -1e4  # what a padded position contributes to the max-pooling (as the torch encoder)
# Input rows an encoder keeps: the words a robot hears are a few thousand; a server fed every
# word of GloVe's table stops keeping at this many (a few MB), and computes the rest.
MAX_KEPT_ROWS = 10000


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * np.tanh(0.5 * x) + 0.5


class _Direction:
    """One layer's weights in one direction, arranged for the step loop."""

    def __init__(self, cell: str, hidden: int, weight_ih, weight_hh, bias_ih, bias_hh):
        h = hidden
        self.cell = cell
        w_ih, w_hh, b_ih, b_hh = (np.asarray(a, np.float32) for a in (weight_ih, weight_hh, bias_ih, bias_hh))
        if cell == "lstm":
            # Gates reordered to i f o g and the sigmoid gates' rows halved, so that one tanh
            # over the whole step gives all four (sigmoid(x) = tanh(x/2)/2 + 1/2); halving is
            # exact in binary floating point.
            order = np.r_[0:2 * h, 3 * h:4 * h, 2 * h:3 * h]
            scale = np.r_[np.full(3 * h, 0.5, np.float32), np.ones(h, np.float32)]
            self.w_in = (w_ih[order] * scale[:, None]).T
            self.w_rec = (w_hh[order] * scale[:, None]).T
            self.bias = (b_ih + b_hh)[order] * scale
            self.b_rec = None
        elif cell == "gru":
            # The new-gate part of b_hh stays inside r * (W_hn h + b_hn).
            self.w_in, self.w_rec = w_ih.T, w_hh.T
            self.bias = b_ih + np.r_[b_hh[:2 * h], np.zeros(h, np.float32)]
            self.b_rec = np.r_[np.zeros(2 * h, np.float32), b_hh[2 * h:]]
        else:
            self.w_in, self.w_rec, self.bias, self.b_rec = w_ih.T, w_hh.T, b_ih + b_hh, None


def _reversal(lengths: np.ndarray, t: int) -> tuple[np.ndarray, np.ndarray]:
    """Index arrays that reverse each sequence within its own length (and back again)."""
    pos = np.arange(t)[None, :]
    idx = np.where(pos < lengths[:, None], lengths[:, None] - 1 - pos, pos)
    return np.arange(len(lengths))[:, None], idx


class Layer:
    """One recurrent layer, both directions' weights stacked for one matrix product per step."""

    def __init__(self, cell: str, hidden: int, directions: Sequence[_Direction]):
        self.cell, self.hidden, self.n_dir = cell, hidden, len(directions)
        self.w_in = np.ascontiguousarray(np.concatenate([d.w_in for d in directions], axis=1))
        self.bias = np.concatenate([d.bias for d in directions])
        self.w_rec = np.ascontiguousarray(np.stack([d.w_rec for d in directions]))   # (dirs, H, G)
        self.b_rec = None if directions[0].b_rec is None else np.stack([d.b_rec for d in directions])[:, None]


def recurrent_layer(x: np.ndarray, lengths: np.ndarray, layer: Layer) -> np.ndarray:
    """(B, T, D) -> (B, T, hidden * directions); the second direction runs backwards within
    each sequence's length, as torch's packed sequences do. Positions past a sequence's end
    hold values nothing reads."""
    b, t, _ = x.shape
    cell, n_dir, h = layer.cell, layer.n_dir, layer.hidden
    g = GATES[cell] * h
    w_rec, b_rec = layer.w_rec, layer.b_rec
    pre = (x.reshape(b * t, -1) @ layer.w_in + layer.bias).reshape(b, t, n_dir, g)
    rows, rev = _reversal(lengths, t)
    steps = np.empty((t, n_dir, b, g), np.float32)
    steps[:, 0] = pre[:, :, 0].transpose(1, 0, 2)
    if n_dir == 2:
        steps[:, 1] = pre[rows, rev, 1].transpose(1, 0, 2)
    state = np.zeros((n_dir, b, h), np.float32)
    memory = np.zeros((n_dir, b, h), np.float32)
    out = np.empty((t, n_dir, b, h), np.float32)
    rec = np.empty((n_dir, b, g), np.float32)
    for i in range(t):
        np.matmul(state, w_rec, out=rec)
        if cell == "lstm":
            rec += steps[i]
            np.tanh(rec, out=rec)
            gates = rec[..., :3 * h]
            gates *= 0.5
            gates += 0.5
            memory *= rec[..., h:2 * h]
            memory += rec[..., :h] * rec[..., 3 * h:]
            np.tanh(memory, out=out[i])
            out[i] *= rec[..., 2 * h:3 * h]
        elif cell == "gru":
            rec += b_rec
            xs = steps[i]
            rz = _sigmoid(xs[..., :2 * h] + rec[..., :2 * h])
            new = np.tanh(xs[..., 2 * h:] + rz[..., :h] * rec[..., 2 * h:])
            z = rz[..., h:]
            out[i] = (1.0 - z) * new + z * state
        else:
            np.tanh(steps[i] + rec, out=out[i])
        state = out[i]
    result = out.transpose(2, 0, 1, 3)                                # (B, T, dirs, H)
    if n_dir == 2:
        result = np.concatenate([result[:, :, 0], result[rows, rev, 1]], axis=-1)
    else:
        result = result[:, :, 0]
    return np.ascontiguousarray(result)


BACKENDS = ("auto", "onnx", "numpy")


class InferenceEncoder:
    """Characters + learned vectors + pretrained vectors -> recurrent layers, as ``models.Encoder``.

    ``backend``: ``numpy`` runs the step loop here; ``onnx`` the same layers in ONNX Runtime
    (``onnx_recurrent``); ``auto`` ONNX Runtime where it is installed."""

    def __init__(self, cfg: EncoderConfig, state: dict, pretrained: Optional[np.ndarray], unknown_word: int,
                 prefix: str = "encoder.", backend: str = "auto", threads: int = 1):
        if backend not in BACKENDS:
            raise ValueError(f"unknown inference backend {backend!r} (known: {', '.join(BACKENDS)})")
        self.cfg = cfg
        get = {k[len(prefix):]: np.asarray(v, np.float32) for k, v in state.items() if k.startswith(prefix)}
        self.word = get.get("word.weight") if cfg.word_dim else None
        self.pre = pretrained if pretrained is not None and pretrained.shape[1] > 1 else None
        self.char = None
        if cfg.char_dim:
            self.char = get["char.weight"]
            w = get["char_conv.weight"]                                 # (filters, char_dim, 3)
            self.char_kernel = w.transpose(2, 1, 0).reshape(-1, w.shape[0])
            self.char_bias = get["char_conv.bias"]
        suffixes = ("", "_reverse")[:2 if cfg.bidirectional else 1]
        weights = [[{n: get[f"rnn.{n}_l{layer}{suffix}"] for n in ("weight_ih", "weight_hh", "bias_ih", "bias_hh")}
                    for suffix in suffixes] for layer in range(cfg.layers)]
        self._rows: dict = {}
        self.unknown = unknown_word  # the learned vocabulary's <unk> id: such rows are not kept
        self.onnx = None
        if backend == "onnx" or (backend == "auto" and onnx_recurrent.available()):
            try:
                self.onnx = onnx_recurrent.OnnxRecurrent(cfg.cell, cfg.hidden, cfg.bidirectional, weights, threads)
            except ImportError:  # find_spec saw it, but it does not import: the numpy loop
                if backend == "onnx":
                    raise ValueError("backend onnx: onnx and onnxruntime do not import here") from None
        self.backend = "onnx" if self.onnx is not None else "numpy"
        # The step loop's weights only where it runs: ONNX Runtime holds its own copy.
        self.layers = [] if self.onnx is not None else [
            Layer(cfg.cell, cfg.hidden, [_Direction(cfg.cell, cfg.hidden, **d) for d in directions])
            for directions in weights]

    def inputs(self, f: Features) -> np.ndarray:
        """(B, T, input) of every view of every word. A word's row depends on the word alone:
        rows of words the model has vectors for are kept, so that a known word's character
        convolution runs once (the cache is bounded by the vocabularies, as the featurizer's,
        and by ``MAX_KEPT_ROWS``)."""
        b, t = f.words.shape
        keys = [(int(w), int(p), c.tobytes()) for w, p, c in
                zip(f.words.reshape(-1), f.pre.reshape(-1), f.chars.reshape(b * t, -1))]
        missing = [i for i, k in enumerate(keys) if k not in self._rows]
        if missing:
            rows = self._compute(Features(f.words.reshape(-1)[missing][:, None], f.pre.reshape(-1)[missing][:, None],
                                          f.chars.reshape(b * t, 1, -1)[missing], np.ones(len(missing), np.int64)))
            fresh = dict(zip(missing, rows[:, 0]))
            for i, row in fresh.items():
                if (keys[i][0] != self.unknown or keys[i][1]) and len(self._rows) < MAX_KEPT_ROWS:
                    self._rows[keys[i]] = row.copy()  # a view would keep the whole batch alive
            return np.stack([fresh[i] if i in fresh else self._rows[k] for i, k in enumerate(keys)]).reshape(b, t, -1)
        return np.stack([self._rows[k] for k in keys]).reshape(b, t, -1)

    def _compute(self, f: Features) -> np.ndarray:
        parts = []
        if self.word is not None:
            parts.append(self.word[f.words])
        if self.pre is not None:
            parts.append(self.pre[f.pre])
            parts.append((f.pre == 0).astype(np.float32)[..., None])
        if self.char is not None:
            b, t, c = f.chars.shape
            x = self.char[f.chars.reshape(b * t, c)]                    # (BT, C, E)
            padded = np.zeros((b * t, c + 2, x.shape[2]), np.float32)
            padded[:, 1:-1] = x
            windows = np.concatenate([padded[:, k:k + c] for k in range(3)], axis=2)
            conv = windows @ self.char_kernel + self.char_bias
            parts.append(np.maximum(conv, 0.0).max(axis=1).reshape(b, t, -1))
        return np.concatenate(parts, axis=-1).astype(np.float32, copy=False)

    def recurrent(self, x: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(per-token outputs, final states) of the recurrent layers."""
        if self.onnx is not None:
            return self.onnx(x, lengths)
        for layer in self.layers:
            x = recurrent_layer(x, lengths, layer)
        last = x[np.arange(len(lengths)), lengths - 1]
        h = self.cfg.hidden
        return x, (np.concatenate([last[:, :h], x[:, 0, h:]], axis=-1) if self.cfg.bidirectional else last)

    def outputs(self, f: Features) -> np.ndarray:
        """Per-token outputs (B, T, out)."""
        return self.recurrent(self.inputs(f), f.lengths)[0]

    def span_vector(self, out: np.ndarray, a: int, e: int) -> np.ndarray:
        """What the action head reads of the words [a, e) of one instruction's states ``out``
        (``models.Encoder.span_pool``): the forward state at the last word, the backward state
        at the first, and the max over the words."""
        last = out[e - 1]
        if self.cfg.bidirectional:
            h = out.shape[-1] // 2
            last = np.concatenate([last[:h], out[a, h:]])
        return np.concatenate([last, out[a:e].max(axis=0)])

    def pooled(self, f: Features) -> np.ndarray:
        """(B, 2 out): the final states and the max over each sequence's tokens."""
        x, final = self.recurrent(self.inputs(f), f.lengths)
        valid = np.arange(x.shape[1])[None, :] < f.lengths[:, None]
        return np.concatenate([final, np.where(valid[..., None], x, np.float32(PADDED)).max(axis=1)], axis=-1)


def _linear(state: dict, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(weight transposed, bias) of the linear layer ``name``: ``x @ w + b``."""
    return np.asarray(state[f"{name}.weight"], np.float32).T, np.asarray(state[f"{name}.bias"], np.float32)


class InferenceDetector:
    """Raw scores, one per label, for each phrase (``models.ActionDetector``)."""

    def __init__(self, encoder: InferenceEncoder, state: dict):
        self.encoder, self.state = encoder, state
        self.w, self.b = _linear(state, "out")

    def __call__(self, f: Features) -> np.ndarray:
        return self.encoder.pooled(f) @ self.w + self.b


class InferenceTagger:
    """IOB tags per token (``models.Tagger``), CRF or not, under the same constrained decoding."""

    def __init__(self, encoder: InferenceEncoder, state: dict, tags: Sequence[str], crf: bool = False):
        self.encoder, self.state, self.tags, self.crf = encoder, state, list(tags), crf
        self.w, self.b = _linear(state, "out")
        self.trans, self.start, self.end = iob_path(self.tags)
        if crf:
            self.trans = np.asarray(state["crf.transitions"], np.float32) + self.trans
            self.start = np.asarray(state["crf.start_transitions"], np.float32) + self.start
            self.end = np.asarray(state["crf.end_transitions"], np.float32)

    def emissions(self, f: Features) -> np.ndarray:
        return self.encoder.outputs(f) @ self.w + self.b

    def decode(self, f: Features, one_run_per_slot: bool = False) -> list[list[int]]:
        em = self.emissions(f)
        if not self.crf:
            em = log_softmax(em)
        return best_paths(em, f.lengths, self.trans, self.start, self.end, self.tags, one_run_per_slot)


def network_state(module) -> dict:
    """A torch module's trained weights as float32 arrays, without the frozen pretrained table."""
    return {k: v.detach().cpu().float().numpy() for k, v in module.state_dict().items()
            if ".pre.weight" not in k and not k.endswith("_mask")}


def from_modules(splitter, detector, taggers: dict, pretrained: Optional[np.ndarray], unknown_word: int,
                 backend: str = "auto", threads: int = 1):
    """(splitter, detector, taggers) to parse with, from trained torch modules."""
    def encoder(module, state):
        return InferenceEncoder(module.encoder.cfg, state, pretrained, unknown_word, backend=backend, threads=threads)

    s, d = network_state(splitter), network_state(detector)
    return (InferenceTagger(encoder(splitter, s), s, splitter.tags),
            InferenceDetector(encoder(detector, d), d),
            {k: InferenceTagger(encoder(t, st), st, t.tags, crf=t.crf is not None)
             for k, t in taggers.items() for st in [network_state(t)]})


class InferenceJoint:
    """``models.JointModel``: one encoder pass per instruction, then its three heads."""

    def __init__(self, encoder: InferenceEncoder, state: dict, split_tags: Sequence[str], slot_tags: Sequence[str]):
        self.encoder, self.state = encoder, state
        self.split_tags, self.slot_tags = list(split_tags), list(slot_tags)
        self.boundary, self.slots, self.action = (_linear(state, n) for n in ("boundary", "slots", "action"))
        self.split_path, self.slot_path = iob_path(self.split_tags), iob_path(self.slot_tags)

    def encode(self, f: Features) -> np.ndarray:
        """Per-word states (B, T, out) of the instructions in ``f``."""
        return self.encoder.outputs(f)

    def boundary_logprobs(self, out: np.ndarray, length: int) -> np.ndarray:
        """(1, length, tags): the boundary tags' log-probabilities of one instruction's words."""
        w, b = self.boundary
        return log_softmax(out[None, :length] @ w + b)

    def boundaries(self, out: np.ndarray, length: int) -> list[int]:
        """Boundary tag ids of one instruction's words (``out``: T x out)."""
        return best_paths(self.boundary_logprobs(out, length), [length], *self.split_path, self.split_tags)[0]

    def action_scores(self, out: np.ndarray, spans: Sequence[tuple[int, int]]) -> np.ndarray:
        """Raw action scores (spans, labels) of token spans of one instruction."""
        w, b = self.action
        # An empty phrase: no words, no evidence.
        rows = [self.encoder.span_vector(out, a, e) if e > a else np.zeros(w.shape[0], np.float32) for a, e in spans]
        return np.stack(rows) @ w + b if rows else np.zeros((0, len(b)), np.float32)

    def slot_logprobs(self, out: np.ndarray) -> np.ndarray:
        """(T, tags): the slot tags' log-probabilities of one instruction's words."""
        w, b = self.slots
        return log_softmax(out @ w + b)

    def slot_tags_of(self, out: np.ndarray, spans: Sequence[tuple[int, int]]) -> list[list[int]]:
        """Slot tag ids of each span, decoded on its own: no slot name begins twice in one."""
        return span_paths(self.slot_logprobs(out), spans, self.slot_path, self.slot_tags)


def mean_probabilities(logprobs: Sequence[np.ndarray]) -> np.ndarray:
    """The log of the members' mean probability of each tag: a tag one member is sure of and
    the others doubt keeps some weight, which a mean of log-probabilities would veto."""
    stacked = np.stack(logprobs)
    top = stacked.max(axis=0)
    return top + np.log(np.exp(stacked - top).mean(axis=0))


class InferenceEnsemble:
    """Joint networks of one config trained from different seeds (``training.members``),
    answering as one: each reads the instruction, their boundary and slot tag probabilities
    are averaged before the one constrained decoding, and their raw action scores are
    averaged, which the other-check was calibrated on."""

    def __init__(self, members: Sequence[InferenceJoint]):
        if len(members) < 2:
            raise ValueError("an ensemble needs at least two networks")
        first = members[0]
        if any(m.split_tags != first.split_tags or m.slot_tags != first.slot_tags for m in members):
            raise ValueError("the ensemble's networks do not share their tags")
        self.members = list(members)
        self.encoder, self.split_tags, self.slot_tags = first.encoder, first.split_tags, first.slot_tags
        self.split_path, self.slot_path = first.split_path, first.slot_path

    def encode(self, f: Features) -> np.ndarray:
        """(B, members, T, out): every member's per-word states."""
        return np.stack([m.encode(f) for m in self.members], axis=1)

    def boundaries(self, out: np.ndarray, length: int) -> list[int]:
        em = mean_probabilities([m.boundary_logprobs(o, length) for m, o in zip(self.members, out)])
        return best_paths(em, [length], *self.split_path, self.split_tags)[0]

    def action_scores(self, out: np.ndarray, spans: Sequence[tuple[int, int]]) -> np.ndarray:
        return np.mean([m.action_scores(o, spans) for m, o in zip(self.members, out)], axis=0)

    def slot_tags_of(self, out: np.ndarray, spans: Sequence[tuple[int, int]]) -> list[list[int]]:
        em = mean_probabilities([m.slot_logprobs(o) for m, o in zip(self.members, out)])
        return span_paths(em, spans, self.slot_path, self.slot_tags)


def joint_from_module(joint, pretrained: Optional[np.ndarray], unknown_word: int, backend: str = "auto",
                      threads: int = 1) -> InferenceJoint:
    """The joint network to parse with, from a trained ``models.JointModel`` of a recurrent
    encoder (a family with another encoder exports its own: ``Family.export``)."""
    state = network_state(joint)
    encoder = InferenceEncoder(joint.encoder.cfg, state, pretrained, unknown_word, backend=backend, threads=threads)
    return InferenceJoint(encoder, state, joint.split_tags, joint.slot_tags)
