"""Out-of-domain rejection: is a phrase's best in-domain action really what was asked?

- ``svm``: the paper's method, an SVM on the detector's maximum raw in-domain score (raw, not
  softmax, which the paper found worse).
- ``svm_scores``: the same SVM on more of the raw scores: the best in-domain score, the
  explicit ``other`` score and the margin between the two best in-domain scores. A short
  in-domain phrase ("take the salt box") has a low top score but an even lower ``other``
  score, which the one-feature SVM cannot see.
- ``class``: the detector's explicit ``other`` label wins when it has the top score.

``auto`` picks, at training time, the method that rejects best on held-out generated phrases.
"""
from __future__ import annotations

import numpy as np
from sklearn.svm import SVC

METHODS = ("svm", "svm_scores", "class")


def max_inside_score(scores: np.ndarray, n_actions: int) -> np.ndarray:
    return scores[:, :n_actions].max(axis=1, keepdims=True)


def score_features(scores: np.ndarray, n_actions: int) -> np.ndarray:
    inside = np.sort(scores[:, :n_actions], axis=1)
    top = inside[:, -1:]
    margin = top - (inside[:, -2:-1] if n_actions > 1 else 0.0)
    return np.hstack([top, scores[:, n_actions:n_actions + 1], margin])


class OtherRejector:
    def __init__(self, n_actions: int, method: str = "svm"):
        if method not in METHODS + ("auto",):
            raise ValueError(f"unknown rejection method {method!r} (known: {', '.join(METHODS)}, auto)")
        self.n_actions, self.method = n_actions, method
        self.svms: dict[str, SVC] = {}

    def _features(self, scores, method):
        return max_inside_score(scores, self.n_actions) if method == "svm" else score_features(scores, self.n_actions)

    def fit(self, scores: np.ndarray, is_other: np.ndarray, seed: int = 0) -> "OtherRejector":
        order = np.random.default_rng(seed).permutation(len(scores))
        fit_idx, pick_idx = (order[: len(order) // 2], order[len(order) // 2:]) if self.method == "auto" else (order, order)
        for method in ("svm", "svm_scores"):
            svm = SVC(kernel="rbf", C=1.0, gamma="scale", class_weight="balanced", random_state=seed)
            svm.fit(self._features(scores[fit_idx], method), is_other[fit_idx].astype(int))
            self.svms[method] = svm
        if self.method == "auto":
            truth = is_other[pick_idx]
            accuracy = {m: float(np.mean(self.reject(scores[pick_idx], m) == truth)) for m in METHODS}
            self.method = max(METHODS, key=lambda m: (accuracy[m], -METHODS.index(m)))
            self.auto_accuracy = accuracy
            for method in ("svm", "svm_scores"):  # refit on all of it for use
                self.svms[method].fit(self._features(scores, method), is_other.astype(int))
        return self

    def reject(self, scores: np.ndarray, method: str | None = None) -> np.ndarray:
        """True where the phrase is out of the robot's repertoire."""
        method = method or self.method
        if len(scores) == 0:
            return np.zeros(0, bool)
        if method == "class":
            return scores.argmax(axis=1) == self.n_actions
        if method not in self.svms:
            raise ValueError(f"the {method} rejector is not trained")
        return self.svms[method].predict(self._features(scores, method)).astype(bool)
