"""The paper's networks: a recurrent encoder family, the action detector and the IOB tagger.

``EncoderConfig`` spans the paper's variants: cell rnn/lstm/gru, layers, hidden size,
bidirectional or not (LSTM, DLSTM, BLSTM, DBLSTM are configs). The action detector has a
linear output of one raw score per label, the raw scores being what other-rejection reads.
The tagger emits one IOB tag per token, optionally through a CRF layer (pytorch-crf), and its
decoding is constrained so that it never outputs an invalid IOB sequence and, for slots, never
two values of the same slot in one phrase.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Optional, Sequence

import numpy as np
import torch
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence

from robot_nlu.nlu.embeddings import UNK, Vocabulary

MAX_WORD_CHARS = 16
CELLS = {"rnn": nn.RNN, "lstm": nn.LSTM, "gru": nn.GRU}


@dataclass
class EncoderConfig:
    cell: str = "lstm"
    layers: int = 1
    hidden: int = 256
    bidirectional: bool = True
    word_dim: int = 64        # learned word vectors (the paper's one-hot input); 0 = none
    char_dim: int = 16        # character CNN, for words never seen; 0 = none
    char_filters: int = 48
    dropout: float = 0.2

    @classmethod
    def from_dict(cls, d: Optional[dict]) -> "EncoderConfig":
        d = dict(d or {})
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"unknown encoder settings: {', '.join(sorted(unknown))}")
        cfg = cls(**d)
        if cfg.cell not in CELLS:
            raise ValueError(f"unknown cell {cfg.cell!r} (known: {', '.join(CELLS)})")
        return cfg

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class Batch:
    words: torch.Tensor       # (B, T) learned-vocabulary ids
    pre: torch.Tensor         # (B, T) pretrained-table ids (0 = none)
    chars: torch.Tensor       # (B, T, C)
    lengths: torch.Tensor     # (B,)
    mask: torch.Tensor        # (B, T) bool


@dataclass
class Featurizer:
    """Turns token lists into padded id tensors for every view of a word."""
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

    def knows(self, word: str) -> bool:
        """Whether the word has a learned or a pretrained vector (not only its characters)."""
        return word in self.words.index or word in self.pretrained.index

    def batch(self, sequences: Sequence[Sequence[str]], word_dropout: float = 0.0,
              rng: Optional[np.random.Generator] = None) -> Batch:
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
        lengths_t = torch.tensor(lengths)
        mask = torch.arange(t)[None, :] < lengths_t[:, None]
        return Batch(torch.from_numpy(words), torch.from_numpy(pre), torch.from_numpy(chars),
                     lengths_t, mask)


def frozen_table(vectors: Optional[np.ndarray]) -> Optional[nn.Embedding]:
    """The pretrained vectors as one frozen lookup, shared by every encoder of a parser."""
    if vectors is None or vectors.shape[1] <= 1:
        return None
    return nn.Embedding.from_pretrained(torch.tensor(vectors, dtype=torch.float32), freeze=True, padding_idx=0)


def trained_state(model: nn.Module) -> dict:
    """A state dict without the frozen pretrained table (the bundle stores that once) in float16."""
    return {k: (v.half() if v.is_floating_point() else v) for k, v in model.state_dict().items()
            if ".pre.weight" not in k}


def load_trained_state(model: nn.Module, state: dict) -> nn.Module:
    missing, unexpected = model.load_state_dict({k: v.float() for k, v in state.items()}, strict=False)
    missing = [k for k in missing if ".pre.weight" not in k]
    if missing or unexpected:
        raise ValueError(f"weights do not fit the model: missing {missing[:3]}, unexpected {unexpected[:3]}")
    return model


class Encoder(nn.Module):
    def __init__(self, cfg: EncoderConfig, n_words: int, n_chars: int, pretrained: Optional[nn.Embedding]):
        super().__init__()
        self.cfg = cfg
        dim = 0
        self.word = nn.Embedding(n_words, cfg.word_dim, padding_idx=0) if cfg.word_dim else None
        dim += cfg.word_dim
        self.pre = pretrained
        if pretrained is not None:
            dim += pretrained.embedding_dim + 1  # + the "not in the pretrained table" flag
        self.char = None
        if cfg.char_dim:
            self.char = nn.Embedding(n_chars, cfg.char_dim, padding_idx=0)
            self.char_conv = nn.Conv1d(cfg.char_dim, cfg.char_filters, kernel_size=3, padding=1)
            dim += cfg.char_filters
        if dim == 0:
            raise ValueError("the encoder needs at least one input view (word, pretrained or char)")
        self.drop = nn.Dropout(cfg.dropout)
        self.rnn = CELLS[cfg.cell](dim, cfg.hidden, num_layers=cfg.layers, batch_first=True,
                                   bidirectional=cfg.bidirectional,
                                   dropout=cfg.dropout if cfg.layers > 1 else 0.0)
        self.out_dim = cfg.hidden * (2 if cfg.bidirectional else 1)
        self.pooled_dim = 2 * self.out_dim

    def features(self, b: Batch) -> torch.Tensor:
        parts = []
        if self.word is not None:
            parts.append(self.word(b.words))
        if self.pre is not None:
            parts.append(self.pre(b.pre))
            parts.append((b.pre == 0).float().unsqueeze(-1))
        if self.char is not None:
            bsz, t, c = b.chars.shape
            x = self.char(b.chars.view(bsz * t, c)).transpose(1, 2)
            x = torch.relu(self.char_conv(x)).max(dim=2).values
            parts.append(x.view(bsz, t, -1))
        return torch.cat(parts, dim=-1)

    def forward(self, b: Batch):
        x = self.drop(self.features(b))
        if bool((b.lengths == x.shape[1]).all()):
            out, state = self.rnn(x)  # no padding (one instruction, or equal phrases): no packing cost
        else:
            packed = pack_padded_sequence(x, b.lengths, batch_first=True, enforce_sorted=False)
            out, state = self.rnn(packed)
            out, _ = pad_packed_sequence(out, batch_first=True, total_length=x.shape[1])
        h = state[0] if isinstance(state, tuple) else state
        final = torch.cat([h[-2], h[-1]], dim=-1) if self.cfg.bidirectional else h[-1]
        masked = out.masked_fill(~b.mask.unsqueeze(-1), -1e4)
        pooled = torch.cat([final, masked.max(dim=1).values], dim=-1)
        return self.drop(out), self.drop(pooled)


class ActionDetector(nn.Module):
    """Raw (unnormalised) scores, one per label, for each phrase."""

    def __init__(self, encoder: Encoder, n_labels: int):
        super().__init__()
        self.encoder = encoder
        self.out = nn.Linear(encoder.pooled_dim, n_labels)

    def forward(self, b: Batch) -> torch.Tensor:
        return self.out(self.encoder(b)[1])

    def loss(self, b: Batch, labels: torch.Tensor) -> torch.Tensor:
        return nn.functional.cross_entropy(self(b), labels)


def iob_transitions(tags: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Additive masks (0 allowed, -1e4 forbidden) for transitions and for the first tag."""
    k = len(tags)
    trans = np.zeros((k, k), np.float32)
    start = np.zeros(k, np.float32)
    for j, tj in enumerate(tags):
        if tj.startswith("I-"):
            start[j] = -1e4
            for i, ti in enumerate(tags):
                if ti[2:] != tj[2:] or ti == "O":
                    trans[i, j] = -1e4
    return trans, start


class Tagger(nn.Module):
    """One IOB tag per token; used for slots and for phrase boundaries alike."""

    def __init__(self, encoder: Encoder, tags: Sequence[str], crf: bool = False):
        super().__init__()
        self.encoder = encoder
        self.tags = list(tags)
        self.out = nn.Linear(encoder.out_dim, len(tags))
        trans, start = iob_transitions(self.tags)
        self.register_buffer("trans_mask", torch.tensor(trans))
        self.register_buffer("start_mask", torch.tensor(start))
        self.crf = None
        if crf:
            from torchcrf import CRF
            self.crf = CRF(len(tags), batch_first=True)

    def emissions(self, b: Batch) -> torch.Tensor:
        return self.out(self.encoder(b)[0])

    def loss(self, b: Batch, gold: torch.Tensor) -> torch.Tensor:
        em = self.emissions(b)
        if self.crf is not None:
            return -self.crf(em, gold, mask=b.mask, reduction="mean")
        return nn.functional.cross_entropy(em[b.mask], gold[b.mask])

    @torch.no_grad()
    def decode(self, b: Batch, one_run_per_slot: bool = False) -> list[list[int]]:
        """Best valid IOB path per sequence; with ``one_run_per_slot`` (slots of a command, not
        phrase boundaries) the best path in which no slot name begins twice."""
        em = self.emissions(b)
        if self.crf is not None:
            trans = self.crf.transitions + self.trans_mask
            start = self.crf.start_transitions + self.start_mask
            end = self.crf.end_transitions
        else:
            em = torch.log_softmax(em, dim=-1)
            trans, start, end = self.trans_mask, self.start_mask, torch.zeros_like(self.start_mask)
        paths = viterbi(em, b.lengths, trans, start, end)
        if not one_run_per_slot:
            return paths
        lengths = b.lengths.tolist()
        for s, path in enumerate(paths):
            begins = [self.tags[t] for t in path if self.tags[t].startswith("B-")]
            if len(begins) != len(set(begins)):  # rare: only then the larger search
                paths[s] = viterbi_one_run_per_slot(em[s, :lengths[s]].detach().numpy(), trans.detach().numpy(),
                                                    start.detach().numpy(), end.detach().numpy(), self.tags)
        return paths


def viterbi(em: torch.Tensor, lengths: torch.Tensor, trans: torch.Tensor, start: torch.Tensor,
            end: torch.Tensor) -> list[list[int]]:
    """Best tag path per sequence under additive transition scores, batched over sequences.

    In numpy: with a dozen tags and a dozen tokens, per-step torch dispatch costs more than
    the arithmetic."""
    em = em.detach().numpy()
    trans, end = trans.detach().numpy(), end.detach().numpy()
    lengths = lengths.tolist()
    bsz, t, _ = em.shape
    score = em[:, 0] + start.detach().numpy()
    back = np.zeros((max(t - 1, 0), bsz, em.shape[2]), np.int64)
    live = np.array(lengths)
    for i in range(1, t):
        cand = score[:, :, None] + trans[None]                   # (B, K_prev, K)
        back[i - 1] = cand.argmax(axis=1)
        new = cand.max(axis=1) + em[:, i]
        score = np.where((i < live)[:, None], new, score)
    last = (score + end).argmax(axis=1)
    paths = []
    for s, n in enumerate(lengths):
        tag = int(last[s])
        path = [tag]
        for i in range(n - 1, 0, -1):
            tag = int(back[i - 1, s, tag])
            path.append(tag)
        paths.append(path[::-1])
    return paths


def viterbi_one_run_per_slot(em: np.ndarray, trans: np.ndarray, start: np.ndarray, end: np.ndarray,
                             tags: Sequence[str]) -> list[int]:
    """The best path of one sequence (em: tokens x tags) among those where each slot name
    begins at most once: Viterbi over (slot names used so far, tag) states."""
    names = sorted({t[2:] for t in tags if t != "O"})
    bit = {t: 1 << names.index(t[2:]) for t in tags if t.startswith("B-")}
    n_masks, k = 1 << len(names), len(tags)
    masks = np.arange(n_masks)
    score = np.full((n_masks, k), -np.inf)
    for j, t in enumerate(tags):
        score[bit.get(t, 0), j] = em[0, j] + start[j]
    back_tag, back_mask = [], []
    for i in range(1, len(em)):
        cand = score[:, :, None] + trans[None]                      # (masks, prev tag, tag)
        best_prev = cand.argmax(axis=1)                             # (masks, tag)
        best = cand.max(axis=1)
        new, prev_mask = best.copy(), np.repeat(masks[:, None], k, axis=1)
        for j, b in ((j, bit[t]) for j, t in enumerate(tags) if t in bit):
            has = (masks & b) != 0
            new[:, j] = np.where(has, best[masks ^ b, j], -np.inf)   # a B- tag adds its slot
            best_prev[:, j] = best_prev[masks ^ b, j]
            prev_mask[:, j] = masks ^ b
        score = new + em[i][None]
        back_tag.append(best_prev)
        back_mask.append(prev_mask)
    m, j = np.unravel_index(int(np.argmax(score + end[None])), score.shape)
    path = [int(j)]
    for bt, bm in zip(reversed(back_tag), reversed(back_mask)):
        m, j = int(bm[m, j]), int(bt[m, j])
        path.append(j)
    return path[::-1]
