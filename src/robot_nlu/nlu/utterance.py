"""The record that flows through the parser's components: one ``Utterance`` per instruction,
one ``Span`` per command. Each component reads what the ones before it wrote and adds its
own fields (tokens, then spans, then each span's scores, action, slots, then the commands);
none tokenises again, so a stage service given the text and the spans answers exactly what
the whole parse would."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from robot_nlu.data.records import Command, Slot


@dataclass
class SlotRun:
    """A slot as tagged: its name and token [start, end) in the utterance."""
    name: str
    start: int
    end: int


@dataclass
class Span:
    """One command's phrase: token [start, end) of the utterance, and what was found in it."""
    start: int
    end: int
    scores: Optional[np.ndarray] = None   # raw detector scores: the domain's actions, then other
    action: str = ""
    confidence: float = 0.0
    rejected: bool = False                # the other-check turned the best action into `other`
    closest: str = ""                     # the best in-domain action, where the other-check was unsure
    tags: Optional[List[str]] = None      # one IOB slot tag per token of the span
    slots: List[Slot] = field(default_factory=list)      # the action's slots, as said
    mentions: List[Slot] = field(default_factory=list)   # other things named (for references)
    runs: List[SlotRun] = field(default_factory=list)    # every tagged run, at its token offsets


@dataclass
class Utterance:
    text: str
    tokens: List[str] = field(default_factory=list)
    spans: List[Span] = field(default_factory=list)
    commands: List[Command] = field(default_factory=list)
    # What a network computed over the whole utterance (a joint encoder's states), kept for
    # the components after it; keyed by the network, never compared or shown.
    encoded: Dict[Any, Any] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def of(cls, text: str, tokens: Sequence[str], offsets: Sequence[Tuple[int, int]] = ()) -> "Utterance":
        """An utterance already tokenised and, where ``offsets`` are given, split."""
        return cls(text, list(tokens), [Span(int(a), int(b)) for a, b in offsets])

    def words(self, span: Span) -> List[str]:
        return self.tokens[span.start:span.end]

    def phrases(self) -> List[List[str]]:
        """Each span's tokens, in order."""
        return [self.words(s) for s in self.spans]

    def offsets(self) -> List[Tuple[int, int]]:
        return [(s.start, s.end) for s in self.spans]
