"""Dispatch rules (config/dispatch.yaml): where each action goes and what it cannot do without.

Pure data and decisions, so the executive's choice between executing a command and asking
for clarification is testable without ROS.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from .paths import config_dir
from .types import Command
from .yamlfile import Checker, load_yaml

TARGET_TYPES = ("service", "action", "topic")


@dataclass(frozen=True)
class Target:
    type: str
    name: str
    requires: tuple[str, ...] = ()


@dataclass(frozen=True)
class DispatchRules:
    targets: dict[str, Target]
    timeout: float = 60.0
    announce: str = ""

    def clarification(self, command: Command, other_action: str) -> Optional[str]:
        """Why this command must not be executed as it is, or None when it can be."""
        if command.action == other_action:
            return f"I cannot do that: \"{command.phrase}\""
        target = self.targets.get(command.action)
        if target is None:
            return f"I have no skill for {command.action}: \"{command.phrase}\""
        have = {s.name for s in command.slots if s.value}
        missing = [r for r in target.requires if r not in have]
        if missing:
            return f"I did not understand the {' and '.join(missing)} in \"{command.phrase}\""
        return None


def load_dispatch_rules(path: str | Path | None = None) -> DispatchRules:
    path = Path(path) if path else config_dir() / "dispatch.yaml"
    data = load_yaml(path)
    check = Checker(path)
    if not isinstance(data, dict):
        check.fail(data, None, "a dispatch file must be a mapping")
    actions = check.mapping(data, "actions")
    targets = {}
    for action, spec in actions.items():
        if not isinstance(spec, dict):
            check.fail(actions, action, f"'{action}' must be a mapping with type and name")
        if spec.get("type") not in TARGET_TYPES:
            check.fail(spec, "type" if "type" in spec else None,
                       f"'{action}': type must be one of {', '.join(TARGET_TYPES)}")
        if not isinstance(spec.get("name"), str) or not spec["name"]:
            check.fail(spec, "name" if "name" in spec else None, f"'{action}': needs a name")
        requires = spec.get("requires", [])
        if not isinstance(requires, list):
            check.fail(spec, "requires", f"'{action}': requires must be a list of slot names")
        targets[str(action)] = Target(spec["type"], spec["name"], tuple(requires))
    timeout = data.get("timeout", 60.0)
    if not isinstance(timeout, (int, float)) or timeout <= 0:
        check.fail(data, "timeout", "timeout must be a positive number of seconds")
    return DispatchRules(targets, float(timeout), str(data.get("announce", "") or ""))
