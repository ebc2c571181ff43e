"""The robot's voice: what the executive says goes on ``~say`` (std_msgs/String) and, where a
sound_play node runs, to it, so that the robot speaks it; ``~speaking`` (std_msgs/Bool) is true
while it does, for the listener to stop hearing the robot itself.

sound_play's action (``~sound_play``, default ``sound_play``) is used when its server is up:
it says when a sentence has been spoken, and the sentences are sent one after the other (a
new goal would cut the one being spoken off). Else its topic (``robotsound``) when sound_play
listens there, the speaking time then estimated from the sentence's length. A sentence that
sound_play neither finishes nor refuses within twice its estimated length is given up, so
``~speaking`` cannot stay true for ever.
"""
from __future__ import annotations

import collections
import threading
import time

import actionlib
import rospy
from std_msgs.msg import Bool, String

WORDS_PER_SECOND = 2.5
MAX_WAITING = 10  # sentences waiting to be spoken; older ones are dropped first


def speaking_time(text: str) -> float:
    return 0.5 + len(text.split()) / WORDS_PER_SECOND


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
        self._published = threading.Lock()  # held while the state is read and published
        self._sending = False
        self._waiting = collections.deque(maxlen=MAX_WAITING)
        self._goal_handle = None   # the sentence sound_play is speaking, and when it is given up
        self._give_up = 0.0
        self._until = 0.0          # end of the sentences sent on the topic, estimated
        self._was = None
        rospy.Timer(rospy.Duration(0.1), lambda _: self._update())
        self._update()

    def __call__(self, text: str):
        if not text:
            return
        self._say.publish(String(data=text))
        if self._client.wait_for_server(rospy.Duration(0.001)):
            with self._lock:
                self._waiting.append(text)
        elif self._topic.get_num_connections() > 0:
            self._topic.publish(self._sound(text))
            with self._lock:
                self._until = max(self._until, time.monotonic()) + speaking_time(text)
        self._update()

    def _sound(self, text: str):
        return self._request(sound=self._request.SAY, command=self._request.PLAY_ONCE, volume=self.volume,
                             arg=text, arg2=self.voice)

    def _update(self):
        # actionlib runs transition callbacks (which call this) in its own threads, under its own
        # locks: it is never called with ours held, and the state is published in order.
        now, send, stale = time.monotonic(), None, None
        with self._lock:
            goal = self._goal_handle
            if goal is not None and (goal.get_comm_state() == actionlib.CommState.DONE or now > self._give_up):
                stale = goal if goal.get_comm_state() != actionlib.CommState.DONE else None
                self._goal_handle = None
            if self._goal_handle is None and self._waiting and not self._sending:
                send, self._sending = self._waiting.popleft(), True
        if stale is not None:
            rospy.logwarn("sound_play did not finish a sentence in time: given up")
            stale.cancel()
        if send is not None:
            handle = self._client.send_goal(self._goal(sound_request=self._sound(send)),
                                            transition_cb=lambda _: self._update())
            with self._lock:
                self._goal_handle, self._give_up, self._sending = handle, now + 2 * speaking_time(send) + 2.0, False
        with self._published:
            with self._lock:
                speaking = (self._goal_handle is not None or self._sending or bool(self._waiting)
                            or time.monotonic() < self._until)
            if speaking != self._was:
                self._was = speaking
                self._speaking.publish(Bool(data=speaking))
