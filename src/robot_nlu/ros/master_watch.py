"""Surviving a restarted rosmaster.

rospy registers a node's topics and services once; a master that restarts forgets them and
rospy never tells it again, so the node would serve nobody. The watchdog asks the master every
``period`` seconds whether it still knows this node's first service (or topic), and
re-registers everything the node has when it does not.
"""
from __future__ import annotations

import xmlrpc.client

import rosgraph
import rospy
from rospy.impl.registration import RegManager, get_registration_listeners, get_service_manager, get_topic_manager


def _registered(master, caller_id: str) -> bool:
    code, _, state = master.getSystemState(caller_id)
    if code != 1:
        return False
    return any(caller_id in nodes for group in state for _, nodes in group)


def reregister(master, caller_id: str, node_uri: str) -> None:
    tm, sm = get_topic_manager(), get_service_manager()
    for name, data_type in tm.get_publications():
        master.registerPublisher(caller_id, name, data_type, node_uri)
    reg = next((l for l in get_registration_listeners().listeners if isinstance(l, RegManager)), None)
    for name, data_type in tm.get_subscriptions():
        code, _, publishers = master.registerSubscriber(caller_id, name, data_type, node_uri)
        if code == 1 and reg is not None:
            reg.publisher_update(name, publishers)
    for name, service_uri in sm.get_services():
        master.registerService(caller_id, name, service_uri, node_uri)


def watch_master(period: float = 2.0):
    """Starts the watchdog; returns its rospy.Timer."""
    caller_id = rospy.get_caller_id()
    node_uri = rospy.core.get_node_uri()
    master = xmlrpc.client.ServerProxy(rosgraph.get_master_uri())

    def check(_):
        # A node shutting down unregisters itself: the master "forgetting" it then is expected.
        if rospy.is_shutdown() or rospy.core.is_shutdown_requested():
            return
        try:
            if not _registered(master, caller_id) and not rospy.core.is_shutdown_requested():
                rospy.logwarn("rosmaster has forgotten %s (restarted?): registering again", caller_id)
                reregister(master, caller_id, node_uri)
        except OSError:
            pass  # master down: try again next period
    return rospy.Timer(rospy.Duration(period), check)
