"""Training a bundle: generate data, train splitter, detector, tagger(s) and the other-check,
measure, and save everything with its config, versions and metrics card."""
from __future__ import annotations

import copy
import json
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
from .models import ActionDetector, Encoder, EncoderConfig, Featurizer, Tagger, frozen_table, trained_state
from .other import OtherRejector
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
    rejection: str = "svm"       # svm (the paper's) or class (explicit other label)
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
        cfg = cls()
        for key, value in data.items():
            if key not in cls.__dataclass_fields__:
                check.fail(data, key, f"unknown training setting '{key}'")
            default = getattr(cfg, key)
            if isinstance(default, dict):
                if not isinstance(value, dict):
                    check.fail(data, key, f"'{key}' must be a mapping")
                merged = dict(default)
                for k, v in value.items():
                    merged[k] = {**merged.get(k, {}), **v} if isinstance(v, dict) else v
                value = merged
            setattr(cfg, key, value)
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        for name in ("splitter", "detector", "tagger"):
            try:
                EncoderConfig.from_dict(cfg.models.get(name))
            except (TypeError, ValueError) as exc:
                check.fail(data.get("models", data), name if name in data.get("models", {}) else None, str(exc))
        return cfg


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


def train(cfg: TrainConfig, out_dir: str | Path, splits: Optional[dict] = None, progress: bool = True,
          command: str = "", evaluate_on: Optional[dict] = None) -> dict:
    t_start = time.perf_counter()
    _seed(cfg.seed)
    torch.set_num_threads(int(cfg.training.get("threads", 2)))
    domain = load_domain(cfg.domain)
    arena = load_arena(cfg.arena)
    if splits is None:
        grammar = load_grammar(domain)
        d = cfg.data
        splits = build_splits(grammar, arena, DatasetConfig(
            train=d["train"], dev=d["dev"], test=d["test"], seed=cfg.seed,
            sampler=SamplerConfig(noise_rate=d.get("noise", 0.0))))
    train_set, dev_set = splits["train"], splits["dev"]
    tcfg = cfg.training
    rng = np.random.default_rng(cfg.seed)

    words = Vocabulary.build((t for ins in train_set for t in ins.tokens), tcfg["min_count"])
    arena_words = {w for vs in arena.lists().values() for v in vs for w in v.split()}
    emb = load_embeddings(cfg.embeddings["kind"], cfg.embeddings.get("cap", 50000),
                          sorted(set(words.words) | arena_words), cfg.embeddings.get("path"))
    feat = Featurizer(words, emb.vocab, char_vocabulary())
    pre = frozen_table(emb.vectors)
    slot_tags = list(domain.iob_tags())
    tag_index = {t: i for i, t in enumerate(slot_tags)}

    def encoder(name):
        return Encoder(EncoderConfig.from_dict(cfg.models[name]), len(words), len(feat.chars), pre)

    def tag_loss(model, chunk, training):
        b = feat.batch([e[0] for e in chunk], tcfg["word_dropout"] if training else 0.0, rng)
        return model.loss(b, _gold_tensor([e[-1] for e in chunk]))

    curves = {}
    # -- splitter
    split_train, split_dev = split_examples(train_set), split_examples(dev_set)
    splitter = Tagger(encoder("splitter"), SPLIT_TAGS)

    def split_score(model):
        pred = _decode_all(model, feat, [e[0] for e in split_dev])
        return float(np.mean([p == g for p, (_, g) in zip(pred, split_dev)]))
    curves["splitter"] = fit("splitter", splitter, split_train, tag_loss, split_score, tcfg, cfg.seed, progress)

    # -- action detector
    ph_train = phrase_examples(train_set, domain, tag_index)
    ph_dev = phrase_examples(dev_set, domain, tag_index)
    detector = ActionDetector(encoder("detector"), len(domain.labels))

    def det_loss(model, chunk, training):
        b = feat.batch([e[0] for e in chunk], tcfg["word_dropout"] if training else 0.0, rng)
        return torch.nn.functional.cross_entropy(model(b), torch.tensor([e[1] for e in chunk]))

    def det_score(model):
        scores = _scores_all(model, feat, [e[0] for e in ph_dev])
        return float(np.mean(scores.argmax(1) == np.array([e[1] for e in ph_dev])))
    curves["detector"] = fit("detector", detector, ph_train, det_loss, det_score, tcfg, cfg.seed, progress)

    # -- slot tagger(s)
    def tag_score_on(examples):
        def score(model):
            pred = _decode_all(model, feat, [e[0] for e in examples])
            return float(np.mean([p == e[2] for p, e in zip(pred, examples)]))
        return score

    taggers = {}
    if cfg.approach == 1:
        groups = {SHARED: (ph_train, ph_dev)}
    elif cfg.approach == 2:
        groups = {}
        for i, label in enumerate(domain.labels):
            groups[label] = ([e for e in ph_train if e[1] == i], [e for e in ph_dev if e[1] == i])
    else:
        raise ValueError(f"approach must be 1 or 2, got {cfg.approach!r}")
    for key, (tr, dv) in groups.items():
        if not tr:
            continue
        tagger = Tagger(encoder("tagger"), slot_tags, crf=cfg.crf)
        curves[f"tagger[{key}]"] = fit(f"tagger[{key}]", tagger, tr, tag_loss, tag_score_on(dv or tr),
                                       tcfg, cfg.seed, progress)
        taggers[key] = tagger

    # -- other rejection, fitted on dev phrases (training scores are overconfident)
    n_act = len(domain.actions)
    dev_scores = _scores_all(detector, feat, [e[0] for e in ph_dev])
    is_other = np.array([e[1] == n_act for e in ph_dev])
    rejector = OtherRejector(n_act, cfg.rejection).fit(dev_scores, is_other, cfg.seed)

    parser = Parser(domain, feat, splitter, detector, taggers, rejector)
    train_seconds = time.perf_counter() - t_start

    # -- metrics
    metrics = {"train_seconds": round(train_seconds, 1), "embeddings_load_seconds": round(emb.load_seconds, 2),
               "sizes": {k: len(v) for k, v in splits.items()}, "rejection": {}, "sets": {}}
    test_ph = phrase_examples(splits.get("test", dev_set), domain, tag_index)
    test_scores = _scores_all(detector, feat, [e[0] for e in test_ph])
    truth = np.array([e[1] == n_act for e in test_ph])
    for method in ("svm", "class"):
        rej = rejector.reject(test_scores, method)
        metrics["rejection"][method] = {
            "accuracy": float(np.mean(rej == truth)),
            "other_recall": float(rej[truth].mean()) if truth.any() else None,
            "inside_kept": float((~rej[~truth]).mean()) if (~truth).any() else None}
    sets = {k: v for k, v in splits.items() if k.startswith("test")}
    sets.update(evaluate_on or {})
    for name, gold in sets.items():
        metrics["sets"][name] = evaluate_parser(parser, gold)
    save(parser, cfg, out_dir, words, emb, slot_tags, metrics, curves, command)
    return metrics


def evaluate_parser(parser: Parser, gold: list[Instruction], strict: bool = False) -> dict:
    preds, spans = [], []
    for ins in gold:
        try:
            toks = parser.tokens(ins.text)
            sp = parser.split(toks)
            preds.append(parser.parse_tokens(toks))
            spans.append(sp)
        except ValueError:
            preds.append([])
            spans.append([])
    return evaluate(gold, preds, scoring_for(parser.domain, strict), spans)


def save(parser: Parser, cfg: TrainConfig, out_dir, words, emb, slot_tags, metrics, curves, command):
    import joblib

    from .report_card import write_card
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = emb.save(out)
    d = parser.domain
    config = {"train_config": asdict(cfg), "models": cfg.models, "crf": cfg.crf, "approach": cfg.approach,
              "domain": {"name": d.name, "span_style": d.span_style, "other_action": d.other_action,
                         "slots": list(d.slots), "allowed_slots": {a: list(s) for a, s in d.allowed_slots.items()},
                         "antecedents": {k: list(v) for k, v in d.antecedents.items()}}}
    (out / "config.json").write_text(json.dumps(config, indent=2))
    (out / "vocab.json").write_text(json.dumps({"words": words.words, "chars": parser.featurizer.chars.words,
                                                "slot_tags": slot_tags, "labels": list(d.labels)}))
    torch.save({"splitter": trained_state(parser.splitter), "detector": trained_state(parser.detector),
                "taggers": {k: trained_state(t) for k, t in parser.taggers.items()}}, out / "weights.pt")
    joblib.dump(parser.rejector, out / "rejector.joblib")
    (out / "curves.json").write_text(json.dumps(curves, indent=2))
    (out / "metrics.json").write_text(json.dumps(_without_failures(metrics), indent=2))
    files += ["config.json", "vocab.json", "weights.pt", "rejector.joblib", "curves.json", "metrics.json"]
    write_card(out / "METRICS.md", d.name, cfg, metrics, command)
    files.append("METRICS.md")
    write_manifest(out, files, {"domain": d.name, "command": command, "seed": cfg.seed})


def _without_failures(metrics: dict) -> dict:
    m = copy.deepcopy(metrics)
    for s in m.get("sets", {}).values():
        s["failures"] = s.get("failures", [])[:20]
    return m
