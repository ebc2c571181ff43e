"""Speech in: espeak-ng audio through Whisper and the parser, and the FBM3 runner."""
import wave

import numpy as np
import pytest

import robot_nlu
from robot_nlu.paths import models_dir
from robot_nlu.speech import fbm3
from robot_nlu.speech.asr import WhisperASR, synthesize, wav_bytes_to_array, word_error_rate


@pytest.fixture(scope="module")
def whisper():
    """The recogniser, where faster-whisper is installed (requirements-noetic.txt has none)."""
    pytest.importorskip("faster_whisper", reason="speech needs faster-whisper (not in requirements-noetic.txt)")
    return WhisperASR


@pytest.fixture(scope="module")
def asr(whisper):
    return whisper(prompt="kitchen, bedroom, coke, mary", threads=1)


@pytest.mark.golden
def test_synthesised_command_through_asr_and_parser(asr, tmp_path):
    wav = synthesize("go to the kitchen and bring me a coke", tmp_path / "c.wav")
    heard = asr.transcribe(wav)
    assert word_error_rate(["go to the kitchen and bring me a coke"], [heard.text]) < 0.3, heard.text
    assert heard.audio_seconds > 1 and heard.real_time_factor > 0
    commands = robot_nlu.open(models_dir() / "gpsr").parse(heard.text)
    assert [c.action for c in commands] == ["motion", "take"]


def test_a_command_is_read_in_the_short_window_and_a_long_talk_in_whispers_own(asr, whisper):
    assert asr._window(3.0) == 1500  # mel frames: 15 s
    assert asr._window(14.0) == 1500 and asr._window(14.5) == 3000  # a second left after the speech, or not
    shorter = whisper(threads=1, window_seconds=10)
    assert [shorter._window(s) for s in (3.0, 9.0, 12.0, 20.0)] == [1000, 1000, 1500, 3000]
    assert whisper(threads=1, window_seconds=30)._window(3.0) == 3000  # Whisper's own, as asked
    with pytest.raises(ValueError, match="window"):
        whisper(window_seconds=45)


@pytest.mark.golden
def test_audio_longer_than_whispers_window_is_read_whole(whisper, tmp_path):
    from robot_nlu.speech.asr import load_audio
    words = load_audio(synthesize("go to the kitchen", tmp_path / "c.wav"))
    talk = np.concatenate([words, np.zeros(16000 * 32, np.float32), words])
    heard = whisper(threads=1, max_seconds=60).transcribe(talk)
    assert heard.audio_seconds > 30 and heard.text.lower().count("kitchen") == 2, heard.text


@pytest.mark.golden
@pytest.mark.parametrize("suggested", [{"prompt": "Find the pringles. Take the pringles."},
                                       {"hotwords": "pringles pantry"}])
def test_the_second_reading_is_the_same_audio_heard_without_suggested_words(whisper, suggested, tmp_path):
    wav = synthesize("find the pringles in the pantry", tmp_path / "p.wav")
    prompted = whisper(threads=1, second_pass=True, **suggested)
    plain = whisper(threads=1)
    heard = prompted.transcribe(wav)
    alone = plain.transcribe(wav).text
    # Either the two readings differ and the plain one is the alternative, or they agree.
    assert heard.alternatives == ([alone] if alone != heard.text else []), (heard.text, alone)
    assert 0 < heard.confidence <= 1


@pytest.mark.golden
def test_a_reading_that_runs_to_its_budget_is_not_trusted(asr, tmp_path):
    from faster_whisper.audio import pad_or_trim

    from robot_nlu.speech.asr import load_audio
    samples = load_audio(synthesize("go to the kitchen, find a coke and bring it to mary", tmp_path / "b.wav"))
    seconds = len(samples) / 16000
    encoded = asr.model.encode(pad_or_trim(asr.model.feature_extractor(samples), asr._window(seconds)))
    [(cut, sure)] = asr._read(encoded, None, None, seconds, budget=4)
    assert sure == 0.0 and 0 < len(asr.tokenizer.encode(cut)) <= 4, cut
    [(whole, sure)] = asr._read(encoded, None, None, seconds)
    assert sure > 0 and "mary" in whole.lower(), whole


@pytest.mark.golden
def test_the_beams_other_hypotheses_can_be_alternatives(whisper, tmp_path):
    heard = whisper(threads=1, nbest=3).transcribe(synthesize("find the pringles", tmp_path / "n.wav"))
    assert 1 <= len(heard.alternatives) <= 2 and heard.text not in heard.alternatives, heard


def test_a_reading_that_repeats_itself_compresses_well(whisper):
    from robot_nlu.speech.asr import _repeats
    assert _repeats("go to the coke. " * 12)
    assert not _repeats("go to the kitchen, find a coke and bring it to mary")


def _silent(path, seconds=1.0):
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(16000)
        w.writeframes(np.zeros(int(16000 * seconds), np.int16).tobytes())


@pytest.mark.golden
def test_fbm3_runner_writes_a_line_for_good_empty_and_corrupt_files(asr, tmp_path):
    audio = tmp_path / "audio"
    audio.mkdir()
    synthesize("bring me the glasses", audio / "a_good.wav")
    _silent(audio / "b_silent.wav")
    (audio / "c_corrupt.wav").write_bytes(b"RIFF\x00\x00garbage")
    (audio / "d_empty.wav").write_bytes(b"")
    out = tmp_path / "results.txt"
    n = fbm3.run(robot_nlu.open(models_dir() / "fbm3"), asr, audio, out, progress=False)
    lines = out.read_text().splitlines()
    assert n == 4 and len(lines) == 4
    rows = [line.split("|") for line in lines]
    assert all(len(r) == 3 for r in rows)
    assert rows[0][0] == "a_good.wav" and rows[0][2].startswith("BRINGING(")
    assert rows[1] == ["b_silent.wav", "", ""]
    assert rows[2] == ["c_corrupt.wav", "", ""] and rows[3] == ["d_empty.wav", "", ""]


def test_wav_bytes_are_resampled_to_16k_mono(tmp_path):
    # One second of 440 Hz at 8 kHz, louder on the left: mono is the mean, the pitch stays.
    t = np.arange(8000) / 8000
    tone = np.sin(2 * np.pi * 440 * t)
    stereo = np.stack([0.6 * tone, 0.2 * tone], axis=1)
    path = tmp_path / "s.wav"
    with wave.open(str(path), "wb") as w:
        w.setnchannels(2)
        w.setsampwidth(2)
        w.setframerate(8000)
        w.writeframes((stereo * 32767).astype(np.int16).tobytes())
    audio = wav_bytes_to_array(path.read_bytes())
    assert audio.shape == (16000,) and audio.dtype == np.float32
    assert abs(float(np.abs(audio).max()) - 0.4) < 0.01
    assert int(np.argmax(np.abs(np.fft.rfft(audio)))) == 440  # 1 s of audio: bin k is k Hz


@pytest.mark.parametrize("data", [b"", b"RIFF\x00\x00garbage", b"not audio at all"])
def test_unreadable_audio_is_a_value_error_for_every_engine_input(tmp_path, data):
    from robot_nlu.speech.asr import load_audio
    with pytest.raises(ValueError):
        load_audio(data)
    (tmp_path / "x.wav").write_bytes(data)
    with pytest.raises(ValueError, match="x.wav"):
        load_audio(tmp_path / "x.wav")


def test_pocketsphinx_is_the_light_option_with_an_nbest_list(tmp_path):
    pytest.importorskip("pocketsphinx", reason="the light speech option needs pocketsphinx")
    from robot_nlu.speech.asr import make_asr
    asr = make_asr("pocketsphinx")
    heard = asr.transcribe(synthesize("find the apple", tmp_path / "k.wav"))
    assert heard.audio_seconds > 0.5 and heard.seconds > 0
    # Poor on synthetic voices as its first guess, but the n-best list holds the words.
    assert "find the apple" in heard.alternatives and len(set(heard.alternatives)) > 1
    assert asr.transcribe(np.zeros(16000, np.float32)).text == ""
    with pytest.raises(ValueError):
        asr.transcribe(tmp_path / "missing.wav")


@pytest.mark.golden
def test_bench_speech_times_the_end_of_an_utterance_to_its_commands(whisper, tmp_path, monkeypatch):
    # A command alone and an instruction of three, heard on one thread, parsed, and timed as the
    # robot would be: over both, and over the three-command one; a file without one has no
    # three-command time.
    import robot_nlu.speech.asr as asr_module
    from robot_nlu.data.records import read_jsonl, write_jsonl
    from robot_nlu.experiments.speech import bench_speech
    from robot_nlu.paths import data_dir
    threads = []
    real_make_asr = asr_module.make_asr
    monkeypatch.setattr(asr_module, "make_asr", lambda *a, **k: threads.append(k.get("threads")) or real_make_asr(*a, **k))
    gold = read_jsonl(data_dir() / "gpsr_dev.jsonl")
    one, three = next(i for i in gold if len(i.commands) == 1), next(i for i in gold if len(i.commands) == 3)
    write_jsonl(tmp_path / "two.jsonl", [one, three])
    write_jsonl(tmp_path / "alone.jsonl", [one])
    result = bench_speech([str(tmp_path / "two.jsonl"), str(tmp_path / "alone.jsonl")],
                          {"gpsr": str(models_dir() / "gpsr")})
    assert threads == [1]
    two, alone = result["two"], result["alone"]
    assert two["sentences"] == 2 and two["text"]["instruction_exact_match"] == 1.0
    assert 0 < two["latency_p50_s"] < 30 and 0 < two["latency_p50_3_commands_s"] < 30
    assert alone["latency_p50_3_commands_s"] is None and alone["latency_p50_s"] > 0
    assert two["speech"]["action_accuracy"] > 0  # the words were heard, not only timed
