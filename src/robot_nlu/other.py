"""Out-of-domain rejection: is a phrase's best in-domain action really what was asked?

``svm`` is the paper's method: an SVM on the detector's maximum raw in-domain score (raw, not
softmax, which the paper found worse). ``class`` is the alternative: the detector's explicit
``other`` label wins when it has the top score.
"""
from __future__ import annotations

import numpy as np
from sklearn.svm import SVC

METHODS = ("svm", "class")


def max_inside_score(scores: np.ndarray, n_actions: int) -> np.ndarray:
    return scores[:, :n_actions].max(axis=1, keepdims=True)


class OtherRejector:
    def __init__(self, n_actions: int, method: str = "svm", svm: SVC | None = None):
        if method not in METHODS:
            raise ValueError(f"unknown rejection method {method!r} (known: {', '.join(METHODS)})")
        self.n_actions, self.method, self.svm = n_actions, method, svm

    def fit(self, scores: np.ndarray, is_other: np.ndarray, seed: int = 0) -> "OtherRejector":
        svm = SVC(kernel="rbf", C=1.0, gamma="scale", class_weight="balanced", random_state=seed)
        svm.fit(max_inside_score(scores, self.n_actions), is_other.astype(int))
        self.svm = svm
        return self

    def reject(self, scores: np.ndarray, method: str | None = None) -> np.ndarray:
        """True where the phrase is out of the robot's repertoire."""
        method = method or self.method
        if len(scores) == 0:
            return np.zeros(0, bool)
        if method == "class":
            return scores.argmax(axis=1) == self.n_actions
        if self.svm is None:
            raise ValueError("the SVM rejector is not trained")
        return self.svm.predict(max_inside_score(scores, self.n_actions)).astype(bool)
