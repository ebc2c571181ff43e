"""What the robot says (gpsr_executive's ``~say``): short sentences from a fixed set a team can
reword (config/voice/DOMAIN.yaml, or ``~voice_file``), never an exception's text.

A line may name the command's values ({object}, {person}, {destination}, ... or FBM3's {theme},
{goal}, ...); of an action's lines the first whose values the command has is said, so "I will
look for the coke" where there is an object and "I will look for mary" where there is a person.
"""
from __future__ import annotations

import string
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

from robot_nlu.data.records import Command
from robot_nlu.data.yamlfile import ConfigError, load_mapping
from robot_nlu.executive.outcomes import Outcome
from robot_nlu.nlu.grounding import core
from robot_nlu.paths import config_dir

# The sentences every voice file must say, with the values each may use.
SENTENCES = {"not_understood": (), "nlu_down": (), "unclear": ("reason",), "stopped": (), "done": (),
             "busy": (), "queue_full": (), "went_wrong": (), "timed_out": (), "unavailable": (),
             "skill_busy": ()}
# How the executive's error begins when the NLU server did not answer (the result says the rest).
NLU_DOWN = "the language understanding server did not answer"
TO_LISTENER = {"me": "you", "my": "your", "mine": "yours", "i": "you", "myself": "yourself", "us": "you",
               "our": "your"}


@dataclass(frozen=True)
class VoiceLines:
    will: Mapping[str, Sequence[str]]
    failed: Mapping[str, Sequence[str]]
    sentences: Mapping[str, str]
    keyword_values: bool = True  # GPSR values are keywords ("coke"); FBM3's are spans ("the red mug")

    def _values(self, command: Command) -> dict:
        out = {}
        for s in command.slots:
            value = s.referent or s.value
            if self.keyword_values:
                value = core(value) or value
            if value:
                out[s.name] = " ".join(TO_LISTENER.get(w, w) for w in value.split())
        return out

    def _first(self, lines: Sequence[str], command: Command) -> str:
        values = self._values(command)
        for line in lines:
            names = {f for _, f, _, _ in string.Formatter().parse(line) if f}
            if names <= values.keys():
                return line.format(**values)
        return ""

    def will_do(self, command: Command) -> str:
        """What the robot is about to do ("I will go to the kitchen.")."""
        return self._first(self.will.get(command.action, ()), command)

    def could_not(self, command: Command, why: str = "") -> str:
        """What it could not do and, where it is known, why in plain words ("I could not find
        the coke. It took too long."). ``why``: '', 'timed_out', 'unavailable' or 'skill_busy'."""
        said = self._first(self.failed.get(command.action, ()), command) or self.sentences["went_wrong"]
        reason = self.sentences.get(why, "") if why else ""
        return f"{said} {reason}".strip()

    def say(self, name: str, **values) -> str:
        return self.sentences[name].format(**values)


def default_voice_file(domain: str) -> Path:
    return config_dir() / "voice" / f"{domain}.yaml"


def load_voice_lines(domain: str, path: str | Path | None = None, actions: Sequence[str] = (),
                     keyword_values: bool = True) -> VoiceLines:
    """A voice file (default config/voice/DOMAIN.yaml); every action of ``actions`` needs lines."""
    path = Path(path) if path else default_voice_file(domain)
    if not path.is_file():
        raise ConfigError(path, 0, f"no voice file for domain {domain!r}: pass one (~voice_file)")
    data, check = load_mapping(path, "a voice file")
    tables = {}
    for key in ("will", "could_not"):
        table = check.mapping(data, key)
        for action in actions:
            if action not in table:
                check.fail(table, None, f"'{key}' has no lines for {action}")
        for action, lines in table.items():
            if not isinstance(lines, list) or not lines or not all(isinstance(x, str) for x in lines):
                check.fail(table, action, f"'{key}.{action}' must be a list of sentences")
            for line in lines:
                _values_named(check, table, action, f"{key}.{action}", line)
        tables[key] = {str(a): tuple(v) for a, v in table.items()}
    sentences = {}
    for name, allowed in SENTENCES.items():
        text = data.get(name)
        if not isinstance(text, str):
            check.fail(data, name if name in data else None, f"'{name}' must be a sentence")
        if not _values_named(check, data, name, name, text) <= set(allowed):
            check.fail(data, name, f"'{name}' may name only {', '.join(allowed) or 'no values'}")
        sentences[name] = text
    return VoiceLines(tables["will"], tables["could_not"], sentences, keyword_values)


def _values_named(check, container, key, where: str, line: str) -> set:
    """The values a line names ({object}, ...), the line refused (ConfigError at its line)
    where it could not be said: an unmatched brace, an empty, numbered or indexed field."""
    try:
        names = [f for _, f, _, _ in string.Formatter().parse(line) if f is not None]
        if not all(n.isidentifier() for n in names):
            raise ValueError("a value must be named, as in {object}")
        line.format(**{n: "x" for n in names})
    except (ValueError, IndexError, KeyError) as exc:
        check.fail(container, key, f"'{where}': cannot say {line!r}: {exc}")
    return set(names)


@dataclass
class Throttle:
    """Lets a sentence through at most once per ``period`` seconds: a burst of instructions
    while busy gets one "I am busy", not one per instruction."""
    period: float = 1.0
    clock: Callable[[], float] = time.monotonic
    _last: dict = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def recent(self, key: str) -> bool:
        """Whether ``key`` was let through within the last period."""
        with self._lock:
            return self.clock() - self._last.get(key, float("-inf")) < self.period

    def allow(self, key: str) -> bool:
        with self._lock:
            now = self.clock()
            if now - self._last.get(key, float("-inf")) < self.period:
                return False
            self._last[key] = now
            return True


def ending(voice: VoiceLines, outcome: Outcome, error: str) -> str:
    """What the robot says when an instruction ends this way ("" for nothing): a failed skill
    has spoken for itself, a dropped instruction was said when it was dropped."""
    if outcome is Outcome.SUCCEEDED:
        return voice.say("done")
    if outcome is Outcome.CLARIFY:
        reason = (error or "").split("; ")[0].strip().rstrip(".")
        return voice.say("unclear", reason=reason) if reason else voice.say("not_understood")
    if outcome is Outcome.NOT_UNDERSTOOD:
        return voice.say("nlu_down" if (error or "").startswith(NLU_DOWN) else "not_understood")
    if outcome is Outcome.PREEMPTED:
        return voice.say("stopped")
    return ""
