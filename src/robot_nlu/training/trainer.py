"""Training the networks of one bundle: the splitter, the action detector and the slot
tagger(s), each fitted with Adam and early stopping on its dev score."""
from __future__ import annotations

import copy
import itertools
import math
import random
import sys
import time
from dataclasses import asdict, replace
from typing import Callable, Optional, Sequence

import numpy as np
import torch
from tqdm import tqdm

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.nlu.decoding import best_paths, iob_path, span_paths
from robot_nlu.nlu.embeddings import Vocabulary, char_vocabulary, load_embeddings
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.models import (ActionDetector, Batch, Encoder, EncoderConfig, JointModel, Tagger, frozen_table,
                                  param_group)
from robot_nlu.nlu.family import family_named, member_key
from robot_nlu.nlu.networks import REFERRED_LATER, SHARED, SPLIT_TAGS
from robot_nlu.training.config import TrainConfig, TrainingConfig, member_seed
from robot_nlu.training.examples import (JointExample, PhraseExample, joint_examples, make_splits, phrase_examples,
                                         said_by_people, split_examples)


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
        tcfg: TrainingConfig, seed: int, progress: bool, by_length=lambda e: len(e.tokens)) -> list[dict]:
    """Adam with early stopping on the dev score; keeps the best epoch's weights."""
    groups = model.param_groups(tcfg.lr) if hasattr(model, "param_groups") else [param_group(model, tcfg.lr)]
    opt = torch.optim.Adam(groups, lr=tcfg.lr)
    rng = random.Random(seed)
    best, best_state, bad, curve = -1.0, None, 0, []
    for epoch in range(1, tcfg.epochs + 1):
        model.train()
        t0, total, n = time.perf_counter(), 0.0, 0
        chunks = _batches(examples, tcfg.batch_size, rng, by_length)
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
            if bad >= tcfg.patience:
                break
        if best >= 1.0:
            break
    model.load_state_dict(best_state)
    return curve


def network_epochs(tcfg: TrainingConfig, name: str) -> int:
    """Epochs for the network ``name`` ("splitter", "detector", "tagger[*]", "joint.2", ...)."""
    return tcfg.network_epochs.get(name.split("[")[0].split(".")[0], tcfg.epochs)


def _gold_tensor(seqs):
    t = max(1, max(len(s) for s in seqs))
    out = torch.zeros((len(seqs), t), dtype=torch.long)
    for i, s in enumerate(seqs):
        out[i, :len(s)] = torch.tensor(s, dtype=torch.long)
    return out


def _decode_all(model: Tagger, feat: Featurizer, seqs, size=256):
    out = []
    for i in range(0, len(seqs), size):
        out += model.decode(Batch.of(feat, seqs[i:i + size]))
    return out


def _share_right(predicted: Sequence, gold: Sequence) -> float:
    return float(np.mean([p == g for p, g in zip(predicted, gold)]))


def _detector_scores(model: ActionDetector, feat: Featurizer, seqs, size=512) -> np.ndarray:
    """The detector's raw scores for each token sequence, one row per sequence."""
    with torch.inference_mode():
        parts = [model(Batch.of(feat, seqs[i:i + size])).numpy() for i in range(0, len(seqs), size)]
    return np.concatenate(parts) if parts else np.zeros((0, 1))


class Trainer:
    """Everything the networks of one bundle share: data, vocabularies, word vectors, settings.
    The report reuses it to train single networks for the paper's tables."""

    def __init__(self, cfg: TrainConfig, splits: Optional[dict] = None, progress: bool = True,
                 embeddings=None):
        _seed(cfg.seed)
        torch.set_num_threads(int(cfg.training.threads))
        self.cfg, self.progress = cfg, progress
        self.domain = load_domain(cfg.domain)
        self.arena = load_arena(cfg.arena)
        self.splits = splits if splits is not None else make_splits(cfg, self.domain, self.arena)
        self.tcfg = cfg.training
        self.rng = np.random.default_rng(cfg.seed)
        train_set = self.splits["train"]
        # The detector's marker is a word of its own, never the unknown word.
        marker = [REFERRED_LATER] * self.tcfg.min_count
        self.words = Vocabulary.build(itertools.chain((t for ins in train_set for t in ins.tokens), marker),
                                      self.tcfg.min_count)
        arena_words = {w for vs in self.arena.lists().values() for v in vs for w in v.split()}
        self.emb = embeddings or load_embeddings(cfg.embeddings.kind, cfg.embeddings.cap,
                                                 sorted(set(self.words.words) | arena_words),
                                                 cfg.embeddings.path)
        self.feat = Featurizer(self.words, self.emb.vocab, char_vocabulary())
        self.table = frozen_table(self.emb.vectors)
        self.slot_tags = list(self.domain.iob_tags())
        self.tag_index = {t: i for i, t in enumerate(self.slot_tags)}
        self.phrases = {name: phrase_examples(data, self.domain, self.tag_index)
                        for name, data in self.splits.items() if name in ("train", "dev", "test", "test_vocab")}

    def said_by_people(self, name: str = "dev") -> np.ndarray:
        """Per command of the split ``name``: whether people said it (``{name}_said``), not the
        generator. Splits given without that part (not made by ``make_splits``) flag nothing, and
        the band of doubt is drawn on all of dev alone."""
        return said_by_people(self.splits[name], self.splits.get(f"{name}_said", []))

    def encoder(self, name: str, override: Optional[dict] = None):
        """The encoder of the network ``name``, as the config's family makes it."""
        return family_named(self.cfg.family).trainer_encoder(self, name, override)

    def recurrent_encoder(self, name: str, override: Optional[dict] = None):
        """The config's recurrent encoder of the network ``name`` (``models``)."""
        settings = {**asdict(self.cfg.models[name]), **(override or {})}
        return Encoder(EncoderConfig.from_dict(settings), len(self.words), len(self.feat.chars), self.table)

    def _fit(self, name, model, train_ex, loss, score, scale: float = 1.0, seed: Optional[int] = None):
        tcfg = replace(self.tcfg, epochs=math.ceil(network_epochs(self.tcfg, name) * scale),
                       patience=math.ceil(self.tcfg.patience * scale))
        return fit(name, model, train_ex, loss, score, tcfg, self.cfg.seed if seed is None else seed, self.progress)

    def _batch(self, seqs, training: bool):
        return Batch.of(self.feat, seqs, self.tcfg.word_dropout if training else 0.0, self.rng)

    # The loss functions ``fit`` calls: every model scores itself against its gold the same way.
    def _tag_loss(self, model: Tagger, chunk, training: bool):
        return model.loss(self._batch([e.tokens for e in chunk], training), _gold_tensor([e.tags for e in chunk]))

    def _action_loss(self, model: ActionDetector, chunk, training: bool):
        return model.loss(self._batch([e.detector_tokens for e in chunk], training),
                          torch.tensor([e.label for e in chunk]))

    def train_splitter(self, override=None):
        tr, dv = split_examples(self.splits["train"]), split_examples(self.splits["dev"])
        model = Tagger(self.encoder("splitter", override), SPLIT_TAGS)

        def score(m):
            return _share_right(_decode_all(m, self.feat, [e.tokens for e in dv]), [e.tags for e in dv])
        return model, self._fit("splitter", model, tr, self._tag_loss, score)

    def train_detector(self, override=None):
        dv = self.phrases["dev"]
        model = ActionDetector(self.encoder("detector", override), len(self.domain.labels))
        return model, self._fit("detector", model, self.phrases["train"], self._action_loss,
                                lambda m: self.action_accuracy(m, dv))

    def scores(self, detector: ActionDetector, examples: Sequence[PhraseExample]) -> np.ndarray:
        return _detector_scores(detector, self.feat, [e.detector_tokens for e in examples])

    def action_accuracy(self, detector, examples: Sequence[PhraseExample]) -> float:
        return _share_right(self.scores(detector, examples).argmax(1), [e.label for e in examples])

    def train_taggers(self, approach: int, crf: bool, override=None):
        tr_all, dv_all = self.phrases["train"], self.phrases["dev"]
        if approach == 1:
            groups = {SHARED: (tr_all, dv_all)}
        elif approach == 2:
            groups = {label: ([e for e in tr_all if e.label == i], [e for e in dv_all if e.label == i])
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
                return _share_right(_decode_all(m, self.feat, [e.tokens for e in dv]), [e.tags for e in dv])
            curves[f"tagger[{key}]"] = self._fit(f"tagger[{key}]", tagger, tr, self._tag_loss, score, scale)
            taggers[key] = tagger
        return taggers, curves

    # ---- the joint model: one encoder, three heads -------------------------------------------
    def _joint_loss(self, model: JointModel, chunk: Sequence[JointExample], training: bool):
        spans = [(i, a, b) for i, e in enumerate(chunk) for a, b in e.spans]
        return model.loss(self._batch([e.tokens for e in chunk], training), _gold_tensor([e.split_tags for e in chunk]),
                          _gold_tensor([e.slot_tags for e in chunk]), spans,
                          torch.tensor([label for e in chunk for label in e.labels]))

    def joint_outputs(self, model: JointModel, examples: Sequence[JointExample], size: int = 256):
        """(boundary paths, action scores of the gold spans, slot paths of the gold spans)."""
        boundary, scores, slots = [], [], []
        split_path, slot_path = iob_path(SPLIT_TAGS), iob_path(self.slot_tags)
        with torch.inference_mode():
            for i in range(0, len(examples), size):
                chunk = examples[i:i + size]
                b = Batch.of(self.feat, [e.tokens for e in chunk])
                out = model(b)
                spans = [(j, a, e_) for j, e in enumerate(chunk) for a, e_ in e.spans]
                em_split, em_slots, actions = model.heads(out, spans)
                boundary += best_paths(torch.log_softmax(em_split, -1).numpy(), b.lengths.tolist(),
                                       *split_path, SPLIT_TAGS)
                scores.append(actions.numpy())
                em = torch.log_softmax(em_slots, -1).numpy()
                for j, e in enumerate(chunk):
                    slots += span_paths(em[j], e.spans, slot_path, self.slot_tags)
        return boundary, (np.concatenate(scores) if scores else np.zeros((0, len(self.domain.labels)))), slots

    def joint_score(self, model: JointModel, examples: Sequence[JointExample]) -> float:
        """The dev score early stopping reads: the mean of the three heads' shares right
        (instructions split right, phrases with the right action, phrases tagged right)."""
        boundary, scores, slots = self.joint_outputs(model, examples)
        gold_slots = [list(e.slot_tags[a:b]) for e in examples for a, b in e.spans]
        return float(np.mean([_share_right(boundary, [list(e.split_tags) for e in examples]),
                              _share_right(scores.argmax(1), [x for e in examples for x in e.labels]),
                              _share_right(slots, gold_slots)]))

    def joint_set(self, name: str) -> list[JointExample]:
        """The joint model's examples of the split ``name`` ("train", "dev", "test", ...)."""
        return joint_examples(self.splits[name], self.domain, self.tag_index)

    def train_joint(self, override=None, member: int = 0):
        """The joint model; ``member`` k > 0 of an ensemble starts from its own seed (its
        weights, its batches' order and its word dropout), on the same data."""
        tr, dv = self.joint_set("train"), self.joint_set("dev")
        seed = member_seed(self.cfg.seed, member)

        def run():
            model = JointModel(self.encoder("encoder", override), self.slot_tags, len(self.domain.labels),
                               SPLIT_TAGS)
            return model, self._fit(member_key(member), model, tr, self._joint_loss, lambda m: self.joint_score(m, dv),
                                    seed=seed)
        if not member:
            return run()
        # A member's own seeds, and the trainer's afterwards as they were: what this trainer
        # trains next (the report reuses trainers) is what a fresh one would.
        kept = random.getstate(), np.random.get_state(), torch.get_rng_state(), self.rng
        _seed(seed)
        self.rng = np.random.default_rng(seed)
        try:
            return run()
        finally:
            random.setstate(kept[0])
            np.random.set_state(kept[1])
            torch.set_rng_state(kept[2])
            self.rng = kept[3]

    def slot_f1(self, taggers: dict, examples: Sequence[PhraseExample]) -> float:
        """seqeval F1 of the tagger(s) over phrases (approach 2 picks the tagger by gold action)."""
        from seqeval.metrics import f1_score
        gold = [[self.slot_tags[t] for t in e.tags] for e in examples]
        pred = [[self.slot_tags[t] for t in path] for path in self._tag_paths(taggers, examples)]
        return float(f1_score(gold, pred))

    def _tag_paths(self, taggers: dict, examples: Sequence[PhraseExample]) -> list:
        """Each phrase's tag ids from its tagger; all ``O`` where its action has none."""
        labels = self.domain.labels
        groups: dict = {}
        for i, e in enumerate(examples):
            key = labels[e.label] if SHARED not in taggers else SHARED
            groups.setdefault(key if key in taggers else SHARED, []).append(i)
        out = [None] * len(examples)
        for key, idx in groups.items():
            if key not in taggers:
                for i in idx:
                    out[i] = [0] * len(examples[i].tokens)
                continue
            for i, path in zip(idx, _decode_all(taggers[key], self.feat, [examples[i].tokens for i in idx])):
                out[i] = path
        return out
