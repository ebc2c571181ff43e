"""The microphone as audio_capture sends it: 20 ms AudioData chunks, without end. One spoken
instruction with silence and noise around it is one utterance with its parse; a minute of
noise is nothing, and the listener's memory stays bounded."""
import json
import queue
import subprocess
import sys
import time

import numpy as np
import pytest
import rospy
from std_msgs.msg import String

from robot_nlu.paths import models_dir, package_root
from robot_nlu.ros.audio import audio_data_class
from robot_nlu.ros.master import start_nlu_server
from robot_nlu.speech.asr import SAMPLE_RATE, load_audio, synthesize

SCRIPTS = package_root() / "scripts"
CHUNK = 320  # samples: 20 ms at 16 kHz


def household_noise(seconds, level, seed=0):
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.normal(0, 1, int(seconds * SAMPLE_RATE)))
    x -= np.convolve(x, np.ones(801) / 801, mode="same")
    return (x / np.abs(x).max() * level).astype(np.float32)


@pytest.fixture(scope="module")
def listening(ros_env, ros_node):
    nlu = start_nlu_server(ros_env, models_dir() / "gpsr", "__name:=nlu_listen")
    node = subprocess.Popen([sys.executable, str(SCRIPTS / "listener"), "__name:=ears", "audio:=/mic/audio",
                             "_nlu:=/nlu_listen"], env=ros_env)
    heard = queue.Queue()
    sub = rospy.Subscriber("/ears/heard", String, lambda m: heard.put(json.loads(m.data)))
    pub = rospy.Publisher("/mic/audio", audio_data_class(), queue_size=1000)
    deadline = time.monotonic() + 120
    while pub.get_num_connections() == 0 or sub.get_num_connections() == 0:
        assert time.monotonic() < deadline and node.poll() is None, "the listener did not come up"
        time.sleep(0.1)
    rospy.wait_for_service("/nlu_listen/parse", timeout=60)
    yield {"pub": pub, "heard": heard, "node": node}
    sub.unregister()
    for p in (node, nlu):
        p.terminate()
        p.wait(15)


def _stream(pub, audio, pace=0.004):
    """``audio`` as 20 ms chunks of 16-bit PCM, faster than real time."""
    cls = audio_data_class()
    pcm = (np.clip(audio, -1, 1) * 32767).astype("<i2")
    for i in range(0, len(pcm), CHUNK):
        pub.publish(cls(data=pcm[i:i + CHUNK].tobytes()))
        time.sleep(pace)


def _rss_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS")) / 1024


def test_a_spoken_instruction_in_a_stream_is_one_utterance_with_its_parse(listening, tmp_path):
    said = load_audio(str(synthesize("go to the kitchen, find a coke and bring it to mary", tmp_path / "c.wav")))
    pad = np.zeros(2 * SAMPLE_RATE, np.float32)
    audio = np.concatenate([pad, said, pad])
    audio = audio + household_noise(len(audio) / SAMPLE_RATE, 0.2 * np.abs(said).max())
    _stream(listening["pub"], audio)
    got = listening["heard"].get(timeout=60)
    time.sleep(2.0)
    assert listening["heard"].empty(), "more than one utterance"
    assert got["ok"], got
    assert [c["action"] for c in got["commands"]] == ["motion", "find", "take"], got
    assert got["end"] > got["start"] and not got["cut"]


def test_a_minute_of_noise_is_heard_as_nothing_and_memory_stays_bounded(listening):
    before = _rss_mb(listening["node"].pid)
    _stream(listening["pub"], household_noise(60, 0.3, seed=1), pace=0.002)
    time.sleep(3.0)
    assert listening["heard"].empty()
    after = _rss_mb(listening["node"].pid)
    with open(f"/proc/{listening['node'].pid}/status") as f:
        peak = next(int(line.split()[1]) for line in f if line.startswith("VmHWM")) / 1024
    print(f"listener RSS {before:.0f} MB -> {after:.0f} MB over a minute of noise (peak {peak:.0f} MB)")
    assert after < 800 and after - before < 50
    assert listening["node"].poll() is None


def test_a_cough_or_a_click_is_no_command(listening):
    rng = np.random.default_rng(3)
    burst = rng.normal(0, 0.3, SAMPLE_RATE // 2).astype(np.float32)  # half a second of a loud hiss
    click = np.zeros(SAMPLE_RATE // 10, np.float32)
    click[::40] = 0.9
    pad = np.zeros(SAMPLE_RATE, np.float32)
    _stream(listening["pub"], np.concatenate([pad, burst, pad, click, pad, burst * 0.5, pad]))
    time.sleep(4.0)
    heard = []
    while not listening["heard"].empty():
        heard.append(listening["heard"].get())
    assert not any(h["commands"] and h["commands"][0]["action"] != "other" for h in heard), heard
