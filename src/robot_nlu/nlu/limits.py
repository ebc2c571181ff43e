"""How much one request may ask of the parser, checked before any work is done.

A service answers everyone on the ROS graph: one request with 100,000 phrases or a
20,000-word phrase would hold the parser (and every other caller) for seconds and take
gigabytes. An instruction is at most ``MAX_TOKENS`` words, so no stage request built from one
needs more; anything beyond is refused with a message, as is a number that is not finite.
Every text a person or a node hands in (an instruction on a topic or a service, the answer to
a question) is held to the same limit (``check_text``), and what is logged or published of it
is a bounded prefix (``preview``), so that a 100 MB message is neither parsed nor echoed.
"""
from __future__ import annotations

import math
import reprlib
from typing import Optional, Sequence

MAX_CHARS = 4000        # characters of one instruction, or of all phrases of one request
MAX_TOKENS = 150        # words of one instruction, or of all phrases of one request
MAX_PHRASES = 32        # phrases (commands) of one request
# Bytes of one serialised service request: every request within the limits above fits with
# room to spare; a bigger one is refused before it becomes Python objects (a 100,000-phrase
# request would otherwise take tens of MB to unpack, and keep them).
MAX_REQUEST_BYTES = 64 * 1024


# What a request handler lets through instead of answering: the process is being stopped.
# Everything else a request raises, native code's BaseException subclasses included (a Rust
# panic in the tokenizer is a pyo3 PanicException), is turned into an error answer.
STOPPING = (KeyboardInterrupt, SystemExit, GeneratorExit)
# Characters of a text kept where it is logged, published or quoted back.
PREVIEW_CHARS = 120


def check_text(text) -> Optional[str]:
    """None for a text within the instruction limits, else why not ("too long: ..."). Cheap
    (it counts characters, then whitespace-separated words), so it runs before any work."""
    if not isinstance(text, str):
        return f"not text: {type(text).__name__}"
    if len(text) > MAX_CHARS:
        return f"too long: {len(text)} characters (limit {MAX_CHARS})"
    words = len(text.split())
    if words > MAX_TOKENS:
        return f"too long: {words} words (limit {MAX_TOKENS})"
    return None


def preview(text, n: int = PREVIEW_CHARS) -> str:
    """At most ``n`` characters of ``text`` (any value, as str), saying how long the rest was."""
    if not isinstance(text, str):
        return reprlib.repr(text)[:n]
    if len(text) <= n:
        return text
    return f"{text[:n]}... ({len(text)} characters)"


def check_phrases(phrases: Sequence[str]) -> list[list[str]]:
    """Space-joined phrases (as the stage services carry them) as token lists, or ValueError
    when the request is too big or not text."""
    if len(phrases) > MAX_PHRASES:
        raise ValueError(f"too many phrases: {len(phrases)} (limit {MAX_PHRASES})")
    if any(not isinstance(p, str) for p in phrases):
        raise ValueError("phrases must be text")
    chars = sum(len(p) for p in phrases)
    if chars > MAX_CHARS:
        raise ValueError(f"phrases too long: {chars} characters in all (limit {MAX_CHARS})")
    return check_tokens([p.split() for p in phrases])


def check_tokens(phrases: Sequence[Sequence[str]]) -> list[list[str]]:
    """Phrases as token lists, within the limits."""
    if len(phrases) > MAX_PHRASES:
        raise ValueError(f"too many phrases: {len(phrases)} (limit {MAX_PHRASES})")
    words = sum(len(t) for t in phrases)
    if words > MAX_TOKENS:
        raise ValueError(f"phrases too long: {words} words in all (limit {MAX_TOKENS})")
    if any(not t for t in phrases):
        raise ValueError("empty phrase: every phrase needs a word")
    if any(len(w) > MAX_CHARS for t in phrases for w in t):
        raise ValueError(f"a word of more than {MAX_CHARS} characters")
    return [list(t) for t in phrases]


def check_finite(name: str, values: Sequence[float], limit: int) -> None:
    if len(values) > limit:
        raise ValueError(f"too many {name}: {len(values)} (limit {limit})")
    bad = next((v for v in values if not math.isfinite(v)), None)
    if bad is not None:
        raise ValueError(f"{name} must be finite numbers, got {bad}")


def check_scores(scores: Sequence[float], phrases: int, labels: int) -> None:
    """Raw detector scores for ``check_other``: ``phrases`` rows of ``labels``, all finite."""
    if not 0 <= phrases <= MAX_PHRASES:
        raise ValueError(f"phrases must be 0..{MAX_PHRASES}, got {phrases}")
    check_finite("scores", scores, MAX_PHRASES * labels)
    if len(scores) != phrases * labels:
        raise ValueError(f"{len(scores)} scores for {phrases} phrases x {labels} labels")


def check_confidences(confidences: Sequence[float]) -> None:
    check_finite("confidences", confidences, MAX_PHRASES)
    bad = next((c for c in confidences if not 0.0 <= c <= 1.0), None)
    if bad is not None:
        raise ValueError(f"confidences must be between 0 and 1, got {bad}")
