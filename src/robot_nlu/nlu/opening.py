"""One way to open a model bundle: ``open_bundle(path)`` (``robot_nlu.open``) checks the
folder and its manifest, builds the networks and the parser's components, and grounds them
in the arena asked for. The command line, the nodes, the benchmarks and the tests all open
bundles here."""
from __future__ import annotations

from pathlib import Path
from typing import Optional, Union

from robot_nlu.data.arena import Arena
from robot_nlu.nlu.bundle import BundleError, load, train_config
from robot_nlu.nlu.parser import Parser


def arena_for(spec: Optional[str], model: Union[str, Path]) -> tuple[Optional[Arena], str]:
    """The arena to ground in and a note on where it came from: ``spec`` (a name, YAML file or
    CompetitionTemplate folder; "none" for no grounding) or, when empty, the arena the bundle
    was trained for, where that can still be read."""
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.yamlfile import ConfigError
    if spec and spec.strip().lower() == "none":
        return None, "no grounding (arena: none)"
    if spec:
        return load_arena(spec), f"arena {spec}"
    try:
        trained = str(train_config(model).get("arena", "default"))
        return load_arena(trained), f"arena {trained} (the model's)"
    except (BundleError, ConfigError, OSError) as exc:
        return None, f"no grounding: the model's arena cannot be read ({exc})"


def open_bundle(path: Union[str, Path], arena: Union[None, str, Arena] = None, backend: str = "auto",
                threads: int = 1) -> Parser:
    """The parser of the bundle at ``path``. ``arena``: None grounds nothing; an Arena, or a
    spec as ``arena_for`` reads it ("" for the model's own arena, "none" for none), grounds
    every slot value in it. ``backend``: how the networks run (``inference.BACKENDS``), on
    ``threads`` threads (one: the robot's other nodes keep theirs). A bundle that is not
    whole, or not ours, is a BundleError naming the file."""
    parser = load(path, backend, threads)
    if isinstance(arena, str):
        arena = arena_for(arena, path)[0]
    return parser.ground_in(arena)
