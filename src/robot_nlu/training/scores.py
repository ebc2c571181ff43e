"""What training measured, as the bundle's card shows it and its metrics.json keeps it: the
other-check's methods on generated test phrases and the end-to-end scores per gold set."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from typing import Optional

from robot_nlu.evaluation.metrics import Metrics


@dataclass(frozen=True)
class RejectionScore:
    accuracy: float
    other_recall: Optional[float]    # None: no out-of-domain phrase to reject
    inside_kept: Optional[float]     # None: no in-domain phrase to keep


@dataclass(frozen=True)
class TrainMetrics:
    """What training measured: its cost, the data sizes, the other-check methods on generated
    test phrases, and the end-to-end scores per gold set."""
    train_seconds: float
    embeddings_load_seconds: float
    sizes: dict[str, int]
    rejection: dict[str, RejectionScore]
    sets: dict[str, Metrics]
    rejection_method: str
    # The other-check's band of doubt and what falls in it on the test phrases ({"low", "high",
    # "asked_inside", "asked_outside", "errors_asked"}); empty for a bundle trained without it.
    band: dict = field(default_factory=dict)

    def to_json(self, failures: Optional[int] = None) -> dict:
        """As the bundle's metrics.json carries it."""
        return {**asdict(replace(self, sets={})), "sets": {k: m.to_json(failures) for k, m in self.sets.items()}}
