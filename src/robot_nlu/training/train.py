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
from robot_nlu.nlu.inference import from_modules, joint_from_module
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
    check_output_folder(out_dir)
    t_start = time.perf_counter()
    tr = Trainer(cfg, splits, progress)
    n_act = len(tr.domain.actions)
    if cfg.architecture == "joint":
        parser, curves, test_scores = _train_joint(tr, cfg)
    else:
        parser, curves, test_scores = _train_separate(tr, cfg)
    train_seconds = time.perf_counter() - t_start
    rejector = parser.rejector

    test_ph = tr.phrases.get("test", tr.phrases["dev"])
    sets = {k: v for k, v in tr.splits.items() if k.startswith("test")}
    sets.update(evaluate_on or {})
    metrics = TrainMetrics(
        train_seconds=round(train_seconds, 1), embeddings_load_seconds=round(tr.emb.load_seconds, 2),
        sizes={k: len(v) for k, v in tr.splits.items()},
        rejection=rejection_scores(rejector, test_scores, np.array([e.label == n_act for e in test_ph])),
        sets={name: evaluate_parser(parser, gold) for name, gold in sets.items()},
        rejection_method=rejector.method)
    save(parser, out_dir, Provenance(asdict(cfg), metrics.to_json(STORED_FAILURES), curves, command, cfg.seed,
                                     render_card(tr.domain.name, cfg, metrics, command)))
    return metrics


def _train_separate(tr: Trainer, cfg: TrainConfig):
    """(parser, curves, detector scores of the test phrases) of the paper's three networks."""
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
    parser = Parser(tr.domain, tr.feat, tr.emb, *from_modules(splitter, detector, taggers, tr.emb.vectors,
                                                              tr.feat.unknown_word), rejector)
    return parser, curves, tr.scores(detector, tr.phrases.get("test", ph_dev))


def _train_joint(tr: Trainer, cfg: TrainConfig):
    """(parser, curves, action scores of the test phrases) of the joint model."""
    from robot_nlu.nlu.parser import JointParser
    if cfg.approach != 1 or cfg.crf:
        raise ValueError("the joint architecture has one slot head (approach 1) without a CRF")
    model, curve = tr.train_joint()
    n_act = len(tr.domain.actions)
    dev, test = tr.joint_set("dev"), tr.joint_set("test" if "test" in tr.splits else "dev")
    joint = joint_from_module(model, tr.emb.vectors, tr.feat.unknown_word)
    if joint.encoder.family == "minilm":
        # Calibrated on what ships: the int8 graph's scores, not the float32 model's.
        def scores(examples):
            return _span_scores(joint, tr.feat, examples)
    else:  # the recurrent networks ship as they were trained (float16 storage aside)
        def scores(examples):
            return tr.joint_outputs(model, examples)[1]
    is_other = np.array([x == n_act for e in dev for x in e.labels])
    rejector = OtherRejector(n_act, cfg.rejection).fit(scores(dev), is_other, cfg.seed)
    return JointParser(tr.domain, tr.feat, tr.emb, joint, rejector), {"joint": curve}, scores(test)


def _span_scores(joint, featurizer, examples, size: int = 64) -> np.ndarray:
    """The parser's raw action scores of each example's gold phrase spans, in order."""
    rows = []
    for i in range(0, len(examples), size):
        chunk = examples[i:i + size]
        states = joint.encode(featurizer.features([list(e.tokens) for e in chunk]))
        rows += [joint.action_scores(out, e.spans) for out, e in zip(states, chunk)]
    return np.concatenate(rows) if rows else np.zeros((0, len(joint.action[1])), np.float32)


def rejection_scores(rejector: OtherRejector, scores: np.ndarray, truth: np.ndarray) -> dict[str, RejectionScore]:
    """Each other-check method on detector scores whose truth (out of domain or not) is known."""
    out = {}
    for method in METHODS:
        rej = rejector.reject(scores, method)
        out[method] = RejectionScore(accuracy=float(np.mean(rej == truth)),
                                     other_recall=float(rej[truth].mean()) if truth.any() else None,
                                     inside_kept=float((~rej[~truth]).mean()) if (~truth).any() else None)
    return out
