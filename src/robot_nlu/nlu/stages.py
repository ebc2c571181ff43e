"""The parser's stages as requests: Split, Classify, CheckOther and FillSlots, each answered
from what the request carries (the instruction's text and its spans as token offsets), by
the parser's own components. The executive calls them in process or through nlu_server's
services (ros/stages.py); a request answers the same whatever was asked before, and a server
restarted between two stages answers as if it had not been.

The older requests that carry phrases as joined strings, without the text, are still read:
their phrases are taken as the whole instruction, in order (``phrases_request``)."""
from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass, field, replace
from typing import List, Sequence, Tuple

import numpy as np

from robot_nlu.data.records import Command
from robot_nlu.nlu.limits import MAX_PHRASES, check_confidences, check_scores, check_tokens
from robot_nlu.nlu.parser import Parser
from robot_nlu.nlu.utterance import Span, Utterance

Offsets = List[Tuple[int, int]]
# The pipeline's steps as the four stages run them (the executive's states of those names),
# each after the request's instruction is tokenised.
STAGES = {"split": ("split", "split"), "classify": ("classify", "classify"),
          "check_other": ("check_other", "check_other"), "fill_slots": ("fill_slots", "ground")}


@dataclass
class Decisions:
    actions: list[str]
    confidences: list[float]
    rejected: list[bool]
    closest: list[str] = field(default_factory=list)  # "" where the other-check was sure


def phrases_request(phrases: Sequence[Sequence[str]]) -> tuple[str, Offsets]:
    """(text, offsets) of a request that gives only phrases: the phrases joined, each one span."""
    tokens = check_tokens(phrases)
    starts = np.cumsum([0] + [len(p) for p in tokens])
    return " ".join(" ".join(p) for p in tokens), [(int(a), int(b)) for a, b in zip(starts[:-1], starts[1:])]


def check_offsets(offsets: Sequence[Tuple[int, int]], n_tokens: int) -> Offsets:
    """The spans of a request, once each lies inside the instruction's tokens, in order and
    apart; else ValueError saying which."""
    if len(offsets) > MAX_PHRASES:
        raise ValueError(f"too many phrases: {len(offsets)} (limit {MAX_PHRASES})")
    out, end = [], 0
    for i, (a, b) in enumerate(offsets):
        a, b = int(a), int(b)
        if not 0 <= a < b <= n_tokens:
            raise ValueError(f"span {i} [{a}, {b}) is not a phrase of the instruction's {n_tokens} tokens")
        if a < end:
            raise ValueError(f"span {i} [{a}, {b}) overlaps the span before it or comes before it")
        out.append((a, b))
        end = b
    return out


class LocalStages:
    """The stages of one parser per domain, in this process."""

    def __init__(self, parsers: dict[str, Parser], default_domain: str, cache_size: int = 16):
        self.parsers, self.default = parsers, default_domain
        # one request at a time per process: the networks' buffers are shared between service threads
        self.lock = threading.Lock()
        # What the networks computed over the last ``cache_size`` instructions (a joint encoder's
        # states), by domain and tokens: a speed-up only, since the same tokens give the same
        # states, so that Split, Classify and FillSlots of one instruction encode it once.
        self.cache_size = cache_size
        self._encoded: "OrderedDict[tuple, dict]" = OrderedDict()

    def parser(self, domain: str = "") -> Parser:
        domain = (domain or self.default).strip().lower()
        if domain not in self.parsers:
            raise ValueError(f"unknown domain {domain!r} (this server has: {', '.join(sorted(self.parsers))})")
        return self.parsers[domain]

    def _tokens(self, p: Parser, text: str) -> Utterance:
        """The request's instruction tokenised, with what was computed over it recently."""
        utt = p.run(Utterance(text), "tokenize", "tokenize")
        key = (p.domain.name, tuple(utt.tokens))
        kept = self._encoded.get(key)
        if kept is not None:
            self._encoded.move_to_end(key)
            utt.encoded = dict(kept)
        return utt

    def _keep(self, p: Parser, utt: Utterance) -> Utterance:
        if self.cache_size > 0 and utt.encoded:
            self._encoded[(p.domain.name, tuple(utt.tokens))] = dict(utt.encoded)
            while len(self._encoded) > self.cache_size:
                self._encoded.popitem(last=False)
        return utt

    def _utterance(self, p: Parser, text: str, offsets: Sequence[Tuple[int, int]]) -> Utterance:
        utt = self._tokens(p, text)
        utt.spans = [Span(a, b) for a, b in check_offsets(offsets, len(utt.tokens))]
        return utt

    def split(self, text: str, domain: str = "") -> tuple[list[str], Offsets]:
        """The instruction's tokens, and its spans (one per command)."""
        p = self.parser(domain)
        with self.lock:
            utt = self._keep(p, p.run(self._tokens(p, text), *STAGES["split"]))
        return utt.tokens, utt.offsets()

    def classify(self, text: str, offsets: Sequence[Tuple[int, int]], domain: str = "") -> tuple[list[str], np.ndarray]:
        """The labels, and one row of raw detector scores per span."""
        p = self.parser(domain)
        with self.lock:
            utt = self._keep(p, p.run(self._utterance(p, text, offsets), *STAGES["classify"]))
        rows = [s.scores for s in utt.spans]
        return list(p.domain.labels), np.stack(rows) if rows else np.zeros((0, len(p.domain.labels)), np.float32)

    def check_other(self, scores, domain: str = "") -> Decisions:
        """Each span's action, or the out-of-domain label, from its raw scores (one row per
        span, or the rows flattened)."""
        p = self.parser(domain)
        n = len(p.domain.labels)
        flat = np.asarray(scores, np.float64).ravel()
        check_scores(flat.tolist(), len(flat) // n if n else 0, n)
        utt = Utterance("", spans=[Span(0, 0, scores=row) for row in flat.astype(np.float32).reshape(-1, n)])
        with self.lock:
            utt = p.run(utt, *STAGES["check_other"])
        return Decisions([s.action for s in utt.spans], [s.confidence for s in utt.spans],
                         [s.rejected for s in utt.spans], [s.closest for s in utt.spans])

    def fill_slots(self, text: str, offsets: Sequence[Tuple[int, int]], actions: Sequence[str],
                   confidences: Sequence[float], domain: str = "", closest: Sequence[str] = ()) -> list[Command]:
        """The commands, slots tagged, references resolved and values grounded; ``closest``,
        where given, the other-check's closest action per phrase."""
        check_confidences(confidences)
        closest = list(closest) or [""] * len(actions)
        if not (len(offsets) == len(actions) == len(confidences) == len(closest)):
            raise ValueError(f"{len(offsets)} phrases, {len(actions)} actions, {len(confidences)} "
                             f"confidences and {len(closest)} closest actions: one of each per phrase")
        p = self.parser(domain)
        with self.lock:
            utt = self._utterance(p, text, offsets)
            for span, action, confidence, near in zip(utt.spans, actions, confidences, closest):
                span.action, span.confidence, span.closest = str(action), float(confidence), str(near)
            return self._keep(p, p.run(utt, *STAGES["fill_slots"])).commands

    def parse(self, text: str, domain: str = "") -> list[Command]:
        p = self.parser(domain)
        with self.lock:
            return p.parse(text)


def as_closest(stages, command: Command, domain: str = "") -> Command:
    """``command``, which the other-check refused unsure, as its closest action, the slots of
    that action tagged in its phrase: what the person confirmed when asked."""
    tokens, _ = stages.split(command.phrase, domain)
    commands = stages.fill_slots(command.phrase, [(0, len(tokens))], [command.closest], [1.0], domain) \
        if tokens else []
    return replace(commands[0], closest="") if commands else replace(command, action=command.closest, closest="")


def parse_through(stages, text: str, domain: str = "") -> list[Command]:
    """The whole parse as four stage calls (``LocalStages`` or nlu_server's services): what
    the executive's states do in turn, for answers to its questions that are whole commands."""
    tokens, offsets = stages.split(text, domain)
    _, scores = stages.classify(text, offsets, domain)
    decided = stages.check_other(scores, domain)
    return stages.fill_slots(text, offsets, decided.actions, decided.confidences, domain, decided.closest)
