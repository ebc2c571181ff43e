"""The FBM3 benchmark runner: a folder of WAV files in, the RoCKIn results file out.

One line per WAV, ``file.wav|transcription|CFR``; a file that cannot be read or is silent
still gets its line, with an empty interpretation.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from urllib.parse import quote

from tqdm import tqdm

from robot_nlu.nlu.limits import STOPPING


def cfr(commands) -> str:
    """RoCKIn's command frame representation: ``ACTION(arg:"value",...)#ACTION(...)``."""
    return "#".join(c.action + "(" + ",".join(f'{s.name}:"{s.value}"' for s in c.slots) + ")" for c in commands)


# Printable ASCII a file name keeps as it is in the results file; the field separator "|",
# "%" (the escape itself) and everything else (control characters, line breaks of any
# reader, non-ASCII) are percent-encoded from the name's bytes, as in a URL.
_NAME_SAFE = "".join(chr(c) for c in range(0x20, 0x7F) if chr(c) not in "%|")


def file_field(name: str) -> str:
    """A file name as one field of one results line: "a|b\nc.wav" -> "a%7Cb%0Ac.wav", so that no
    name can end its line early or forge another."""
    return quote(os.fsencode(name), safe=_NAME_SAFE)


def run(parser, asr, audio_dir: str | Path, out_path: str | Path, progress: bool = True) -> int:
    """One line per .wav file of ``audio_dir`` (in name order): its escaped name (``file_field``),
    the transcription, the frames. Audio that cannot be read (not a regular file, a rate or
    length out of bounds) or a parse that fails gets empty fields, and the run goes on."""
    files = sorted(p for p in Path(audio_dir).iterdir() if p.suffix.lower() == ".wav")
    with open(out_path, "w", encoding="utf-8") as out:
        for wav in tqdm(files, desc="fbm3", disable=not progress, file=sys.stderr, unit="wav"):
            text = frames = ""
            try:
                text = asr.transcribe(wav).text
            except ValueError as exc:
                print(f"robot_nlu: {file_field(wav.name)}: {exc}", file=sys.stderr)
            except STOPPING:
                raise
            except BaseException as exc:  # noqa: B036 - one bad file must not cost the others
                print(f"robot_nlu: {file_field(wav.name)}: {type(exc).__name__}: {exc}", file=sys.stderr)
            clean = " ".join(text.replace("|", " ").split())
            try:
                frames = cfr(parser.parse(clean)) if clean else ""
            except STOPPING:
                raise
            except BaseException:  # noqa: B036 - the line is written all the same
                frames = ""
            out.write(f"{file_field(wav.name)}|{clean}|{frames}\n")
    return len(files)
