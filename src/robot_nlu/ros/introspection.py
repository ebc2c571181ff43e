"""Introspection for smach_viewer: our own server, also where smach_ros is installed.

It publishes the same topics with the same message types as smach_ros (the smach_msgs
definitions, built at run time with genpy where smach_msgs is missing, so that the md5sums
are the real ones), so the real smach_viewer attaches to it. Unlike smach_ros' server it never
unpickles what arrives on ``container_init``: smach_ros does, which lets anyone who can publish
on the ROS graph run code in the executive. Setting the initial state from there is off by
default (``accept_initial_states``) and then takes only the names of the container's states.
"""
from __future__ import annotations

import base64
import dataclasses
import pickle
import threading

import genpy.dynamic
import rospy
from std_msgs.msg import Header

_HEADER = "\n" + "=" * 80 + "\nMSG: std_msgs/Header\n" + Header._full_text
DEFINITIONS = {
    "SmachContainerStructure": "Header header\nstring path\nstring[] children\nstring[] internal_outcomes\n"
                               "string[] outcomes_from\nstring[] outcomes_to\nstring[] container_outcomes\n" + _HEADER,
    "SmachContainerStatus": "Header header\nstring path\nstring[] initial_states\nstring[] active_states\n"
                            "string local_data\nstring info\n" + _HEADER,
    "SmachContainerInitialStatusCmd": "string path\nstring[] initial_states\nstring local_data\n",
}
MD5 = {"SmachContainerStructure": "3d3d1e0d0f99779ee9e58101a5dcf7ea",
       "SmachContainerStatus": "5ba2bb79ac19e3842d562a191f2a675b",
       "SmachContainerInitialStatusCmd": "45f8cf31fc29b829db77f23001f788d6"}


def smach_msgs_classes() -> dict:
    """The smach_msgs message classes: the installed package's, or built from the definitions."""
    try:
        from smach_msgs import msg
        return {name: getattr(msg, name) for name in DEFINITIONS}
    except ImportError:
        out = {}
        for name, text in DEFINITIONS.items():
            out[name] = genpy.dynamic.generate_dynamic(f"smach_msgs/{name}", text)[f"smach_msgs/{name}"]
        return out


def _bounded(value, depth: int = 0):
    """Userdata as introspection sends it every two seconds: texts cut to an instruction's
    length, lists to MAX_ITEMS, so that nothing a person said is re-published whole; our
    records (Command, Question) as plain dicts, which any viewer unpickles without our code."""
    from robot_nlu.nlu.limits import MAX_CHARS, preview
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        value = dataclasses.asdict(value)
    if isinstance(value, str):
        return preview(value, MAX_CHARS)
    if depth > 4:
        return "…"
    if isinstance(value, dict):
        return {k: _bounded(v, depth + 1) for k, v in list(value.items())[:MAX_ITEMS]}
    if isinstance(value, (list, tuple)):
        return [_bounded(v, depth + 1) for v in value[:MAX_ITEMS]]
    return value


MAX_ITEMS = 64


def _structure(container):
    children, frm, to, outcome = list(container.get_children()), [], [], []
    for (o, f, t) in container.get_internal_edges():
        outcome.append(o)
        frm.append(f)
        to.append(t if t is not None else "None")
    return children, outcome, frm, to


class IntrospectionServer:
    """What smach_ros.IntrospectionServer does for a flat container: structure and status on
    ``NAME/smach/...`` every ``period`` seconds and on every transition."""

    def __init__(self, name: str, container, path: str, period: float = 2.0, accept_initial_states: bool = False):
        self.name, self.container, self.path, self.period = name.rstrip("/"), container, path, period
        self.accept_initial_states = accept_initial_states
        self.msgs = smach_msgs_classes()
        self._lock = threading.Lock()
        self._timer = None

    def start(self):
        base = f"{self.name}/smach"
        self._structure_pub = rospy.Publisher(base + "/container_structure", self.msgs["SmachContainerStructure"],
                                              queue_size=1, latch=True)
        self._status_pub = rospy.Publisher(base + "/container_status", self.msgs["SmachContainerStatus"],
                                           queue_size=10, latch=True)
        self._init_sub = rospy.Subscriber(base + "/container_init", self.msgs["SmachContainerInitialStatusCmd"],
                                          self._on_init)
        # ``info`` says why a status was sent, in smach_ros' words: its callback's arguments
        # on a transition, HEARTBEAT when periodic.
        self.container.register_transition_cb(self._on_change)
        self.container.register_start_cb(self._on_change)
        self.container.register_termination_cb(self._on_change)
        self._timer = rospy.Timer(rospy.Duration(self.period), lambda _: self.publish("HEARTBEAT"))
        self.publish("Initial state")

    def _on_change(self, *args, **kwargs):
        self.publish(f"{args}, {kwargs}")

    def stop(self):
        if self._timer:
            self._timer.shutdown()

    def publish(self, info: str = ""):
        with self._lock:
            children, outcome, frm, to = _structure(self.container)
            self._structure_pub.publish(self.msgs["SmachContainerStructure"](
                header=Header(stamp=rospy.Time.now()), path=self.path, children=children,
                internal_outcomes=outcome, outcomes_from=frm, outcomes_to=to,
                container_outcomes=list(self.container.get_registered_outcomes())))
            try:
                userdata = {k: _bounded(v) for k, v in self.container.userdata._data.items()}
                data = base64.b64encode(pickle.dumps(userdata, 2)).decode("ascii")
            except Exception:  # noqa: BLE001 - unpicklable userdata must not stop introspection
                data = ""
            self._status_pub.publish(self.msgs["SmachContainerStatus"](
                header=Header(stamp=rospy.Time.now()), path=self.path,
                initial_states=list(self.container.get_initial_states()),
                active_states=list(self.container.get_active_states()), local_data=data, info=info))

    def _on_init(self, msg):
        """``local_data`` (pickled userdata) is ignored, whatever it holds."""
        if not self.accept_initial_states or msg.path != self.path:
            rospy.logwarn_throttle(10, "%s: ignored container_init for %r (initial states from the network "
                                   "are off; ~accept_container_init enables them)", self.name, msg.path)
            return
        states = list(msg.initial_states)
        known = set(self.container.get_children())
        if not states or not set(states) <= known:
            rospy.logwarn("%s: container_init names unknown states %s", self.name, states)
            return
        self.container.set_initial_state(states)
        self.publish("REMOTE_INIT")
