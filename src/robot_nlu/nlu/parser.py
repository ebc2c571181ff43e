"""The Parser: text -> tokens -> phrases -> action + confidence -> other check -> slots ->
references -> Commands. Each stage is a method, so the SMACH executive (in-process or through
the stage services) and the one-shot parse service run the same code.
"""
from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Protocol, Sequence, Tuple

import numpy as np

from robot_nlu.data.domain import Domain
from robot_nlu.data.iob import runs
from robot_nlu.data.records import Command, Slot
from robot_nlu.data.text import tokenize
from robot_nlu.data.words import PRONOUNS
from robot_nlu.nlu.embeddings import Embeddings
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.inference import InferenceDetector, InferenceJoint, InferenceTagger
from robot_nlu.nlu.limits import MAX_CHARS, MAX_TOKENS
from robot_nlu.nlu.references import resolve
from robot_nlu.nlu.rejection import OtherRejector
from robot_nlu.nlu.splitting import Splitter

SPLIT_TAGS = ("O", "B-cmd", "I-cmd")
SHARED = "*"  # approach 1: one tagger for every action
# Appended to a phrase the detector reads when a later phrase of the instruction points back
# (it, them, him, there, ...): "i need my watch" alone is a request, and context when "bring
# it to me" follows; a detector that sees one phrase at a time could not tell the two apart.
REFERRED_LATER = "<referred-later>"
_POINTING_BACK = frozenset().union(*PRONOUNS.values()) - {"this", "that", "these", "those"}


def detector_phrases(phrases: Sequence[Sequence[str]]) -> list[list[str]]:
    """The phrases of one instruction as the action detector reads them."""
    later = [False] * len(phrases)
    seen = False
    for i in range(len(phrases) - 1, -1, -1):
        later[i] = seen
        seen = seen or any(t in _POINTING_BACK for t in phrases[i])
    return [list(p) + [REFERRED_LATER] if flag else list(p) for p, flag in zip(phrases, later)]


def slots_from_tags(tokens: Sequence[str], tags: Sequence[str]) -> list[Slot]:
    """Slots as said: each labelled run of tags is one value."""
    return [Slot(r.name, " ".join(tokens[r.start:r.end])) for r in runs(tags)]


def spans_from_tags(tags: Sequence[str]) -> list[tuple[int, int]]:
    """Token [start, end) of each phrase the splitter tagged ``B-cmd I-cmd ...``."""
    return [(r.start, r.end) for r in runs(tags)]


def softmax(scores: np.ndarray) -> np.ndarray:
    e = np.exp(scores - scores.max(axis=1, keepdims=True))
    return e / e.sum(axis=1, keepdims=True)


# How far below ``other`` a phrase of unknown words puts its actions' raw scores.
NO_EVIDENCE_MARGIN = 30.0


@dataclass
class Classification:
    action: str
    confidence: float
    rejected: bool        # the other-check turned the best in-domain action into `other`


class PhraseParser(Protocol):
    """What the evaluator drives: ours, and the peers that share our splitter and references."""
    domain: Domain

    def tokens(self, text: str) -> List[str]:
        ...

    def split(self, tokens: Sequence[str]) -> List[Tuple[int, int]]:
        ...

    def parse_spans(self, tokens: Sequence[str], spans: Sequence[Tuple[int, int]]) -> List[Command]:
        ...

    def parse(self, text: str) -> List[Command]:
        ...


class Parser:
    def __init__(self, domain: Domain, featurizer: Featurizer, pretrained: Embeddings, splitter: InferenceTagger,
                 detector: InferenceDetector, taggers: dict[str, InferenceTagger], rejector: OtherRejector,
                 marks_referred: bool = True):
        self.domain, self.featurizer, self.pretrained = domain, featurizer, pretrained
        self.splitter, self.detector, self.taggers, self.rejector = splitter, detector, taggers, rejector
        self.marks_referred = marks_referred  # False: a bundle from before REFERRED_LATER
        self.phrase_splitter = None  # None: the bundle's learned splitter
        self.grounder = None  # None: slot values are not grounded in an arena

    @property
    def backend(self) -> str:
        """How the networks run: ``onnx`` or ``numpy`` (``inference.BACKENDS``)."""
        return self.detector.encoder.backend

    def ground_in(self, arena) -> "Parser":
        """Grounds every slot value in ``arena`` (an Arena, or None for none) from now on."""
        from robot_nlu.nlu.grounding import Grounder
        self.grounder = Grounder(arena, self.domain) if arena is not None else None
        return self

    def use_splitter(self, splitter: Splitter) -> "Parser":
        """Splits with ``splitter.split(tokens)`` (e.g. splitting.DependencySplitter) from now on."""
        self.phrase_splitter = splitter
        return self

    # ---- stages -------------------------------------------------------------------------
    def tokens(self, text) -> list[str]:
        if not isinstance(text, str):
            raise ValueError(f"the instruction must be text, got {type(text).__name__}")
        if len(text) > MAX_CHARS:
            raise ValueError(f"instruction too long: {len(text)} characters (limit {MAX_CHARS})")
        tokens = tokenize(text)
        if not tokens:
            raise ValueError("empty instruction: no words to parse")
        if len(tokens) > MAX_TOKENS:
            raise ValueError(f"instruction too long: {len(tokens)} words (limit {MAX_TOKENS})")
        return tokens

    def split(self, tokens: Sequence[str]) -> list[tuple[int, int]]:
        """Token spans of the phrases, one per command; connectives fall outside."""
        if self.phrase_splitter is not None:
            return self.phrase_splitter.split(tokens) or [(0, len(tokens))]
        return self.learned_split(tokens)

    def learned_split(self, tokens: Sequence[str]) -> list[tuple[int, int]]:
        tags = self.splitter.decode(self.featurizer.features([tokens]))[0]
        spans = spans_from_tags([SPLIT_TAGS[t] for t in tags])
        # Never drop what was said: with no phrase found, the whole instruction is one.
        return spans or [(0, len(tokens))]

    def classify(self, phrases: Sequence[Sequence[str]]) -> np.ndarray:
        """Raw detector scores, (phrases, labels): the domain's actions, then ``other``.
        ``phrases`` are all the phrases of one instruction, in order. A phrase without one word
        the model knows ("éèê 你好") carries no evidence for any action: its in-domain scores
        are put far below its ``other`` score, so every other-check calls it out of domain."""
        return self.without_evidence(phrases, self.detector_scores(
            detector_phrases(phrases) if self.marks_referred else phrases))

    def without_evidence(self, phrases: Sequence[Sequence[str]], scores: np.ndarray) -> np.ndarray:
        """``scores`` with the in-domain scores of phrases of only unknown words put below ``other``."""
        n = len(self.domain.actions)
        for i, phrase in enumerate(phrases):
            if not any(self.featurizer.knows(w) for w in phrase):
                scores[i, :n] = min(scores[i].min(), scores[i, n]) - NO_EVIDENCE_MARGIN
        return scores

    def detector_scores(self, read: Sequence[Sequence[str]]) -> np.ndarray:
        """Raw detector scores of phrases already as the detector reads them (``detector_phrases``)."""
        if not read:
            return np.zeros((0, len(self.domain.labels)), np.float32)
        return self.detector(self.featurizer.features(read))

    def check_other(self, scores: np.ndarray) -> list[Classification]:
        rejected = self.rejector.reject(scores)
        n = len(self.domain.actions)
        probs = softmax(scores) if len(scores) else scores
        out = []
        for row, prob, rej in zip(scores, probs, rejected):
            best = int(row[:n].argmax())
            if rej:
                out.append(Classification(self.domain.other_action, float(max(prob[n], 1 - prob[best])), True))
            else:
                out.append(Classification(self.domain.actions[best], float(prob[best]), False))
        return out

    def phrase_tags(self, phrases: Sequence[Sequence[str]], actions: Sequence[str]) -> list[list[str]]:
        """IOB tags of each phrase, from its action's tagger (approach 2) or the shared one."""
        tags: list = [None] * len(phrases)
        groups: dict[str, list[int]] = {}
        for i, a in enumerate(actions):
            groups.setdefault(a if a in self.taggers else SHARED, []).append(i)
        for key, idx in groups.items():
            tagger = self.taggers[key]
            decoded = tagger.decode(self.featurizer.features([phrases[i] for i in idx]), one_run_per_slot=True)
            for i, path in zip(idx, decoded):
                tags[i] = [tagger.tags[t] for t in path]
        return tags

    def fill_slots(self, phrases: Sequence[Sequence[str]], actions: Sequence[str],
                   tags: Optional[Sequence[Sequence[str]]] = None) -> tuple[list[list[Slot]], list[list[Slot]]]:
        """(slots of each command, other things named in each phrase); ``tags``: the phrases'
        IOB tags where already known, else the tagger's."""
        tags = self.phrase_tags(phrases, actions) if tags is None else tags
        slots, mentions = [], []
        for phrase, tag_seq, action in zip(phrases, tags, actions):
            allowed = set(self.domain.allowed_slots.get(action, ()))
            found = slots_from_tags(phrase, tag_seq)
            # Approach 1 (and approach 2's other tagger): a slot the action may not carry is
            # no slot of the command, but may still be what a later pronoun points at.
            slots.append([s for s in found if s.name in allowed])
            mentions.append([s for s in found if s.name not in allowed])
        return slots, mentions

    def build_commands(self, phrases: Sequence[Sequence[str]], actions: Sequence[str],
                       confidences: Sequence[float], tags: Optional[Sequence[Sequence[str]]] = None) -> list[Command]:
        """The last stage: slots for each phrase's action, then references resolved."""
        for a in actions:
            if a not in self.domain.labels:
                raise ValueError(f"unknown action {a!r} for domain {self.domain.name}")
        slots, mentions = self.fill_slots(phrases, actions, tags)
        commands = [Command(a, s, " ".join(p), float(c))
                    for a, c, s, p in zip(actions, confidences, slots, phrases)]
        commands = resolve(commands, self.domain, mentions)
        return self.grounder.ground(commands) if self.grounder else commands

    # ---- all of it ----------------------------------------------------------------------
    def parse_tokens(self, tokens: Sequence[str]) -> list[Command]:
        return self.parse_spans(tokens, self.split(tokens))

    def parse_spans(self, tokens: Sequence[str], spans: Sequence[tuple[int, int]]) -> list[Command]:
        phrases = [list(tokens[a:b]) for a, b in spans]
        decisions = self.check_other(self.classify(phrases))
        return self.build_commands(phrases, [d.action for d in decisions], [d.confidence for d in decisions])

    def parse(self, text: str) -> list[Command]:
        return self.parse_tokens(self.tokens(text))

    # ---- loading ------------------------------------------------------------------------
    @classmethod
    def load(cls, folder: str | Path, backend: str = "auto", threads: int = 1) -> "Parser":
        """The parser of a model bundle (``bundle.load``)."""
        from robot_nlu.nlu.bundle import load
        return load(folder, backend, threads)


class JointParser(Parser):
    """The parser of a joint bundle (``models.JointModel``): one encoder pass over the whole
    instruction gives the phrase boundaries, each phrase's action and its slots.

    ``parse`` encodes the instruction once and runs the three heads on it. The stages keep
    their signatures: ``classify`` and ``fill_slots`` are given phrases; phrases exactly as one
    of the last ``SPLITS_KEPT`` splits returned them (as the executive calls the stages: split,
    classify, fill) are read from that instruction's states, at the spans it split them from.
    Other phrases (a stage service called with phrases of its own) are read as the
    instruction their words make in order."""

    SPLITS_KEPT = 16

    def __init__(self, domain: Domain, featurizer: Featurizer, pretrained: Embeddings, joint: InferenceJoint,
                 rejector: OtherRejector):
        super().__init__(domain, featurizer, pretrained, None, None, {}, rejector, marks_referred=False)
        self.joint = joint
        self._context: Optional[tuple[tuple, np.ndarray]] = None  # the last instruction and its states
        # phrases of a recent split -> (its instruction's states, the phrases' spans); rospy
        # serves each connection in a thread of its own, hence the lock
        self._splits: "OrderedDict[tuple, tuple[np.ndarray, list]]" = OrderedDict()
        self._lock = threading.Lock()

    @property
    def backend(self) -> str:
        return self.joint.encoder.backend

    def _states(self, tokens: Sequence[str]) -> np.ndarray:
        key = tuple(tokens)
        context = self._context
        if context is None or context[0] != key:
            context = (key, self.joint.encode(self.featurizer.features([list(tokens)]))[0])
            self._context = context  # one assignment: a request in another thread sees old or new
        return context[1]

    def _phrase_states(self, phrases: Sequence[Sequence[str]]) -> tuple[np.ndarray, list[tuple[int, int]]]:
        with self._lock:
            kept = self._splits.get(tuple(tuple(p) for p in phrases))
        if kept is not None:
            return kept
        tokens = [t for p in phrases for t in p]
        starts = np.cumsum([0] + [len(p) for p in phrases])
        return self._states(tokens), [(int(a), int(b)) for a, b in zip(starts[:-1], starts[1:])]

    def split(self, tokens: Sequence[str]) -> list[tuple[int, int]]:
        states = self._states(tokens)  # the phrases' context, also when another splitter cuts them
        spans = super().split(tokens)
        with self._lock:
            self._splits[tuple(tuple(tokens[a:b]) for a, b in spans)] = (states, list(spans))
            while len(self._splits) > self.SPLITS_KEPT:
                self._splits.popitem(last=False)
        return spans

    def learned_split(self, tokens: Sequence[str]) -> list[tuple[int, int]]:
        if not tokens:
            return [(0, 0)]
        tags = self.joint.boundaries(self._states(tokens), len(tokens))
        return spans_from_tags([SPLIT_TAGS[t] for t in tags]) or [(0, len(tokens))]

    def detector_scores(self, read: Sequence[Sequence[str]]) -> np.ndarray:
        if not read:
            return np.zeros((0, len(self.domain.labels)), np.float32)
        return self.joint.action_scores(*self._phrase_states(read))

    def phrase_tags(self, phrases: Sequence[Sequence[str]], actions: Sequence[str]) -> list[list[str]]:
        paths = self.joint.slot_tags_of(*self._phrase_states(phrases))
        return [[self.joint.slot_tags[t] for t in path] for path in paths]

    def parse_spans(self, tokens: Sequence[str], spans: Sequence[tuple[int, int]]) -> list[Command]:
        # The states in hand, not the shared last context: a request in another thread may
        # replace that between two heads.
        states = self._states(tokens)
        phrases = [list(tokens[a:b]) for a, b in spans]
        decisions = self.check_other(self.without_evidence(phrases, self.joint.action_scores(states, spans)))
        tags = [[self.joint.slot_tags[t] for t in path] for path in self.joint.slot_tags_of(states, spans)]
        return self.build_commands(phrases, [d.action for d in decisions], [d.confidence for d in decisions], tags)
