"""Parsing runs the trained networks in numpy or ONNX Runtime, not in torch: both give torch's
outputs, for every encoder variant of the paper, on batches of phrases of unequal length."""
import numpy as np
import pytest
import torch

import robot_nlu
from robot_nlu.nlu import onnx_recurrent
from robot_nlu.nlu.decoding import best_paths
from robot_nlu.nlu.embeddings import Vocabulary, char_vocabulary
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.inference import (InferenceDetector, InferenceEncoder, InferenceTagger, joint_from_module,
                                     network_state)
from robot_nlu.nlu.models import ActionDetector, Batch, Encoder, EncoderConfig, JointModel, Tagger, frozen_table
from robot_nlu.nlu.networks import SPLIT_TAGS, JointNetworks
from robot_nlu.nlu.stages import LocalStages, parse_through, phrases_request

WORDS = "go to the kitchen find a coke and bring it to mary <referred-later>".split()
PHRASES = [["go", "to", "the", "kitchen"], ["find", "a", "zzyzx"], ["bring", "it", "to", "mary", "now", "please"], ["go"]]
VARIANTS = {
    "DBLSTM (the default)": dict(cell="lstm", layers=2, bidirectional=True),
    "LSTM": dict(cell="lstm", layers=1, bidirectional=False),
    "BGRU": dict(cell="gru", layers=1, bidirectional=True),
    "DRNN": dict(cell="rnn", layers=2, bidirectional=False),
}
BACKENDS = ["numpy"] + (["onnx"] if onnx_recurrent.available() else [])


def _parts(variant, seed=0):
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    pretrained = Vocabulary(["<pad>"] + WORDS[:8])
    vectors = np.vstack([np.zeros((1, 6)), rng.normal(size=(8, 6))]).astype(np.float32)
    feat = Featurizer(Vocabulary.build(WORDS), pretrained, char_vocabulary())
    cfg = EncoderConfig(hidden=12, word_dim=5, char_dim=4, char_filters=7, **VARIANTS[variant])

    def encoder():
        return Encoder(cfg, len(feat.words), len(feat.chars), frozen_table(vectors))
    return feat, vectors, encoder


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("variant", list(VARIANTS))
def test_detector_scores_and_tag_emissions_equal_torchs(variant, backend):
    feat, vectors, encoder = _parts(variant)
    detector = ActionDetector(encoder(), 5).eval()
    tagger = Tagger(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"]).eval()
    for m in (detector, tagger):  # trained weights are not near zero
        for p in m.parameters():
            if p.requires_grad:
                p.data.normal_(0, 0.5)
    batch, f = Batch.of(feat, PHRASES), feat.features(PHRASES)

    def fast(module):
        state = network_state(module)
        return InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend=backend), state
    with torch.inference_mode():
        want_scores, want_em = detector(batch).numpy(), tagger.emissions(batch).numpy()
    got_scores = InferenceDetector(*fast(detector))(f)
    fast_tagger = InferenceTagger(*fast(tagger), tagger.tags)
    got_em = fast_tagger.emissions(f)
    np.testing.assert_allclose(got_scores, want_scores, rtol=1e-5, atol=1e-5)
    valid = f.lengths[:, None] > np.arange(f.words.shape[1])[None, :]
    np.testing.assert_allclose(got_em[valid], want_em[valid], rtol=1e-5, atol=1e-5)
    assert fast_tagger.decode(f, one_run_per_slot=True) == tagger.decode(batch, one_run_per_slot=True)
    # The second call reads known words' inputs from the encoder's rows: the same outputs.
    np.testing.assert_allclose(fast_tagger.emissions(f), got_em, rtol=0, atol=0)


def test_a_crf_taggers_paths_equal_torchs():
    feat, vectors, encoder = _parts("DBLSTM (the default)", seed=3)
    tagger = Tagger(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"], crf=True).eval()
    for p in tagger.parameters():
        if p.requires_grad:
            p.data.normal_(0, 0.5)
    state = network_state(tagger)
    fast = InferenceTagger(InferenceEncoder(tagger.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy"),
                           state, tagger.tags, crf=True)
    assert fast.decode(feat.features(PHRASES), True) == tagger.decode(Batch.of(feat, PHRASES), True)


def test_unknown_words_are_not_kept_so_random_text_does_not_grow_the_server():
    feat, vectors, encoder = _parts("LSTM")
    module = Tagger(encoder(), ["O", "B-x", "I-x"]).eval()
    state = network_state(module)
    fast = InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy")
    fast.outputs(feat.features([["go", "to", "the", "kitchen"]]))
    kept = len(fast._rows)
    for i in range(50):
        fast.outputs(feat.features([[f"qx{i}", f"zv{i}"]]))
    assert len(fast._rows) == kept


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_joint_networks_heads_equal_torchs(backend):
    feat, vectors, encoder = _parts("DBLSTM (the default)", seed=5)
    model = JointModel(encoder(), ["O", "B-x", "I-x", "B-y", "I-y"], 4, SPLIT_TAGS).eval()
    for p in model.parameters():
        if p.requires_grad:
            p.data.normal_(0, 0.5)
    words = "go to the kitchen and find a zzyzx".split()
    spans = [(0, 4), (5, 8), (2, 3)]
    with torch.inference_mode():
        out = model(Batch.of(feat, [words]))
        boundary, slots, actions = model.heads(out, [(0, a, b) for a, b in spans])
    fast = joint_from_module(model, vectors, feat.unknown_word, backend=backend)
    states = fast.encode(feat.features([words]))[0]
    np.testing.assert_allclose(states, out[0].numpy(), rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(fast.action_scores(states, spans), actions.numpy(), rtol=1e-5, atol=1e-5)
    assert fast.slot_tags_of(states, spans) == [
        best_paths(torch.log_softmax(slots, -1).numpy()[:, a:b], [b - a], *fast.slot_path, fast.slot_tags, True)[0]
        for a, b in spans]


def test_a_joint_bundle_parses_through_the_same_stages(tiny_joint):
    folder, metrics, parser = tiny_joint
    assert isinstance(parser.networks, JointNetworks) and metrics.sets["test_iid"].action_accuracy > 0.5
    text = "go to the kitchen and find the milk then bring it to me"
    again = robot_nlu.open(folder)
    assert [c.to_json() for c in again.parse(text)] == [c.to_json() for c in parser.parse(text)]
    # The executive's stages, one after the other, give what parse gives.
    stages = LocalStages({"gpsr": parser}, "gpsr")
    assert parse_through(stages, text) == parser.parse(text)
    # Another request in between changes nothing: the answer is the request's.
    _, offsets = stages.split(text)
    scores = stages.classify(text, offsets)[1]
    parser.parse("bring me the coke from the kitchen and go to the bedroom")
    np.testing.assert_array_equal(stages.classify(text, offsets)[1], scores)
    # The older request of phrases alone: read as the instruction their words make.
    alone = stages.classify(*phrases_request([["go", "to", "the", "bedroom"]]))[1]
    np.testing.assert_array_equal(alone, stages.classify("go to the bedroom", [(0, 4)])[1])
    np.testing.assert_array_equal(alone, LocalStages({"gpsr": again}, "gpsr").classify("go to the bedroom", [(0, 4)])[1])


def test_kept_rows_are_copies_and_their_number_is_bounded(monkeypatch):
    from robot_nlu.nlu import inference
    monkeypatch.setattr(inference, "MAX_KEPT_ROWS", 3)
    feat, vectors, encoder = _parts("LSTM")
    module = Tagger(encoder(), ["O", "B-x", "I-x"]).eval()
    state = network_state(module)
    fast = InferenceEncoder(module.encoder.cfg, state, vectors, feat.unknown_word, backend="numpy")
    fast.outputs(feat.features([["go", "to", "the", "kitchen", "find", "a"]]))
    assert len(fast._rows) == 3 and all(row.base is None for row in fast._rows.values())


@pytest.mark.parametrize("name", ["gpsr", "fbm3"])
def test_the_shipped_defaults_parse_without_torch_or_transformers(name):
    """Nothing of training is imported to parse, and the recurrent layers run in ONNX Runtime."""
    pytest.importorskip("onnxruntime")
    pytest.importorskip("tokenizers")
    import subprocess
    import sys
    code = ("import sys, robot_nlu; p = robot_nlu.open(sys.argv[1]); "
            "print(p.backend, len(p.parse('go to the kitchen and find the milk')), "
            "sorted(m for m in ('torch', 'transformers') if m in sys.modules))")
    from robot_nlu.paths import models_dir
    out = subprocess.run([sys.executable, "-c", code, str(models_dir() / name)], capture_output=True, text=True,
                         timeout=120, check=True).stdout.split()
    assert out == ["onnx", "2", "[]"]
