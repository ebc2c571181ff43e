"""Decoding IOB tags from a tagger's emission scores: the best valid path (never ``O I-x``),
and for the slots of one command the best path in which no slot name begins twice. numpy only:
with a dozen tags and a dozen tokens, per-step framework dispatch costs more than the arithmetic."""
from __future__ import annotations

from typing import Sequence

import numpy as np

FORBIDDEN = -1e4


def iob_transitions(tags: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Additive masks (0 allowed, -1e4 forbidden) for transitions and for the first tag."""
    k = len(tags)
    trans = np.zeros((k, k), np.float32)
    start = np.zeros(k, np.float32)
    for j, tj in enumerate(tags):
        if tj.startswith("I-"):
            start[j] = FORBIDDEN
            for i, ti in enumerate(tags):
                if ti[2:] != tj[2:] or ti == "O":
                    trans[i, j] = FORBIDDEN
    return trans, start


def iob_path(tags: Sequence[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(transitions, start, end) of plain IOB decoding over log-probabilities (no CRF)."""
    trans, start = iob_transitions(tags)
    return trans, start, np.zeros(len(tags), np.float32)


def log_softmax(x: np.ndarray) -> np.ndarray:
    shifted = x - x.max(axis=-1, keepdims=True)
    return shifted - np.log(np.exp(shifted).sum(axis=-1, keepdims=True))


def viterbi(em: np.ndarray, lengths: Sequence[int], trans: np.ndarray, start: np.ndarray,
            end: np.ndarray) -> list[list[int]]:
    """Best tag path per sequence (em: batch x tokens x tags) under additive transition
    scores, vectorised over the batch."""
    lengths = [int(n) for n in lengths]
    bsz, t, _ = em.shape
    score = em[:, 0] + start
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


def best_paths(em: np.ndarray, lengths: Sequence[int], trans: np.ndarray, start: np.ndarray, end: np.ndarray,
               tags: Sequence[str], one_run_per_slot: bool = False) -> list[list[int]]:
    """Best valid IOB path per sequence; with ``one_run_per_slot`` (slots of a command, not
    phrase boundaries) the best path in which no slot name begins twice. ``em`` are scores
    already on the path's scale: log-probabilities, or a CRF's emissions."""
    paths = viterbi(em, lengths, trans, start, end)
    if not one_run_per_slot:
        return paths
    for s, path in enumerate(paths):
        begins = [tags[t] for t in path if tags[t].startswith("B-")]
        if len(begins) != len(set(begins)):  # rare: only then the larger search
            paths[s] = viterbi_one_run_per_slot(em[s, :int(lengths[s])], trans, start, end, tags)
    return paths


def span_paths(log_probs: np.ndarray, spans: Sequence[tuple[int, int]], path: tuple, tags: Sequence[str]
               ) -> list[list[int]]:
    """The slot tag path of each token span [start, end) of one sequence's ``log_probs``
    (tokens x tags), decoded on its own with no slot name twice; an empty span has none."""
    return [best_paths(log_probs[None, a:e], [e - a], *path, tags, one_run_per_slot=True)[0] if e > a else []
            for a, e in spans]
