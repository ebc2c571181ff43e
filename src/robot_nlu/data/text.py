"""Spoken-style normalisation, shared by the generator and the parser.

Speech recognisers and people typing produce different surface forms of the same words; both
are mapped to lowercase words without punctuation, with numbers spelt out, so the models see
one form.
"""
from __future__ import annotations

import re
import unicodedata

from num2words import num2words

_NUMBER = re.compile(r"\d+(?:\.\d+)?")
# Apostrophes inside words are kept ("person's" stays one token); all other punctuation splits.
_NON_WORD = re.compile(r"[^\w']+|(?<!\w)'|'(?!\w)")


def _spell_number(match: re.Match) -> str:
    text = match.group(0)
    try:
        words = num2words(float(text) if "." in text else int(text))
    except (OverflowError, ValueError, NotImplementedError):
        return " ".join(text)
    return " " + words.replace("-", " ").replace(",", "") + " "


def normalize(text: str) -> str:
    """Lowercase, numbers in words, punctuation and control characters removed."""
    text = unicodedata.normalize("NFKC", text)
    text = text.replace("’", "'").lower()
    text = _NUMBER.sub(_spell_number, text)
    text = _NON_WORD.sub(" ", text).replace("_", " ")
    return " ".join(text.split())


def tokenize(text: str) -> list[str]:
    return normalize(text).split()
