"""A trained model on disk: files, a manifest with their checksums, and a format version.

Loading checks all of it first, so a missing, truncated or foreign bundle is refused with a
message that says which file and what is wrong, before any model is built.

Model folders are passed between teams, and the manifest is an unsigned hash beside the files:
it proves a file is intact, not that whoever made it is honest. So a bundle is safe to load by
what it can hold, not by its checksums: only JSON and numpy arrays read without pickle, and
nothing the manifest does not list (format 1 held a pickled rejector, which runs code when
loaded). Format 3 keeps the network weights as arrays too (weights.npz), so that a parser is
built without torch; format 2's weights.pt is still read, through torch's ``weights_only``
loader, where torch is installed.

Nor is a file trusted to be the size or the kind it says (docs/security.md): every file is a
regular one (no link, FIFO or device), inside the folder, under a cap per file, read once and
checked against its checksum as read; arrays are parsed with their declared sizes checked
before anything is allocated, an ONNX graph is checked before ONNX Runtime sees it (no
external data, standard operators only), and the training config names no path outside the
bundle. Whatever goes wrong is one BundleError line naming the file and the reason.
"""
from __future__ import annotations

import hashlib
import io
import json
import os
import pickle
import platform
import re
import reprlib
import time
from dataclasses import dataclass
from pathlib import Path
import numpy as np

from robot_nlu.data.domain import Domain
from robot_nlu.nlu.embeddings import Embeddings, Vocabulary
from robot_nlu.nlu.encoder_config import EncoderConfig
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.files import UnsafeFile, npy_array, npz_arrays, read_regular
from robot_nlu.nlu.inference import GATES, InferenceEncoder
from robot_nlu.nlu.limits import STOPPING
from robot_nlu.nlu.family import BuildParts, families, family_named, family_of
from robot_nlu.nlu.parser import Parser
from robot_nlu.nlu.rejection import OtherRejector

FORMAT = 3
READ_FORMATS = (2, 3)
MANIFEST = "manifest.json"
WEIGHTS, FORMAT_2_WEIGHTS = "weights.npz", "weights.pt"
# What the loader reads, then what it never reads but training writes for people.
LOADED = ("config.json", "vocab.json", "pretrained.npy", "pretrained.json", WEIGHTS,
          "rejector.json", "rejector.npz")
# The files of every bundle; an encoder family may add its own (``Family.files``: the minilm
# family's int8 ONNX graph and WordPiece tokenizer), listed by ``bundle_files``.
FILES = LOADED + ("curves.json", "metrics.json", "METRICS.md")
FORMAT_2_FILES = tuple(FORMAT_2_WEIGHTS if f == WEIGHTS else f for f in FILES)
FORMAT_1_REJECTOR = "rejector.joblib"  # a pickle: never loaded, only recognised and refused
_SHA256 = re.compile(r"^[0-9a-f]{64}$")


_MiB = 1 << 20
# The most bytes each file may have: several times the shipped bundles' (the MiniLM graph is
# 22 MB, the GloVe rows 5 MB, the LSTM weights 2-5 MB), far below what would exhaust a robot.
# An .npz may unpack to at most its own cap (numpy.savez stores arrays uncompressed).
MAX_BYTES = {MANIFEST: 1 * _MiB, "config.json": 1 * _MiB, "vocab.json": 16 * _MiB,
             "pretrained.npy": 128 * _MiB, "pretrained.json": 16 * _MiB, WEIGHTS: 128 * _MiB,
             FORMAT_2_WEIGHTS: 128 * _MiB, "rejector.json": 1 * _MiB, "rejector.npz": 16 * _MiB,
             "curves.json": 16 * _MiB, "metrics.json": 16 * _MiB, "METRICS.md": 4 * _MiB}
# Sizes a bundle's config may give a recurrent encoder: the shipped ones have 1-2 layers of
# 96-128 units, and each must fit the weights it comes with (checked before building).
MAX_LAYERS, MAX_UNITS = 8, 4096
# Operator domains of a graph ONNX Runtime may run: the standard ones (no contrib or custom ops).
STANDARD_DOMAINS = ("", "ai.onnx", "ai.onnx.ml")


class BundleError(ValueError):
    """One line: the file and what is wrong with it."""

    def __init__(self, message):
        super().__init__(" ".join(str(message).split()))


def family_files() -> dict[str, int]:
    """The files the encoder families add to a bundle, and the most bytes each may have."""
    return {name: cap for family in families().values() for name, cap in family.files.items()}


def bundle_files() -> tuple:
    """Every file a format-3 bundle may hold besides its manifest."""
    return FILES + tuple(family_files())


def _cap(name: str) -> int:
    return MAX_BYTES.get(name) or family_files()[name]


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def library_versions() -> dict:
    import sklearn
    import torch

    from robot_nlu.version import __version__
    return {"robot_nlu": __version__, "python": platform.python_version(), "torch": torch.__version__,
            "numpy": np.__version__, "scikit-learn": sklearn.__version__}


def manifest_files(folder: Path, files) -> dict:
    """The manifest's ``files``: each name and its sha256."""
    unknown = sorted(set(files) - set(bundle_files()))
    if unknown:  # the loader would refuse the bundle, so refuse to write it
        raise ValueError(f"not files of a format-{FORMAT} bundle: {', '.join(unknown)}")
    return {name: sha256(folder / name) for name in sorted(files)}


def write_manifest(folder: str | Path, files: list[str], info: dict) -> dict:
    folder = Path(folder)
    manifest = {"format": FORMAT, "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                "versions": library_versions(), **info, "files": manifest_files(folder, files)}
    (folder / MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
    return manifest


def _read_manifest(folder: Path) -> dict:
    path = folder / MANIFEST
    try:
        manifest = json.loads(read_regular(path, MAX_BYTES[MANIFEST]).decode("utf-8"))
    except FileNotFoundError:
        raise BundleError(f"{path}: missing; {folder} is not a robot_nlu model bundle") from None
    except UnsafeFile as exc:
        raise BundleError(str(exc)) from None
    except (OSError, ValueError, RecursionError) as exc:
        raise BundleError(f"{path}: unreadable manifest ({exc})") from None
    if not isinstance(manifest, dict):
        raise BundleError(f"{path}: a manifest is a JSON object, this is a {type(manifest).__name__}")
    version = manifest.get("format")
    if version == 1:
        raise BundleError(f"{path}: bundle format 1, whose rejector is a pickle (rejector.joblib) that "
                          f"can run code when loaded; this robot_nlu reads only format {FORMAT}. Retrain "
                          "with `python -m robot_nlu train`, or, if you trust whoever made it, convert "
                          "it: load rejector.joblib, save it with OtherRejector.save, delete it and "
                          "rewrite the manifest")
    if version not in READ_FORMATS:
        raise BundleError(f"{path}: bundle format {reprlib.repr(version)}, this robot_nlu reads formats "
                          f"{' and '.join(map(str, READ_FORMATS))}; retrain with `python -m robot_nlu train`")
    files = manifest.get("files")
    if not isinstance(files, dict) or not all(isinstance(d, str) and _SHA256.match(d) for d in files.values()):
        raise BundleError(f"{path}: no complete file list ('files' must map every file of the "
                          "bundle to its sha256)")
    return manifest


def check_bundle(folder: str | Path) -> dict:
    """The manifest, once the folder holds exactly the files it lists, each known and intact."""
    return _verify(Path(folder))[0]


def _verify(folder: Path, keep=()) -> tuple[dict, dict[str, bytes]]:
    """(the manifest, the bytes of the listed files named in ``keep``): every listed file read
    once (bounded) and checked against its checksum as read, so that what is loaded is what
    was checked, even if the folder changes meanwhile."""
    if not folder.is_dir():
        raise BundleError(f"{folder}: no model bundle here (not a directory)")
    manifest = _read_manifest(folder)
    listed, version = manifest["files"], manifest["format"]
    files, loaded = _files_of(version)
    for name in listed:
        if name not in files:  # also any path: "../x", "sub/x" are not a bundle's files
            raise BundleError(f"{folder / MANIFEST}: lists {name[:100]!r}, which is no file of a format-{version} "
                              f"bundle (those are {', '.join(files)})")
    for name in loaded:
        if name not in listed:
            raise BundleError(f"{folder / MANIFEST}: no complete file list ({name} is not listed)")
    for entry in sorted(p.name for p in folder.iterdir()):
        if entry != MANIFEST and entry not in listed:
            raise BundleError(f"{folder / entry[:100]}: not listed in the manifest; a bundle holds only the "
                              "files its manifest lists (remove it, or retrain)")
    contents = {}
    for name, digest in listed.items():
        f = folder / name
        try:
            data = read_regular(f, _cap(name))
        except FileNotFoundError:
            raise BundleError(f"{f}: missing from the bundle") from None
        except UnsafeFile as exc:
            raise BundleError(str(exc)) from None
        except OSError as exc:
            raise BundleError(f"{f}: unreadable ({exc.strerror or exc})") from None
        if hashlib.sha256(data).hexdigest() != digest:
            raise BundleError(f"{f}: corrupt or truncated (checksum does not match the manifest)")
        if name in keep:
            contents[name] = data
    return manifest, contents


def _files_of(version: int) -> tuple[tuple, tuple]:
    """(every file, the files the loader reads) of a bundle of that format."""
    if version == 2:
        return FORMAT_2_FILES, tuple(FORMAT_2_WEIGHTS if f == WEIGHTS else f for f in LOADED)
    return bundle_files(), LOADED


# ---- a Parser to and from a bundle -------------------------------------------------------

@dataclass
class Provenance:
    """What a bundle says about how it was made, beside the model: the training config, the
    scores, the learning curves, the command that trained it, and its metrics card."""
    train_config: dict
    metrics: dict
    curves: dict
    command: str
    seed: int
    card: str


def check_output_folder(folder: str | Path) -> None:
    """ValueError, before minutes of training, when ``folder`` holds files that are not a
    bundle's: the bundle written there would be refused for them."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{folder}: not a directory, cannot hold a model bundle")
    strangers = sorted(p.name for p in folder.iterdir()) if folder.is_dir() else []
    strangers = [n for n in strangers if n not in bundle_files() + (MANIFEST, FORMAT_1_REJECTOR, FORMAT_2_WEIGHTS)]
    if strangers:
        raise ValueError(f"{folder}: holds {', '.join(strangers[:5])}, which no bundle holds; "
                         "train into an empty or new folder")


def save(parser: Parser, folder: str | Path, provenance: Provenance) -> dict:
    """Writes ``parser`` as a bundle that ``load`` reads back; returns the manifest."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    # Retraining into an older bundle's folder: its rejector pickle (format 1) or torch weights
    # (format 2) would be unlisted files, and the new bundle refused.
    (out / FORMAT_1_REJECTOR).unlink(missing_ok=True)
    (out / FORMAT_2_WEIGHTS).unlink(missing_ok=True)
    for name in family_files():  # an earlier bundle's, of another family, written again below if this is one
        (out / name).unlink(missing_ok=True)
    files = parser.pretrained.save(out)
    d = parser.domain
    nets = parser.networks
    family = family_named(nets.family)
    networks, config, written = family.save(nets, out)
    files += written
    slot_tags = list(nets.slot_tag_names)
    config = {"train_config": provenance.train_config, "family": family.name, **config,
              "detector_marks_referred": nets.marks_referred, "domain": d.to_dict()}
    _write_json(out / "config.json", config, indent=2)
    _write_json(out / "vocab.json", {"words": parser.featurizer.words.words, "chars": parser.featurizer.chars.words,
                                     "slot_tags": slot_tags, "labels": list(d.labels)})
    save_weights(out / WEIGHTS, networks)
    files += parser.rejector.save(out)
    _write_json(out / "curves.json", provenance.curves, indent=2)
    _write_json(out / "metrics.json", provenance.metrics, indent=2)
    (out / "METRICS.md").write_text(provenance.card, encoding="utf-8")
    files += ["config.json", "vocab.json", WEIGHTS, "curves.json", "metrics.json", "METRICS.md"]
    return write_manifest(out, files, {"domain": d.name, "command": provenance.command, "seed": provenance.seed})


def load(folder: str | Path, backend: str = "auto", threads: int = 1) -> Parser:
    """The Parser a bundle holds, once ``check_bundle`` found the folder whole; anything of the
    wrong shape inside is a BundleError naming the folder. ``backend``: how the networks run
    (``inference.BACKENDS``), on ``threads`` threads (one: the robot's other nodes keep theirs)."""
    folder = Path(folder)
    manifest, contents = _verify(folder, keep=LOADED + tuple(family_files()) + (FORMAT_2_WEIGHTS,))
    try:
        return _build(folder, contents, backend, threads)
    except (BundleError, *STOPPING):
        raise
    # What a bundle's JSON or arrays of the wrong shape raise while the models are built, and
    # what native code raises on a file it cannot read (a Rust panic is a BaseException).
    except BaseException as exc:  # noqa: B036
        raise BundleError(f"{folder}: cannot build the models from this bundle ({_first_line(exc)})") from None


def _first_line(exc: BaseException) -> str:
    return (str(exc).strip().splitlines() or [type(exc).__name__])[0][:300] or type(exc).__name__


def write_card_section(folder: str | Path, title: str, text: str) -> None:
    """Puts ``## title`` with ``text`` into the bundle's METRICS.md (in place of an earlier
    section of that title) and the card's new checksum into the manifest: measurements made on
    the bundle as shipped (`bench latency --card`) join the scores training wrote."""
    folder = Path(folder)
    manifest = check_bundle(folder)
    card = (folder / "METRICS.md").read_text(encoding="utf-8")
    # An earlier section of that title, up to the next section of its level or the end.
    card = re.sub(rf"^## {re.escape(title)}\n.*?(?=^## |\Z)", "", card, flags=re.MULTILINE | re.DOTALL)
    card = card.rstrip("\n") + f"\n\n## {title}\n\n" + text.strip("\n") + "\n"
    _replace(folder / "METRICS.md", card)
    manifest["files"]["METRICS.md"] = hashlib.sha256(card.encode("utf-8")).hexdigest()
    _replace(folder / MANIFEST, json.dumps(manifest, indent=2) + "\n")


def _replace(path: Path, text: str) -> None:
    """``path`` holds ``text``, or its old content if writing failed half way."""
    part = path.with_name(path.name + ".part")
    part.write_text(text, encoding="utf-8")
    os.replace(part, path)


# An arena a bundle may name: one of config/arenas/ by name, never a path (a bundle from a
# shared drive must not make us read files outside it; a team's own arena is given with
# --arena or ~arena).
_ARENA_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")


def train_config(folder: str | Path) -> dict:
    """The training config a bundle records (config.json's train_config), as a plain dict,
    once the arena it names is a name (``config/arenas/NAME.yaml``), not a path."""
    folder = Path(folder)
    contents = _verify(folder, keep=("config.json",))[1]
    try:
        config = dict(json.loads(contents["config.json"].decode("utf-8"))["train_config"])
    except (KeyError, TypeError, ValueError, RecursionError) as exc:
        raise BundleError(f"{folder}/config.json: no training config ({exc})") from None
    arena = config.get("arena", "default")
    if not isinstance(arena, str) or not _ARENA_NAME.match(arena):
        raise BundleError(f"{folder}/config.json: train_config.arena {str(arena)[:100]!r} is a path, which "
                          "may point outside the bundle: only an arena name is followed (give the arena "
                          "with --arena or ~arena)")
    return config


def _write_json(path: Path, obj, indent=None) -> None:
    path.write_text(json.dumps(obj, indent=indent), encoding="utf-8")


def tagger_key(key: str) -> str:
    """The name of a slot tagger's weights: ``tagger[*]`` (approach 1) or ``tagger[ACTION]``."""
    return f"tagger[{key}]"


def save_weights(path: Path, networks: dict[str, dict]) -> None:
    """Every network's arrays in one .npz, as float16 (half the size; parsing is unchanged
    within the tests' tolerance), named ``NETWORK/PARAMETER``."""
    np.savez(path, **{f"{net}/{name}": np.asarray(a, np.float16) for net, state in networks.items()
                      for name, a in state.items()})


def load_weights(path: Path) -> dict[str, dict]:
    """What ``save_weights`` wrote, as float32 arrays per network; read without pickle."""
    try:
        data = read_regular(path, MAX_BYTES[WEIGHTS])
    except UnsafeFile as exc:
        raise BundleError(str(exc)) from None
    return _weights(data, Path(path))


def _weights(data: bytes, path: Path) -> dict[str, dict]:
    if not data.startswith(b"PK\x03\x04"):  # else numpy would go on to see whether it is a pickle
        raise BundleError(f"{path}: not a .npz archive of arrays")
    try:
        arrays = npz_arrays(data, MAX_BYTES[WEIGHTS])
    except UnsafeFile as exc:
        raise BundleError(f"{path}: not a bundle's weights ({exc})") from None
    networks: dict[str, dict] = {}
    for key, a in arrays.items():
        net, sep, name = key.partition("/")
        if not sep:
            raise BundleError(f"{path}: not a bundle's weights ({key[:100]!r} is not NETWORK/PARAMETER)")
        networks.setdefault(net, {})[name] = a.astype(np.float32)
    return networks


def _load_format_2_weights(data: bytes, path: Path) -> dict[str, dict]:
    """weights.pt (its checked bytes) through torch's safe unpickler: tensors and plain
    containers, never code."""
    try:
        import torch
    except ImportError:
        raise BundleError(f"{path}: a format-2 bundle's torch weights need torch; retrain, or load it "
                          "once where torch is installed and save it again") from None
    try:
        state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        raise BundleError(f"{path}: refused by torch's safe loader, which reads only tensors and plain "
                          f"containers ({_torch_reason(exc)}); loading it any other way could run code") from None
    except (RuntimeError, EOFError, ValueError, OSError) as exc:  # truncated, empty or not torch's
        raise BundleError(f"{path}: not readable as torch weights ({_torch_reason(exc)})") from None
    if not isinstance(state, dict) or not isinstance(state.get("taggers"), dict):
        raise BundleError(f"{path}: not a bundle's weights (needs splitter, detector and taggers)")

    def arrays(sd) -> dict:
        return {k: v.float().numpy() for k, v in sd.items() if not k.endswith("_mask")}
    return {"splitter": arrays(state["splitter"]), "detector": arrays(state["detector"]),
            **{tagger_key(k): arrays(sd) for k, sd in state["taggers"].items()}}


# torch's message is mostly advice on how to turn the check off, worded differently from one
# version to the next; what it refused is the clause with "unsupported".
_TORCH_REFUSAL = re.compile(r"(?:trying to load )?unsupported.*?(?=\.\s|\.?$)", re.IGNORECASE | re.MULTILINE)


def _torch_reason(exc: Exception) -> str:
    found = _TORCH_REFUSAL.search(str(exc))
    return found.group(0) if found else (str(exc).strip().splitlines() or [type(exc).__name__])[0]


def _json(contents: dict, folder: Path, name: str):
    try:
        return json.loads(contents[name].decode("utf-8"))
    except (ValueError, RecursionError) as exc:
        raise BundleError(f"{folder / name}: not JSON ({exc})") from None


def _pretrained(contents: dict, folder: Path) -> Embeddings:
    """The bundle's pretrained rows (``Embeddings.save``'s two files), checked: words and one
    row of numbers per word."""
    meta = _json(contents, folder, "pretrained.json")
    words = meta.get("words") if isinstance(meta, dict) else None
    if not isinstance(words, list) or not all(isinstance(w, str) for w in words) or \
            not isinstance(meta.get("name"), str):
        raise BundleError(f"{folder}/pretrained.json: not a table's name and words")
    try:
        vectors = npy_array(contents["pretrained.npy"])
    except UnsafeFile as exc:
        raise BundleError(f"{folder}/pretrained.npy: {exc}") from None
    if vectors.ndim != 2 or vectors.shape[0] != len(words) or vectors.shape[1] > MAX_UNITS:
        raise BundleError(f"{folder}/pretrained.npy: shape {list(vectors.shape)} for {len(words)} words")
    return Embeddings(meta["name"], Vocabulary(words), vectors.astype(np.float32))


def _check_encoder(cfg: EncoderConfig, state: dict, where: str, prefix: str = "encoder.") -> None:
    """The config's sizes within bounds and those of the weights it comes with, before anything
    is allocated by them (a layer of 10^9 units would take gigabytes to set up)."""
    sizes = {"layers": cfg.layers, "hidden": cfg.hidden, "word_dim": cfg.word_dim, "char_dim": cfg.char_dim,
             "char_filters": cfg.char_filters}
    for key, value in sizes.items():
        low, high = (1, MAX_LAYERS) if key == "layers" else (1 if key == "hidden" else 0, MAX_UNITS)
        if not isinstance(value, int) or isinstance(value, bool) or not low <= value <= high:
            raise BundleError(f"{where}: {key} {str(value)[:20]} is not a whole number from {low} to {high})")
    g = GATES[cfg.cell] * cfg.hidden
    for layer in range(cfg.layers):
        for suffix in ("", "_reverse")[:2 if cfg.bidirectional else 1]:
            expected = {"weight_hh": (g, cfg.hidden), "bias_ih": (g,), "bias_hh": (g,)}
            for name, shape in expected.items():
                key = f"{prefix}rnn.{name}_l{layer}{suffix}"
                if key not in state or tuple(np.shape(state[key])) != shape:
                    raise BundleError(f"{where}: {key} does not fit {cfg.layers} {cfg.cell} "
                                      f"layers of {cfg.hidden} units)")
            ih = state.get(f"{prefix}rnn.weight_ih_l{layer}{suffix}")
            if ih is None or np.ndim(ih) != 2 or np.shape(ih)[0] != g:
                raise BundleError(f"{where}: {prefix}rnn.weight_ih_l{layer}{suffix} does not fit its layers)")


def _build(folder: Path, contents: dict, backend: str, threads: int) -> Parser:
    config = _json(contents, folder, "config.json")
    vocab = _json(contents, folder, "vocab.json")
    domain = Domain.from_dict(config["domain"])
    pretrained = _pretrained(contents, folder)
    featurizer = Featurizer(Vocabulary(vocab["words"]), pretrained.vocab, Vocabulary(vocab["chars"]))
    weights = (_weights(contents[WEIGHTS], folder / WEIGHTS) if WEIGHTS in contents
               else _load_format_2_weights(contents[FORMAT_2_WEIGHTS], folder / FORMAT_2_WEIGHTS))

    def encoder(name, state):
        cfg = EncoderConfig.from_dict(config["models"][name])
        _check_encoder(cfg, state, f"{folder}: cannot build the models from this bundle (its {name}")
        return InferenceEncoder(cfg, state, pretrained.vectors, featurizer.unknown_word, backend=backend,
                                threads=threads)

    def network(key: str) -> dict:
        if key not in weights:
            raise BundleError(f"{folder}: the weights hold no {key} network")
        return weights[key]

    try:
        rejector = OtherRejector.from_bytes(contents["rejector.json"], contents["rejector.npz"], folder)
    except ValueError as exc:  # its message names the file
        raise BundleError(str(exc)) from None
    if rejector.n_actions != len(domain.actions):
        raise BundleError(f"{folder}/rejector.json: made for {rejector.n_actions} actions, the domain has "
                          f"{len(domain.actions)}")
    parts = BuildParts(folder, contents, config, vocab, domain, featurizer, pretrained, weights, backend, threads,
                       encoder, network)
    try:
        family = family_of(config)
    except ValueError as exc:
        raise BundleError(f"{folder}/config.json: {exc}") from None
    return Parser(domain, featurizer, pretrained, family.build(parts), rejector)


# The parts a BERT WordPiece tokenizer is made of (None: absent), the only ones handed to the
# Rust library: some others panic on a malformed setting while they are read.
_TOKENIZER_PARTS = {"normalizer": (None, "BertNormalizer"), "pre_tokenizer": (None, "BertPreTokenizer"),
                    "model": ("WordPiece",), "post_processor": (None, "TemplateProcessing", "BertProcessing"),
                    "decoder": (None, "WordPiece")}


def check_tokenizer(data: bytes, path: Path) -> str:
    """The tokenizer's JSON text, once it is a WordPiece tokenizer of BERT's parts."""
    try:
        text = data.decode("utf-8")
        tok = json.loads(text)
    except (ValueError, RecursionError) as exc:
        raise BundleError(f"{path}: no WordPiece tokenizer (not JSON: {exc})") from None
    if not isinstance(tok, dict):
        raise BundleError(f"{path}: no WordPiece tokenizer (not a JSON object)")
    for part, kinds in _TOKENIZER_PARTS.items():
        value = tok.get(part)
        kind = value.get("type") if isinstance(value, dict) else value
        if kind not in kinds:
            raise BundleError(f"{path}: no WordPiece tokenizer ({part} {str(kind)[:60]!r}; "
                              f"a bundle's may be {', '.join(map(str, kinds))})")
    return text


def check_graph(model: bytes, path: Path) -> None:
    """BundleError unless ``model`` is an ONNX graph of standard operators whose every tensor
    lies inside it: ONNX Runtime would read a tensor's external data from a file named by the
    graph (relative to the working directory for a graph given as bytes), and run a custom
    domain's operators from code it was given."""
    try:
        import onnx
    except ImportError:
        raise BundleError(f"{path}: checking a transformer graph needs the onnx package (requirements.txt "
                          "and requirements-noetic.txt pin it)") from None
    try:
        proto = onnx.ModelProto()
        proto.ParseFromString(model)
    except Exception as exc:  # noqa: BLE001 - protobuf's DecodeError and its kin
        raise BundleError(f"{path}: not an ONNX graph ({_first_line(exc)})") from None
    problem = _graph_problem(proto, onnx)
    if problem:
        raise BundleError(f"{path}: refused: {problem}")


def _graph_problem(proto, onnx) -> str:
    """What makes the graph unsafe to hand to ONNX Runtime ("" for nothing)."""
    for opset in proto.opset_import:
        if opset.domain not in STANDARD_DOMAINS:
            return f"operator set {opset.domain[:100]!r} is not a standard ONNX domain"
    if len(proto.functions):
        return "it defines functions of its own (only standard operators are run)"
    graphs, tensors = [proto.graph], []
    while graphs:
        graph = graphs.pop()
        tensors += list(graph.initializer)
        for sparse in graph.sparse_initializer:
            tensors += [sparse.values, sparse.indices]
        for node in graph.node:
            if node.domain not in STANDARD_DOMAINS:
                return f"operator {node.domain[:100]}.{node.op_type[:100]} is not a standard ONNX operator"
            for a in node.attribute:
                if a.HasField("t"):
                    tensors.append(a.t)
                tensors += list(a.tensors)
                for sparse in ([a.sparse_tensor] if a.HasField("sparse_tensor") else []) + list(a.sparse_tensors):
                    tensors += [sparse.values, sparse.indices]
                if a.HasField("g"):
                    graphs.append(a.g)
                graphs += list(a.graphs)
    for t in tensors:
        if t.data_location == onnx.TensorProto.EXTERNAL or len(t.external_data):
            where = next((e.value for e in t.external_data if e.key == "location"), "")
            return f"tensor {t.name[:100]!r} keeps its data in an external file ({where[:100]!r})"
    return ""
