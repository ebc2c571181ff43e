"""Cutting utterances out of a microphone's stream: one spoken instruction in silence and
noise is one utterance; noise alone, silence alone, and any chunk size give nothing unbounded."""
import numpy as np
import pytest

from robot_nlu.speech.asr import load_audio, synthesize
from robot_nlu.speech.vad import SAMPLE_RATE, Segmenter, VadConfig, make_vad


@pytest.fixture(scope="module")
def spoken(tmp_path_factory):
    path = synthesize("go to the kitchen, find a coke and bring it to mary",
                      tmp_path_factory.mktemp("vad") / "command.wav")
    return load_audio(str(path))


def household_noise(seconds, level, seed=0):
    """Brown noise (a fan, a fridge): the running sum of white noise, centred."""
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.normal(0, 1, int(seconds * SAMPLE_RATE)))
    x -= np.convolve(x, np.ones(801) / 801, mode="same")
    return (x / np.abs(x).max() * level).astype(np.float32)


def stream(segmenter, audio, chunk):
    out = []
    for i in range(0, len(audio), chunk):
        out += segmenter.push(audio[i:i + chunk])
    return out + segmenter.flush()


@pytest.mark.parametrize("chunk", [320, 1, 4000])  # 20 ms chunks as audio_capture sends, and odd sizes
def test_one_instruction_between_silence_and_noise_is_one_utterance(spoken, chunk):
    pad = np.zeros(2 * SAMPLE_RATE, np.float32)
    audio = np.concatenate([pad, spoken, pad])
    audio = audio + household_noise(len(audio) / SAMPLE_RATE, 0.3 * np.abs(spoken).max())
    got = stream(Segmenter(make_vad("silero")), audio, chunk)
    assert len(got) == 1, [(u.start, u.end) for u in got]
    said = (2.0, 2.0 + len(spoken) / SAMPLE_RATE)
    assert got[0].start <= said[0] + 0.3 and got[0].end >= said[1] - 0.3 and not got[0].cut
    assert abs(len(got[0].samples) / SAMPLE_RATE - (got[0].end - got[0].start)) < 0.05


def test_a_minute_of_household_noise_is_no_utterance():
    seg = Segmenter(make_vad("silero"))
    assert stream(seg, household_noise(60, 0.3), 320) == []


def test_an_hour_of_silence_holds_no_more_than_its_pre_roll():
    seg = Segmenter(make_vad("webrtc"), VadConfig(pre_roll=0.2))
    silence = np.zeros(SAMPLE_RATE * 60, np.float32)
    for _ in range(60):
        assert seg.push(silence) == []
    assert len(seg._pre) * seg.vad.frame <= 0.25 * SAMPLE_RATE and len(seg._pending) < seg.vad.frame


class AlwaysSpeech:
    """A detector that hears a voice in everything (a stream that never stops)."""
    name, frame = "always", 480

    def __call__(self, frame):
        return 1.0

    def reset(self):
        pass


def test_a_stream_that_never_stops_is_cut_at_the_longest_utterance():
    seg = Segmenter(AlwaysSpeech(), VadConfig(max_utterance=5.0))
    got = stream(seg, np.ones(SAMPLE_RATE * 21, np.float32) * 0.1, 320)
    assert [u.cut for u in got] == [True, True, True, True, False]
    assert all(len(u.samples) <= 5.0 * SAMPLE_RATE + 480 for u in got)


def test_a_cough_is_shorter_than_an_utterance():
    seg = Segmenter(AlwaysSpeech(), VadConfig(min_speech=0.3))
    assert stream(seg, np.ones(int(0.1 * SAMPLE_RATE), np.float32), 320) == []


@pytest.mark.parametrize("bad", [dict(threshold=0), dict(threshold=1.5), dict(end_silence=0),
                                 dict(max_utterance=-1), dict(min_speech=30, max_utterance=20)])
def test_settings_that_cannot_work_are_refused(bad):
    with pytest.raises(ValueError):
        Segmenter(AlwaysSpeech(), VadConfig(**bad))


def test_an_unknown_detector_is_named():
    with pytest.raises(ValueError, match="silero or webrtc"):
        make_vad("ears")
