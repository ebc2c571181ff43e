"""A trained model on disk: files, a manifest with their checksums, and a format version.

Loading checks all of it first, so a missing, truncated or foreign bundle is refused with a
message that says which file and what is wrong, before any model is built.

Model folders are passed between teams, and the manifest is an unsigned hash beside the files:
it proves a file is intact, not that whoever made it is honest. So a bundle is safe to load by
what it can hold, not by its checksums: since format 2 only JSON, numpy arrays read without
pickle and torch weights read with ``weights_only=True``, and nothing the manifest does not
list (format 1 held a pickled rejector, which runs code when loaded).
"""
from __future__ import annotations

import hashlib
import json
import platform
import re
import time
from pathlib import Path

FORMAT = 2
MANIFEST = "manifest.json"
# What the loader reads, then what it never reads but training writes for people.
LOADED = ("config.json", "vocab.json", "pretrained.npy", "pretrained.json", "weights.pt",
          "rejector.json", "rejector.npz")
FILES = LOADED + ("curves.json", "metrics.json", "METRICS.md")
_SHA256 = re.compile(r"^[0-9a-f]{64}$")


class BundleError(ValueError):
    pass


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def library_versions() -> dict:
    import numpy
    import sklearn
    import torch

    from . import __version__
    return {"robot_nlu": __version__, "python": platform.python_version(), "torch": torch.__version__,
            "numpy": numpy.__version__, "scikit-learn": sklearn.__version__}


def manifest_files(folder: Path, files) -> dict:
    """The manifest's ``files``: each name and its sha256."""
    unknown = sorted(set(files) - set(FILES))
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
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise BundleError(f"{path}: missing; {folder} is not a robot_nlu model bundle") from None
    except (OSError, ValueError) as exc:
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
    if version != FORMAT:
        raise BundleError(f"{path}: bundle format {version!r}, this robot_nlu reads "
                          f"format {FORMAT}; retrain with `python -m robot_nlu train`")
    files = manifest.get("files")
    if not isinstance(files, dict) or not all(isinstance(d, str) and _SHA256.match(d) for d in files.values()):
        raise BundleError(f"{path}: no complete file list ('files' must map every file of the "
                          "bundle to its sha256)")
    return manifest


def check_bundle(folder: str | Path) -> dict:
    """The manifest, once the folder holds exactly the files it lists, each known and intact."""
    folder = Path(folder)
    if not folder.is_dir():
        raise BundleError(f"{folder}: no model bundle here (not a directory)")
    manifest = _read_manifest(folder)
    listed = manifest["files"]
    for name in listed:
        if name not in FILES:  # also any path: "../x", "sub/x" are not in FILES
            raise BundleError(f"{folder / MANIFEST}: lists {name!r}, which is no file of a format-{FORMAT} "
                              f"bundle (those are {', '.join(FILES)})")
    for name in LOADED:
        if name not in listed:
            raise BundleError(f"{folder / MANIFEST}: no complete file list ({name} is not listed)")
    for entry in sorted(p.name for p in folder.iterdir()):
        if entry != MANIFEST and entry not in listed:
            raise BundleError(f"{folder / entry}: not listed in the manifest; a bundle holds only the "
                              "files its manifest lists (remove it, or retrain)")
    for name, digest in listed.items():
        f = folder / name
        if f.is_symlink() or (f.exists() and not f.is_file()):
            raise BundleError(f"{f}: not a plain file")
        if not f.is_file():
            raise BundleError(f"{f}: missing from the bundle")
        if sha256(f) != digest:
            raise BundleError(f"{f}: corrupt or truncated (checksum does not match the manifest)")
    return manifest
