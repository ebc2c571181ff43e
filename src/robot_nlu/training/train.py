"""Training a bundle: generate data, train splitter, detector, tagger(s) and the other-check,
measure, and save everything with its config, versions and metrics card."""
from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path
from typing import Optional

import numpy as np

from robot_nlu.evaluation.harness import evaluate_parser
from robot_nlu.nlu.bundle import Provenance, check_output_folder, save
from robot_nlu.nlu.family import family_named
from robot_nlu.nlu.parser import Parser
from robot_nlu.nlu.rejection import METHODS, OtherRejector
from robot_nlu.training.card import render_card
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.scores import RejectionScore, TrainMetrics
from robot_nlu.training.trainer import Trainer

# metrics.json keeps this many failing instructions per set; the card and the CLI never list more.
STORED_FAILURES = 20


def train(cfg: TrainConfig, out_dir: str | Path, splits: Optional[dict] = None, progress: bool = True,
          command: str = "", evaluate_on: Optional[dict] = None) -> TrainMetrics:
    # A config changed after it was loaded is checked again: a family that cannot average
    # networks would train one set and be described as several.
    problem = family_named(cfg.family).check(cfg)
    if problem:
        raise ValueError(f"family {cfg.family}: {problem}")
    check_output_folder(out_dir)
    t_start = time.perf_counter()
    tr = Trainer(cfg, splits, progress)
    n_act = len(tr.domain.actions)
    networks, rejector, curves, test_scores = family_named(cfg.family).train(tr, cfg)
    parser = Parser(tr.domain, tr.feat, tr.emb, networks, rejector)
    train_seconds = time.perf_counter() - t_start

    test_ph = tr.phrases.get("test", tr.phrases["dev"])
    # A bundle that learns every template has no held-out-template set to score.
    sets = {k: v for k, v in tr.splits.items() if k.startswith("test") and v}
    sets.update(evaluate_on or {})
    truth = np.array([e.label == n_act for e in test_ph])
    metrics = TrainMetrics(
        train_seconds=round(train_seconds, 1), embeddings_load_seconds=round(tr.emb.load_seconds, 2),
        sizes={k: len(v) for k, v in tr.splits.items()},
        rejection=rejection_scores(rejector, test_scores, truth),
        sets={name: evaluate_parser(parser, gold) for name, gold in sets.items()},
        rejection_method=rejector.method, band=band_scores(rejector, test_scores, truth))
    save(parser, out_dir, Provenance(asdict(cfg), metrics.to_json(STORED_FAILURES), curves, command, cfg.seed,
                                     render_card(tr.domain.name, cfg, metrics, command)))
    return metrics


def band_scores(rejector: OtherRejector, scores: np.ndarray, truth: np.ndarray) -> dict:
    """The band of doubt, and the shares of in-domain and out-of-domain phrases that fall in it
    (the robot asks about them), and of the other-check's wrong decisions."""
    acceptance = rejector.acceptance(scores)
    asked, wrong = rejector.unsure(acceptance), (acceptance <= 0) != truth

    def share(mask):
        return round(float(asked[mask].mean()), 4) if mask.any() else None
    return {"low": rejector.band[0], "high": rejector.band[1], "asked_inside": share(~truth),
            "asked_outside": share(truth), "errors_asked": share(wrong)}


def rejection_scores(rejector: OtherRejector, scores: np.ndarray, truth: np.ndarray) -> dict[str, RejectionScore]:
    """Each other-check method on detector scores whose truth (out of domain or not) is known."""
    out = {}
    for method in METHODS:
        rej = rejector.reject(scores, method)
        out[method] = RejectionScore(accuracy=float(np.mean(rej == truth)),
                                     other_recall=float(rej[truth].mean()) if truth.any() else None,
                                     inside_kept=float((~rej[~truth]).mean()) if (~truth).any() else None)
    return out
