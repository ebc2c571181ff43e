"""What a network reads of a word: its learned-vocabulary id, its pretrained-table id and its
characters, padded into arrays for a batch of token sequences. Plain numpy, so that parsing
needs no deep-learning framework; the training side turns the arrays into tensors."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from robot_nlu.nlu.embeddings import UNK, Vocabulary

MAX_WORD_CHARS = 16


@dataclass
class Features:
    words: np.ndarray      # (B, T) learned-vocabulary ids
    pre: np.ndarray        # (B, T) pretrained-table ids (0 = none)
    chars: np.ndarray      # (B, T, C)
    lengths: np.ndarray    # (B,)
    # The words themselves, for an encoder that cuts them into its own pieces (``subwords``).
    tokens: Optional[Sequence[Sequence[str]]] = None


@dataclass
class Featurizer:
    """Turns token lists into padded id arrays for every view of a word."""
    words: Vocabulary
    pretrained: Vocabulary
    chars: Vocabulary
    _cache: dict = field(default_factory=dict, repr=False)

    def _word(self, w: str):
        hit = self._cache.get(w)
        if hit is None:
            chars = self.chars.ids(w[:MAX_WORD_CHARS])
            word, pre = self.words.index.get(w), self.pretrained.index.get(w, 0)
            hit = (self.words.index[UNK] if word is None else word, pre, chars)
            # Only words the model knows: the cache is then bounded by the vocabularies, and a
            # server fed random text does not grow.
            if word is not None or pre:
                self._cache[w] = hit
        return hit

    @property
    def unknown_word(self) -> int:
        """The learned-vocabulary id of every word it does not hold."""
        return self.words.index[UNK]

    def knows(self, word: str) -> bool:
        """Whether the word has a learned or a pretrained vector (not only its characters)."""
        return word in self.words.index or word in self.pretrained.index

    def features(self, sequences: Sequence[Sequence[str]], word_dropout: float = 0.0,
                 rng: Optional[np.random.Generator] = None) -> Features:
        n = len(sequences)
        lengths = [max(1, len(s)) for s in sequences]
        t = max(lengths) if lengths else 1
        words = np.zeros((n, t), np.int64)
        pre = np.zeros((n, t), np.int64)
        chars = np.zeros((n, t, MAX_WORD_CHARS), np.int64)
        unk = self.words.index[UNK]
        for i, seq in enumerate(sequences):
            for j, w in enumerate(seq):
                wid, pid, cids = self._word(w)
                words[i, j], pre[i, j] = wid, pid
                chars[i, j, :len(cids)] = cids
            if not seq:  # an empty phrase still needs one (padding) step
                words[i, 0] = unk
        if word_dropout and rng is not None:
            drop = (rng.random(words.shape) < word_dropout) & (words > 1)
            words[drop] = unk
        return Features(words, pre, chars, np.array(lengths, np.int64), sequences)
