"""Speech into the executive: WAV files named on a topic, or WAV bytes on an audio topic."""
from __future__ import annotations

import genpy.dynamic
import rospy
from std_msgs.msg import String


def audio_data_class():
    """audio_common_msgs/AudioData (``uint8[] data``): the installed one, or built at run time."""
    try:
        from audio_common_msgs.msg import AudioData
        return AudioData
    except ImportError:
        return genpy.dynamic.generate_dynamic("audio_common_msgs/AudioData", "uint8[] data\n")[
            "audio_common_msgs/AudioData"]


def listen_for_speech(on_text, arena: str = "default", engine: str = "whisper", max_seconds=None, on_error=None):
    """Subscribes ``~audio_file`` (std_msgs/String: a WAV path) and ``~audio``
    (audio_common_msgs/AudioData holding one complete 16-bit WAV utterance); what is heard goes
    to ``on_text`` -- an empty string when nothing could be recognised, so it is reported.
    Audio that cannot be understood (not a regular file, a rate outside 8-48 kHz, longer than
    ``max_seconds``, default ``~max_audio_seconds`` or 30 s) goes, with the reason, to
    ``on_error`` where given, else to ``on_text`` as "": never a hang or an exception."""
    from robot_nlu.data.arena import load_arena
    from robot_nlu.nlu.limits import STOPPING, preview
    from robot_nlu.ros.convert import bounded_message, too_big
    from robot_nlu.speech.asr import MAX_SECONDS, audio_bytes_cap, make_asr
    from robot_nlu.speech.prompts import command_prompt
    if max_seconds is None:
        max_seconds = float(rospy.get_param("~max_audio_seconds", MAX_SECONDS))
    asr = make_asr(engine, prompt=command_prompt(load_arena(arena)), max_seconds=max_seconds)

    def refused(reason: str):
        rospy.logwarn("%s", preview(reason, 300))
        (on_error or (lambda _: on_text("")))(reason)

    def heard(message, audio):
        try:
            if too_big(message):
                return refused(f"audio not understood: {too_big(message)}")
            try:
                text = asr.transcribe(audio()).text
            except ValueError as exc:
                return refused(str(exc))
            rospy.loginfo("heard: %r", preview(text))
            on_text(text)
        except STOPPING:
            raise
        except BaseException as exc:  # noqa: B036 - the subscriber thread must live on
            refused(f"audio not understood: {type(exc).__name__}: {preview(str(exc))}")

    # Messages over the byte cap are not unpacked (a path is short; a WAV within the duration
    # cap fits the audio cap).
    return [rospy.Subscriber("~audio_file", bounded_message(String, 64 * 1024),
                             lambda m: heard(m, lambda: m.data), queue_size=5),
            rospy.Subscriber("~audio", bounded_message(audio_data_class(), audio_bytes_cap(max_seconds)),
                             lambda m: heard(m, lambda: bytes(m.data)), queue_size=5)]
