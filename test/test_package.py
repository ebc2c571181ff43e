"""The catkin package is honest: every ROS package the code imports or runs is declared, so
`rosdep install` brings it on a team's robot."""
import re
import xml.etree.ElementTree as ET

from robot_nlu.paths import package_root

ROOT = package_root()
# ROS packages whose Python modules or programs the package uses, by import or command name.
ROS_MODULES = {"rospy", "std_msgs", "smach", "smach_msgs", "genpy", "actionlib", "actionlib_msgs", "rosgraph",
               "rostest", "rosunit", "roslaunch", "rosservice", "rosmaster"}
ROS_COMMANDS = {"roslaunch": "roslaunch", "rosrun": "rosbash", "rosmaster": "rosmaster", "rosservice": "rosservice",
                "rostest": "rostest"}


def _declared():
    root = ET.parse(ROOT / "package.xml").getroot()
    return {el.text.strip() for el in root if el.tag.endswith("depend") and el.text}


def _python_files():
    return [p for d in ("src", "scripts", "test") for p in (ROOT / d).rglob("*")
            if p.is_file() and (p.suffix == ".py" or p.parent.name in ("scripts", "rostest")) and "egg-info" not in str(p)]


def test_every_imported_ros_package_is_declared():
    used = set()
    for path in _python_files():
        for name in re.findall(r"^\s*(?:from|import) ([a-z_]+)", path.read_text(errors="replace"), re.M):
            if name in ROS_MODULES:
                used.add(name)
    assert used - _declared() == set()
    assert {"rospy", "genpy", "rosgraph"} <= used


def test_every_ros_program_the_package_runs_is_declared():
    used = set()
    for path in _python_files():
        for cmd in re.findall(r'\[\s*"(ros[a-z]+)"', path.read_text(errors="replace")):
            if cmd in ROS_COMMANDS:
                used.add(ROS_COMMANDS[cmd])
    assert used - _declared() == set()
    assert "roslaunch" in used


def test_rostest_files_are_built_by_cmake():
    cmake = (ROOT / "CMakeLists.txt").read_text()
    tests = sorted(p.name for p in (ROOT / "test" / "rostest").glob("*.test"))
    assert tests and all(f"add_rostest(test/rostest/{t})" in cmake for t in tests)


def test_every_path_the_readme_names_is_in_the_package():
    readme = (ROOT / "README.md").read_text()
    assert "../shared" not in readme  # a user's clone has no such folder
    named = set(re.findall(r"\b((?:data|config|models|launch)/[\w./-]+\.(?:jsonl|yaml|launch|md))", readme))
    missing = [p for p in named if not (ROOT / p).exists() and "DOMAIN" not in p and "NAME" not in p]
    assert named and missing == []


def test_every_private_parameter_of_the_nodes_is_in_the_ros_reference():
    readme = (ROOT / "docs" / "ros.md").read_text()
    used = set()
    for path in (ROOT / "src" / "robot_nlu" / "ros").glob("*.py"):
        used |= set(re.findall(r'get_param\("(~[a-z_]+)"', path.read_text()))
    assert {"~call_wait", "~queue_size", "~accept_container_init", "~voice_file", "~port"} <= used
    assert sorted(p for p in used if f"`{p}`" not in readme) == []


def test_a_shipped_bundle_is_found_by_its_name_as_well_as_by_its_path():
    from robot_nlu.paths import model_folder, models_dir
    assert model_folder("", "fbm3") == str(models_dir() / "fbm3")
    assert model_folder("gpsr-separate") == str(models_dir() / "gpsr-separate")
    assert model_folder("some/where/else") == "some/where/else"
    assert model_folder("no-such-bundle") == "no-such-bundle"  # Parser.load says what is wrong
