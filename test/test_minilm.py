"""The MiniLM encoder family: the pretrained transformer under the joint heads, shipped as an
int8 ONNX graph that the same Parser, CLI and services load."""
import json

import numpy as np
import pytest

import robot_nlu
from robot_nlu.families.minilm import FILES as TRANSFORMER_FILES
from robot_nlu.nlu.bundle import MANIFEST, BundleError, sha256
from robot_nlu.nlu.networks import JointNetworks
from robot_nlu.nlu.stages import LocalStages, parse_through
from robot_nlu.nlu.subwords import MAX_PIECES, WordPieces

transformers = pytest.importorskip("transformers")
pytest.importorskip("onnxruntime")
torch = pytest.importorskip("torch")


@pytest.fixture(scope="module")
def pieces():
    from robot_nlu.nlu.minilm import pretrained_folder
    return WordPieces((pretrained_folder() / "tokenizer.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def encoder():
    from robot_nlu.nlu.encoder_config import TransformerConfig
    from robot_nlu.nlu.minilm import TransformerEncoder
    return TransformerEncoder(TransformerConfig()).eval()


def test_each_word_is_read_at_its_first_piece(pieces):
    p = pieces.batch([["snag", "the", "bjorn"], ["go"]])
    # [CLS] s ##na ##g the bjorn [SEP]: "the" starts at 4
    assert p.first[0].tolist() == [1, 4, 5]
    assert p.first[1].tolist() == [1, 0, 0]  # padding reads [CLS]
    assert p.mask.sum(axis=1).tolist() == [7, 3]
    assert p.ids[0, 0] == pieces.cls and p.ids[0, 6] == pieces.sep


def test_words_the_normaliser_erases_and_long_noise_keep_their_own_position(pieces):
    p = pieces.batch([["\u200b", "go"]])
    assert p.ids[0, 1] == pieces.unk and p.first[0].tolist() == [1, 2]
    noise = ["x" * 40 + str(i) for i in range(150)]  # the longest instruction a request may hold
    p = pieces.batch([noise])
    assert p.ids.shape[1] <= MAX_PIECES and len(set(p.first[0].tolist())) == 150
    assert pieces.batch([[]]).first.tolist() == [[0]]


def test_the_exported_graph_reads_words_as_torch_does_on_other_shapes_than_it_was_traced_with(encoder):
    from robot_nlu.nlu.encoder_config import TransformerConfig
    from robot_nlu.nlu.features import Features
    from robot_nlu.nlu.models import Batch
    from robot_nlu.nlu.onnx_transformer import TransformerRuntime
    sentences = [["search", "the", "garage", "for", "a", "hammer"], ["fetch", "my", "wallet"],
                 ["whoever", "is", "waving", "follow", "them", "to", "the", "exit", "please"]]
    with torch.inference_mode():
        expected = encoder(Batch(*(torch.zeros(1),) * 5, tokens=sentences))[0].numpy()
    f = Features(*(None,) * 4, tokens=sentences)
    exact = TransformerRuntime(TransformerConfig(), encoder.export_onnx(), encoder.pieces.json).outputs(f)
    for i, s in enumerate(sentences):
        np.testing.assert_allclose(exact[i, :len(s)], expected[i, :len(s)], rtol=1e-4, atol=1e-4)
    small = TransformerRuntime(TransformerConfig(), encoder.export_int8(), encoder.pieces.json).outputs(f)
    for i, s in enumerate(sentences):
        a, b = small[i, :len(s)].ravel(), expected[i, :len(s)].ravel()
        assert a @ b / np.linalg.norm(a) / np.linalg.norm(b) > 0.9  # int8: close, not equal


def test_a_minilm_bundle_parses_through_the_same_stages(tiny_minilm):
    folder, metrics, parser = tiny_minilm
    assert isinstance(parser.networks, JointNetworks) and parser.backend == "onnx"
    assert metrics.sets["test_real"].action_accuracy > 0.5
    listed = json.loads((folder / MANIFEST).read_text())["files"]
    assert set(TRANSFORMER_FILES) <= set(listed)
    assert all((folder / name).stat().st_size < 30 * 2**20 for name in listed)
    text = "go to the kitchen and find the milk then bring it to me"
    again = robot_nlu.open(folder)
    assert [c.to_json() for c in again.parse(text)] == [c.to_json() for c in parser.parse(text)]
    # The executive's four stages, one after the other, give what parse gives.
    assert parse_through(LocalStages({"gpsr": parser}, "gpsr"), text) == parser.parse(text)
    # Words of no language it knows still come back as a command, never dropped.
    assert len(parser.parse("éèê 你好")) == 1
    assert parser.parse(" ".join(["qwzx"] * 150))


def _copy(folder, tmp_path):
    import shutil
    out = tmp_path / "bundle"
    shutil.copytree(folder, out)
    return out


def _relist(folder, files):
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"] = {name: sha256(folder / name) for name in files}
    (folder / MANIFEST).write_text(json.dumps(manifest))


def test_a_minilm_bundle_without_its_graph_or_with_a_foreign_one_is_refused(tiny_minilm, tmp_path):
    folder, _, _ = tiny_minilm
    out = _copy(folder, tmp_path)
    (out / "transformer.onnx").unlink()
    _relist(out, [n for n in json.loads((folder / MANIFEST).read_text())["files"] if n != "transformer.onnx"])
    with pytest.raises(BundleError, match="transformer.onnx is not listed"):
        robot_nlu.open(out)
    out = _copy(folder, tmp_path / "b")
    (out / "transformer.onnx").write_bytes(b"not a graph")
    _relist(out, json.loads((folder / MANIFEST).read_text())["files"])
    with pytest.raises(BundleError, match="transformer.onnx: not an ONNX graph"):
        robot_nlu.open(out)


def test_the_minilm_family_runs_under_the_joint_heads(tmp_path):
    from robot_nlu.data.yamlfile import ConfigError
    from robot_nlu.training.config import TrainConfig
    path = tmp_path / "c.yaml"
    path.write_text("family: minilm\napproach: 2\n")
    with pytest.raises(ConfigError, match="one slot head"):
        TrainConfig.load(path)
