"""Reading IOB tag sequences as seqeval reads them (the slot F1 is scored with seqeval), so that
what the parser returns, what the generator annotates and what the metric counts agree.

The reading is written out here rather than imported: seqeval's ``get_entities`` sits in a
package whose import pulls scikit-learn and scipy (half a second, tens of MB) onto every
parse, for a dozen lines. test_iob checks that both read every tag sequence alike.
"""
from __future__ import annotations

from typing import NamedTuple, Optional, Sequence


class Run(NamedTuple):
    name: str
    start: int
    end: int    # exclusive


def runs(tags: Sequence[str]) -> list[Run]:
    """The labelled runs of ``tags``: ``B-x I-x`` is one run, an ``I-x`` after another label or
    after ``O`` starts one, and ``B-b I-a`` is two (seqeval's ``get_entities``, IOB2)."""
    out: list[Run] = []
    name: Optional[str] = None
    start = 0
    for i, tag in enumerate(tags):
        prefix, label = (tag[0], tag[2:]) if tag != "O" else ("O", None)
        continues = prefix == "I" and label == name
        if name is not None and not continues:
            out.append(Run(name, start, i))
            name = None
        if prefix in ("B", "I") and not continues:
            name, start = label, i
    if name is not None:
        out.append(Run(name, start, len(tags)))
    return out
