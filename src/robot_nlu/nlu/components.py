"""The parser's components, each a named step that reads an ``Utterance`` and adds its part:

    tokenize -> split -> classify -> check_other -> fill_slots -> resolve -> ground

A bundle's parser is these in this order (``PIPELINE``); the one-shot parse, the stage
services, the executive and the evaluation all run them through ``Parser.run``, whole or
from one named step to another, so that there is one composition of the pipeline.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from robot_nlu.data.domain import Domain
from robot_nlu.data.iob import runs
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.references import resolve
from robot_nlu.data.text import tokenize
from robot_nlu.data.words import slot_value
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.limits import MAX_CHARS, MAX_TOKENS
from robot_nlu.nlu.networks import spans_from_tags
from robot_nlu.nlu.rejection import OtherRejector
from robot_nlu.nlu.utterance import SlotRun, Span, Utterance

PIPELINE = ("tokenize", "split", "classify", "check_other", "fill_slots", "resolve", "ground")
# How far below ``other`` a phrase of unknown words puts its actions' raw scores.
NO_EVIDENCE_MARGIN = 30.0


def softmax(scores: np.ndarray) -> np.ndarray:
    e = np.exp(scores - scores.max(axis=1, keepdims=True))
    return e / e.sum(axis=1, keepdims=True)


class Tokenize:
    """The instruction's words (data/text.py), within the limits a request is held to."""
    name = "tokenize"

    def __call__(self, utt: Utterance) -> Utterance:
        text = utt.text
        if not isinstance(text, str):
            raise ValueError(f"the instruction must be text, got {type(text).__name__}")
        if len(text) > MAX_CHARS:
            raise ValueError(f"instruction too long: {len(text)} characters (limit {MAX_CHARS})")
        tokens = tokenize(text)
        if not tokens:
            raise ValueError("empty instruction: no words to parse")
        if len(tokens) > MAX_TOKENS:
            raise ValueError(f"instruction too long: {len(tokens)} words (limit {MAX_TOKENS})")
        utt.tokens = tokens
        return utt


class Split:
    """One span per command: the networks' boundary tags, or ``splitter.split(tokens)`` (e.g.
    splitting.DependencySplitter). Never drops what was said: with no phrase found, the whole
    instruction is one."""
    name = "split"

    def __init__(self, networks, splitter=None):
        self.networks, self.splitter = networks, splitter

    def __call__(self, utt: Utterance) -> Utterance:
        if self.splitter is not None:
            offsets = self.splitter.split(utt.tokens)
        else:
            offsets = spans_from_tags(self.networks.boundaries(utt))
        utt.spans = [Span(a, b) for a, b in offsets or [(0, len(utt.tokens))]]
        return utt


class Classify:
    """Each span's raw detector scores (the domain's actions, then ``other``). A span without
    one word the model knows ("éèê 你好") carries no evidence for any action: its in-domain
    scores are put far below its ``other`` score, so every other-check calls it out of domain."""
    name = "classify"

    def __init__(self, networks, featurizer: Featurizer, domain: Domain):
        self.networks, self.featurizer, self.domain = networks, featurizer, domain

    def __call__(self, utt: Utterance) -> Utterance:
        if not utt.spans:
            return utt
        scores = self.networks.action_scores(utt)
        n = len(self.domain.actions)
        for span, row in zip(utt.spans, scores):
            if not any(self.featurizer.knows(w) for w in utt.words(span)):
                row[:n] = min(row.min(), row[n]) - NO_EVIDENCE_MARGIN
            span.scores = row
        return utt


class CheckOther:
    """Each span's action from its scores, or the out-of-domain label where the rejector
    (the paper's SVM on the top score, or its successors) calls the best action outside."""
    name = "check_other"

    def __init__(self, rejector: OtherRejector, domain: Domain):
        self.rejector, self.domain = rejector, domain

    def __call__(self, utt: Utterance) -> Utterance:
        if not utt.spans:
            return utt
        scores = np.stack([s.scores for s in utt.spans])
        acceptance = self.rejector.acceptance(scores)
        rejected, unsure = acceptance <= 0, self.rejector.unsure(acceptance)
        n = len(self.domain.actions)
        for span, row, prob, rej, doubt in zip(utt.spans, scores, softmax(scores), rejected, unsure):
            best = int(row[:n].argmax())
            span.rejected = bool(rej)
            span.closest = self.domain.actions[best] if doubt else ""
            if rej:
                span.action, span.confidence = self.domain.other_action, float(max(prob[n], 1 - prob[best]))
            else:
                span.action, span.confidence = self.domain.actions[best], float(prob[best])
        return utt


class FillSlots:
    """Each span's IOB tags for its action, and the slots they mark. A slot the action may
    not carry (approach 1, and approach 2's other tagger) is no slot of the command, but may
    still be what a later pronoun points at: it is kept as a mention."""
    name = "fill_slots"

    def __init__(self, networks, domain: Domain):
        self.networks, self.domain = networks, domain
        self.keyword_style = domain.span_style == "keyword"

    def __call__(self, utt: Utterance) -> Utterance:
        for span in utt.spans:
            if span.action not in self.domain.labels:
                raise ValueError(f"unknown action {span.action!r} for domain {self.domain.name}")
        todo = [s for s in utt.spans if s.tags is None]
        if todo:
            tags = self.networks.slot_tags(_only(utt, todo), [s.action for s in todo])
            for span, seq in zip(todo, tags):
                span.tags = seq
        for span in utt.spans:
            allowed = set(self.domain.allowed_slots.get(span.action, ()))
            words = utt.words(span)
            tagged = runs(span.tags)
            found = [Slot(r.name, slot_value(r.name, words[r.start:r.end], self.keyword_style)) for r in tagged]
            span.runs = [SlotRun(r.name, span.start + r.start, span.start + r.end) for r in tagged]
            span.slots = [s for s in found if s.name in allowed]
            span.mentions = [s for s in found if s.name not in allowed]
        return utt


def _only(utt: Utterance, spans: Sequence[Span]) -> Utterance:
    """``utt`` with only ``spans`` (its encoded states shared)."""
    if len(spans) == len(utt.spans):
        return utt
    part = Utterance(utt.text, utt.tokens, list(spans))
    part.encoded = utt.encoded
    return part


class Resolve:
    """The commands, in order, with what each pronoun and "there" points at (references.py)."""
    name = "resolve"

    def __init__(self, domain: Domain):
        self.domain = domain

    def __call__(self, utt: Utterance) -> Utterance:
        commands = [Command(s.action, list(s.slots), " ".join(utt.words(s)), float(s.confidence), s.closest)
                    for s in utt.spans]
        utt.commands = resolve(commands, self.domain, [s.mentions for s in utt.spans])
        return utt


class Ground:
    """Each slot value named as an arena entity (grounding.py); nothing without an arena."""
    name = "ground"

    def __init__(self, grounder=None):
        self.grounder = grounder

    def __call__(self, utt: Utterance) -> Utterance:
        if self.grounder is not None:
            utt.commands = self.grounder.ground(utt.commands)
        return utt


def components_of(domain: Domain, featurizer: Featurizer, networks, rejector: OtherRejector,
                  grounder: Optional[object] = None) -> list:
    """The components of ``PIPELINE`` for a bundle's networks, in order."""
    return [Tokenize(), Split(networks), Classify(networks, featurizer, domain), CheckOther(rejector, domain),
            FillSlots(networks, domain), Resolve(domain), Ground(grounder)]
