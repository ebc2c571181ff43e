"""The robot's voice through sound_play: its action where the server is up, its topic where it
only listens there, and ``~speaking`` while the robot speaks, for the listener to go deaf."""
import queue
import subprocess
import sys
import time

import actionlib
import pytest
import rospy
from roshelpers import Executive, stop
from std_msgs.msg import Bool

from robot_nlu.paths import models_dir, package_root
from robot_nlu.ros.master import start_nlu_server

SCRIPTS = package_root() / "scripts"


@pytest.fixture(scope="module")
def voices(ros_env, ros_node):
    from sound_play.msg import SoundRequest, SoundRequestAction, SoundRequestResult
    spoken, said_on_topic, speaking = queue.Queue(), queue.Queue(), queue.Queue()

    cut_off = []

    def play(goal):  # a sound_play that takes half a second a sentence
        spoken.put(goal.sound_request)
        for _ in range(10):
            time.sleep(0.05)
            if server.is_preempt_requested():
                cut_off.append(goal.sound_request.arg)
                server.set_preempted()
                return
        server.set_succeeded(SoundRequestResult(playing=False, stamp=rospy.Time.now()))
    server = actionlib.SimpleActionServer("/voice_action", SoundRequestAction, execute_cb=play, auto_start=False)
    server.start()
    subs = [rospy.Subscriber("/voice_topic", SoundRequest, said_on_topic.put),
            rospy.Subscriber("/exec_voice/speaking", Bool, lambda m: speaking.put(m.data)),
            rospy.Subscriber("/exec_quiet/speaking", Bool, lambda m: speaking.put(m.data))]
    nlu = start_nlu_server(ros_env, models_dir() / "gpsr", "__name:=nlu_voice")
    procs = [subprocess.Popen([sys.executable, str(SCRIPTS / "gpsr_executive"), f"__name:={name}", "_nlu:=/nlu_voice",
                               f"_sound_play:={action}", "_sound_play_topic:=/voice_topic"], env=ros_env)
             for name, action in (("exec_voice", "/voice_action"), ("exec_quiet", "/no_such_action"))]
    executives = [Executive("/exec_voice"), Executive("/exec_quiet")]
    for ex in executives:
        ex.wait_until_up(procs + [nlu], timeout=120)
    rospy.wait_for_service("/nlu_voice/fill_slots", timeout=60)
    deadline = time.monotonic() + 30
    while subs[0].get_num_connections() < 2:
        assert time.monotonic() < deadline, "the executives do not publish on the sound_play topic"
        time.sleep(0.1)
    yield {"executives": executives, "spoken": spoken, "topic": said_on_topic, "speaking": speaking,
           "cut_off": cut_off}
    for s in subs:
        s.unregister()
    stop(procs + [nlu])


def _drain(q):
    out = []
    while not q.empty():
        out.append(q.get())
    return out


def test_sound_play_speaks_what_the_robot_says_through_its_action(voices):
    ex = voices["executives"][0]
    _drain(voices["speaking"])
    result = ex.say("what is the capital of france", timeout=60)
    said = voices["spoken"].get(timeout=10)
    assert said.sound == said.SAY and said.command == said.PLAY_ONCE
    assert said.arg == ex.says.get(timeout=5) and "cannot do that" in said.arg, said
    time.sleep(1.5)
    assert _drain(voices["speaking"])[-2:] == [True, False]
    assert result["outcome"] == "clarify"
    assert voices["topic"].empty()  # the action was there: nothing on the topic


def test_without_its_action_sound_play_gets_the_sentence_on_its_topic(voices):
    ex = voices["executives"][1]
    ex.say("what is the capital of france", timeout=60)
    said = voices["topic"].get(timeout=10)
    assert said.sound == said.SAY and "cannot do that" in said.arg
    assert said.arg == ex.says.get(timeout=5)


def test_sentences_said_in_a_row_are_spoken_one_after_the_other(voices):
    ex = voices["executives"][0]
    _drain(voices["spoken"])
    ex.drain()
    for _ in range(3):
        ex.publish("what is the capital of france")
    said = []
    while sum("cannot do that" in s for s in said) < 3:  # and "I am busy", said meanwhile
        said.append(voices["spoken"].get(timeout=20).arg)
    time.sleep(1.0)
    assert voices["cut_off"] == [], said  # each was finished before the next was sent
