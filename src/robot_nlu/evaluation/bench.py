"""The names ros/service_bench.py imports from here. The benchmarks are robot_nlu.experiments,
one module each; what the ROS benchmarks share with them below training is evaluation.timing
(the instructions timed, the summary of times) and evaluation.hostile (the hostile lines)."""
from robot_nlu.evaluation.hostile import hostile_lines  # noqa: F401
from robot_nlu.evaluation.timing import INSTRUCTIONS  # noqa: F401
from robot_nlu.evaluation.timing import summary as _summary  # noqa: F401
