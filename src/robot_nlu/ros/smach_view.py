"""smach_view: a live view of every SMACH executive's introspection in a browser
(``rosrun robot_nlu smach_view``, then open http://localhost:8765/), for where smach_viewer
(wxPython, Noetic only) is not installed.

It finds introspection servers by their topics' type (``*/smach/container_structure``,
smach_msgs/SmachContainerStructure), ours or any smach_ros executive's; ``~server`` keeps to
one (``/gpsr_executive``). ``~host`` (127.0.0.1: this machine only) and ``~port`` (8765) say
where the page is served.
"""
from __future__ import annotations

import rospy

from robot_nlu.executive.state_view import StateView, serve
from robot_nlu.ros.introspection import smach_msgs_classes

STRUCTURE = "smach_msgs/SmachContainerStructure"
SUFFIX = "/smach/container_structure"


def _watch(view: StateView, msgs: dict, only: str, subscribed: dict):
    """Subscribes to introspection servers that appeared since the last look."""
    try:
        topics = rospy.get_published_topics()
    except Exception as exc:  # noqa: BLE001 - a master restarting: look again next time
        rospy.logwarn_throttle(30, "smach_view: cannot list topics: %r", exc)
        return
    for topic, kind in topics:
        if kind != STRUCTURE or not topic.endswith(SUFFIX) or topic in subscribed:
            continue
        server = topic[:-len(SUFFIX)]
        if only and server != only:
            continue
        rospy.loginfo("smach_view: showing %s", server)
        subscribed[topic] = (
            rospy.Subscriber(topic, msgs["SmachContainerStructure"],
                             lambda m, s=server: view.on_structure(s, m.path, m.children, m.outcomes_from,
                                                                   m.outcomes_to, m.internal_outcomes,
                                                                   m.container_outcomes)),
            rospy.Subscriber(server + "/smach/container_status", msgs["SmachContainerStatus"],
                             lambda m, s=server: view.on_status(s, m.path, m.active_states, m.local_data),
                             queue_size=5))


def main():
    rospy.init_node("smach_view")
    host, port = rospy.get_param("~host", "127.0.0.1"), int(rospy.get_param("~port", 8765))
    only = rospy.resolve_name(rospy.get_param("~server", "")) if rospy.get_param("~server", "") else ""
    view, msgs, subscribed = StateView(), smach_msgs_classes(), {}
    try:
        server = serve(view, host, port)
    except OSError as exc:
        rospy.logfatal("smach_view cannot serve on %s:%d: %s (set ~port)", host, port, exc)
        raise SystemExit(1)
    rospy.loginfo("smach_view: open http://%s:%d/ in a browser", "localhost" if host in ("127.0.0.1", "") else host,
                  port)
    _watch(view, msgs, only, subscribed)
    rospy.Timer(rospy.Duration(2.0), lambda _: _watch(view, msgs, only, subscribed))
    rospy.spin()
    server.shutdown()
