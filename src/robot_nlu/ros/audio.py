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


def listen_for_speech(on_text, arena: str = "default", engine: str = "whisper"):
    """Subscribes ``~audio_file`` (std_msgs/String: a WAV path) and ``~audio``
    (audio_common_msgs/AudioData holding one complete 16-bit WAV utterance); what is heard goes
    to ``on_text`` -- an empty string when nothing could be recognised, so it is reported."""
    from robot_nlu.data.arena import load_arena
    from robot_nlu.speech.asr import arena_bias, make_asr
    asr = make_asr(engine, prompt=arena_bias(load_arena(arena)))

    def heard(audio):
        try:
            text = asr.transcribe(audio).text
        except ValueError as exc:
            rospy.logwarn("could not read audio: %s", exc)
            text = ""
        rospy.loginfo("heard: %r", text)
        on_text(text)

    return [rospy.Subscriber("~audio_file", String, lambda m: heard(m.data), queue_size=5),
            rospy.Subscriber("~audio", audio_data_class(), lambda m: heard(bytes(m.data)), queue_size=5)]
