"""Where an utterance begins and ends in a microphone's stream.

A robot's microphone never stops: ``audio_capture`` publishes a few hundred bytes at a time.
A voice activity detector scores short frames (Silero's network, run in ONNX Runtime from the
silero-vad package's own graph, or WebRTC's classic detector), and the ``Segmenter`` turns
those scores into utterances: speech that lasts at least ``min_speech``, ended by
``end_silence`` of quiet, cut at ``max_utterance`` so that a stream that never stops (a fan
the detector takes for a voice) cannot grow without end. What it holds is bounded by
``max_utterance`` and a short pre-roll, whatever the stream.
"""
from __future__ import annotations

import collections
import importlib.util
from dataclasses import dataclass
from pathlib import Path
from typing import Deque, List, Optional, Protocol

import numpy as np

SAMPLE_RATE = 16000


class FrameVad(Protocol):
    """Scores fixed frames of 16 kHz mono float32 audio: the probability of speech in each."""
    name: str
    frame: int  # samples per frame

    def __call__(self, frame: np.ndarray) -> float:
        ...

    def reset(self) -> None:
        ...


class SileroVad:
    """Silero VAD (MIT), its ONNX graph as the silero-vad package ships it, in ONNX Runtime:
    512-sample frames with the 64 samples before each as context, the recurrent state
    carried from frame to frame."""
    name = "silero"
    frame = 512
    context = 64

    def __init__(self, threads: int = 1):
        from robot_nlu.nlu.runtime import session
        self.session = session(silero_graph().read_bytes(), threads)
        self.reset()

    def reset(self) -> None:
        self._state = np.zeros((2, 1, 128), np.float32)
        self._context = np.zeros(self.context, np.float32)

    def __call__(self, frame: np.ndarray) -> float:
        x = np.concatenate([self._context, frame.astype(np.float32)])[None, :]
        out, self._state = self.session.run(None, {"input": x, "state": self._state,
                                                   "sr": np.array(SAMPLE_RATE, np.int64)})
        self._context = x[0, -self.context:]
        return float(out[0, 0])


def silero_graph() -> Path:
    """The graph file inside the installed silero-vad package (found without importing it:
    its Python side imports torch, which a listening robot does not need)."""
    spec = importlib.util.find_spec("silero_vad")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the Silero VAD needs the silero-vad package (pip install -r requirements.txt)")
    path = Path(list(spec.submodule_search_locations)[0]) / "data" / "silero_vad.onnx"
    if not path.is_file():
        raise RuntimeError(f"the silero-vad package has no {path.name}")
    return path


class WebRtcVad:
    """WebRTC's detector (webrtcvad-wheels): 30 ms frames, aggressiveness 0-3, speech or not."""
    name = "webrtc"
    frame = 480

    def __init__(self, aggressiveness: int = 3):
        import webrtcvad
        self.vad = webrtcvad.Vad(int(aggressiveness))

    def reset(self) -> None:
        pass

    def __call__(self, frame: np.ndarray) -> float:
        pcm = (np.clip(frame, -1.0, 1.0) * 32767).astype("<i2").tobytes()
        return 1.0 if self.vad.is_speech(pcm, SAMPLE_RATE) else 0.0


def make_vad(name: str = "silero") -> FrameVad:
    if name == "silero":
        return SileroVad()
    if name == "webrtc":
        return WebRtcVad()
    raise ValueError(f"unknown voice activity detector {name!r}: silero or webrtc")


@dataclass(frozen=True)
class VadConfig:
    threshold: float = 0.5      # a frame is speech at this probability or more
    min_speech: float = 0.3     # seconds of speech an utterance needs (a cough is not one)
    end_silence: float = 0.6    # seconds of quiet that end an utterance
    max_utterance: float = 20.0  # seconds: an utterance is cut here
    pre_roll: float = 0.2       # seconds kept before the first speech frame (its onset)

    def check(self) -> "VadConfig":
        if not 0.0 < self.threshold < 1.0:
            raise ValueError(f"the speech threshold must lie between 0 and 1, not {self.threshold}")
        for name in ("min_speech", "end_silence", "max_utterance"):
            if not 0 < getattr(self, name) <= 600:
                raise ValueError(f"{name} must be a number of seconds above 0 and at most 600, "
                                 f"not {getattr(self, name)}")
        if self.pre_roll < 0 or self.min_speech > self.max_utterance:
            raise ValueError("pre_roll must be >= 0 and min_speech at most max_utterance")
        return self


@dataclass(frozen=True)
class Utterance:
    samples: np.ndarray  # 16 kHz mono float32
    start: float         # seconds since the stream began
    end: float
    cut: bool = False    # ended by max_utterance, not by silence


class Segmenter:
    """Audio of any chunk size in (``push``), finished utterances out."""

    def __init__(self, vad: FrameVad, config: VadConfig = VadConfig()):
        self.vad, self.config = vad, config.check()
        self._seconds = vad.frame / SAMPLE_RATE
        self._now = 0  # samples of the stream before the next frame
        self.reset()
        self._now = 0

    def reset(self) -> None:
        """Forgets the utterance in progress (the robot started speaking, the stream broke off);
        the clock counts what was waiting as passed."""
        self._now = getattr(self, "_now", 0) + len(getattr(self, "_pending", ()))
        self._pending = np.zeros(0, np.float32)
        self._pre: Deque[np.ndarray] = collections.deque(maxlen=max(1, round(self.config.pre_roll / self._seconds)))
        self._frames: List[np.ndarray] = []
        self._speech = 0   # speech frames in the current utterance
        self._quiet = 0    # quiet frames since the last speech frame
        self._start: Optional[int] = None  # sample where the current utterance begins
        self.vad.reset()

    def skip(self, samples: int) -> None:
        """Audio that passed unheard: the clock goes on."""
        self._now += int(samples)

    @property
    def clock(self) -> int:
        """Samples of the stream so far, heard or skipped."""
        return self._now + len(self._pending)

    def push(self, samples: np.ndarray) -> List[Utterance]:
        out = []
        data = np.concatenate([self._pending, np.asarray(samples, np.float32)])
        f = self.vad.frame
        whole = len(data) // f * f
        for i in range(0, whole, f):
            got = self._frame(data[i:i + f])
            if got is not None:
                out.append(got)
        self._pending = data[whole:]
        return out

    def flush(self) -> List[Utterance]:
        """The utterance in progress, if it is long enough (the stream ended)."""
        got = self._finish(cut=False) if self._start is not None else None
        return [got] if got is not None else []

    def _frame(self, frame: np.ndarray) -> Optional[Utterance]:
        c = self.config
        speech = self.vad(frame) >= c.threshold
        self._now += len(frame)
        if self._start is None:
            if not speech:
                self._pre.append(frame)
                return None
            self._frames = list(self._pre) + [frame]
            self._start = self._now - len(self._frames) * self.vad.frame
            self._speech, self._quiet = 0, 0
            self._pre.clear()
        else:
            self._frames.append(frame)
        if speech:
            self._speech, self._quiet = self._speech + 1, 0
        else:
            self._quiet += 1
        if self._quiet * self._seconds >= c.end_silence:
            return self._finish(cut=False)
        if len(self._frames) * self._seconds >= c.max_utterance:
            return self._finish(cut=True)
        return None

    def _finish(self, cut: bool) -> Optional[Utterance]:
        frames, start, speech = self._frames, self._start, self._speech
        # Keep a little of the quiet after the last word: its end may fall in it.
        keep = len(frames) - max(0, self._quiet - round(0.2 / self._seconds))
        self._frames, self._start, self._speech, self._quiet = [], None, 0, 0
        if speech * self._seconds < self.config.min_speech:
            return None
        samples = np.concatenate(frames[:keep]) if keep else np.zeros(0, np.float32)
        return Utterance(samples, start / SAMPLE_RATE, (start + keep * self.vad.frame) / SAMPLE_RATE, cut)
