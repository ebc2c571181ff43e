"""Training a bundle: generate data, train splitter, detector, tagger(s) and the other-check,
measure, and save everything with its config, versions and metrics card."""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Optional

import numpy as np

from robot_nlu.evaluation.harness import evaluate_parser
from robot_nlu.evaluation.metrics import Metrics
from robot_nlu.nlu.bundle import Provenance, check_output_folder, save
from robot_nlu.nlu.inference import from_modules
from robot_nlu.nlu.parser import Parser
from robot_nlu.nlu.rejection import METHODS, OtherRejector
from robot_nlu.training.card import render_card
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.trainer import Trainer

# metrics.json keeps this many failing instructions per set; the card and the CLI never list more.
STORED_FAILURES = 20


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

    def to_json(self, failures: Optional[int] = None) -> dict:
        """As the bundle's metrics.json carries it."""
        return {**asdict(replace(self, sets={})), "sets": {k: m.to_json(failures) for k, m in self.sets.items()}}


def train(cfg: TrainConfig, out_dir: str | Path, splits: Optional[dict] = None, progress: bool = True,
          command: str = "", evaluate_on: Optional[dict] = None) -> TrainMetrics:
    check_output_folder(out_dir)
    t_start = time.perf_counter()
    tr = Trainer(cfg, splits, progress)
    curves = {}
    splitter, curves["splitter"] = tr.train_splitter()
    detector, curves["detector"] = tr.train_detector()
    taggers, tagger_curves = tr.train_taggers(cfg.approach, cfg.crf)
    curves.update(tagger_curves)

    # Fitted on dev phrases: on the phrases it was trained on the detector is overconfident.
    n_act = len(tr.domain.actions)
    ph_dev = tr.phrases["dev"]
    is_other = np.array([e.label == n_act for e in ph_dev])
    rejector = OtherRejector(n_act, cfg.rejection).fit(tr.scores(detector, ph_dev), is_other, cfg.seed)

    parser = Parser(tr.domain, tr.feat, tr.emb, *from_modules(splitter, detector, taggers, tr.emb.vectors, tr.feat.unknown_word),
                    rejector)
    train_seconds = time.perf_counter() - t_start

    test_ph = tr.phrases.get("test", ph_dev)
    sets = {k: v for k, v in tr.splits.items() if k.startswith("test")}
    sets.update(evaluate_on or {})
    metrics = TrainMetrics(
        train_seconds=round(train_seconds, 1), embeddings_load_seconds=round(tr.emb.load_seconds, 2),
        sizes={k: len(v) for k, v in tr.splits.items()},
        rejection=rejection_scores(rejector, tr.scores(detector, test_ph), np.array([e.label == n_act for e in test_ph])),
        sets={name: evaluate_parser(parser, gold) for name, gold in sets.items()},
        rejection_method=rejector.method)
    save(parser, out_dir, Provenance(asdict(cfg), metrics.to_json(STORED_FAILURES), curves, command, cfg.seed,
                                     render_card(tr.domain.name, cfg, metrics, command)))
    return metrics


def rejection_scores(rejector: OtherRejector, scores: np.ndarray, truth: np.ndarray) -> dict[str, RejectionScore]:
    """Each other-check method on detector scores whose truth (out of domain or not) is known."""
    out = {}
    for method in METHODS:
        rej = rejector.reject(scores, method)
        out[method] = RejectionScore(accuracy=float(np.mean(rej == truth)),
                                     other_recall=float(rej[truth].mean()) if truth.any() else None,
                                     inside_kept=float((~rej[~truth]).mean()) if (~truth).any() else None)
    return out
