"""A trained model on disk: files, a manifest with their checksums, and a format version.

Loading checks all of it first, so a missing, truncated or foreign bundle is refused with a
message that says which file and what is wrong, before any model is built.
"""
from __future__ import annotations

import hashlib
import json
import platform
import time
from pathlib import Path

FORMAT = 1
MANIFEST = "manifest.json"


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


def write_manifest(folder: str | Path, files: list[str], info: dict) -> dict:
    folder = Path(folder)
    manifest = {"format": FORMAT, "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                "versions": library_versions(), **info,
                "files": {name: sha256(folder / name) for name in sorted(files)}}
    (folder / MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
    return manifest


def check_bundle(folder: str | Path) -> dict:
    """The manifest, once every file it lists is present and intact."""
    folder = Path(folder)
    if not folder.is_dir():
        raise BundleError(f"{folder}: no model bundle here (not a directory)")
    path = folder / MANIFEST
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise BundleError(f"{path}: missing; {folder} is not a robot_nlu model bundle") from None
    except (OSError, ValueError) as exc:
        raise BundleError(f"{path}: unreadable manifest ({exc})") from None
    if manifest.get("format") != FORMAT:
        raise BundleError(f"{path}: bundle format {manifest.get('format')!r}, this robot_nlu reads "
                          f"format {FORMAT}; retrain with `python -m robot_nlu train`")
    for name, digest in manifest.get("files", {}).items():
        f = folder / name
        if not f.is_file():
            raise BundleError(f"{f}: missing from the bundle")
        if sha256(f) != digest:
            raise BundleError(f"{f}: corrupt or truncated (checksum does not match the manifest)")
    return manifest
