"""listener: the robot's microphone stream in, what people said out.

``rosrun robot_nlu listener audio:=/audio/audio`` subscribes to ``audio``
(audio_common_msgs/AudioData chunks, as audio_capture publishes them) and ``audio_info``
(audio_common_msgs/AudioInfo: rate, channels, format; or the parameters ``~rate``,
``~channels``, ``~format``), cuts utterances with a voice activity detector (``~vad``:
silero or webrtc; ``~threshold``, ``~min_speech``, ``~end_silence``, ``~max_utterance``),
recognises each one (``~asr_engine``, ``~asr_model``, prompted with example commands in
``~arena``'s words; ``~second_pass`` also reads it without the prompt), keeps the reading the
``~nlu`` server understands best, and publishes it on ``~heard`` (std_msgs/String, JSON: text,
readings, confidence, start and end as ROS times, cut, commands, ok, error) and its text on
``~text``, which ``~forward`` (a topic, e.g. /gpsr_executive/instruction) also receives.
While ``~speaking`` (std_msgs/Bool, from the robot's voice) is true, it hears nothing.

Audio is handled in one worker thread behind a queue of at most ``~max_backlog`` seconds:
a recogniser that falls behind drops the oldest audio (said in the log), never memory.
"""
from __future__ import annotations

import json
import queue
import threading

import genpy.dynamic
import rospy
from std_msgs.msg import Bool, String

DEFAULT_MODEL = "tiny.en"
AUDIO_INFO = ("uint8 channels\nuint32 sample_rate\nstring sample_format\nuint32 bitrate\nstring coding_format\n")


def audio_info_class():
    """audio_common_msgs/AudioInfo: the installed one, or built at run time (same md5sum)."""
    try:
        from audio_common_msgs.msg import AudioInfo
        return AudioInfo
    except ImportError:
        return genpy.dynamic.generate_dynamic("audio_common_msgs/AudioInfo", AUDIO_INFO)["audio_common_msgs/AudioInfo"]


class _Worker:
    """Chunks in from the subscriber's thread, recognised utterances out from its own."""

    def __init__(self, make_listener, publish, max_backlog: float):
        self.make_listener, self.publish = make_listener, publish
        self.listener = make_listener(None)
        self._chunks: queue.Queue = queue.Queue()
        self._bytes, self._lock = 0, threading.Lock()
        self.max_backlog = max_backlog
        threading.Thread(target=self._run, name="listener", daemon=True).start()

    def _limit(self) -> int:
        fmt = self.listener.decoder.fmt
        return int(self.max_backlog * fmt.rate * fmt.frame_bytes)

    def put(self, data: bytes):
        with self._lock:
            if self._bytes + len(data) > self._limit():
                rospy.logwarn_throttle(5, "listener: recognition is behind by more than %g s: audio dropped",
                                       self.max_backlog)
                return
            self._bytes += len(data)
        self._chunks.put(("audio", data))

    def control(self, kind: str, value):
        self._chunks.put((kind, value))

    def _run(self):
        while not rospy.is_shutdown():
            try:
                kind, value = self._chunks.get(timeout=0.2)
            except queue.Empty:
                continue
            try:
                if kind == "audio":
                    with self._lock:
                        self._bytes -= len(value)
                    heard = self.listener.feed(value)
                elif kind == "mute":
                    self.listener.mute(value)
                    heard = []
                else:  # a new format: what was in progress is finished first
                    heard = self.listener.finish()
                    self.listener = self.make_listener(value)
                for h in heard:
                    self.publish(h)
            except ValueError as exc:
                rospy.logwarn_throttle(5, "listener: %s", exc)
            except Exception as exc:  # noqa: BLE001 - one bad utterance must not stop the listening
                rospy.logerr("listener: could not recognise an utterance: %r", exc)


def _understand(nlu: str):
    """What the NLU server makes of an utterance: of its readings the one the parser
    understands best (speech/choosing.py), with its commands, as JSON fields. An NLU that does
    not answer is an error in the answer, not a stop of the listening."""
    from robot_nlu.ros.convert import msg_to_command
    from robot_nlu.speech.choosing import choose
    from robot_nlu.srv import Parse
    name = rospy.resolve_name(f"{nlu}/parse")
    proxy = rospy.ServiceProxy(name, Parse, persistent=False)
    errors = {}

    def parse(text: str):
        try:
            rospy.wait_for_service(name, timeout=2.0)
            resp = proxy(text=text, domain="")
        except (rospy.ROSException, rospy.ServiceException) as exc:
            errors[text] = f"{name} did not answer: {type(exc).__name__}"
            return []
        if not resp.ok:
            errors[text] = resp.error
        return [msg_to_command(c) for c in resp.commands]

    def understand(readings) -> dict:
        errors.clear()
        text, commands = choose(readings, parse)
        text = text or readings[0]
        return {"text": text, "commands": [c.to_json() for c in commands], "ok": text not in errors,
                "error": errors.get(text, "")}
    return understand


def main():
    rospy.init_node("listener")
    from robot_nlu.data.arena import load_arena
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
        vad_name = rospy.get_param("~vad", "silero")
        make_vad(vad_name)
        words = rospy.get_param("~arena", "") or "default"
        asr = make_asr(rospy.get_param("~asr_engine", "whisper"),
                       prompt=command_prompt(load_arena("default" if words == "none" else words)),
                       model=rospy.get_param("~asr_model", DEFAULT_MODEL),
                       second_pass=bool(rospy.get_param("~second_pass", False)))
    except (ValueError, RuntimeError) as exc:
        rospy.logfatal("listener cannot start: %s", exc)
        raise SystemExit(1)

    def make_listener(new_fmt):
        return StreamListener(asr, Segmenter(make_vad(vad_name), config), new_fmt or fmt)

    heard_pub = rospy.Publisher("~heard", String, queue_size=10)
    text_pub = rospy.Publisher("~text", String, queue_size=10)
    forward = rospy.get_param("~forward", "")
    forward_pub = rospy.Publisher(forward, String, queue_size=10) if forward else None
    began = rospy.Time.now()
    understand = _understand(rospy.get_param("~nlu", "robot_nlu"))

    def publish(h):
        stamp = lambda s: (began + rospy.Duration.from_sec(s)).to_sec()  # noqa: E731
        understood = understand([h.text, *h.alternatives])
        text = understood["text"]
        rospy.loginfo("listener: heard %r (%.1f-%.1f s, recognised in %.2f s)", text[:200], h.start, h.end,
                      h.recognition_seconds)
        heard_pub.publish(String(data=json.dumps({"confidence": h.confidence, "start": stamp(h.start),
                                                  "end": stamp(h.end), "cut": h.cut,
                                                  "readings": [h.text, *h.alternatives], **understood})))
        text_pub.publish(String(data=text))
        if forward_pub is not None:
            forward_pub.publish(String(data=text))

    worker = _Worker(make_listener, publish, float(rospy.get_param("~max_backlog", 10.0)))
    from robot_nlu.ros.audio import audio_data_class

    def on_info(msg):
        try:
            new = AudioFormat(int(msg.sample_rate), int(msg.channels), msg.sample_format or "S16LE").check()
        except ValueError as exc:
            rospy.logwarn_throttle(10, "listener: ignored audio_info: %s", exc)
            return
        if new != worker.listener.decoder.fmt:
            rospy.loginfo("listener: audio is %s", new)
            worker.control("format", new)

    rospy.Subscriber("audio", audio_data_class(), lambda m: worker.put(bytes(m.data)), queue_size=100)
    rospy.Subscriber("audio_info", audio_info_class(), on_info, queue_size=1)
    rospy.Subscriber("~speaking", Bool, lambda m: worker.control("mute", bool(m.data)), queue_size=10)
    rospy.loginfo("listener ready: %s VAD, %s, on %s", vad_name, asr.name, rospy.resolve_name("audio"))
    rospy.spin()
