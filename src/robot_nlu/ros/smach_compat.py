"""smach, from ROS where it is installed, else from PyPI's standalone-smach fork, logging to rospy.

The executive uses StateMachine, State and CBState, which the fork has as ROS has them.
"""
from __future__ import annotations


def import_smach():
    import rospy
    import smach

    smach.set_loggers(rospy.loginfo, rospy.logwarn, rospy.logdebug, rospy.logerr)
    if hasattr(smach, "set_shutdown_check"):
        smach.set_shutdown_check(rospy.is_shutdown)
    return smach
