"""Dispatch rules (config/dispatch/DOMAIN.yaml): where each action goes and what it cannot do
without, and the plan for one instruction's commands.

Pure data and decisions, so the executive's choice between executing a command and asking
for clarification is testable without ROS (the choice itself: clarifying.next_step).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command
from robot_nlu.data.yamlfile import ConfigError, load_mapping
from robot_nlu.data.references import unresolved
from robot_nlu.paths import config_dir

TARGET_TYPES = ("service", "action", "topic")


@dataclass(frozen=True)
class Target:
    type: str
    name: str
    requires: tuple[str, ...] = ()
    timeout: Optional[float] = None  # the file's timeout where None


@dataclass(frozen=True)
class DispatchRules:
    targets: dict[str, Target]
    timeout: float = 60.0
    announce: str = ""

    def timeout_of(self, action: str) -> float:
        """Seconds the skill of ``action`` has to answer, its wait for the skill server included."""
        own = self.targets[action].timeout if action in self.targets else None
        return self.timeout if own is None else own

    def clarification(self, command: Command, domain: Domain) -> Optional[str]:
        """Why this command must not be executed as it is, or None when it can be."""
        if command.action == domain.other_action:
            return f"Sorry, I cannot do that: I heard \"{command.phrase}\""
        target = self.targets.get(command.action)
        if target is None:
            return f"I have no skill for {command.action}: \"{command.phrase}\""
        have = {s.name for s in command.slots if s.value}
        missing = [r for r in target.requires if r not in have]
        if missing:
            return f"I did not understand the {' and '.join(missing)} in \"{command.phrase}\""
        pointing = unresolved(command, domain)
        if pointing:
            words = " and ".join(f'"{s.value}"' for s in pointing)
            return f"I do not know what {words} means in \"{command.phrase}\""
        return None


def _seconds(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0


def default_dispatch_file(domain: str) -> Path:
    return config_dir() / "dispatch" / f"{domain}.yaml"


def load_dispatch_rules(path: str | Path | None = None, domain: str = "gpsr") -> DispatchRules:
    """A dispatch file, or the shipped one for ``domain`` (config/dispatch/DOMAIN.yaml)."""
    if not path:
        path = default_dispatch_file(domain)
        if not path.is_file():
            raise ConfigError(path, 0, f"no dispatch rules for domain {domain!r}: pass a dispatch file (~dispatch)")
    data, check = load_mapping(path, "a dispatch file")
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
        own = spec.get("timeout")
        if own is not None and not _seconds(own):
            check.fail(spec, "timeout", f"'{action}': timeout must be a positive number of seconds")
        targets[str(action)] = Target(spec["type"], spec["name"], tuple(requires),
                                      None if own is None else float(own))
    timeout = data.get("timeout", 60.0)
    if not _seconds(timeout):
        check.fail(data, "timeout", "timeout must be a positive number of seconds")
    return DispatchRules(targets, float(timeout), str(data.get("announce", "") or ""))
