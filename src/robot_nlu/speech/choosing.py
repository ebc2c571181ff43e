"""Which of a recogniser's readings to act on: the one the parser understands best.

A reading that the parser takes for the robot's commands with high confidence, whose slot
values name things of the arena, is more likely what was said than one it calls out of domain
or whose places and objects match nothing ("find the cloak" against "find the coke").
"""
from __future__ import annotations

from typing import Callable, Sequence, Tuple

from robot_nlu.data.records import Command


def reading_score(commands: Sequence[Command], other_action: str) -> Tuple[float, float]:
    """(how much of it is understood, how sure): the share of its commands that are no
    out-of-domain request plus the share of its slots grounded in the arena, then the mean
    confidence. ``other_action`` in any case, so that GPSR's and FBM3's both count."""
    if not commands:
        return (-1.0, 0.0)
    slots = [s for c in commands for s in c.slots]
    grounded = sum(1 for s in slots if s.grounded) / len(slots) if slots else 0.0
    in_domain = sum(1 for c in commands if c.action.lower() != other_action.lower()) / len(commands)
    return (in_domain + grounded, sum(c.confidence for c in commands) / len(commands))


def choose(readings: Sequence[str], parse: Callable[[str], Sequence[Command]],
           other_action: str = "other") -> Tuple[str, list]:
    """The reading (and its commands) that scores best; the first on a tie (the recogniser's own
    best)."""
    best = None
    for text in readings:
        if not text.strip():
            continue
        try:
            commands = list(parse(text))
        except ValueError:  # a reading the parser refuses (too long, say) is understood least
            commands = []
        score = reading_score(commands, other_action)
        if best is None or score > best[0]:
            best = (score, text, commands)
    return (best[1], best[2]) if best else ("", [])
