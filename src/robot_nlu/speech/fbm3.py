"""The FBM3 benchmark runner: a folder of WAV files in, the RoCKIn results file out.

One line per WAV, ``file.wav|transcription|CFR``; a file that cannot be read or is silent
still gets its line, with an empty interpretation.
"""
from __future__ import annotations

import sys
from pathlib import Path

from tqdm import tqdm


def cfr(commands) -> str:
    """RoCKIn's command frame representation: ``ACTION(arg:"value",...)#ACTION(...)``."""
    return "#".join(c.action + "(" + ",".join(f'{s.name}:"{s.value}"' for s in c.slots) + ")" for c in commands)


def run(parser, asr, audio_dir: str | Path, out_path: str | Path, progress: bool = True) -> int:
    files = sorted(p for p in Path(audio_dir).iterdir() if p.suffix.lower() == ".wav")
    with open(out_path, "w", encoding="utf-8") as out:
        for wav in tqdm(files, desc="fbm3", disable=not progress, file=sys.stderr, unit="wav"):
            try:
                text = asr.transcribe(wav).text
            except ValueError:
                text = ""
            clean = " ".join(text.replace("|", " ").split())
            try:
                frames = cfr(parser.parse(clean)) if clean else ""
            except ValueError:
                frames = ""
            out.write(f"{wav.name}|{clean}|{frames}\n")
    return len(files)
