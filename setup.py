"""Python packaging for robot_nlu: catkin reads this (catkin_python_setup) and so does pip."""
from setuptools import find_packages, setup

try:
    from catkin_pkg.python_setup import generate_distutils_setup
except ImportError:  # pip outside a ROS environment: same metadata, by hand
    def generate_distutils_setup(**kwargs):
        return dict(name="robot_nlu", version="0.1.0", **kwargs)

setup(**generate_distutils_setup(packages=find_packages("src"), package_dir={"": "src"}))
