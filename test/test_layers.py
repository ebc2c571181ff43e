"""The library's imports go one way: no module imports itself through others, and no folder
(data, nlu, training, ...) imports one that imports it back. Which way each folder may import
is the layers contract in .importlinter, which `make test` checks with lint-imports."""
import sys

import pytest

from robot_nlu.paths import package_root

grimp = pytest.importorskip("grimp")  # Python 3.11 and later: not in the Noetic venv

PACKAGE = "robot_nlu"

@pytest.fixture
def graph():
    # The package as it is in src/: where a catkin workspace is sourced, robot_nlu is first
    # its build's package of generated messages, which reaches src/ only once imported.
    with pytest.MonkeyPatch.context() as patch:
        patch.syspath_prepend(str(package_root() / "src"))
        patch.delitem(sys.modules, PACKAGE)
        return grimp.build_graph(PACKAGE, include_external_packages=True, cache_dir=None)


def folders(graph) -> set:
    """robot_nlu's direct children: its folders and its top-level modules."""
    return graph.find_children(PACKAGE)


def on_a_cycle(graph, names, as_packages: bool = False) -> set:
    """The names that import one of the others and are imported back by it."""
    return {a for a in names for b in names
            if a != b and graph.chain_exists(importer=a, imported=b, as_packages=as_packages)
            and graph.chain_exists(importer=b, imported=a, as_packages=as_packages)}


def test_no_module_imports_itself_through_others(graph):
    modules = {m for m in graph.modules if m == PACKAGE or m.startswith(PACKAGE + ".")}
    assert on_a_cycle(graph, modules) == set()


def test_no_folder_imports_one_that_imports_it_back(graph):
    assert on_a_cycle(graph, folders(graph), as_packages=True) == set()


def test_only_ros_imports_the_generated_messages(graph):
    # robot_nlu.msg and robot_nlu.srv are built by catkin outside src/: the graph holds their
    # imports as imports of robot_nlu itself, whose lines name them.
    importers = set()
    for module in graph.find_modules_that_directly_import(PACKAGE):
        for detail in graph.get_import_details(importer=module, imported=PACKAGE):
            if any(f"{PACKAGE}.{name}" in detail["line_contents"] for name in ("msg", "srv")):
                importers.add(module)
    assert importers and all(m.startswith(f"{PACKAGE}.ros.") for m in importers)
