"""Training a bundle: generate data, train splitter, detector, tagger(s) and the other-check,
measure, and save everything with its config, versions and metrics card."""
from __future__ import annotations

import copy
import json
import math
import random
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Optional

import numpy as np
import torch
from tqdm import tqdm

from .arena import load_arena
from .bundle import write_manifest
from .domain import Domain, load_domain
from .embeddings import Vocabulary, char_vocabulary, load_embeddings
from .evaluation import evaluate, scoring_for
from .generator.dataset import DatasetConfig, build_splits
from .generator.grammar import load_grammar
from .generator.sampler import SamplerConfig
from .models import CELLS, ActionDetector, Encoder, EncoderConfig, Featurizer, Tagger, frozen_table, trained_state
from .other import METHODS, OtherRejector
from .pipeline import SHARED, SPLIT_TAGS, Parser
from .types import Instruction
from .yamlfile import Checker, load_yaml


@dataclass
class TrainConfig:
    domain: str = "gpsr"
    arena: str = "default"
    seed: int = 1
    data: dict = field(default_factory=lambda: {"train": 20000, "dev": 2000, "test": 3000, "noise": 0.02})
    embeddings: dict = field(default_factory=lambda: {"kind": "glove", "cap": 50000})
    approach: int = 1            # 1: one tagger, disallowed slots dropped; 2: one tagger per action
    crf: bool = False
    rejection: str = "auto"      # svm (the paper's), svm_scores, class (explicit other label), or auto
    models: dict = field(default_factory=lambda: {
        "splitter": {"hidden": 96}, "detector": {"hidden": 128}, "tagger": {"hidden": 128}})
    training: dict = field(default_factory=lambda: {
        "epochs": 6, "batch_size": 64, "lr": 0.002, "patience": 2, "word_dropout": 0.1,
        "min_count": 2, "threads": 2})

    @classmethod
    def load(cls, path: str | Path, **overrides) -> "TrainConfig":
        data = load_yaml(path)
        check = Checker(path)
        if not isinstance(data, dict):
            check.fail(data, None, "a training config must be a mapping")
        cfg = cls(**_merged(check, data, SETTINGS, asdict(cls())))
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        return cfg


# What each setting may be, so that a wrong one is refused with its file, line and key before
# any data is generated: (type, test, what the message says it must be).
def _whole(low: int):
    return (int, lambda v: v >= low, f"a whole number, at least {low}")


def _one_of(*values):
    return (type(values[0]), lambda v: v in values, "one of " + ", ".join(map(str, values)))


_SHARE = (float, lambda v: 0 <= v < 1, "a number from 0 up to (not including) 1")
_TEXT = (str, lambda v: bool(v.strip()), "a non-empty string")
_FLAG = (bool, lambda v: True, "true or false")
_ENCODER = {"cell": _one_of(*CELLS), "layers": _whole(1), "hidden": _whole(1), "bidirectional": _FLAG,
            "word_dim": _whole(0), "char_dim": _whole(0), "char_filters": _whole(1), "dropout": _SHARE}
SETTINGS = {
    "domain": _TEXT, "arena": _TEXT, "seed": _whole(0), "approach": _one_of(1, 2), "crf": _FLAG,
    "rejection": _one_of(*METHODS, "auto"),
    "data": {"train": _whole(1), "dev": _whole(1), "test": _whole(1),
             "noise": (float, lambda v: 0 <= v <= 1, "a number from 0 to 1")},
    "embeddings": {"kind": _one_of("onehot", "glove", "file"), "cap": _whole(0), "path": _TEXT},
    "models": {name: _ENCODER for name in ("splitter", "detector", "tagger")},
    "training": {"epochs": _whole(1), "batch_size": _whole(1), "lr": (float, lambda v: v > 0, "a number above 0"),
                 "patience": _whole(1), "word_dropout": _SHARE, "min_count": _whole(1), "threads": _whole(1)},
}


def _merged(check: Checker, mapping: dict, rules: dict, default: dict, where: str = "") -> dict:
    """``default`` updated with a config mapping, each value checked against its rule."""
    out = dict(default)
    for key, value in mapping.items():
        name = f"{where}.{key}" if where else str(key)
        rule = rules.get(key)
        if rule is None:
            check.fail(mapping, key, f"unknown training setting '{name}' (known: {', '.join(rules)})")
        if isinstance(rule, dict):
            if not isinstance(value, dict):
                check.fail(mapping, key, f"'{name}' must be a mapping")
            out[key] = _merged(check, value, rule, out.get(key) or {}, name)
        else:
            out[key] = _checked(check, mapping, key, rule, name)
    return out


def _checked(check: Checker, mapping: dict, key, rule: tuple, name: str):
    kind, test, must_be = rule
    value = mapping[key]
    if kind is float and isinstance(value, str):  # YAML 1.1 reads 1e-3 (no dot) as a string
        try:
            value = float(value)
        except ValueError:
            pass
    if kind is bool:
        fits = isinstance(value, bool)
    else:
        fits = not isinstance(value, bool) and isinstance(value, (int, float) if kind is float else kind)
    if not fits or not test(value):
        check.fail(mapping, key, f"'{name}' must be {must_be}, got {value!r}")
    return float(value) if kind is float else value


def _seed(seed: int):
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def _batches(examples, size, rng, by_length):
    # Similar lengths together: far less padding through the recurrent layers on a CPU.
    order = sorted(range(len(examples)), key=lambda i: (by_length(examples[i]), rng.random()))
    chunks = [order[i:i + size] for i in range(0, len(order), size)]
    rng.shuffle(chunks)
    return chunks


def fit(name: str, model: torch.nn.Module, examples: list, loss_fn: Callable, score_fn: Callable,
        tcfg: dict, seed: int, progress: bool, by_length=lambda e: len(e[0])) -> list[dict]:
    """Adam with early stopping on the dev score; keeps the best epoch's weights."""
    opt = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=tcfg["lr"])
    rng = random.Random(seed)
    best, best_state, bad, curve = -1.0, None, 0, []
    for epoch in range(1, tcfg["epochs"] + 1):
        model.train()
        t0, total, n = time.perf_counter(), 0.0, 0
        chunks = _batches(examples, tcfg["batch_size"], rng, by_length)
        bar = tqdm(chunks, desc=f"{name} epoch {epoch}", disable=not progress, leave=False,
                   file=sys.stderr, unit="batch")
        for chunk in bar:
            loss = loss_fn(model, [examples[i] for i in chunk], True)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            opt.step()
            total, n = total + loss.item(), n + 1
            if n % 20 == 0:
                bar.set_postfix(loss=f"{total / n:.4f}")
        model.eval()
        score = score_fn(model)
        curve.append({"epoch": epoch, "loss": total / max(n, 1), "dev": score,
                      "seconds": time.perf_counter() - t0})
        if progress:
            print(f"  {name} epoch {epoch}: loss {total / max(n, 1):.4f} dev {score:.4f} "
                  f"({curve[-1]['seconds']:.1f} s)", file=sys.stderr)
        if score > best + 1e-5:
            best, best_state, bad = score, copy.deepcopy(model.state_dict()), 0
        else:
            bad += 1
            if bad >= tcfg["patience"]:
                break
        if best >= 1.0:
            break
    model.load_state_dict(best_state)
    return curve


def phrase_examples(instructions: list[Instruction], domain: Domain, tag_index: dict) -> list:
    """(phrase tokens, label id, tag ids) for every command; mentions stay tagged in other phrases."""
    labels = {a: i for i, a in enumerate(domain.labels)}
    out = []
    for ins in instructions:
        tags = list(ins.tags)
        for a, b, name in ins.mentions:
            tags[a:b] = [f"B-{name}"] + [f"I-{name}"] * (b - a - 1)
        for (a, b), cmd in zip(ins.spans, ins.commands):
            out.append((ins.tokens[a:b], labels[cmd.action], [tag_index[t] for t in tags[a:b]]))
    return out


def split_examples(instructions: list[Instruction]) -> list:
    out = []
    for ins in instructions:
        tags = [0] * len(ins.tokens)
        for a, b in ins.spans:
            tags[a] = 1
            for i in range(a + 1, b):
                tags[i] = 2
        out.append((ins.tokens, tags))
    return out


def _gold_tensor(seqs):
    t = max(1, max(len(s) for s in seqs))
    out = torch.zeros((len(seqs), t), dtype=torch.long)
    for i, s in enumerate(seqs):
        out[i, :len(s)] = torch.tensor(s, dtype=torch.long)
    return out


def _decode_all(model: Tagger, feat: Featurizer, seqs, size=256):
    out = []
    for i in range(0, len(seqs), size):
        out += model.decode(feat.batch(seqs[i:i + size]))
    return out


def _scores_all(model: ActionDetector, feat: Featurizer, seqs, size=512) -> np.ndarray:
    with torch.inference_mode():
        parts = [model(feat.batch(seqs[i:i + size])).numpy() for i in range(0, len(seqs), size)]
    return np.concatenate(parts) if parts else np.zeros((0, 1))


def make_splits(cfg: TrainConfig, domain: Domain, arena) -> dict:
    d = cfg.data
    return build_splits(load_grammar(domain), arena, DatasetConfig(
        train=d["train"], dev=d["dev"], test=d["test"], seed=cfg.seed,
        sampler=SamplerConfig(noise_rate=d.get("noise", 0.0))))


class Trainer:
    """Everything the networks of one bundle share: data, vocabularies, word vectors, settings.
    The report reuses it to train single networks for the paper's tables."""

    def __init__(self, cfg: TrainConfig, splits: Optional[dict] = None, progress: bool = True,
                 embeddings=None):
        _seed(cfg.seed)
        torch.set_num_threads(int(cfg.training.get("threads", 2)))
        self.cfg, self.progress = cfg, progress
        self.domain = load_domain(cfg.domain)
        self.arena = load_arena(cfg.arena)
        self.splits = splits if splits is not None else make_splits(cfg, self.domain, self.arena)
        self.tcfg = cfg.training
        self.rng = np.random.default_rng(cfg.seed)
        train_set = self.splits["train"]
        self.words = Vocabulary.build((t for ins in train_set for t in ins.tokens), self.tcfg["min_count"])
        arena_words = {w for vs in self.arena.lists().values() for v in vs for w in v.split()}
        self.emb = embeddings or load_embeddings(cfg.embeddings["kind"], cfg.embeddings.get("cap", 50000),
                                                 sorted(set(self.words.words) | arena_words),
                                                 cfg.embeddings.get("path"))
        self.feat = Featurizer(self.words, self.emb.vocab, char_vocabulary())
        self.table = frozen_table(self.emb.vectors)
        self.slot_tags = list(self.domain.iob_tags())
        self.tag_index = {t: i for i, t in enumerate(self.slot_tags)}
        self.phrases = {name: phrase_examples(data, self.domain, self.tag_index)
                        for name, data in self.splits.items() if name in ("train", "dev", "test", "test_vocab")}

    def encoder(self, name: str, override: Optional[dict] = None) -> Encoder:
        settings = {**self.cfg.models[name], **(override or {})}
        return Encoder(EncoderConfig.from_dict(settings), len(self.words), len(self.feat.chars), self.table)

    def _fit(self, name, model, train_ex, loss, score, scale: float = 1.0):
        tcfg = {**self.tcfg, "epochs": math.ceil(self.tcfg["epochs"] * scale),
                "patience": math.ceil(self.tcfg["patience"] * scale)}
        return fit(name, model, train_ex, loss, score, tcfg, self.cfg.seed, self.progress)

    def _tag_loss(self, model, chunk, training):
        b = self.feat.batch([e[0] for e in chunk], self.tcfg["word_dropout"] if training else 0.0, self.rng)
        return model.loss(b, _gold_tensor([e[-1] for e in chunk]))

    def train_splitter(self, override=None):
        tr, dv = split_examples(self.splits["train"]), split_examples(self.splits["dev"])
        model = Tagger(self.encoder("splitter", override), SPLIT_TAGS)

        def score(m):
            pred = _decode_all(m, self.feat, [e[0] for e in dv])
            return float(np.mean([p == g for p, (_, g) in zip(pred, dv)]))
        return model, self._fit("splitter", model, tr, self._tag_loss, score)

    def train_detector(self, override=None):
        dv = self.phrases["dev"]
        model = ActionDetector(self.encoder("detector", override), len(self.domain.labels))

        def loss(m, chunk, training):
            b = self.feat.batch([e[0] for e in chunk], self.tcfg["word_dropout"] if training else 0.0, self.rng)
            return torch.nn.functional.cross_entropy(m(b), torch.tensor([e[1] for e in chunk]))

        def score(m):
            return self.action_accuracy(m, dv)
        return model, self._fit("detector", model, self.phrases["train"], loss, score)

    def action_accuracy(self, detector, examples) -> float:
        scores = _scores_all(detector, self.feat, [e[0] for e in examples])
        return float(np.mean(scores.argmax(1) == np.array([e[1] for e in examples])))

    def train_taggers(self, approach: int, crf: bool, override=None):
        tr_all, dv_all = self.phrases["train"], self.phrases["dev"]
        if approach == 1:
            groups = {SHARED: (tr_all, dv_all)}
        elif approach == 2:
            groups = {label: ([e for e in tr_all if e[1] == i], [e for e in dv_all if e[1] == i])
                      for i, label in enumerate(self.domain.labels)}
        else:
            raise ValueError(f"approach must be 1 or 2, got {approach!r}")
        taggers, curves = {}, {}
        for key, (tr, dv) in groups.items():
            if not tr:
                continue
            tagger = Tagger(self.encoder("tagger", override), self.slot_tags, crf=crf)
            dv = dv or tr
            # A per-action tagger sees a fraction of the phrases; counted in epochs, its budget and
            # its patience would be a fraction of the shared tagger's updates, and approach 2
            # would lose on training budget, not on its design.
            scale = min(len(tr_all) / len(tr), 10.0)

            def score(m, dv=dv):
                pred = _decode_all(m, self.feat, [e[0] for e in dv])
                return float(np.mean([p == e[2] for p, e in zip(pred, dv)]))
            curves[f"tagger[{key}]"] = self._fit(f"tagger[{key}]", tagger, tr, self._tag_loss, score, scale)
            taggers[key] = tagger
        return taggers, curves

    def slot_f1(self, taggers: dict, examples) -> float:
        """seqeval F1 of the tagger(s) over phrases (approach 2 picks the tagger by gold action)."""
        from seqeval.metrics import f1_score
        gold, pred = [], []
        labels = self.domain.labels
        groups: dict = {}
        for i, e in enumerate(examples):
            key = labels[e[1]] if SHARED not in taggers else SHARED
            groups.setdefault(key if key in taggers else SHARED, []).append(i)
        out = [None] * len(examples)
        for key, idx in groups.items():
            if key not in taggers:
                for i in idx:
                    out[i] = [0] * len(examples[i][0])
                continue
            for i, path in zip(idx, _decode_all(taggers[key], self.feat, [examples[i][0] for i in idx])):
                out[i] = path
        for e, path in zip(examples, out):
            gold.append([self.slot_tags[t] for t in e[2]])
            pred.append([self.slot_tags[t] for t in path])
        return float(f1_score(gold, pred))


def train(cfg: TrainConfig, out_dir: str | Path, splits: Optional[dict] = None, progress: bool = True,
          command: str = "", evaluate_on: Optional[dict] = None) -> dict:
    t_start = time.perf_counter()
    tr = Trainer(cfg, splits, progress)
    domain, feat = tr.domain, tr.feat
    curves = {}
    splitter, curves["splitter"] = tr.train_splitter()
    detector, curves["detector"] = tr.train_detector()
    taggers, tagger_curves = tr.train_taggers(cfg.approach, cfg.crf)
    curves.update(tagger_curves)

    # -- other rejection, fitted on dev phrases (training scores are overconfident)
    n_act = len(domain.actions)
    ph_dev = tr.phrases["dev"]
    dev_scores = _scores_all(detector, feat, [e[0] for e in ph_dev])
    is_other = np.array([e[1] == n_act for e in ph_dev])
    rejector = OtherRejector(n_act, cfg.rejection).fit(dev_scores, is_other, cfg.seed)

    parser = Parser(domain, feat, splitter, detector, taggers, rejector)
    train_seconds = time.perf_counter() - t_start

    # -- metrics
    metrics = {"train_seconds": round(train_seconds, 1), "embeddings_load_seconds": round(tr.emb.load_seconds, 2),
               "sizes": {k: len(v) for k, v in tr.splits.items()}, "rejection": {}, "sets": {},
               "rejection_method": rejector.method}
    test_ph = tr.phrases.get("test", ph_dev)
    metrics["rejection"] = rejection_scores(rejector, _scores_all(detector, feat, [e[0] for e in test_ph]),
                                            np.array([e[1] == n_act for e in test_ph]))
    sets = {k: v for k, v in tr.splits.items() if k.startswith("test")}
    sets.update(evaluate_on or {})
    for name, gold in sets.items():
        metrics["sets"][name] = evaluate_parser(parser, gold)
    save(parser, cfg, out_dir, tr.words, tr.emb, tr.slot_tags, metrics, curves, command)
    return metrics


def rejection_scores(rejector: OtherRejector, scores: np.ndarray, truth: np.ndarray) -> dict:
    out = {}
    for method in METHODS:
        rej = rejector.reject(scores, method)
        out[method] = {"accuracy": float(np.mean(rej == truth)),
                       "other_recall": float(rej[truth].mean()) if truth.any() else None,
                       "inside_kept": float((~rej[~truth]).mean()) if (~truth).any() else None}
    return out


def evaluate_parser(parser: Parser, gold: list[Instruction], strict: bool = False) -> dict:
    preds, spans = [], []
    for ins in gold:
        try:
            toks = parser.tokens(ins.text)
            sp = parser.split(toks)
            preds.append(parser.parse_spans(toks, sp))
            spans.append(sp)
        except ValueError:
            preds.append([])
            spans.append([])
    return evaluate(gold, preds, scoring_for(parser.domain, strict), spans)


def save(parser: Parser, cfg: TrainConfig, out_dir, words, emb, slot_tags, metrics, curves, command):
    from .report_card import write_card
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    # Retraining into a format-1 bundle's folder: its pickle would be an unlisted file, and the
    # new bundle refused.
    (out / "rejector.joblib").unlink(missing_ok=True)
    files = emb.save(out)
    d = parser.domain
    config = {"train_config": asdict(cfg), "models": cfg.models, "crf": cfg.crf, "approach": cfg.approach,
              "domain": d.to_dict()}
    (out / "config.json").write_text(json.dumps(config, indent=2))
    (out / "vocab.json").write_text(json.dumps({"words": words.words, "chars": parser.featurizer.chars.words,
                                                "slot_tags": slot_tags, "labels": list(d.labels)}))
    torch.save({"splitter": trained_state(parser.splitter), "detector": trained_state(parser.detector),
                "taggers": {k: trained_state(t) for k, t in parser.taggers.items()}}, out / "weights.pt")
    files += parser.rejector.save(out)
    (out / "curves.json").write_text(json.dumps(curves, indent=2))
    (out / "metrics.json").write_text(json.dumps(_without_failures(metrics), indent=2))
    files += ["config.json", "vocab.json", "weights.pt", "curves.json", "metrics.json"]
    write_card(out / "METRICS.md", d.name, cfg, metrics, command)
    files.append("METRICS.md")
    write_manifest(out, files, {"domain": d.name, "command": command, "seed": cfg.seed})


def _without_failures(metrics: dict) -> dict:
    m = copy.deepcopy(metrics)
    for s in m.get("sets", {}).values():
        s["failures"] = s.get("failures", [])[:20]
    return m
