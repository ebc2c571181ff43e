"""robot_nlu: natural language commands for service robots.

The core library (everything outside ``robot_nlu.ros``) never imports rospy, so it runs and
tests without a ROS master.
"""

__version__ = "0.1.0"
