"""Arena vocabulary: the names, places, objects and people descriptions a robot may hear.

Two sources: our YAML (``config/arenas/*.yaml``) and a RoboCup@Home CompetitionTemplate-style
data folder (``names/names.md``, ``maps/location_names.md`` with ``(p)`` marking placements,
``maps/room_names.md``, ``objects/objects.md`` with ``# Class drinks (drink)`` tables).
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

from robot_nlu.data.text import normalize
from robot_nlu.data.yamlfile import Checker, ConfigError, line_of, load_mapping, read_text
from robot_nlu.paths import config_dir

# Lists that every arena must have, and those with a sensible default when absent.
REQUIRED = ("names", "rooms", "placements", "objects")
LIST_FIELDS = ("names", "rooms", "placements", "locations", "gestures", "poses", "clothes",
               "tell", "questions")
# People and sentences to tell are general English, not one arena's: where an arena leaves them
# out it gets the default arena's (the grammar's $gesture, $pose, ... cannot sample from none).
GENERAL = ("gestures", "poses", "clothes", "tell", "questions")


@dataclass(frozen=True)
class Category:
    name: str       # plural, as in "drinks"
    singular: str   # as in "drink"
    objects: tuple[str, ...]


@dataclass(frozen=True)
class Arena:
    name: str
    names: tuple[str, ...]
    rooms: tuple[str, ...]
    placements: tuple[str, ...]     # furniture an object can be put on or taken from
    locations: tuple[str, ...]      # other places one can go to (doors, corners, ...)
    categories: tuple[Category, ...]
    gestures: tuple[str, ...] = ()  # "waving", "raising their left arm"
    poses: tuple[str, ...] = ()     # "sitting", "lying down"
    clothes: tuple[str, ...] = ()   # "a red shirt"
    tell: tuple[str, ...] = ()      # things to tell: "the time", "your name"
    questions: tuple[str, ...] = field(default=())

    @property
    def objects(self) -> tuple[str, ...]:
        return tuple(o for c in self.categories for o in c.objects)

    def lists(self) -> dict[str, tuple[str, ...]]:
        """The arena as the grammar sees it: ``$name`` -> phrases."""
        return {
            "name": self.names, "room": self.rooms, "placement": self.placements,
            "location": self.placements + self.locations, "place": self.rooms + self.placements
            + self.locations, "object": self.objects,
            "category": tuple(c.name for c in self.categories),
            "category_singular": tuple(c.singular for c in self.categories),
            "gesture": self.gestures, "pose": self.poses, "clothes": self.clothes,
            "tell": self.tell, "question": self.questions,
        }

    def split(self, heldout: float, seed: int) -> tuple["Arena", "Arena"]:
        """Two arenas with disjoint names, places and objects (the second for held-out tests).

        Categories stay in both (their names are part of the grammar's pattern), each keeping
        part of its objects; gestures, poses and sentences to tell are shared.
        """
        rng = random.Random(seed)

        def cut(items):
            items = list(items)
            rng.shuffle(items)
            k = max(1, round(len(items) * heldout)) if len(items) > 1 else 0
            return tuple(sorted(items[k:])), tuple(sorted(items[:k]))

        parts = {f: cut(getattr(self, f)) for f in ("names", "rooms", "placements", "locations")}
        cats = [(c, cut(c.objects)) for c in self.categories]
        train = replace(self, name=self.name + "-train", **{f: p[0] for f, p in parts.items()},
                        categories=tuple(replace(c, objects=o[0]) for c, o in cats))
        test = replace(self, name=self.name + "-heldout", **{f: p[1] or p[0] for f, p in parts.items()},
                       categories=tuple(replace(c, objects=o[1] or o[0]) for c, o in cats))
        return train, test


def load_arena(path_or_name: str | Path) -> Arena:
    """An arena by name (``config/arenas/NAME.yaml``), YAML path, or CompetitionTemplate folder."""
    path = Path(path_or_name)
    if path.is_dir():
        return load_competition_template(path)
    if not path.suffix:
        path = config_dir() / "arenas" / f"{path_or_name}.yaml"
    return _load_yaml_arena(path)


def _default_path() -> Path:
    return config_dir() / "arenas" / "default.yaml"


def _clean(path: str | Path, values: list[tuple[int, str]]) -> tuple[str, ...]:
    """(line, value) pairs as the parser will see them, so "Living-Room" matches "living room"."""
    out = []
    for line, v in values:
        n = _normalized(path, line, v)
        if n not in out:
            out.append(n)
    return tuple(out)


def _normalized(path: str | Path, line: int, value: str) -> str:
    # A value with no words left could never be heard nor generated: a mistake in the file.
    n = normalize(value)
    if not n:
        raise ConfigError(path, line, f"{value!r} has no words once punctuation is removed")
    return n


def _with_general(path: Path, lists: dict) -> dict:
    missing = [f for f in GENERAL if not lists.get(f)]
    if not missing or path.resolve() == _default_path().resolve():
        return lists
    base = load_arena("default")
    return {**lists, **{f: getattr(base, f) for f in missing}}


def _load_yaml_arena(path: Path) -> Arena:
    data, check = load_mapping(path, "an arena file")
    known = set(LIST_FIELDS) | {"name", "objects"}
    for key in data:
        if key not in known:
            check.fail(data, key, f"unknown arena field '{key}' (known: {', '.join(sorted(known))})")
    lists = {f: _yaml_list(check, data, f, required=f in REQUIRED) for f in LIST_FIELDS}
    objects = check.mapping(data, "objects")
    categories = []
    for cat_name, spec in objects.items():
        if not isinstance(spec, dict):
            check.fail(objects, cat_name, f"category '{cat_name}' must be a mapping with "
                                          "'singular' and 'items'")
        singular = spec.get("singular")
        if not isinstance(singular, str):
            check.fail(spec, None, f"category '{cat_name}' needs a 'singular' string")
        categories.append(Category(_normalized(path, line_of(objects, cat_name), str(cat_name)),
                                   _normalized(path, line_of(spec, "singular"), singular),
                                   _yaml_list(check, spec, "items")))
    return Arena(name=str(data.get("name", path.stem)), categories=tuple(categories),
                 **_with_general(path, lists))


def _yaml_list(check: Checker, container: dict, key: str, required: bool = True) -> tuple[str, ...]:
    values = check.strings(container, key, required)
    return _clean(check.path, [(line_of(container.get(key), i), v) for i, v in enumerate(values)])


_TABLE_ROW = re.compile(r"^\s*\|(.+)\|\s*$")
_CLASS = re.compile(r"^#+\s*class\s+(.+?)\s*\((.+?)\)\s*$", re.IGNORECASE)


def _table_cells(path: Path) -> list[tuple[int, list[str]]]:
    """(line number, cells) of each data row of the markdown tables in a file."""
    rows = []
    for lineno, line in enumerate(read_text(path).splitlines(), 1):
        m = _TABLE_ROW.match(line)
        if not m:
            continue
        cells = [c.strip() for c in m.group(1).split("|")]
        if all(re.fullmatch(r":?-{2,}:?", c) for c in cells if c):
            continue
        rows.append((lineno, cells))
    return rows[1:] if rows else rows  # first row is the header


def _name_column(path: Path) -> list[tuple[int, str]]:
    # Tables carry an ID column first where there are two or more columns.
    out = []
    for lineno, cells in _table_cells(path):
        cell = cells[1] if len(cells) > 1 and re.fullmatch(r"\d+", cells[0]) else cells[0]
        if cell:
            out.append((lineno, cell))
    return out


def load_competition_template(folder: Path) -> Arena:
    def need(rel):
        p = folder / rel
        if not p.is_file():
            raise ConfigError(p, 0, f"missing: a CompetitionTemplate folder needs {rel}")
        return p

    names_md, rooms_md = need("names/names.md"), need("maps/room_names.md")
    locations_md = need("maps/location_names.md")
    placements, locations = [], []
    for lineno, cell in _name_column(locations_md):
        if re.search(r"\(p\)\s*$", cell):
            placements.append((lineno, re.sub(r"\(p\)\s*$", "", cell)))
        else:
            locations.append((lineno, cell))
    categories, current, items = [], None, []
    objects_md = need("objects/objects.md")
    for lineno, line in enumerate(read_text(objects_md).splitlines(), 1):
        m = _CLASS.match(line)
        if m:
            if current:
                categories.append(Category(current[0], current[1], _clean(objects_md, items)))
            current, items = (_normalized(objects_md, lineno, m.group(1)),
                              _normalized(objects_md, lineno, m.group(2))), []
            continue
        row = _TABLE_ROW.match(line)
        if row and current:
            cell = row.group(1).split("|")[0].strip()
            if cell and not re.fullmatch(r":?-{2,}:?", cell) and cell.lower() not in ("objectname", "object name", "name"):
                items.append((lineno, cell.replace("_", " ")))
        elif row and not current:
            raise ConfigError(objects_md, lineno, "object table before any '# Class NAME (singular)' heading")
    if current:
        categories.append(Category(current[0], current[1], _clean(objects_md, items)))
    names, rooms = _clean(names_md, _name_column(names_md)), _clean(rooms_md, _name_column(rooms_md))
    for label, values, p in (("names", names, names_md), ("rooms", rooms, rooms_md),
                             ("placements", placements, locations_md),
                             ("object categories", categories, objects_md)):
        if not values:
            raise ConfigError(p, 0, f"no {label} found")
    # People and sentences are not part of the template; ours are general English.
    return Arena(name=folder.name, names=names, rooms=rooms, placements=_clean(locations_md, placements),
                 locations=_clean(locations_md, locations),
                 categories=tuple(c for c in categories if c.objects),
                 **_with_general(folder, {}))
