"""A microphone's stream in, recognised utterances out: raw PCM chunks of any size (as
``audio_capture`` publishes them) are decoded to 16 kHz mono, cut into utterances by the
voice activity detector, and each utterance is recognised. ROS-free: ros/listener.py feeds it.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import List, Optional

import numpy as np

from robot_nlu.speech.asr import MAX_RATE, MIN_RATE, SAMPLE_RATE
from robot_nlu.speech.vad import Segmenter, Utterance

FORMATS = {"S16LE": ("<i2", 32768.0), "S32LE": ("<i4", 2147483648.0), "F32LE": ("<f4", 1.0)}


@dataclass(frozen=True)
class AudioFormat:
    """What the stream's bytes are: audio_capture's default is 16 kHz mono S16LE."""
    rate: int = SAMPLE_RATE
    channels: int = 1
    sample_format: str = "S16LE"

    def check(self) -> "AudioFormat":
        if not MIN_RATE <= self.rate <= MAX_RATE:
            raise ValueError(f"audio not understood: sample rate {self.rate} Hz (8-48 kHz)")
        if not 1 <= self.channels <= 8:
            raise ValueError(f"audio not understood: {self.channels} channels (1-8)")
        if self.sample_format not in FORMATS:
            raise ValueError(f"audio not understood: sample format {str(self.sample_format)[:40]!r} "
                             f"({', '.join(FORMATS)})")
        return self

    @property
    def frame_bytes(self) -> int:
        return np.dtype(FORMATS[self.sample_format][0]).itemsize * self.channels


class PcmDecoder:
    """Bytes of any chunking -> float32 mono at 16 kHz. A chunk that ends inside a sample keeps
    its last bytes for the next (never more than one frame's); other rates are resampled by
    soxr's streaming resampler, so chunk edges leave no clicks."""

    def __init__(self, fmt: AudioFormat):
        self.fmt = fmt.check()
        self._rest = b""
        self._dtype, self._scale = FORMATS[fmt.sample_format]
        self._resampler = None
        if fmt.rate != SAMPLE_RATE:
            import soxr
            self._resampler = soxr.ResampleStream(fmt.rate, SAMPLE_RATE, 1, dtype="float32")

    def decode(self, data: bytes) -> np.ndarray:
        data = self._rest + bytes(data)
        whole = len(data) // self.fmt.frame_bytes * self.fmt.frame_bytes
        self._rest = data[whole:]
        pcm = np.frombuffer(data[:whole], self._dtype).astype(np.float32) / self._scale
        if self.fmt.sample_format == "F32LE":  # floats may say anything: NaN, inf, 1e30
            pcm = np.clip(np.nan_to_num(pcm, nan=0.0, posinf=1.0, neginf=-1.0), -1.0, 1.0)
        if self.fmt.channels > 1:
            pcm = pcm.reshape(-1, self.fmt.channels).mean(axis=1)
        if self._resampler is not None:
            pcm = self._resampler.resample_chunk(pcm)
        return np.ascontiguousarray(pcm, np.float32)


@dataclass(frozen=True)
class Heard:
    """One recognised utterance."""
    text: str
    confidence: Optional[float]  # the recogniser's, where it gives one
    start: float                 # seconds since the stream began
    end: float
    cut: bool                    # the utterance reached the longest one allowed
    recognition_seconds: float
    alternatives: tuple = ()     # other readings of it, for the parser to choose among


class StreamListener:
    """Feeds a stream through a ``Segmenter`` into an ASR. ``mute`` (the robot is speaking)
    drops what comes meanwhile and the utterance in progress, so the robot never hears itself.

    Times: with ``at`` (when a chunk arrived, seconds), an utterance's start and end are in the
    same clock: the stream's start is the first chunk's arrival less its length, and a chunk
    that arrives more than ``GAP`` seconds after the audio before it ended (the driver paused,
    audio was dropped) breaks off the utterance in progress and moves the clock on. Readings
    below ``min_confidence`` are not heard: Whisper, prompted, writes a command out of noise,
    a cough or a click, but without confidence."""

    GAP = 1.0

    def __init__(self, asr, segmenter: Segmenter, fmt: AudioFormat = AudioFormat(), min_confidence: float = 0.0):
        self.asr, self.segmenter = asr, segmenter
        self.decoder = PcmDecoder(fmt)
        self.min_confidence = min_confidence
        self._muted = False
        self._t0: Optional[float] = None

    def set_format(self, fmt: AudioFormat) -> List[Heard]:
        """A new format for the bytes from now on; the utterance in progress is finished."""
        heard = self.finish()
        self.decoder = PcmDecoder(fmt)
        return heard

    def mute(self, muted: bool) -> None:
        if muted and not self._muted:
            self.segmenter.reset()
        self._muted = bool(muted)

    def feed(self, data: bytes, at: Optional[float] = None) -> List[Heard]:
        samples = self.decoder.decode(data)
        if at is not None:
            if self._t0 is None:
                self._t0 = at - len(samples) / SAMPLE_RATE
            late = at - (self._t0 + (self.segmenter.clock + len(samples)) / SAMPLE_RATE)
            if late > self.GAP:
                self.segmenter.reset()
                self.segmenter.skip(int(late * SAMPLE_RATE))
        if self._muted:
            self.segmenter.skip(len(samples))
            return []
        return self._heard(self.segmenter.push(samples))

    def finish(self) -> List[Heard]:
        return self._heard(self.segmenter.flush())

    def _heard(self, utterances) -> List[Heard]:
        out = []
        for u in utterances:
            h = self.recognise(u)
            if (h.text or h.alternatives) and (h.confidence is None or h.confidence >= self.min_confidence):
                out.append(h)
        return out

    def recognise(self, utterance: Utterance) -> Heard:
        t0 = time.perf_counter()
        transcript = self.asr.transcribe(utterance.samples)
        offset = self._t0 or 0.0
        return Heard(transcript.text.strip(), transcript.confidence, offset + utterance.start, offset + utterance.end,
                     utterance.cut, time.perf_counter() - t0, tuple(transcript.alternatives))
