"""YAML loading that remembers line numbers, so a bad config names its file, line and problem."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml


class ConfigError(ValueError):
    def __init__(self, path: str | Path, line: int, problem: str):
        super().__init__(f"{path}:{line}: {problem}")
        self.path, self.line, self.problem = str(path), line, problem


class LineDict(dict):
    """A mapping from YAML that knows the line of itself and of each key (1-based)."""
    line: int = 0
    lines: dict


class LineList(list):
    line: int = 0
    lines: list


class _Loader(yaml.SafeLoader):
    pass


# Vocabulary is full of "on", "off", "yes" and "no"; only true/false are booleans here.
_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))


def _mapping(loader, node):
    out = LineDict()
    out.line, out.lines = node.start_mark.line + 1, {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in out:
            raise ConfigError(loader.name, key_node.start_mark.line + 1, f"duplicate key {key!r}")
        out[key] = loader.construct_object(value_node, deep=True)
        out.lines[key] = key_node.start_mark.line + 1
    return out


def _sequence(loader, node):
    out = LineList(loader.construct_object(child, deep=True) for child in node.value)
    out.line, out.lines = node.start_mark.line + 1, [c.start_mark.line + 1 for c in node.value]
    return out


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _sequence)


def read_text(path: str | Path) -> str:
    """A config file's text; unreadable or not UTF-8 is a ConfigError naming file and line."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ConfigError(path, 0, f"cannot read: {exc.strerror}") from exc
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ConfigError(path, line, f"not UTF-8 text (byte 0x{data[exc.start]:02x}); save the file "
                                      "as UTF-8") from None


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    loader = _Loader(read_text(path))
    loader.name = str(path)
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise ConfigError(path, mark.line + 1 if mark else 0, f"invalid YAML: {exc.problem}") from exc
    finally:
        loader.dispose()


def line_of(container: Any, key: Any = None) -> int:
    """The line of ``container[key]`` (or of the container itself), 0 if unknown."""
    if key is None:
        return getattr(container, "line", 0)
    lines = getattr(container, "lines", None)
    try:
        return lines[key] if lines is not None else 0
    except (KeyError, IndexError, TypeError):
        return getattr(container, "line", 0)


class Checker:
    """Small helpers for validating a loaded YAML document against what the code expects."""

    def __init__(self, path: str | Path):
        self.path = str(path)

    def fail(self, container: Any, key: Any, problem: str):
        raise ConfigError(self.path, line_of(container, key), problem)

    def mapping(self, container: Any, key: Any, required: bool = True) -> dict:
        value = container.get(key) if isinstance(container, dict) else None
        if value is None and not required:
            return LineDict()
        if not isinstance(value, dict):
            self.fail(container, key if isinstance(container, dict) and key in container else None,
                      f"'{key}' must be a mapping")
        return value

    def strings(self, container: Any, key: Any, required: bool = True) -> list[str]:
        value = container.get(key) if isinstance(container, dict) else None
        if value is None and not required:
            return []
        if not isinstance(value, list) or not value:
            self.fail(container, key if isinstance(container, dict) and key in container else None,
                      f"'{key}' must be a non-empty list of strings")
        for i, item in enumerate(value):
            if not isinstance(item, str) or not item.strip():
                self.fail(value, i, f"item {i + 1} of '{key}' must be a non-empty string, got {item!r}")
        return [v.strip() for v in value]


def load_mapping(path: str | Path, what: str) -> tuple:
    """A YAML file that must hold a mapping (every config file of ours), and the Checker that
    names its lines: ConfigError, naming ``what`` it should have been, when it does not."""
    data = load_yaml(path)
    check = Checker(path)
    if not isinstance(data, dict):
        check.fail(data, None, f"{what} must be a mapping")
    return data, check
