"""smach, from ROS where it is installed, else from PyPI's standalone-smach fork.

The fork's Concurrence calls ``Thread.isAlive()``, which Python 3.9 removed; its module gets a
Thread with that old name (the real smach never needs it). Logging goes to rospy either way.
"""
from __future__ import annotations

import threading
import types


class _Thread(threading.Thread):
    def isAlive(self):  # noqa: N802 - the name the fork calls
        return self.is_alive()


def import_smach():
    import rospy
    import smach
    import smach.concurrence as concurrence

    if not hasattr(threading.Thread, "isAlive") and "isAlive" in open(concurrence.__file__).read():
        patched = types.ModuleType("threading")
        patched.__dict__.update(threading.__dict__)
        patched.Thread = _Thread
        concurrence.threading = patched
    smach.set_loggers(rospy.loginfo, rospy.logwarn, rospy.logdebug, rospy.logerr)
    if hasattr(smach, "set_shutdown_check"):
        smach.set_shutdown_check(rospy.is_shutdown)
    return smach
