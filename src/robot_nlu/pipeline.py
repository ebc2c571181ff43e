"""The Parser: text -> tokens -> phrases -> action + confidence -> other check -> slots ->
references -> Commands. Each stage is a method, so the SMACH executive (in-process or through
the stage services) and the one-shot parse service run the same code.
"""
from __future__ import annotations

import json
import pickle
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

import numpy as np
import torch

from .bundle import BundleError, check_bundle
from .domain import Domain
from .embeddings import Embeddings, Vocabulary
from .limits import MAX_CHARS, MAX_TOKENS
from .models import ActionDetector, Encoder, EncoderConfig, Featurizer, Tagger, frozen_table, load_trained_state
from .other import OtherRejector
from .references import resolve
from .text import tokenize
from .types import Command, Slot

SPLIT_TAGS = ("O", "B-cmd", "I-cmd")
SHARED = "*"  # approach 1: one tagger for every action


def slots_from_tags(tokens: Sequence[str], tags: Sequence[str]) -> list[Slot]:
    """Slots as said: each B-x I-x... run of tags is one value."""
    out, name, words = [], None, []
    for tok, tag in list(zip(tokens, tags)) + [("", "O")]:
        if name and not (tag.startswith("I-") and tag[2:] == name):
            out.append(Slot(name, " ".join(words)))
            name, words = None, []
        if tag.startswith("B-") or (tag.startswith("I-") and name is None):
            name, words = tag[2:], [tok]
        elif tag.startswith("I-"):
            words.append(tok)
    return out


def spans_from_tags(tags: Sequence[str]) -> list[tuple[int, int]]:
    spans, start = [], None
    for i, tag in enumerate(list(tags) + ["O"]):
        if start is not None and tag != "I-cmd":
            spans.append((start, i))
            start = None
        if tag in ("B-cmd", "I-cmd") and start is None:
            start = i
    return spans


@dataclass
class Classification:
    action: str
    confidence: float
    rejected: bool        # the other-check turned the best in-domain action into `other`
    best_inside: str      # the best in-domain action, before the other-check


class Parser:
    def __init__(self, domain: Domain, featurizer: Featurizer, splitter: Tagger,
                 detector: ActionDetector, taggers: dict[str, Tagger], rejector: OtherRejector,
                 info: Optional[dict] = None):
        self.domain, self.featurizer = domain, featurizer
        self.splitter, self.detector, self.taggers, self.rejector = splitter, detector, taggers, rejector
        self.info = info or {}
        self.phrase_splitter = None  # None: the bundle's learned splitter
        for m in [splitter, detector, *taggers.values()]:
            m.eval()

    def use_splitter(self, splitter) -> "Parser":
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

    @torch.inference_mode()
    def learned_split(self, tokens: Sequence[str]) -> list[tuple[int, int]]:
        tags = self.splitter.decode(self.featurizer.batch([tokens]))[0]
        spans = spans_from_tags([SPLIT_TAGS[t] for t in tags])
        # Never drop what was said: with no phrase found, the whole instruction is one.
        return spans or [(0, len(tokens))]

    @torch.inference_mode()
    def classify(self, phrases: Sequence[Sequence[str]]) -> np.ndarray:
        """Raw detector scores, (phrases, labels): the domain's actions, then ``other``."""
        if not phrases:
            return np.zeros((0, len(self.domain.labels)), np.float32)
        return self.detector(self.featurizer.batch(phrases)).numpy()

    def check_other(self, scores: np.ndarray) -> list[Classification]:
        rejected = self.rejector.reject(scores)
        n = len(self.domain.actions)
        probs = torch.softmax(torch.from_numpy(scores), dim=1).numpy() if len(scores) else scores
        out = []
        for row, prob, rej in zip(scores, probs, rejected):
            best = int(row[:n].argmax())
            if rej:
                out.append(Classification(self.domain.other_action, float(max(prob[n], 1 - prob[best])),
                                          True, self.domain.actions[best]))
            else:
                out.append(Classification(self.domain.actions[best], float(prob[best]), False,
                                          self.domain.actions[best]))
        return out

    @torch.inference_mode()
    def phrase_tags(self, phrases: Sequence[Sequence[str]], actions: Sequence[str]) -> list[list[str]]:
        """IOB tags of each phrase, from its action's tagger (approach 2) or the shared one."""
        tags: list = [None] * len(phrases)
        groups: dict[str, list[int]] = {}
        for i, a in enumerate(actions):
            groups.setdefault(a if a in self.taggers else SHARED, []).append(i)
        for key, idx in groups.items():
            tagger = self.taggers[key]
            decoded = tagger.decode(self.featurizer.batch([phrases[i] for i in idx]))
            for i, path in zip(idx, decoded):
                tags[i] = [tagger.tags[t] for t in path]
        return tags

    def fill_slots(self, phrases: Sequence[Sequence[str]], actions: Sequence[str]
                   ) -> tuple[list[list[Slot]], list[list[Slot]]]:
        """(slots of each command, other things named in each phrase)."""
        tags = self.phrase_tags(phrases, actions)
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
                       confidences: Sequence[float]) -> list[Command]:
        """The last stage: slots for each phrase's action, then references resolved."""
        for a in actions:
            if a not in self.domain.labels:
                raise ValueError(f"unknown action {a!r} for domain {self.domain.name}")
        slots, mentions = self.fill_slots(phrases, actions)
        commands = [Command(a, s, " ".join(p), float(c))
                    for a, c, s, p in zip(actions, confidences, slots, phrases)]
        return resolve(commands, self.domain, mentions)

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
    def load(cls, folder: str | Path) -> "Parser":
        folder = Path(folder)
        manifest = check_bundle(folder)
        try:
            return _build(folder, manifest)
        except BundleError:
            raise
        # What a bundle's JSON or arrays of the wrong shape raise while the models are built.
        except (KeyError, IndexError, TypeError, AttributeError, ValueError, RuntimeError, OSError) as exc:
            raise BundleError(f"{folder}: cannot build the models from this bundle ({exc})") from exc


def _load_weights(path: Path) -> dict:
    """weights.pt through torch's safe unpickler: tensors and plain containers, never code."""
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        raise BundleError(f"{path}: refused by torch's safe loader, which reads only tensors and plain "
                          f"containers ({_torch_reason(exc)}); loading it any other way could run code") from None
    except RuntimeError as exc:
        raise BundleError(f"{path}: not readable as torch weights ({_torch_reason(exc)})") from None


# torch's message is mostly advice on how to turn the check off, worded differently from one
# version to the next; what it refused is the clause with "unsupported".
_TORCH_REFUSAL = re.compile(r"(?:trying to load )?unsupported.*?(?=\.\s|\.?$)", re.IGNORECASE | re.MULTILINE)


def _torch_reason(exc: Exception) -> str:
    found = _TORCH_REFUSAL.search(str(exc))
    return found.group(0) if found else (str(exc).strip().splitlines() or [type(exc).__name__])[0]


def _build(folder: Path, manifest: dict) -> Parser:
    config = json.loads((folder / "config.json").read_text(encoding="utf-8"))
    vocab = json.loads((folder / "vocab.json").read_text(encoding="utf-8"))
    domain = Domain.from_dict(config["domain"])
    pretrained = Embeddings.load(folder)
    featurizer = Featurizer(Vocabulary(vocab["words"]), pretrained.vocab, Vocabulary(vocab["chars"]))
    state = _load_weights(folder / "weights.pt")

    table = frozen_table(pretrained.vectors)

    def encoder(name):
        return Encoder(EncoderConfig.from_dict(config["models"][name]), len(featurizer.words),
                       len(featurizer.chars), table)

    restore = load_trained_state

    splitter = restore(Tagger(encoder("splitter"), SPLIT_TAGS), state["splitter"])
    detector = restore(ActionDetector(encoder("detector"), len(domain.labels)), state["detector"])
    taggers = {key: restore(Tagger(encoder("tagger"), vocab["slot_tags"], crf=config["crf"]), sd)
               for key, sd in state["taggers"].items()}
    try:
        rejector = OtherRejector.load(folder)
    except ValueError as exc:  # its message names the file
        raise BundleError(str(exc)) from None
    if rejector.n_actions != len(domain.actions):
        raise BundleError(f"{folder}/rejector.json: made for {rejector.n_actions} actions, the domain has "
                          f"{len(domain.actions)}")
    return Parser(domain, featurizer, splitter, detector, taggers, rejector,
                  info={"manifest": manifest, "config": config, "folder": str(folder)})
