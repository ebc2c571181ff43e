"""The task executive's decisions, without ROS: the dispatch rules and plan, the instruction
queue, the outcomes."""
