"""Every third-party package the library imports is declared where a team looks for it:
package.xml (rosdep) where rosdep has a key, requirements.txt where it has none, so that
`rosdep install --from-paths src` plus the requirements leave a robot that starts the nodes."""
import ast
import re
import sys
import xml.etree.ElementTree as ET

import pytest

from robot_nlu.paths import package_root

ROOT = package_root()
# ROS packages: their import name is the package name.
ROS_PACKAGES = {"rospy", "std_msgs", "genpy", "actionlib", "actionlib_msgs", "rosgraph", "smach", "smach_msgs",
                "audio_common_msgs", "sound_play"}
# Import name -> rosdep key, for the packages that have one (ros/rosdistro rosdep/python.yaml).
ROSDEP_KEYS = {"numpy": "python3-numpy", "yaml": "python3-yaml", "sklearn": "python3-sklearn",
               "scipy": "python3-scipy", "tqdm": "python3-tqdm", "onnxruntime": "python3-onnxruntime-pip",
               "rapidfuzz": "python3-rapidfuzz-pip", "matplotlib": "python3-matplotlib",
               "transformers": "python3-transformers-pip", "pocketsphinx": "python3-pocketsphinx-pip",
               "torch": "python3-torch"}
# Imported only to train or to run experiments, never by a node: requirements.txt is enough
# (python3-torch has no definition on Ubuntu 20.04, where Noetic runs).
TRAINING_ONLY = {"torch", "torchcrf", "transformers", "gensim", "seqeval", "matplotlib", "sklearn_crfsuite"}


def third_party_imports() -> dict:
    """Import name -> the library files that import it, wherever in the file the import is."""
    found = {}
    for path in sorted((ROOT / "src" / "robot_nlu").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for name in names:
                top = name.split(".")[0]
                if top not in sys.stdlib_module_names and top not in ("robot_nlu", "__future__"):
                    found.setdefault(top, []).append(str(path.relative_to(ROOT)))
    return found


def package_xml_depends() -> set:
    root = ET.parse(ROOT / "package.xml").getroot()
    return {el.text.strip() for el in root if el.tag.endswith("depend") and el.text}


def _normal(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def requirements() -> set:
    names = set()
    for path in ROOT.glob("requirements*.txt"):
        for line in path.read_text().splitlines():
            match = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", line)
            if match and not line.lstrip().startswith("#"):
                names.add(_normal(match.group(1)))
    return names


def undeclared(imports: dict, declared: set, required: set, distributions: dict) -> list:
    missing = []
    for name in sorted(imports):
        if name in ROS_PACKAGES:
            ok = name in declared
        elif name in ROSDEP_KEYS and name not in TRAINING_ONLY:
            ok = ROSDEP_KEYS[name] in declared
        else:
            ok = any(_normal(d) in required for d in distributions.get(name, [name]))
        if not ok:
            missing.append(f"{name} (imported by {imports[name][0]})")
    return missing


@pytest.mark.skipif(sys.version_info < (3, 10), reason="needs sys.stdlib_module_names")
def test_every_third_party_import_is_declared():
    from importlib.metadata import packages_distributions
    imports = third_party_imports()
    assert {"numpy", "onnxruntime", "tokenizers", "rapidfuzz", "simplemma", "num2words", "rospy"} <= set(imports)
    assert undeclared(imports, package_xml_depends(), requirements(), packages_distributions()) == []


@pytest.mark.skipif(sys.version_info < (3, 10), reason="needs sys.stdlib_module_names")
def test_a_node_import_with_a_rosdep_key_must_be_in_package_xml():
    # requirements.txt alone does not do where rosdep has a key: rosdep installs from package.xml
    imports = {"onnxruntime": ["nlu/onnx_transformer.py"], "audio_common_msgs": ["ros/audio.py"],
               "tokenizers": ["nlu/subwords.py"]}
    missing = undeclared(imports, {"python3-numpy"}, {"onnxruntime", "tokenizers"}, {})
    assert missing == ["audio_common_msgs (imported by ros/audio.py)", "onnxruntime (imported by nlu/onnx_transformer.py)"]
