"""The paper's networks: a recurrent encoder family, the action detector and the IOB tagger.

``EncoderConfig`` spans the paper's variants: cell rnn/lstm/gru, layers, hidden size,
bidirectional or not (LSTM, DLSTM, BLSTM, DBLSTM are configs). The action detector has a
linear output of one raw score per label, the raw scores being what other-rejection reads.
The tagger emits one IOB tag per token, optionally through a CRF layer (pytorch-crf), and its
decoding is constrained so that it never outputs an invalid IOB sequence and, for slots, never
two values of the same slot in one phrase.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np
import torch
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence

from robot_nlu.nlu.decoding import best_paths, iob_transitions
from robot_nlu.nlu.encoder_config import CELL_NAMES, EncoderConfig
from robot_nlu.nlu.features import Features, Featurizer

CELLS = dict(zip(CELL_NAMES, (nn.RNN, nn.LSTM, nn.GRU)))


@dataclass
class Batch:
    words: torch.Tensor       # (B, T) learned-vocabulary ids
    pre: torch.Tensor         # (B, T) pretrained-table ids (0 = none)
    chars: torch.Tensor       # (B, T, C)
    lengths: torch.Tensor     # (B,)
    mask: torch.Tensor        # (B, T) bool
    tokens: Optional[Sequence[Sequence[str]]] = None   # the words (``Features.tokens``)

    @classmethod
    def from_features(cls, f: Features) -> "Batch":
        lengths = torch.from_numpy(f.lengths)
        mask = torch.arange(f.words.shape[1])[None, :] < lengths[:, None]
        return cls(torch.from_numpy(f.words), torch.from_numpy(f.pre), torch.from_numpy(f.chars), lengths, mask,
                   f.tokens)

    @classmethod
    def of(cls, featurizer: Featurizer, sequences: Sequence[Sequence[str]], word_dropout: float = 0.0,
           rng: Optional[np.random.Generator] = None) -> "Batch":
        """``featurizer.features`` of ``sequences`` as tensors, for training."""
        return cls.from_features(featurizer.features(sequences, word_dropout, rng))


def frozen_table(vectors: Optional[np.ndarray]) -> Optional[nn.Embedding]:
    """The pretrained vectors as one frozen lookup, shared by every encoder of a parser."""
    if vectors is None or vectors.shape[1] <= 1:
        return None
    return nn.Embedding.from_pretrained(torch.tensor(vectors, dtype=torch.float32), freeze=True, padding_idx=0)


def param_group(module: nn.Module, lr: float) -> dict:
    """An optimiser's parameter group: the module's trainable parameters at rate ``lr``."""
    return {"params": [p for p in module.parameters() if p.requires_grad], "lr": lr}


def inside(seq: torch.Tensor, starts: torch.Tensor, ends: torch.Tensor) -> torch.Tensor:
    """(S, T) bool: which positions of each row of ``seq`` lie in its span [start, end)."""
    t = torch.arange(seq.shape[1])[None, :]
    return (t >= starts[:, None]) & (t < ends[:, None])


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

    def span_pool(self, out: torch.Tensor, rows: torch.Tensor, starts: torch.Tensor, ends: torch.Tensor) -> torch.Tensor:
        """(spans, 2 out) for token spans [start, end) of the instructions ``rows``: the forward
        state at the span's last word, the backward state at its first (bidirectional), and the
        max over its words."""
        seq = out[rows]                                                    # (S, T, D)
        pooled = seq.masked_fill(~inside(seq, starts, ends).unsqueeze(-1), -1e4).max(dim=1).values
        last = seq[torch.arange(len(rows)), ends - 1]
        if self.cfg.bidirectional:
            h = seq.shape[-1] // 2
            first = seq[torch.arange(len(rows)), starts]
            final = torch.cat([last[:, :h], first[:, h:]], dim=-1)
        else:
            final = last
        return torch.cat([final, pooled], dim=-1)

    def param_groups(self, lr: float) -> list[dict]:
        return [param_group(self, lr)]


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
        return best_paths(em.numpy(), b.lengths.tolist(), trans.numpy(), start.numpy(), end.numpy(),
                          self.tags, one_run_per_slot)


class JointModel(nn.Module):
    """One encoder pass over the whole instruction and three heads on it: phrase boundaries
    (B/I/O per word), the action of each phrase (from its words' states, which have seen the
    rest of the instruction) and the IOB slot tags of each word. Trained with the sum of the
    three losses."""

    def __init__(self, encoder: Encoder, slot_tags: Sequence[str], n_labels: int, split_tags: Sequence[str]):
        super().__init__()
        self.encoder = encoder
        self.split_tags, self.slot_tags = list(split_tags), list(slot_tags)
        self.boundary = nn.Linear(encoder.out_dim, len(split_tags))
        self.slots = nn.Linear(encoder.out_dim, len(slot_tags))
        self.action = nn.Linear(encoder.pooled_dim, n_labels)

    def forward(self, b: Batch):
        return self.encoder(b)[0]

    def heads(self, out: torch.Tensor, spans) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(boundary emissions, slot emissions, action scores of ``spans``: (row, start, end) triples)."""
        rows, starts, ends = (torch.tensor(c, dtype=torch.long) for c in zip(*spans))
        pooled = self.encoder.span_pool(out, rows, starts, ends)
        return self.boundary(out), self.slots(out), self.action(pooled)

    def param_groups(self, lr: float) -> list[dict]:
        """The encoder's parameters at its own rate (a pretrained one learns slowly), the heads' at ``lr``."""
        heads = [p for name, p in self.named_parameters() if not name.startswith("encoder.")]
        return self.encoder.param_groups(lr) + [{"params": heads, "lr": lr}]

    def loss(self, b: Batch, split_gold: torch.Tensor, slot_gold: torch.Tensor, spans, labels: torch.Tensor):
        boundary, slots, actions = self.heads(self(b), spans)
        return (nn.functional.cross_entropy(boundary[b.mask], split_gold[b.mask])
                + nn.functional.cross_entropy(slots[b.mask], slot_gold[b.mask])
                + nn.functional.cross_entropy(actions, labels))
