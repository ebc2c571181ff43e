"""listener: the robot's microphone stream in, what people said out.

``rosrun robot_nlu listener audio:=/audio/audio`` subscribes to ``audio``
(audio_common_msgs/AudioData chunks, as audio_capture publishes them with ``format:=wave``)
and the AudioInfo beside it (``audio_info`` next to ``audio``: /audio/audio_info; or the
parameters ``~rate``, ``~channels``, ``~format``), cuts utterances with a voice activity
detector (``~vad``: silero or webrtc; ``~threshold``, ``~min_speech``, ``~end_silence``,
``~max_utterance``), recognises each one (``~asr_engine``, ``~asr_model``, prompted with
example commands in ``~arena``'s words; ``~second_pass`` also reads it without the prompt),
keeps the reading the ``~nlu`` server understands best, and publishes it on ``~heard``
(std_msgs/String, JSON: text, readings, confidence, start and end as ROS times, cut, commands,
ok, error) and its text on ``~text``, which ``~forward`` (a topic, e.g.
/gpsr_executive/instruction) also receives. Readings below ``~min_confidence`` are not heard.
While ``speaking`` (std_msgs/Bool, remap it to the robot's voice, /gpsr_executive/speaking)
is true, and ``~hangover`` seconds after, it hears nothing; a ``speaking`` that stays true
longer than ``~max_mute`` seconds is taken for a stuck voice, and listening resumes.

Audio is handled in one worker thread behind a queue of at most ``~max_backlog`` seconds:
a recogniser that falls behind drops the newest chunks (said in the log), never memory; the
gap breaks the utterance off.
"""
from __future__ import annotations

import json
import math
import queue
import threading
import time

import genpy.dynamic
import rospy
from std_msgs.msg import Bool, String

DEFAULT_MODEL = "tiny.en"
AUDIO_INFO = ("uint8 channels\nuint32 sample_rate\nstring sample_format\nuint32 bitrate\nstring coding_format\n")
MAX_CHUNK_BYTES = 1 << 20  # one AudioData message: audio_capture sends a few hundred bytes
PCM_CODINGS = ("", "wave", "wav", "pcm", "raw")


def audio_info_class():
    """audio_common_msgs/AudioInfo: the installed one, or built at run time (same md5sum)."""
    try:
        from audio_common_msgs.msg import AudioInfo
        return AudioInfo
    except ImportError:
        return genpy.dynamic.generate_dynamic("audio_common_msgs/AudioInfo", AUDIO_INFO)["audio_common_msgs/AudioInfo"]


def _seconds(name: str, default: float, most: float = 600.0) -> float:
    value = float(rospy.get_param(name, default))
    if not (math.isfinite(value) and 0 < value <= most):
        raise ValueError(f"{name} must be a number of seconds above 0 and at most {most:g}, not {value}")
    return value


class _Worker:
    """Chunks in from the subscriber's thread, recognised utterances out from its own."""

    def __init__(self, listener, publish, max_backlog: float, hangover: float, max_mute: float):
        self.listener, self.publish = listener, publish
        self._chunks: queue.Queue = queue.Queue()
        self._bytes, self._lock = 0, threading.Lock()
        self.max_backlog, self.hangover, self.max_mute = max_backlog, hangover, max_mute
        self._format = None         # a new format waiting to be taken up
        self._refusing = ""         # why the stream's bytes are not audio we can read
        self._speaking_since = None  # the robot speaks (monotonic time it began)
        self._deaf_until = 0.0
        threading.Thread(target=self._run, name="listener", daemon=True).start()

    def _limit(self) -> int:
        fmt = self.listener.decoder.fmt
        return int(self.max_backlog * fmt.rate * fmt.frame_bytes)

    def put(self, data: bytes):
        if self._refusing:
            rospy.logwarn_throttle(10, "listener: audio dropped: %s", self._refusing)
            return
        with self._lock:
            if self._bytes + len(data) > self._limit():
                rospy.logwarn_throttle(5, "listener: recognition is behind by more than %g s: newest audio dropped",
                                       self.max_backlog)
                return
            self._bytes += len(data)
        self._chunks.put((data, rospy.get_time()))

    def set_format(self, fmt):
        self._format = fmt

    def refuse(self, reason: str):
        self._refusing = reason

    def speaking(self, flag: bool):
        now = time.monotonic()
        if flag:
            self._speaking_since = self._speaking_since or now
        else:
            self._speaking_since = None
            self._deaf_until = now + self.hangover

    def _deaf(self) -> bool:
        now = time.monotonic()
        if self._speaking_since is not None and now - self._speaking_since > self.max_mute:
            rospy.logwarn_throttle(30, "listener: 'speaking' has been true for over %g s: listening anyway",
                                   self.max_mute)
            return False
        return self._speaking_since is not None or now < self._deaf_until

    def _run(self):
        while not rospy.is_shutdown():
            try:
                data, at = self._chunks.get(timeout=0.2)
            except queue.Empty:
                continue
            with self._lock:
                self._bytes -= len(data)
            try:
                heard = []
                fmt, self._format = self._format, None
                if fmt is not None and fmt != self.listener.decoder.fmt:
                    heard += self.listener.set_format(fmt)
                self.listener.mute(self._deaf())
                heard += self.listener.feed(data, at)
                for h in heard:
                    self.publish(h)
            except ValueError as exc:
                rospy.logwarn_throttle(5, "listener: %s", exc)
            except Exception as exc:  # noqa: BLE001 - one bad utterance must not stop the listening
                rospy.logerr("listener: could not recognise an utterance: %r", exc)


def _understand(nlu: str, timeout: float):
    """What the NLU server makes of an utterance: of its readings the one the parser
    understands best (speech/choosing.py), with its commands, as JSON fields. An NLU that does
    not answer within ``timeout`` is an error in the answer, not a stop of the listening."""
    from robot_nlu.ros.convert import msg_to_command
    from robot_nlu.ros.waits import BoundedCalls
    from robot_nlu.speech.choosing import choose
    from robot_nlu.srv import Parse
    name = rospy.resolve_name(f"{nlu}/parse")
    calls, errors = BoundedCalls(), {}

    def parse(text: str):
        try:
            rospy.wait_for_service(name, timeout=2.0)
            resp = calls.call(name, Parse, timeout, lambda: rospy.is_shutdown(), text=text, domain="")
        except (rospy.ROSException, rospy.ServiceException) as exc:
            errors[text] = f"{name} did not answer: {type(exc).__name__}"
            return []
        if not resp.ok:
            errors[text] = resp.error
        return [msg_to_command(c) for c in resp.commands]

    def understand(readings) -> dict:
        errors.clear()
        readings = [r for r in readings if r] or [""]
        text, commands = choose(readings, parse)
        text = text or readings[0]
        return {"text": text, "commands": [c.to_json() for c in commands], "ok": text not in errors,
                "error": errors.get(text, "")}
    return understand


def main():
    rospy.init_node("listener")
    from robot_nlu.data.arena import load_arena
    from robot_nlu.nlu.limits import preview
    from robot_nlu.ros.audio import audio_data_class
    from robot_nlu.ros.convert import bounded_message, too_big
    from robot_nlu.speech.asr import make_asr
    from robot_nlu.speech.prompts import command_prompt
    from robot_nlu.speech.stream import AudioFormat, StreamListener
    from robot_nlu.speech.vad import Segmenter, VadConfig, make_vad

    try:
        config = VadConfig(threshold=float(rospy.get_param("~threshold", 0.5)),
                           min_speech=float(rospy.get_param("~min_speech", 0.3)),
                           end_silence=float(rospy.get_param("~end_silence", 0.6)),
                           max_utterance=float(rospy.get_param("~max_utterance", 20.0))).check()
        fmt = AudioFormat(int(rospy.get_param("~rate", 16000)), int(rospy.get_param("~channels", 1)),
                          str(rospy.get_param("~format", "S16LE"))).check()
        backlog, hangover = _seconds("~max_backlog", 10.0), _seconds("~hangover", 0.4, 10.0)
        max_mute, call_timeout = _seconds("~max_mute", 30.0, 3600.0), _seconds("~call_timeout", 5.0)
        min_confidence = float(rospy.get_param("~min_confidence", 0.15))
        vad = make_vad(rospy.get_param("~vad", "silero"))
        words = rospy.get_param("~arena", "") or "default"
        asr = make_asr(rospy.get_param("~asr_engine", "whisper"),
                       prompt=command_prompt(load_arena("default" if words == "none" else words)),
                       max_seconds=config.max_utterance + 1.0, model=rospy.get_param("~asr_model", DEFAULT_MODEL),
                       second_pass=bool(rospy.get_param("~second_pass", False)))
    except (ValueError, RuntimeError) as exc:
        rospy.logfatal("listener cannot start: %s", exc)
        raise SystemExit(1)

    heard_pub = rospy.Publisher("~heard", String, queue_size=10)
    text_pub = rospy.Publisher("~text", String, queue_size=10)
    forward = rospy.get_param("~forward", "")
    forward_pub = rospy.Publisher(forward, String, queue_size=10) if forward else None
    understand = _understand(rospy.get_param("~nlu", "robot_nlu"), call_timeout)

    def publish(h):
        understood = understand([h.text, *h.alternatives])
        text = understood["text"]
        rospy.loginfo("listener: heard %r (%.1f-%.1f, recognised in %.2f s)", preview(text), h.start, h.end,
                      h.recognition_seconds)
        heard_pub.publish(String(data=json.dumps({"confidence": h.confidence, "start": h.start, "end": h.end,
                                                  "cut": h.cut, "readings": [h.text, *h.alternatives],
                                                  **understood})))
        text_pub.publish(String(data=text))
        if forward_pub is not None:
            forward_pub.publish(String(data=text))

    listener = StreamListener(asr, Segmenter(vad, config), fmt, min_confidence)
    worker = _Worker(listener, publish, backlog, hangover, max_mute)

    def on_audio(msg):
        big = too_big(msg)
        if big:
            rospy.logwarn_throttle(10, "listener: audio chunk dropped: %s", big)
            return
        worker.put(bytes(msg.data))

    def on_info(msg):
        if too_big(msg):
            rospy.logwarn_throttle(10, "listener: ignored audio_info: %s", too_big(msg))
            return
        coding = str(msg.coding_format).lower()
        if coding not in PCM_CODINGS:
            worker.refuse(f"the stream is {preview(coding, 20)}, not PCM: start audio_capture with format:=wave")
            return
        try:
            new = AudioFormat(int(msg.sample_rate), int(msg.channels), str(msg.sample_format) or "S16LE").check()
        except ValueError as exc:
            rospy.logwarn_throttle(10, "listener: ignored audio_info: %s", exc)
            return
        worker.refuse("")
        if new != listener.decoder.fmt:
            rospy.loginfo("listener: audio is %s", new)
        worker.set_format(new)

    audio = rospy.resolve_name("audio")
    info = rospy.get_param("~audio_info", "") or audio.rsplit("/", 1)[0] + "/audio_info"
    rospy.Subscriber(audio, bounded_message(audio_data_class(), MAX_CHUNK_BYTES), on_audio, queue_size=100)
    rospy.Subscriber(info, bounded_message(audio_info_class(), 4096), on_info, queue_size=1)
    rospy.Subscriber("speaking", Bool, lambda m: worker.speaking(bool(m.data)), queue_size=10)
    rospy.loginfo("listener ready: %s VAD, %s, on %s (format from %s)", vad.name, asr.name, audio, info)
    rospy.spin()
