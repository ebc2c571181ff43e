"""Arena vocabulary: the names, places, objects and people descriptions a robot may hear.

Two sources: our YAML (``config/arenas/*.yaml``) and a RoboCup@Home CompetitionTemplate data
folder as published (``names/names.md``, ``maps/location_names.md`` with ``(p)`` marking
placements, ``maps/room_names.md``, ``objects/*.md`` with ``# Class drinks (drink)`` tables).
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


_SEPARATOR_CELL = re.compile(r":?-{2,}:?")
_CLASS = re.compile(r"^#+\s*class\s+(.+?)\s*$", re.IGNORECASE)
_CLASS_WITH_SINGULAR = re.compile(r"^(.+?)\s*\((.+?)\)$")
_PLACEMENT_MARK = re.compile(r"\(p\)\s*$", re.IGNORECASE)


def _cells(line: str) -> list[str] | None:
    """The cells of a markdown table line, or None for prose: a row starts with a pipe; a
    separator line may leave its outer pipes out (``:---:|:---:``)."""
    text = line.strip()
    if "|" not in text:
        return None
    row = text.startswith("|")
    text = text[1:] if row else text
    text = text[:-1] if text.endswith("|") else text
    cells = [c.strip() for c in text.split("|")]
    if not row and not all(_SEPARATOR_CELL.fullmatch(c) for c in cells if c):
        return None
    return cells


def _table_rows(lines: list[tuple[int, str]]) -> list[tuple[int, list[str]]]:
    """(line number, cells) of the data rows of the markdown tables among ``lines``: a row
    right above a separator line (``| --- |``, ``:---:|:---:``) is a header and left out."""
    rows = []
    for lineno, line in lines:
        cells = _cells(line)
        if cells is None:
            continue
        if all(_SEPARATOR_CELL.fullmatch(c) for c in cells if c) and any(cells):
            if rows and rows[-1][0] == lineno - 1:
                rows.pop()
            continue
        rows.append((lineno, cells))
    return rows


def _file_rows(path: Path) -> list[tuple[int, list[str]]]:
    return _table_rows(list(enumerate(read_text(path).splitlines(), 1)))


def _strip_id(cells: list[str]) -> list[str]:
    # Tables carry a number column first ("| 3 | shelf (p) | cleaning supplies |").
    return cells[1:] if len(cells) > 1 and re.fullmatch(r"\d+", cells[0]) else cells


def _name_column(path: Path) -> list[tuple[int, str]]:
    out = []
    for lineno, cells in _file_rows(path):
        cells = _strip_id(cells)
        if cells and cells[0]:
            out.append((lineno, cells[0]))
    return out


def _every_cell(path: Path) -> list[tuple[int, str]]:
    """Each cell of each row: the names table has a column per kind of name."""
    return [(lineno, c) for lineno, cells in _file_rows(path) for c in _strip_id(cells) if c]


def _placements_and_locations(path: Path) -> tuple[list, list]:
    """Placements are marked "(p)"; a table that marks none (older templates) counts the
    locations that hold an object category as placements."""
    marked, plain, with_category = [], [], []
    rows = _file_rows(path)
    for lineno, cells in rows:
        cells = _strip_id(cells)
        if not cells or not cells[0]:
            continue
        name = cells[0]
        if _PLACEMENT_MARK.search(name):
            marked.append((lineno, _PLACEMENT_MARK.sub("", name)))
        else:
            plain.append((lineno, name))
            if len(cells) > 1 and cells[1]:
                with_category.append((lineno, name))
    if marked:
        return marked, plain
    if not with_category:
        raise ConfigError(path, rows[0][0] if rows else 0,
                          "no placement: mark the locations objects are put on or taken from "
                          "with '(p)' after the name, as in '| 3 | shelf (p) |'")
    return with_category, [x for x in plain if x not in with_category]


def _object_files(folder: Path) -> list[Path]:
    objects = folder / "objects"
    if not objects.is_dir():
        raise ConfigError(objects, 0, "missing: a CompetitionTemplate folder needs objects/ with a markdown "
                                      "file of '# Class NAME (singular)' sections (objects.md, test.md, ...)")
    files = [p for p in sorted(objects.glob("*.md"))
             if any(_CLASS.match(line) for line in read_text(p).splitlines())]
    if not files:
        raise ConfigError(objects, 0, "no markdown file here has a '# Class NAME (singular)' section, "
                                      "as in '# Class drinks (drink)' above a table of objects")
    return files


def _categories(files: list[Path]) -> tuple[Category, ...]:
    """Every file's '# Class plural (singular)' sections, one category per name, objects of all."""
    found: dict[tuple[str, str], list] = {}
    for path in files:
        lines = read_text(path).splitlines()
        heads = [(i, _CLASS.match(line)) for i, line in enumerate(lines)]
        heads = [(i, m) for i, m in heads if m]
        for k, (i, m) in enumerate(heads):
            named = _CLASS_WITH_SINGULAR.match(m.group(1))
            if not named:
                raise ConfigError(path, i + 1, f"'{lines[i].strip()}': a class heading names the category and "
                                               "its singular in brackets, as in '# Class drinks (drink)'")
            key = (_normalized(path, i + 1, named.group(1).replace("_", " ")),
                   _normalized(path, i + 1, named.group(2).replace("_", " ")))
            end = heads[k + 1][0] if k + 1 < len(heads) else len(lines)
            body = [(j + 1, lines[j]) for j in range(i + 1, end)]
            for lineno, cells in _table_rows(body):
                if cells and cells[0] and not cells[0].startswith("!["):
                    found.setdefault(key, []).append((path, lineno, cells[0].replace("_", " ")))
        first_table = next((j for j, line in enumerate(lines) if _cells(line) is not None), None)
        if heads and first_table is not None and first_table < heads[0][0]:
            raise ConfigError(path, first_table + 1, "object table before any '# Class NAME (singular)' heading")
    out = []
    for (name, singular), items in found.items():
        objects: list[str] = []
        for path, lineno, value in items:
            n = _normalized(path, lineno, value)
            if n not in objects:
                objects.append(n)
        out.append(Category(name, singular, tuple(objects)))
    return tuple(out)


def load_competition_template(folder: Path) -> Arena:
    """A RoboCup@Home CompetitionTemplate checkout as published: names/names.md (a column per
    kind of name), maps/room_names.md, maps/location_names.md ("(p)" marks placements) and
    the '# Class' sections of every objects/*.md (objects.md, test.md, per-test files)."""
    def need(rel):
        p = folder / rel
        if not p.is_file():
            raise ConfigError(p, 0, f"missing: a CompetitionTemplate folder needs {rel}")
        return p

    names_md, rooms_md = need("names/names.md"), need("maps/room_names.md")
    locations_md = need("maps/location_names.md")
    object_files = _object_files(folder)
    placements, locations = _placements_and_locations(locations_md)
    categories = _categories(object_files)
    names, rooms = _clean(names_md, _every_cell(names_md)), _clean(rooms_md, _name_column(rooms_md))
    for label, values, p in (("names", names, names_md), ("rooms", rooms, rooms_md),
                             ("object categories with objects", categories, object_files[0])):
        if not values:
            raise ConfigError(p, 0, f"no {label} found")
    placements = _clean(locations_md, placements)
    # People and sentences are not part of the template; ours are general English.
    return Arena(name=folder.name, names=names, rooms=rooms, placements=placements,
                 locations=tuple(x for x in _clean(locations_md, locations) if x not in placements),
                 categories=categories, **_with_general(folder, {}))
