"""``bench vad``: which voice activity detector cuts a robot's stream best. Each detector hears
spoken commands with silence around them, clean and at 10 dB SNR of household noise and of
babble, and a minute of each noise alone. Good is one utterance per command that covers it,
and nothing in noise alone."""
from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Sequence

import numpy as np

from robot_nlu.experiments.synthetic_speech import (SAMPLE_RATE, at_snr, household_noise, make_babble, read_wav,
                                                    voiced, voices)
from robot_nlu.speech.vad import Segmenter, make_vad

CHUNK = 320  # 20 ms, as audio_capture sends it


def _stream(vad_name: str, audio: np.ndarray):
    seg, out = Segmenter(make_vad(vad_name)), []
    t0 = time.perf_counter()
    for i in range(0, len(audio), CHUNK):
        out += seg.push(audio[i:i + CHUNK])
    return out + seg.flush(), time.perf_counter() - t0


def bench_vad(texts: Sequence[str], detectors: Sequence[str] = ("silero", "webrtc"),
              voice_names: Sequence[str] = ("espeak-ng", "festival-slt")) -> dict:
    pad = np.zeros(2 * SAMPLE_RATE, np.float32)
    rows = []
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        babble = make_babble(tmp)
        speak = voices()
        spoken = []
        for v in voice_names:
            for k, text in enumerate(texts):
                path = tmp / f"{v}{k}.wav"
                speak[v](text, path)
                spoken.append(read_wav(path))
        noises = {"household": lambda n, k: household_noise(n, np.random.default_rng(k)),
                  "babble": lambda n, k: np.resize(babble[(k * 7919) % len(babble):], n)}
        for name in detectors:
            for condition in ("clean", "household", "babble"):
                right, seconds, audio_seconds = 0, 0.0, 0.0
                for k, said in enumerate(spoken):
                    audio = np.concatenate([pad, said, pad])
                    if condition != "clean":
                        audio = audio + at_snr(said, noises[condition](len(audio), k), 10.0)
                    got, took = _stream(name, audio)
                    seconds, audio_seconds = seconds + took, audio_seconds + len(audio) / SAMPLE_RATE
                    span = voiced(said)
                    start, end = 2.0 + span.start / SAMPLE_RATE, 2.0 + span.stop / SAMPLE_RATE
                    right += len(got) == 1 and got[0].start <= start + 0.05 and got[0].end >= end - 0.05
                rows.append({"detector": name, "condition": condition, "commands": len(spoken),
                             "one_utterance_covering_it": round(right / len(spoken), 3),
                             "real_time_factor": round(seconds / audio_seconds, 4)})
            for condition, make in noises.items():
                got, _ = _stream(name, at_snr(spoken[0], make(60 * SAMPLE_RATE, 1), 10.0))
                rows.append({"detector": name, "condition": f"a minute of {condition} noise alone",
                             "utterances": len(got), "seconds_taken_for_speech": round(sum(u.end - u.start for u in got), 1)})
    return {"rows": rows}
