"""Reading IOB tag sequences: seqeval's reading, the one the slot F1 is scored with, so that
what the parser returns, what the generator annotates and what the metric counts agree."""
from __future__ import annotations

from typing import NamedTuple, Sequence

from seqeval.metrics.sequence_labeling import get_entities


class Run(NamedTuple):
    name: str
    start: int
    end: int    # exclusive


def runs(tags: Sequence[str]) -> list[Run]:
    """The labelled runs of ``tags``: ``B-x I-x`` is one run, an ``I-x`` after another label or
    after ``O`` starts one, and ``B-b I-a`` is two (seqeval's ``get_entities``)."""
    return [Run(name, start, end + 1) for name, start, end in get_entities(list(tags))]
