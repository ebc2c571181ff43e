"""The robot's voice: what the executive says goes on ``~say`` (std_msgs/String) and, where a
sound_play node runs, to it, so that the robot speaks it; ``~speaking`` (std_msgs/Bool) is true
while it does, for the listener to stop hearing the robot itself.

sound_play's action (``~sound_play``, default ``sound_play``) is used when its server is up:
it says when the sentence has been spoken. Else its topic (``robotsound``) when sound_play
listens there, the speaking time then estimated from the sentence's length.
"""
from __future__ import annotations

import threading
import time

import actionlib
import rospy
from std_msgs.msg import Bool, String

WORDS_PER_SECOND = 2.5


class Speaker:
    def __init__(self):
        from sound_play.msg import SoundRequest, SoundRequestAction, SoundRequestGoal
        self._request, self._goal = SoundRequest, SoundRequestGoal
        self.voice = rospy.get_param("~voice", "")
        self.volume = float(rospy.get_param("~volume", 1.0))
        self._say = rospy.Publisher("~say", String, queue_size=10)
        self._speaking = rospy.Publisher("~speaking", Bool, queue_size=10, latch=True)
        self._topic = rospy.Publisher(rospy.get_param("~sound_play_topic", "robotsound"), SoundRequest, queue_size=10)
        self._client = actionlib.ActionClient(rospy.get_param("~sound_play", "sound_play"), SoundRequestAction)
        self._lock = threading.Lock()
        self._goals = []          # goal handles of sentences being spoken
        self._until = 0.0         # end of a sentence sent on the topic, estimated
        self._was = None
        rospy.Timer(rospy.Duration(0.1), lambda _: self._update())
        self._update()

    def __call__(self, text: str):
        if not text:
            return
        self._say.publish(String(data=text))
        request = self._request(sound=self._request.SAY, command=self._request.PLAY_ONCE, volume=self.volume,
                                arg=text, arg2=self.voice)
        if self._client.wait_for_server(rospy.Duration(0.001)):
            with self._lock:
                self._goals.append(self._client.send_goal(self._goal(sound_request=request),
                                                          transition_cb=lambda _: self._update()))
        elif self._topic.get_num_connections() > 0:
            self._topic.publish(request)
            with self._lock:
                self._until = max(self._until, time.monotonic()) + 0.5 + len(text.split()) / WORDS_PER_SECOND
        self._update()

    def _update(self):
        with self._lock:
            self._goals = [g for g in self._goals if g.get_comm_state() != actionlib.CommState.DONE]
            speaking = bool(self._goals) or time.monotonic() < self._until
            changed, self._was = speaking != self._was, speaking
        if changed:
            self._speaking.publish(Bool(data=speaking))
