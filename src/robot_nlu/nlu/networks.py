"""The trained networks behind the parser's components, as the components call them: the
phrase boundaries of an utterance, the raw action scores of its spans, and the IOB slot tags
of its spans. Two arrangements answer the same three questions:

- ``SeparateNetworks``: the paper's three networks (splitter, action detector, slot taggers),
  each reading words of its own;
- ``JointNetworks``: one encoder over the whole instruction (recurrent or a transformer) and
  three heads on its states, so that a phrase is read in the context of the instruction.

Both answer from the utterance alone: the same tokens and spans give the same answer,
whatever was asked before.
"""
from __future__ import annotations

from typing import List, Sequence

import numpy as np

from robot_nlu.data.iob import runs
from robot_nlu.data.records import Slot
from robot_nlu.data.words import PRONOUNS
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.inference import InferenceDetector, InferenceJoint, InferenceTagger
from robot_nlu.nlu.utterance import Utterance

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


class SeparateNetworks:
    """The paper's networks: a boundary tagger, an action detector and one slot tagger for
    every action (approach 2) or one for all (approach 1, ``SHARED``)."""

    def __init__(self, featurizer: Featurizer, splitter: InferenceTagger, detector: InferenceDetector,
                 taggers: dict[str, InferenceTagger], marks_referred: bool = True, family: str = ""):
        self.featurizer, self.splitter, self.detector, self.taggers = featurizer, splitter, detector, taggers
        self.marks_referred = marks_referred  # False: a bundle whose detector never saw REFERRED_LATER
        self.family = family  # the encoder family that built them (nlu/family.py)

    @property
    def backend(self) -> str:
        return self.detector.encoder.backend

    @property
    def slot_tag_names(self) -> Sequence[str]:
        return next(iter(self.taggers.values())).tags

    def boundaries(self, utt: Utterance) -> List[str]:
        path = self.splitter.decode(self.featurizer.features([utt.tokens]))[0]
        return [SPLIT_TAGS[t] for t in path]

    def action_scores(self, utt: Utterance) -> np.ndarray:
        phrases = utt.phrases()
        read = detector_phrases(phrases) if self.marks_referred else phrases
        return self.detector(self.featurizer.features(read))

    def slot_tags(self, utt: Utterance, actions: Sequence[str]) -> List[List[str]]:
        """Each span's tags, from its action's tagger (approach 2) or the shared one."""
        phrases = utt.phrases()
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


class JointNetworks:
    """One encoder pass over the utterance, three heads on its states. The states are kept on
    the utterance (``Utterance.encoded``) for the components after the first."""

    marks_referred = False

    def __init__(self, featurizer: Featurizer, joint: InferenceJoint, family: str = ""):
        self.featurizer, self.joint, self.family = featurizer, joint, family

    @property
    def backend(self) -> str:
        return self.joint.encoder.backend

    @property
    def slot_tag_names(self) -> Sequence[str]:
        return self.joint.slot_tags

    def states(self, utt: Utterance) -> np.ndarray:
        if self not in utt.encoded:
            utt.encoded[self] = self.joint.encode(self.featurizer.features([list(utt.tokens)]))[0]
        return utt.encoded[self]

    def boundaries(self, utt: Utterance) -> List[str]:
        return [SPLIT_TAGS[t] for t in self.joint.boundaries(self.states(utt), len(utt.tokens))]

    def action_scores(self, utt: Utterance) -> np.ndarray:
        return self.joint.action_scores(self.states(utt), utt.offsets())

    def slot_tags(self, utt: Utterance, actions: Sequence[str]) -> List[List[str]]:
        paths = self.joint.slot_tags_of(self.states(utt), utt.offsets())
        return [[self.joint.slot_tags[t] for t in path] for path in paths]
