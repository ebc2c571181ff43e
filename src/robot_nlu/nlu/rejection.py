"""Out-of-domain rejection: is a phrase's best in-domain action really what was asked?

- ``svm``: the paper's method, an SVM on the detector's maximum raw in-domain score (raw, not
  softmax, which the paper found worse).
- ``svm_scores``: the same SVM on more of the raw scores: the best in-domain score, the
  explicit ``other`` score and the margin between the two best in-domain scores. A short
  in-domain phrase ("take the salt box") has a low top score but an even lower ``other``
  score, which the one-feature SVM cannot see.
- ``class``: the detector's explicit ``other`` label wins when it has the top score.
- ``margin``: the same two scores, best in-domain against ``other``, with the boundary moved
  to the most accepting cut at which at most ``TARGET_ACCEPTANCE`` of the calibration's
  out-of-domain phrases are accepted: trained with real out-of-domain requests, the ``other``
  score of a request of an unseen kind is often second by a small margin, and a boundary drawn
  on held-out scenarios sees that. Calibration's in-domain phrases are mostly generated, and
  far from any cut; an error rate weighing both sides alike moved the cut far into real
  commands, so the cut holds the out-of-domain side to its target and accepts all else.

Each method gives an *acceptance*: positive where the phrase is in the repertoire, the further
from zero the surer. Near zero is the band of doubt (``band``): drawn on the calibration
phrases so that at most ``ASK_SHARE`` of the in-domain phrases it accepts, and of the
out-of-domain ones it refuses, fall inside it. There the robot asks before it acts or refuses.
The share holds for all calibration phrases and, on its own, for those people said (real
commands and requests, not generated ones): a generated phrase is accepted far more surely than
a person's command, so a band drawn on all of them alone reached into ordinary commands, by
how much depending on the draw of the generator.

``auto`` picks, at training time, the method that rejects best on held-out generated phrases.

scikit-learn fits the SVMs; what is kept, used and saved is only their arrays (support
vectors, dual coefficients, intercept, gamma), evaluated here with numpy. A bundle's rejector
is therefore ``rejector.json`` plus ``rejector.npz`` read without pickle: loading a model
folder someone sent must never run code.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

METHODS = ("svm", "svm_scores", "class", "margin")
SVM_METHODS = ("svm", "svm_scores")
JSON_FILE, ARRAYS_FILE = "rejector.json", "rejector.npz"
# The most a rejector's files may hold (a fitted SVM keeps a few thousand support vectors of
# one to three features: kilobytes), and the most actions it may be made for.
MAX_JSON_BYTES, MAX_ARRAYS_BYTES = 1 << 20, 16 << 20
MAX_ACTIONS = 1000
# The most of its sure decisions a band of doubt may turn into questions, on each side: a robot
# that asks one command in twenty is bearable, one that asks every other one is not.
ASK_SHARE = 0.05
# The fewest phrases people said, on one side of the boundary, whose share may narrow the
# band: the 5 % of a handful is one phrase, no evidence of where people's commands lie.
FEWEST_SAID = 20
# The share of the calibration's out-of-domain phrases the margin method may accept: below the
# 0.05 a robot should keep to on requests of kinds nobody calibrated on, which fare worse.
TARGET_ACCEPTANCE = 0.02
# Where an SVM has seen no phrase (below every support vector's best score): a sure refusal.
NO_EVIDENCE = -1e6


def max_inside_score(scores: np.ndarray, n_actions: int) -> np.ndarray:
    return scores[:, :n_actions].max(axis=1, keepdims=True)


def score_features(scores: np.ndarray, n_actions: int) -> np.ndarray:
    inside = np.sort(scores[:, :n_actions], axis=1)
    top = inside[:, -1:]
    margin = top - (inside[:, -2:-1] if n_actions > 1 else 0.0)
    return np.hstack([top, scores[:, n_actions:n_actions + 1], margin])


def class_margin(scores: np.ndarray, n_actions: int) -> np.ndarray:
    """The best in-domain score less the ``other`` score, one per phrase."""
    return scores[:, :n_actions].max(axis=1) - scores[:, n_actions]


def acceptance_threshold(values: np.ndarray, is_other: np.ndarray, target: float = TARGET_ACCEPTANCE) -> float:
    """The lowest cut on ``values`` (in domain above it) above which at most ``target`` of the
    out-of-domain values lie; halfway to the next value, so that a close one is not on the edge."""
    outside = np.sort(values[is_other])
    if not len(outside):
        return 0.0
    allowed = int(np.floor(len(outside) * target + 1e-9))
    cut = outside[len(outside) - 1 - allowed]
    above = values[values > cut]
    return float((cut + above.min()) / 2) if len(above) else float(cut)


def _band_edges(acceptance: np.ndarray, is_other: np.ndarray, share: float,
                fewest: int = 1) -> tuple[Optional[float], Optional[float]]:
    """(low, high), each None where fewer than ``fewest`` phrases are on its side."""
    accepted = np.sort(acceptance[~is_other & (acceptance > 0)])
    refused = np.sort(acceptance[is_other & (acceptance <= 0) & (acceptance > NO_EVIDENCE)])
    high = float(accepted[int(len(accepted) * share)]) if len(accepted) >= fewest else None
    low = float(refused[-1 - int(len(refused) * share)]) if len(refused) >= fewest else None
    return low, high


def doubt_band(acceptance: np.ndarray, is_other: np.ndarray, share: float = ASK_SHARE,
               said: Optional[np.ndarray] = None) -> tuple[float, float]:
    """(low, high) around zero: at most ``share`` of the accepted in-domain phrases lie in
    [0, high), and of the refused out-of-domain ones in (low, 0); where ``said`` marks the
    phrases people said, the same holds for them alone, on a side with at least
    ``FEWEST_SAID`` of them."""
    low, high = _band_edges(acceptance, is_other, share)
    if said is not None:
        said = np.asarray(said, bool)
        said_low, said_high = _band_edges(acceptance[said], is_other[said], share, FEWEST_SAID)
        low = low if said_low is None else max(low, said_low)
        high = high if said_high is None else min(high, said_high)
    return min(low or 0.0, 0.0), max(high or 0.0, 0.0)


def _features(scores: np.ndarray, n_actions: int, method: str) -> np.ndarray:
    return max_inside_score(scores, n_actions) if method == "svm" else score_features(scores, n_actions)


@dataclass
class RbfSvm:
    """A fitted two-class RBF-kernel SVM as plain arrays; ``classes[1]`` where the decision is positive."""
    support_vectors: np.ndarray  # (n_sv, n_features)
    dual_coef: np.ndarray        # (n_sv,)
    intercept: float
    gamma: float
    classes: tuple[int, int]

    @classmethod
    def from_sklearn(cls, svc) -> "RbfSvm":
        # sklearn already flips libsvm's signs for two classes, so that its public dual_coef_
        # and intercept_ give decision_function: positive means classes_[1].
        return cls(np.asarray(svc.support_vectors_, np.float64), np.asarray(svc.dual_coef_, np.float64)[0],
                   float(svc.intercept_[0]), float(svc._gamma), tuple(int(c) for c in svc.classes_))

    def decision_function(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, np.float64)
        sv = self.support_vectors
        sq = (x * x).sum(1)[:, None] + (sv * sv).sum(1)[None, :] - 2.0 * x @ sv.T
        return np.exp(-self.gamma * np.maximum(sq, 0.0)) @ self.dual_coef + self.intercept

    def predict(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(self.classes)[(self.decision_function(x) > 0).astype(int)]


class OtherRejector:
    def __init__(self, n_actions: int, method: str = "svm"):
        if method not in METHODS + ("auto",):
            raise ValueError(f"unknown rejection method {method!r} (known: {', '.join(METHODS)}, auto)")
        self.n_actions, self.method = n_actions, method
        self.svms: dict[str, RbfSvm] = {}
        self.threshold = 0.0                    # the margin method's cut
        self.band: tuple[float, float] = (0.0, 0.0)

    def fit(self, scores: np.ndarray, is_other: np.ndarray, seed: int = 0,
            said: Optional[np.ndarray] = None) -> "OtherRejector":
        """Fitted on calibration phrases' raw scores; ``said`` marks those people said (see
        ``doubt_band``)."""
        order = np.random.default_rng(seed).permutation(len(scores))
        fit_idx, pick_idx = (order[: len(order) // 2], order[len(order) // 2:]) if self.method == "auto" else (order, order)
        self._fit_svms(scores[fit_idx], is_other[fit_idx], seed)
        if self.method == "auto":
            truth = is_other[pick_idx]
            accuracy = {m: float(np.mean(self.reject(scores[pick_idx], m) == truth)) for m in METHODS}
            self.method = max(METHODS, key=lambda m: (accuracy[m], -METHODS.index(m)))
            self.auto_accuracy = accuracy
            self._fit_svms(scores, is_other, seed)  # refit on all of it for use
        self.band = doubt_band(self.acceptance(scores), is_other, said=said)
        return self

    def _fit_svms(self, scores: np.ndarray, is_other: np.ndarray, seed: int):
        from sklearn.svm import SVC
        for method in SVM_METHODS:
            svm = SVC(kernel="rbf", C=1.0, gamma="scale", class_weight="balanced", random_state=seed)
            svm.fit(_features(scores, self.n_actions, method), is_other.astype(int))
            self.svms[method] = RbfSvm.from_sklearn(svm)
        self.threshold = -acceptance_threshold(class_margin(scores, self.n_actions), is_other)

    def acceptance(self, scores: np.ndarray, method: str | None = None) -> np.ndarray:
        """How far in the repertoire each phrase is: positive in, zero or less out."""
        method = method or self.method
        if len(scores) == 0:
            return np.zeros(0)
        if method == "class":
            return class_margin(scores, self.n_actions)
        if method == "margin":
            return class_margin(scores, self.n_actions) + self.threshold
        if method not in self.svms:
            raise ValueError(f"the {method} rejector is not trained")
        svm, x = self.svms[method], _features(scores, self.n_actions, method)
        sign = 1.0 if svm.classes[1] == 0 else -1.0  # positive decision means classes[1]
        # Below every support vector's best in-domain score the SVM has seen nothing, and an
        # RBF kernel there answers with its intercept alone: no evidence for an action.
        return np.where(x[:, 0] < svm.support_vectors[:, 0].min(), NO_EVIDENCE, sign * svm.decision_function(x))

    def reject(self, scores: np.ndarray, method: str | None = None) -> np.ndarray:
        """True where the phrase is out of the robot's repertoire."""
        return self.acceptance(scores, method) <= 0

    def unsure(self, acceptance: np.ndarray) -> np.ndarray:
        """True where an acceptance lies in the band of doubt."""
        low, high = self.band
        return (acceptance > low) & (acceptance < high)

    # ---- on disk: JSON and a pickle-free .npz ----------------------------------------------
    def save(self, folder: str | Path) -> list[str]:
        folder = Path(folder)
        meta = {"method": self.method, "n_actions": self.n_actions, "threshold": self.threshold,
                "band": list(self.band),
                "svms": {m: {"intercept": s.intercept, "gamma": s.gamma, "classes": list(s.classes)}
                         for m, s in self.svms.items()}}
        if hasattr(self, "auto_accuracy"):
            meta["auto_accuracy"] = self.auto_accuracy
        (folder / JSON_FILE).write_text(json.dumps(meta, indent=2) + "\n")
        arrays = {}
        for m, s in self.svms.items():
            arrays[f"{m}.support_vectors"], arrays[f"{m}.dual_coef"] = s.support_vectors, s.dual_coef
        np.savez(folder / ARRAYS_FILE, **arrays)
        return [JSON_FILE, ARRAYS_FILE]

    @classmethod
    def load(cls, folder: str | Path) -> "OtherRejector":
        """Reads what ``save`` wrote; anything else is a ValueError naming the file."""
        from robot_nlu.nlu.files import read_regular
        folder = Path(folder)
        meta_path, arrays_path = folder / JSON_FILE, folder / ARRAYS_FILE
        return cls.from_bytes(read_regular(meta_path, MAX_JSON_BYTES), read_regular(arrays_path, MAX_ARRAYS_BYTES),
                              folder)

    @classmethod
    def from_bytes(cls, meta_bytes: bytes, arrays_bytes: bytes, folder: str | Path) -> "OtherRejector":
        """``load`` of the two files' contents, read by the caller (a bundle's checked loader);
        ``folder`` names them in messages."""
        from robot_nlu.nlu.files import UnsafeFile, npz_arrays
        meta_path, arrays_path = Path(folder) / JSON_FILE, Path(folder) / ARRAYS_FILE
        try:
            meta = json.loads(meta_bytes.decode("utf-8"))
        except (ValueError, RecursionError) as exc:
            raise ValueError(f"{meta_path}: not JSON ({exc})") from None
        if not isinstance(meta, dict) or not isinstance(meta.get("svms"), dict):
            raise ValueError(f"{meta_path}: not a rejector (needs 'method', 'n_actions' and 'svms')")
        n_actions = meta.get("n_actions")
        if not isinstance(n_actions, int) or isinstance(n_actions, bool) or not 1 <= n_actions <= MAX_ACTIONS:
            raise ValueError(f"{meta_path}: 'n_actions' must be a whole number from 1 to {MAX_ACTIONS}, "
                             f"got {n_actions!r}")
        if meta.get("method") not in METHODS:
            raise ValueError(f"{meta_path}: unknown rejection method {meta.get('method')!r}")
        rejector = cls(n_actions, meta["method"])
        # Files written before the margin method and the band: neither moves a decision.
        threshold, band = meta.get("threshold", 0.0), meta.get("band", [0.0, 0.0])
        if not _finite(threshold) or not (isinstance(band, list) and len(band) == 2 and all(map(_finite, band))
                                         and band[0] <= 0 <= band[1]):
            raise ValueError(f"{meta_path}: 'threshold' must be a number and 'band' two numbers, "
                             f"[low <= 0, high >= 0]")
        rejector.threshold, rejector.band = float(threshold), (float(band[0]), float(band[1]))
        if "auto_accuracy" in meta:
            rejector.auto_accuracy = meta["auto_accuracy"]
        try:
            arrays = npz_arrays(arrays_bytes, MAX_ARRAYS_BYTES)
        except UnsafeFile as exc:
            if not arrays_bytes.startswith(b"PK\x03\x04"):
                raise ValueError(f"{arrays_path}: {exc}") from None
            raise ValueError(f"{arrays_path}: not a rejector's arrays ({exc})") from None
        try:
            for m, spec in meta["svms"].items():
                rejector.svms[m] = _svm_from_disk(m, spec, arrays, n_actions)
        except (ValueError, KeyError, TypeError) as exc:
            raise ValueError(f"{arrays_path}: not a rejector's arrays ({exc})") from None
        missing = [m for m in SVM_METHODS if m not in rejector.svms]
        if missing:
            raise ValueError(f"{meta_path}: no {', '.join(missing)} SVM")
        return rejector


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and bool(np.isfinite(v))


def _svm_from_disk(method: str, spec: dict, arrays, n_actions: int) -> RbfSvm:
    if method not in SVM_METHODS:
        raise ValueError(f"unknown SVM {method!r}")
    n_features = _features(np.zeros((1, n_actions + 1)), n_actions, method).shape[1]
    sv = arrays[f"{method}.support_vectors"]
    coef = arrays[f"{method}.dual_coef"]
    # Numbers of the right shapes only: np.load without pickle gives no objects, but a file
    # could still hold strings or arrays that do not fit together.
    if sv.dtype.kind != "f" or coef.dtype.kind != "f" or sv.ndim != 2 or sv.shape[1] != n_features \
            or coef.shape != (sv.shape[0],):
        raise ValueError(f"{method}: support vectors {sv.dtype}{list(sv.shape)} and dual coefficients "
                         f"{coef.dtype}{list(coef.shape)} do not fit {n_features} features")
    classes = tuple(int(c) for c in spec["classes"])
    if len(classes) != 2:
        raise ValueError(f"{method}: a two-class SVM needs two classes, got {list(classes)}")
    return RbfSvm(sv.astype(np.float64), coef.astype(np.float64), float(spec["intercept"]),
                  float(spec["gamma"]), classes)
