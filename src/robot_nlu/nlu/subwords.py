"""Words as a pretrained transformer reads them: WordPiece pieces between [CLS] and [SEP], and
for each word the position of its first piece, whose state stands for the word (JointBERT's
first-sub-token reading). Plain numpy over the `tokenizers` package, shared by training and
parsing, so that both cut a word into the same pieces."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

import numpy as np

# Pieces of one sequence, [CLS] and [SEP] included; MiniLM reads at most 512 positions.
MAX_PIECES = 256
# Pieces kept of one word: a name is a few, a 4,000-character string of noise would be hundreds.
MAX_WORD_PIECES = 8
# Words whose pieces are kept, the most recently read: a robot hears a few thousand words, and
# a server fed endless distinct words keeps no more than these (a few hundred KB).
KEPT_WORDS = 4096


@dataclass
class Pieces:
    ids: np.ndarray      # (B, S) piece ids, 0-padded
    mask: np.ndarray     # (B, S) 1 for a piece, 0 for padding
    first: np.ndarray    # (B, T) position of each word's first piece (0, [CLS], for padding)


class WordPieces:
    """A Hugging Face ``tokenizer.json`` (WordPiece) cutting pre-split words into pieces."""

    def __init__(self, tokenizer_json: str):
        from tokenizers import Tokenizer
        self.json = tokenizer_json  # what a bundle saves, as it was read
        self.tokenizer = Tokenizer.from_str(tokenizer_json)
        self.tokenizer.no_truncation()
        self.tokenizer.no_padding()
        ids = [self.tokenizer.token_to_id(t) for t in ("[CLS]", "[SEP]", "[UNK]")]
        if None in ids:
            raise ValueError("the tokenizer has no [CLS], [SEP] or [UNK] piece: not a BERT WordPiece tokenizer")
        self.cls, self.sep, self.unk = ids
        self.word = lru_cache(maxsize=KEPT_WORDS)(self._pieces)

    def _pieces(self, w: str) -> tuple[int, ...]:
        """The pieces of one word; [UNK] for a word the normaliser leaves nothing of (``word``,
        through a bounded cache)."""
        return tuple(self.tokenizer.encode(w, add_special_tokens=False).ids[:MAX_WORD_PIECES]) or (self.unk,)

    def batch(self, sequences: Sequence[Sequence[str]]) -> Pieces:
        longest = max([len(s) for s in sequences] + [1])
        rows, firsts = [], []
        for seq in sequences:
            # A long instruction gets fewer pieces per word, so that every word keeps a position
            # of its own; by its own length, so that it is cut alike in any batch.
            cap = max(1, min(MAX_WORD_PIECES, (MAX_PIECES - 2) // max(1, len(seq))))
            ids, first = [self.cls], []
            for w in seq:
                first.append(len(ids))
                ids += self.word(w)[:cap]
            rows.append(ids + [self.sep])
            firsts.append(first or [0])  # an empty phrase reads [CLS]
        n, s = len(rows), max(len(r) for r in rows) if rows else 2
        out = Pieces(np.zeros((n, s), np.int64), np.zeros((n, s), np.int64), np.zeros((n, longest), np.int64))
        for i, (ids, first) in enumerate(zip(rows, firsts)):
            out.ids[i, :len(ids)] = ids
            out.mask[i, :len(ids)] = 1
            out.first[i, :len(first)] = first
        return out
