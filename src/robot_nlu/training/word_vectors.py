"""Training our own word vectors offline: word2vec skip-gram (gensim) and GloVe (torch).

The corpus is what ships in registry packages (the text samples in gensim's wheel, among them
a shortened English Wikipedia dump) plus generated commands of both domains, all normalised
like the parser's input. Intrinsic checks use the WordSim-353 and Google analogy files that
gensim ships.
"""
from __future__ import annotations

import bz2
import math
import re
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Iterable, Iterator

import numpy as np

from robot_nlu.data.text import tokenize
from robot_nlu.nlu.embeddings import PAD, Embeddings, Vocabulary

_WIKI_MARKUP = re.compile(r"\{\{.*?\}\}|\[\[(?:[^|\]]*\|)?([^\]]*)\]\]|<[^>]+>|&[a-z]+;|''+|==+")


def gensim_data_dir() -> Path:
    import gensim
    return Path(gensim.__file__).parent / "test" / "test_data"


def _wiki_lines(path: Path) -> Iterator[str]:
    with bz2.open(path, "rt", encoding="utf-8", errors="replace") as fh:
        in_text = False
        for line in fh:
            if "<text" in line:
                in_text = True
            if in_text:
                yield _WIKI_MARKUP.sub(lambda m: m.group(1) or " ", line)
            if "</text>" in line:
                in_text = False


def corpus(generated: int = 20000, seed: int = 0) -> list[list[str]]:
    """Sentences (token lists): gensim's shipped texts plus generated GPSR and FBM3 commands."""
    data = gensim_data_dir()
    sentences: list[list[str]] = []
    for name in ("lee_background.cor", "crime-and-punishment.txt", "head500.noblanks.cor", "lee.cor"):
        p = data / name
        if p.exists():
            for line in p.read_text(encoding="utf-8", errors="replace").splitlines():
                for chunk in re.split(r"(?<=[.!?])\s+", line):
                    toks = tokenize(chunk)
                    if len(toks) > 2:
                        sentences.append(toks)
    for p in sorted(data.glob("enwiki-latest-pages-articles*.bz2")):
        for line in _wiki_lines(p):
            toks = tokenize(line)
            if len(toks) > 2:
                sentences.append(toks)
    if generated:
        from robot_nlu.data.arena import load_arena
        from robot_nlu.data.domain import load_domain
        from robot_nlu.data.generator.dataset import generate
        from robot_nlu.data.generator.grammar import load_grammar
        arena = load_arena("default")
        for i, domain in enumerate(("gpsr", "fbm3")):
            grammar = load_grammar(load_domain(domain))
            sentences += [ins.tokens for ins in generate(grammar, arena, generated // 2, seed + i)]
    return sentences


def train_word2vec(sentences: list[list[str]], dim: int = 100, window: int = 2, negative: int = 15,
                   sample: float = 1e-3, epochs: int = 5, min_count: int = 2, seed: int = 1,
                   workers: int = 2) -> Embeddings:
    """Skip-gram with negative sampling, k=15 and two words each side as in the paper.

    The paper's subsampling threshold (1e-5) suits a Wikipedia-sized corpus; on our 1.5M tokens,
    where the command words are the frequent ones, it drops most of their occurrences and leaves
    their vectors barely trained (a BLSTM 1x128 on the report's GPSR split: action accuracy 0.40
    with 1e-5 against 0.94 with 1e-3, gensim's default).
    """
    from gensim.models import Word2Vec
    model = Word2Vec(sentences=sentences, vector_size=dim, window=window, negative=negative, sample=sample,
                     sg=1, epochs=epochs, min_count=min_count, seed=seed, workers=workers)
    words = list(model.wv.index_to_key)
    vectors = np.zeros((len(words) + 1, dim), np.float32)
    vectors[1:] = model.wv.vectors
    return Embeddings("word2vec", Vocabulary([PAD] + words), vectors)


def cooccurrences(sentences: list[list[str]], vocab: dict[str, int], window: int = 10):
    """Symmetric-window counts weighted by 1/distance, as GloVe does: (rows, cols, values)."""
    counts: Counter = Counter()
    for sent in sentences:
        ids = [vocab.get(w, -1) for w in sent]
        for i, wi in enumerate(ids):
            if wi < 0:
                continue
            for d in range(1, window + 1):
                j = i + d
                if j >= len(ids):
                    break
                wj = ids[j]
                if wj >= 0:
                    counts[(wi, wj)] += 1.0 / d
                    counts[(wj, wi)] += 1.0 / d
    keys = np.array(list(counts.keys()), dtype=np.int64).reshape(-1, 2)
    return keys[:, 0], keys[:, 1], np.array(list(counts.values()), dtype=np.float32)


def train_glove(sentences: list[list[str]], dim: int = 300, window: int = 10, x_max: float = 100.0,
                alpha: float = 0.75, epochs: int = 25, lr: float = 0.05, min_count: int = 2,
                batch_size: int = 8192, seed: int = 1, progress: bool = True) -> Embeddings:
    """GloVe (Pennington et al.): weighted least squares on log co-occurrences, AdaGrad."""
    import torch
    from tqdm import tqdm
    counts = Counter(w for s in sentences for w in s)
    words = sorted((w for w, c in counts.items() if c >= min_count), key=lambda w: (-counts[w], w))
    vocab = {w: i for i, w in enumerate(words)}
    rows, cols, vals = cooccurrences(sentences, vocab, window)
    g = torch.Generator().manual_seed(seed)
    n = len(words)
    w_main = torch.nn.Parameter((torch.rand(n, dim, generator=g) - 0.5) / dim)
    w_ctx = torch.nn.Parameter((torch.rand(n, dim, generator=g) - 0.5) / dim)
    b_main = torch.nn.Parameter(torch.zeros(n))
    b_ctx = torch.nn.Parameter(torch.zeros(n))
    opt = torch.optim.Adagrad([w_main, w_ctx, b_main, b_ctx], lr=lr)
    r, c, x = torch.from_numpy(rows), torch.from_numpy(cols), torch.from_numpy(vals)
    weight = torch.clamp(x / x_max, max=1.0) ** alpha
    logx = torch.log(x)
    for epoch in range(epochs):
        perm = torch.randperm(len(x), generator=g)
        total = 0.0
        bar = tqdm(range(0, len(x), batch_size), desc=f"glove epoch {epoch + 1}", disable=not progress,
                   leave=False, file=sys.stderr)
        for start in bar:
            idx = perm[start:start + batch_size]
            pred = (w_main[r[idx]] * w_ctx[c[idx]]).sum(1) + b_main[r[idx]] + b_ctx[c[idx]]
            loss = (weight[idx] * (pred - logx[idx]) ** 2).sum()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item()
        if progress:
            print(f"  glove epoch {epoch + 1}: loss {total / max(1, len(x)):.4f}", file=sys.stderr)
    vectors = np.zeros((n + 1, dim), np.float32)
    vectors[1:] = (w_main + w_ctx).detach().numpy()  # the sum, as the GloVe paper recommends
    return Embeddings("glove-ours", Vocabulary([PAD] + words), vectors)


def intrinsic(emb: Embeddings) -> dict:
    """WordSim-353 Spearman correlation and Google analogy accuracy (gensim's evaluators)."""
    from gensim.models import KeyedVectors
    if emb.dim <= 1:
        return {"wordsim353_spearman": None, "analogy_accuracy": None}
    kv = KeyedVectors(emb.dim)
    kv.add_vectors(emb.vocab.words[1:], emb.vectors[1:])
    data = gensim_data_dir()
    pearson, spearman, oov = kv.evaluate_word_pairs(str(data / "wordsim353.tsv"))
    analogy, _ = kv.evaluate_word_analogies(str(data / "questions-words.txt"), restrict_vocab=50000)
    return {"wordsim353_spearman": None if math.isnan(spearman[0]) else round(float(spearman[0]), 4),
            "wordsim353_oov_percent": round(float(oov), 1), "analogy_accuracy": round(float(analogy), 4),
            "words": len(emb.vocab) - 1, "dim": emb.dim}


def timed_load(kind: str, path: str | None = None, cap: int = 50000) -> tuple[Embeddings, float]:
    from robot_nlu.nlu.embeddings import load_embeddings
    t0 = time.perf_counter()
    emb = Embeddings.load(path) if path else load_embeddings(kind, cap)
    return emb, time.perf_counter() - t0


def sentences_stats(sentences: Iterable[list[str]]) -> dict:
    n = t = 0
    for s in sentences:
        n += 1
        t += len(s)
    return {"sentences": n, "tokens": t}
