"""Word vectors: lookups, out-of-vocabulary behaviour, save/load, tiny trainings."""
import numpy as np
import pytest

from robot_nlu.nlu.embeddings import UNK, Embeddings, Vocabulary, char_vocabulary, load_embeddings, load_glove
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.models import Batch
from robot_nlu.training import word_vectors as et

SENTENCES = [s.split() for s in [
    "bring the coke to the kitchen", "bring the milk to the bedroom", "take the coke from the table",
    "take the milk from the fridge", "go to the kitchen", "go to the bedroom", "find the coke",
    "find the milk in the kitchen"]] * 30


def test_vocabulary_maps_unknown_words_to_unk():
    v = Vocabulary.build(["go", "go", "to", "kitchen"], min_count=2)
    assert v.ids(["go", "kitchen"]) == [v.index["go"], v.index[UNK]]


def test_glove_loads_offline_with_cap_and_extra_words():
    emb = load_glove(cap=1000, extra_words=["pringles", "kitchen", "notaword123"])
    assert emb.dim == 50 and emb.contains("the") and emb.contains("pringles")
    assert not emb.contains("notaword123")
    assert np.all(emb.lookup("notaword123") == 0)          # OOV: the zero row...
    assert np.linalg.norm(emb.lookup("kitchen")) > 0


def test_oov_words_keep_their_characters_and_a_flag():
    emb = load_glove(cap=1000)
    feat = Featurizer(Vocabulary.build(["go", "to", "the"]), emb.vocab, char_vocabulary())
    b = Batch.of(feat, [["go", "to", "zorblax"], ["go", "to", "qwimby"]])
    assert b.pre[0, 2] == 0 and b.pre[1, 2] == 0               # not in the table: flagged by id 0
    assert b.words[0, 2] == b.words[1, 2]                      # same <unk> learned id...
    assert not np.array_equal(b.chars[0, 2].numpy(), b.chars[1, 2].numpy())  # ...but distinct characters


def test_save_load_round_trip(tmp_path):
    emb = Embeddings("x", Vocabulary(["<pad>", "a", "b"]), np.arange(6, dtype=np.float32).reshape(3, 2))
    emb.save(tmp_path)
    back = Embeddings.load(tmp_path)
    assert back.vocab.words == emb.vocab.words and np.allclose(back.vectors, emb.vectors)
    assert np.allclose(load_embeddings("file", 0, path=str(tmp_path)).vectors, emb.vectors)
    with pytest.raises(ValueError, match="unknown embeddings"):
        load_embeddings("fasttext", 0)


def test_tiny_word2vec_and_glove_trainings_put_similar_words_together():
    for emb in (et.train_word2vec(SENTENCES, dim=16, epochs=20, sample=0, workers=1, seed=3),
                et.train_glove(SENTENCES, dim=16, epochs=60, lr=0.1, progress=False, seed=3)):
        def cos(a, b):
            x, y = emb.lookup(a), emb.lookup(b)
            return float(x @ y / (np.linalg.norm(x) * np.linalg.norm(y)))
        assert emb.contains("coke") and emb.dim == 16
        assert cos("coke", "milk") > cos("coke", "go"), emb.name


def test_cooccurrences_are_symmetric_and_distance_weighted():
    rows, cols, vals = et.cooccurrences([["a", "b", "c"]], {"a": 0, "b": 1, "c": 2}, window=2)
    got = {(int(r), int(c)): float(v) for r, c, v in zip(rows, cols, vals)}
    assert got[(0, 1)] == got[(1, 0)] == 1.0 and got[(0, 2)] == 0.5
