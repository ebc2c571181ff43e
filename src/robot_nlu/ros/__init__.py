"""The ROS shell over the library: the only package that imports rospy or smach."""
