"""Reading files someone else made (a model bundle from a shared drive, a recording) without
trusting them: a regular file only, never more bytes than a cap, and arrays parsed from those
bytes without pickle and with their sizes checked before anything is allocated for them.

A path that is a symlink, a FIFO or a device is refused before it is opened (a FIFO would
block the reader forever, a device never ends); it is opened without following a link and
without blocking, and checked again on the open descriptor, so that swapping the file between
the check and the open changes nothing. ``numpy.load`` and ``zipfile`` would trust the sizes
a file declares (a 1 KB zip member may inflate to gigabytes, a .npy header may declare a shape
of 10^12 rows); here every declared size is compared with the cap first.
"""
from __future__ import annotations

import io
import math
import os
import stat
import zipfile
from pathlib import Path

import numpy as np

# A .npy header is a short dict literal; numpy's own default limit.
NPY_HEADER_BYTES = 10000
# Dimensions of one array: a bundle's weights have at most 4.
NPY_MAX_DIMS = 4
# Arrays of one .npz: a bundle's weights hold a few dozen.
NPZ_MAX_MEMBERS = 1024


class UnsafeFile(ValueError):
    """A file that is not what it must be: ``read_regular``'s message names the file and says
    why, the array readers' say why, for the caller to name the file."""


def mib(n: int) -> str:
    return f"{n / (1 << 20):g} MiB"


def check_regular(path: str | Path, cap: int) -> int:
    """The size of ``path``, once ``lstat`` shows a regular file (no link, FIFO or device) of
    at most ``cap`` bytes; UnsafeFile otherwise, FileNotFoundError where there is none."""
    st = os.lstat(path)
    _check_mode(path, st)
    if st.st_size > cap:
        raise UnsafeFile(f"{path}: {st.st_size} bytes, more than the {mib(cap)} such a file may have")
    return st.st_size


def _check_mode(path, st) -> None:
    if stat.S_ISLNK(st.st_mode):
        raise UnsafeFile(f"{path}: not a plain file (a symbolic link)")
    if not stat.S_ISREG(st.st_mode):
        kind = ("a FIFO" if stat.S_ISFIFO(st.st_mode) else "a directory" if stat.S_ISDIR(st.st_mode)
                else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
                else "a socket" if stat.S_ISSOCK(st.st_mode) else "of another kind")
        raise UnsafeFile(f"{path}: not a plain file ({kind})")


def read_regular(path: str | Path, cap: int) -> bytes:
    """The bytes of ``path`` (``check_regular``), read from a descriptor opened without following
    a link or blocking, and never more than ``cap`` of them even if the file grows meanwhile."""
    check_regular(path, cap)
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        if exc.errno in (getattr(os, "ELOOP", -1), getattr(os, "ENXIO", -1)):  # swapped for a link or a FIFO
            raise UnsafeFile(f"{path}: not a plain file") from None
        raise
    with os.fdopen(fd, "rb") as fh:
        st = os.fstat(fh.fileno())
        _check_mode(path, st)
        data = fh.read(cap + 1)
    if len(data) > cap:
        raise UnsafeFile(f"{path}: more than the {mib(cap)} such a file may have")
    return data


def npy_array(data: bytes, kinds: str = "f") -> np.ndarray:
    """The array of .npy bytes, as ``numpy.load(allow_pickle=False)`` gives it, once its header
    (at most ``NPY_HEADER_BYTES``) declares a dtype of ``kinds`` and a shape whose bytes are
    exactly the ones that follow. The array is a read-only view of ``data``. UnsafeFile's
    message is the reason, for the caller to put after the file's name."""
    fmt = np.lib.format
    fp = io.BytesIO(data)
    try:
        version = fmt.read_magic(fp)
        if version == (1, 0):
            shape, fortran, dtype = fmt.read_array_header_1_0(fp, max_header_size=NPY_HEADER_BYTES)
        elif version == (2, 0):
            shape, fortran, dtype = fmt.read_array_header_2_0(fp, max_header_size=NPY_HEADER_BYTES)
        else:
            raise ValueError(f".npy format {version} (numpy writes 1.0 and 2.0)")
    except (ValueError, SyntaxError, EOFError, TypeError) as exc:
        raise UnsafeFile(f"not an array of numbers ({str(exc).splitlines()[0][:200]})") from None
    if dtype.hasobject or dtype.kind not in kinds or dtype.fields is not None or dtype.subdtype is not None:
        raise UnsafeFile(f"holds {dtype}, not numbers (object arrays and records are refused)")
    if len(shape) > NPY_MAX_DIMS or any(not isinstance(d, int) or d < 0 for d in shape):
        raise UnsafeFile(f"shape {shape} is no weight array's")
    count = math.prod(shape)
    offset = fp.tell()
    if count * dtype.itemsize != len(data) - offset:
        raise UnsafeFile(f"declares shape {list(shape)} of {dtype} ({count * dtype.itemsize} bytes) "
                         f"but holds {len(data) - offset} bytes")
    array = np.frombuffer(data, dtype, count, offset)
    return array.reshape(shape[::-1]).T if fortran else array.reshape(shape)


def npz_arrays(data: bytes, cap: int, kinds: str = "f") -> dict[str, np.ndarray]:
    """The arrays of .npz bytes by name (``numpy.savez``'s names, without ``.npy``). Every
    member's declared size is checked against ``cap`` (all of them together) before any is
    inflated; zipfile then inflates no more than a member declares and checks its CRC.
    UnsafeFile's message is the reason, as ``npy_array``'s."""
    if not data.startswith(b"PK\x03\x04"):  # else numpy would go on to see whether it is a pickle
        raise UnsafeFile("not a .npz archive of arrays")
    try:
        archive = zipfile.ZipFile(io.BytesIO(data))
        members = archive.infolist()
        if len(members) > NPZ_MAX_MEMBERS:
            raise UnsafeFile(f"{len(members)} arrays, more than {NPZ_MAX_MEMBERS}")
        declared = sum(m.file_size for m in members)
        if declared > cap:
            raise UnsafeFile(f"its arrays declare {declared} bytes, more than the {mib(cap)} "
                             "such a file may unpack to")
        arrays: dict[str, np.ndarray] = {}
        for m in members:
            if not m.filename.endswith(".npy") or m.filename[:-4] in arrays:
                raise UnsafeFile(f"member {m.filename[:100]!r} is not one named array")
            try:
                arrays[m.filename[:-4]] = npy_array(archive.read(m), kinds)
            except UnsafeFile as exc:
                raise UnsafeFile(f"{m.filename[:-4][:100]!r} {exc}") from None
    except UnsafeFile:
        raise
    except (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError, EOFError, ValueError, OSError) as exc:
        raise UnsafeFile(f"not a .npz archive of arrays ({str(exc).splitlines()[0][:200]})") from None
    return arrays
