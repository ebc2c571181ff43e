"""What an attacker can hand the library: a tampered bundle from a shared drive, a malformed
recording, an endless text, a file name that forges lines. Each is one clear error or a
bounded answer, with the process alive and its memory bounded."""
import json
import os
import shutil
import subprocess
import sys
import threading
import wave
import zipfile

import numpy as np
import pytest

import robot_nlu
from robot_nlu import cli
from robot_nlu.nlu.bundle import MANIFEST, MAX_BYTES, WEIGHTS, BundleError, load_weights, sha256, train_config
from robot_nlu.nlu.limits import MAX_CHARS, MAX_TOKENS, check_text, preview
from robot_nlu.nlu.lines import MAX_LINE_BYTES, input_lines, parse_line
from robot_nlu.paths import models_dir


def _copy(name, tmp_path):
    folder = tmp_path / name
    shutil.copytree(models_dir() / name, folder)
    return folder


@pytest.fixture
def minilm_copy(tiny_minilm, tmp_path):
    """A copy of a bundle of the transformer family (its ONNX graph and tokenizer) to tamper with."""
    folder = tmp_path / "minilm"
    shutil.copytree(tiny_minilm[0], folder)
    return folder


def _relist(folder, *names):
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"].update({n: sha256(folder / n) for n in names})
    (folder / MANIFEST).write_text(json.dumps(manifest))


def _cli_error(folder, tmp_path, capsys) -> str:
    """The one stderr line of `parse --model folder` refusing the bundle."""
    src = tmp_path / "in.txt"
    src.write_text("go to the kitchen\n")
    assert cli.main(["parse", "--model", str(folder), "--input", str(src)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("robot_nlu: error: ") and len(err.strip().splitlines()) == 1, err
    return err


# ---- the bundle loader ------------------------------------------------------------------

def test_a_graph_whose_tensor_is_external_data_is_refused_before_onnx_runtime_reads_it(minilm_copy, tmp_path,
                                                                                         monkeypatch, capsys):
    onnx = pytest.importorskip("onnx")
    from onnx.external_data_helper import set_external_data
    folder = minilm_copy
    model = onnx.load_model_from_string((folder / "transformer.onnx").read_bytes())
    tensor = next(t for t in model.graph.initializer if t.raw_data and len(t.dims) == 1)
    # The secret lies in the working directory: ONNX Runtime resolves a graph-from-bytes there.
    monkeypatch.chdir(tmp_path)
    (tmp_path / "secret.bin").write_bytes(os.urandom(len(tensor.raw_data)))
    set_external_data(tensor, location="secret.bin")
    tensor.ClearField("raw_data")
    tensor.data_location = onnx.TensorProto.EXTERNAL
    (folder / "transformer.onnx").write_bytes(model.SerializeToString())
    _relist(folder, "transformer.onnx")
    with pytest.raises(BundleError, match=r"transformer.onnx: refused: .*external file \('secret.bin'\)"):
        robot_nlu.open(folder)
    assert "external file" in _cli_error(folder, tmp_path, capsys)


def test_a_graph_with_an_operator_outside_the_standard_domains_is_refused(minilm_copy):
    onnx = pytest.importorskip("onnx")
    folder = minilm_copy
    model = onnx.load_model_from_string((folder / "transformer.onnx").read_bytes())
    model.graph.node[0].domain = "com.evil"
    model.opset_import.add(domain="com.evil", version=1)
    (folder / "transformer.onnx").write_bytes(model.SerializeToString())
    _relist(folder, "transformer.onnx")
    with pytest.raises(BundleError, match=r"transformer.onnx: refused: operator set 'com.evil'"):
        robot_nlu.open(folder)


def test_a_manifest_that_is_a_symlink_is_not_followed(tmp_path, capsys):
    folder = _copy("gpsr", tmp_path)
    (tmp_path / "elsewhere.json").write_bytes((folder / MANIFEST).read_bytes())
    (folder / MANIFEST).unlink()
    (folder / MANIFEST).symlink_to(tmp_path / "elsewhere.json")
    with pytest.raises(BundleError, match=r"manifest.json: not a plain file \(a symbolic link\)"):
        robot_nlu.open(folder)
    assert "symbolic link" in _cli_error(folder, tmp_path, capsys)


def test_a_manifest_that_is_a_fifo_is_refused_without_blocking(tmp_path):
    folder = _copy("gpsr", tmp_path)
    (folder / MANIFEST).unlink()
    os.mkfifo(folder / MANIFEST)
    # In a process of its own, with a deadline: opening a FIFO for reading blocks until a
    # writer comes, which none does.
    run = subprocess.run([sys.executable, "-m", "robot_nlu", "parse", "--model", str(folder)], input=b"hi\n",
                         capture_output=True, timeout=120)
    assert run.returncode == 2
    assert b"manifest.json: not a plain file (a FIFO)" in run.stderr and b"Traceback" not in run.stderr


def _zip_bomb(path, declared: int):
    """An .npz whose one member is a valid .npy header and ``declared`` bytes of zeros, deflated
    (about a thousandth of that on disk)."""
    header = np.lib.format.header_data_from_array_1_0(np.zeros(0, np.float32))
    header["shape"] = (declared // 4,)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        with archive.open("joint/encoder.rnn.weight_ih_l0.npy", "w", force_zip64=True) as member:
            np.lib.format.write_array_header_1_0(member, header)
            block = bytes(1 << 22)
            for _ in range(declared // len(block)):
                member.write(block)


def test_a_zip_bomb_as_weights_is_refused_before_it_is_inflated(tmp_path, capsys):
    folder = _copy("gpsr", tmp_path)
    _zip_bomb(folder / WEIGHTS, 1 << 30)
    assert (folder / WEIGHTS).stat().st_size < MAX_BYTES[WEIGHTS]  # small on disk: only its members tell
    _relist(folder, WEIGHTS)
    with pytest.raises(BundleError, match=r"weights.npz: not a bundle's weights \(its arrays declare 1073741\d+ bytes"):
        robot_nlu.open(folder)
    assert "declare" in _cli_error(folder, tmp_path, capsys)


def _npy_with(header: dict, body: bytes, pad: int = 0) -> bytes:
    """.npy bytes (format 2.0) of this header, ``pad`` spaces longer than it needs, and body."""
    text = (repr(header) + " " * pad + "\n").encode("latin1")
    return b"\x93NUMPY\x02\x00" + len(text).to_bytes(4, "little") + text + body


@pytest.mark.parametrize("case, make, message", [
    ("huge header", lambda: _npy_with({"descr": "<f2", "fortran_order": False, "shape": (3, 4)}, bytes(24),
                                      pad=200_000), r"pretrained.npy: .*not an array of numbers .*[Hh]eader"),
    ("absurd shape", lambda: _npy_with({"descr": "<f2", "fortran_order": False, "shape": (10 ** 12, 50)},
                                       bytes(4000)), r"pretrained.npy: .*declares shape \[1000000000000, 50\]"),
    ("object dtype", lambda: _npy_with({"descr": "|O", "fortran_order": False, "shape": (2,)}, bytes(16)),
     r"pretrained.npy: .*holds object"),
])
def test_a_pretrained_table_with_a_hostile_npy_header_is_refused(case, make, message, tmp_path):
    folder = _copy("gpsr", tmp_path)
    (folder / "pretrained.npy").write_bytes(make())
    _relist(folder, "pretrained.npy")
    with pytest.raises(BundleError, match=message):
        robot_nlu.open(folder)


def test_a_file_over_its_cap_is_refused_before_it_is_read(tmp_path):
    folder = _copy("gpsr", tmp_path)
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["padding"] = "x" * (MAX_BYTES[MANIFEST] + 1)
    (folder / MANIFEST).write_text(json.dumps(manifest))
    with pytest.raises(BundleError, match=r"manifest.json: \d+ bytes, more than the 1 MiB"):
        robot_nlu.open(folder)


@pytest.mark.parametrize("key, value", [("hidden", 10 ** 9), ("layers", 10 ** 6), ("hidden", -1),
                                        ("char_filters", 10 ** 8)])
def test_absurd_sizes_in_the_config_are_refused_before_anything_is_allocated(key, value, tmp_path):
    folder = _copy("gpsr", tmp_path)
    config = json.loads((folder / "config.json").read_text())
    config["models"]["encoder"][key] = value
    (folder / "config.json").write_text(json.dumps(config))
    _relist(folder, "config.json")
    with pytest.raises(BundleError, match=rf"cannot build the models from this bundle \(its encoder: {key} "):
        robot_nlu.open(folder)


def test_encoder_sizes_that_do_not_fit_the_weights_are_refused_before_anything_is_allocated(tmp_path):
    folder = _copy("gpsr", tmp_path)
    config = json.loads((folder / "config.json").read_text())
    config["models"]["encoder"]["hidden"] = 4000  # within bounds, but not the weights' 128
    (folder / "config.json").write_text(json.dumps(config))
    _relist(folder, "config.json")
    with pytest.raises(BundleError, match=r"weight_hh_l0 does not fit 2 lstm layers of 4000 units"):
        robot_nlu.open(folder)


def _precompiled_charsmap_tokenizer(folder):
    """A tokenizer.json that is JSON and a tokenizer's shape, whose normaliser the Rust
    library panics on while reading it."""
    tok = json.loads((folder / "tokenizer.json").read_text())
    tok["normalizer"] = {"type": "Precompiled", "precompiled_charsmap": "AAAA"}
    return json.dumps(tok)


@pytest.mark.parametrize("content", ["{not json", '{"model": {"type": "WordPiece"}}', "panics"])
def test_a_malformed_tokenizer_is_one_bundle_error_line(content, minilm_copy, tmp_path, capsys):
    folder = minilm_copy
    text = _precompiled_charsmap_tokenizer(folder) if content == "panics" else content
    (folder / "tokenizer.json").write_text(text)
    _relist(folder, "tokenizer.json")
    with pytest.raises(BundleError, match=r"tokenizer.json(: no| is no) WordPiece tokenizer"):
        robot_nlu.open(folder)
    assert "tokenizer.json" in _cli_error(folder, tmp_path, capsys)


@pytest.mark.parametrize("arena", ["../../etc/passwd", "/etc/arena.yaml", "sub/dir"])
def test_a_training_config_naming_a_path_outside_the_bundle_is_not_followed(arena, tmp_path):
    from robot_nlu.nlu.opening import arena_for
    folder = _copy("gpsr", tmp_path)
    config = json.loads((folder / "config.json").read_text())
    config["train_config"]["arena"] = arena
    (folder / "config.json").write_text(json.dumps(config))
    _relist(folder, "config.json")
    with pytest.raises(BundleError, match=r"train_config.arena .* is a path"):
        train_config(folder)
    found, note = arena_for("", str(folder))
    assert found is None and "is a path" in note
    assert train_config(models_dir() / "gpsr")["arena"] == "default"  # a name is followed


def test_the_shipped_weights_read_as_numpy_reads_them():
    for name in ("gpsr", "fbm3-separate"):
        ours = load_weights(models_dir() / name / WEIGHTS)
        with np.load(models_dir() / name / WEIGHTS, allow_pickle=False) as theirs:
            assert sorted(f"{n}/{p}" for n, ps in ours.items() for p in ps) == sorted(theirs.files)
            for key in theirs.files:
                net, _, p = key.partition("/")
                np.testing.assert_array_equal(ours[net][p], theirs[key].astype(np.float32))


# ---- every request answered ------------------------------------------------------------

def rust_panic() -> BaseException:
    """A real pyo3 PanicException (a BaseException, not an Exception), from the Rust tokenizer
    reading the pretrained MiniLM's tokenizer with a normaliser it panics on."""
    from tokenizers import Tokenizer
    from robot_nlu.nlu.minilm import pretrained_folder
    try:
        Tokenizer.from_str(_precompiled_charsmap_tokenizer(pretrained_folder()))
    except BaseException as exc:  # noqa: B036
        assert not isinstance(exc, Exception)
        return exc
    raise AssertionError("the tokenizer did not panic")


class PanickingTokenizer:
    """The bundle's tokenizer, panicking as the Rust library does on one word."""

    def __init__(self, real, panic):
        self.real, self.panic = real, panic

    def encode(self, word, **kwargs):
        if word == "kaboom":
            raise self.panic
        return self.real.encode(word, **kwargs)


@pytest.fixture(scope="module")
def panicking_parser(tiny_minilm):
    parser = robot_nlu.open(tiny_minilm[0])
    pieces = parser.networks.joint.encoder.pieces
    pieces.tokenizer = PanickingTokenizer(pieces.tokenizer, rust_panic())
    return parser


def test_a_tokenizer_panic_costs_only_its_own_line(panicking_parser, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(robot_nlu, "open", lambda *a, **k: panicking_parser)
    src = tmp_path / "in.txt"
    src.write_text("find the kaboom\ngo to the kitchen\n")
    assert cli.main(["parse", "--model", str(models_dir() / "gpsr"), "--input", str(src), "--arena", "none"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(rows) == 2
    assert rows[0]["commands"] == [] and rows[0]["error"].startswith("internal error: PanicException")
    assert rows[1]["commands"] and "error" not in rows[1]


def test_a_line_of_gigabytes_costs_no_more_than_the_line_cap():
    import io

    class Endless(io.RawIOBase):
        """``size`` bytes of "go " and no newline, then one short line, made as they are read."""

        def __init__(self, size):
            self.left, self.tail = size, b"\nfind the milk\n"

        def readable(self):
            return True

        def readinto(self, buffer):
            if self.left <= 0:
                n = min(len(buffer), len(self.tail))
                buffer[:n], self.tail = self.tail[:n], self.tail[n:]
                return n
            n = min(len(buffer), self.left)
            buffer[:n] = (b"go " * (n // 3 + 1))[:n]
            self.left -= n
            return n

    lines = input_lines(io.BufferedReader(Endless(3 << 30)))
    first = next(lines)
    assert len(first) == MAX_LINE_BYTES and first.size == 3 << 30
    commands, out = parse_line(None, first)
    assert commands == [] and out["error"].startswith("instruction too long: 3221225472 bytes")
    assert len(out["text"]) < 200
    assert next(lines) == "find the milk"


# ---- every text bounded like an instruction ----------------------------------------------

@pytest.mark.parametrize("text, why", [("x" * (MAX_CHARS + 1), f"{MAX_CHARS + 1} characters"),
                                       ("go " * (MAX_TOKENS + 1), f"{MAX_TOKENS + 1} words"),
                                       ("y" * 10_000_000, "10000000 characters"), (None, "not text")])
def test_a_text_over_the_instruction_limit_is_refused_by_the_shared_check(text, why):
    assert why in check_text(text)
    assert check_text("go to the kitchen and find the milk") is None
    assert check_text("x" * MAX_CHARS) is None


def test_what_is_logged_or_published_of_a_text_is_a_bounded_prefix():
    huge = "bring me " + "a" * 10_000_000
    shown = preview(huge)
    assert shown.startswith("bring me aaa") and len(shown) < 200 and "10000009 characters" in shown
    assert preview("find the milk") == "find the milk"
    assert len(preview(list(range(10 ** 6)))) <= 120


# ---- audio ---------------------------------------------------------------------------------

def _wav(path, rate, seconds=None, frames=None):
    frames = frames if frames is not None else int(rate * seconds)
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(max(rate, 1))
        w.writeframes(np.zeros(frames, np.int16).tobytes())
    if rate == 0:  # wave refuses to write a rate of 0: set the header's field by hand
        data = bytearray(path.read_bytes())
        data[24:28] = (0).to_bytes(4, "little")
        path.write_bytes(bytes(data))
    return path


@pytest.mark.parametrize("rate, frames, message", [
    (1, 2000, "sample rate 1 Hz"), (0, 2000, "sample rate 0 Hz"), (96000, 9600, "sample rate 96000 Hz"),
    (16000, 16000 * 31, "31.0 s long"),
])
def test_a_wav_out_of_bounds_is_an_answer_not_a_hang_or_an_exception(rate, frames, message, tmp_path):
    from robot_nlu.speech.asr import load_audio
    path = _wav(tmp_path / "x.wav", rate, frames=frames)
    with pytest.raises(ValueError, match=rf"audio not understood: .*x.wav: {message}"):
        load_audio(path)
    with pytest.raises(ValueError, match=rf"^audio not understood: {message}"):
        load_audio(path.read_bytes())


def test_the_duration_cap_is_configurable(tmp_path):
    from robot_nlu.speech.asr import load_audio
    path = _wav(tmp_path / "x.wav", 16000, seconds=3)
    assert len(load_audio(path)) == 48000
    with pytest.raises(ValueError, match="3.0 s long .limit 2 s"):
        load_audio(path, max_seconds=2)


def test_a_fifo_named_as_audio_is_refused_without_blocking(tmp_path):
    from robot_nlu.speech.asr import load_audio
    os.mkfifo(tmp_path / "x.wav")
    outcome = []

    def read():
        try:
            load_audio(tmp_path / "x.wav")
        except ValueError as exc:
            outcome.append(str(exc))
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    reader.join(10)
    if reader.is_alive():  # unblock the reader, then fail
        with open(tmp_path / "x.wav", "wb"):
            pass
        pytest.fail("reading a FIFO blocked")
    assert outcome and "not a plain file (a FIFO)" in outcome[0]


class FixedASR:
    """Hears the same words in every readable file; refuses what load_audio refuses."""

    def transcribe(self, path):
        from robot_nlu.speech.asr import Transcript, load_audio
        load_audio(path)
        return Transcript("find the apple")


def test_file_names_cannot_forge_lines_in_the_fbm3_results(tmp_path):
    from robot_nlu.speech import fbm3
    audio = tmp_path / "audio"
    audio.mkdir()
    names = ["plain.wav", "a|forged|frame.wav", "two\nlines.wav", "sep\u2028x.wav", "bad rate.wav"]
    for name in names:
        _wav(audio / name, 1 if name == "bad rate.wav" else 16000, seconds=1)
    out = tmp_path / "results.txt"
    parser = robot_nlu.open(models_dir() / "fbm3")
    assert fbm3.run(parser, FixedASR(), audio, out, progress=False) == len(names)
    lines = out.read_text(encoding="utf-8").splitlines()
    assert len(lines) == len(names) and all(line.count("|") == 2 for line in lines)
    fields = {line.split("|")[0]: line.split("|")[1:] for line in lines}
    assert set(fields) == {"plain.wav", "a%7Cforged%7Cframe.wav", "two%0Alines.wav", "sep%E2%80%A8x.wav",
                           "bad rate.wav"}
    assert fields["plain.wav"][0] == "find the apple" and fields["plain.wav"][1]
    assert fields["bad rate.wav"] == ["", ""]


# ---- bounded memory ----------------------------------------------------------------------

def test_the_word_piece_and_lemma_caches_are_bounded(tiny_minilm):
    from robot_nlu.nlu import grounding, subwords
    pieces = robot_nlu.open(tiny_minilm[0]).networks.joint.encoder.pieces
    for i in range(subwords.KEPT_WORDS + 500):
        pieces.word(f"zq{i}x")
    assert pieces.word.cache_info().currsize == subwords.KEPT_WORDS
    for i in range(grounding.KEPT_LEMMAS + 500):
        grounding._lemmas([f"zq{i}s"])
    assert grounding._LEMMATIZER._cached_lemmatize.cache_info().currsize <= grounding.KEPT_LEMMAS
