"""The official RoboCup@Home GPSR command types (2023 onwards), sampled with our annotation.

``config/grammars/gpsr_competition.yaml`` holds each command type as its parts: phrases of one
action (our templates), the words between them, and follow-ups drawn from a group, as the
official generator chains them ("go to the kitchen then find a cup and take it and bring it to
me"). A sampled command keeps where each word of the generator's vocabulary stands, so a
parse can be checked for losing any of it.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path
from typing import Union

from robot_nlu.data.arena import Arena
from robot_nlu.data.domain import Domain
from robot_nlu.data.generator.grammar import Grammar, Template, make_template, open_grammar
from robot_nlu.data.generator.sampler import Sampler, SamplerConfig
from robot_nlu.data.records import Instruction
from robot_nlu.paths import config_dir

# An arena too small for a command's distinct places still gets a command, after this many tries.
MAX_TRIES = 50
# Official commands are written: no noise, no fillers, articles that agree.
COMPETITION_SAMPLING = SamplerConfig(agree_articles=True)


@dataclass(frozen=True)
class FollowUp:
    group: str


Part = Union[Template, str, FollowUp]   # a phrase, the words between phrases, a follow-up


@dataclass(frozen=True)
class CompetitionGrammar:
    grammar: Grammar                          # its lexicon, for the sampler
    mentions: frozenset                       # the lists whose words must land in a slot
    categories: dict[str, dict[str, float]]   # "people" -> command type -> weight
    commands: dict[str, tuple[Part, ...]]
    follow_ups: dict[str, tuple[Part, ...]]
    groups: dict[str, tuple[str, ...]]
    distinct: frozenset = frozenset()         # lists none of whose words are said twice in a command


@dataclass(frozen=True)
class CompetitionCommand:
    """One sampled official command: its type, its annotation, and its vocabulary's words as
    (first token, end token, list name)."""
    type: str
    instruction: Instruction
    mentions: tuple[tuple[int, int, str], ...]


def default_path(domain: Domain) -> Path:
    return config_dir() / "grammars" / f"{domain.name}_competition.yaml"


def load_competition(domain: Domain, path: str | Path | None = None) -> CompetitionGrammar:
    path = Path(path) if path else default_path(domain)
    data, check, lexicon, known = open_grammar(domain, path, "competition grammar")
    mentions = check.strings(data, "mentions")
    for name in mentions:
        if name not in known:
            check.fail(data, "mentions", f"mention list ${name} is neither in the lexicon nor an arena list")

    distinct = check.strings(data, "distinct", required=False)
    for name in distinct:
        if name not in mentions:
            check.fail(data, "distinct", f"distinct list ${name} is not one of the mention lists")
    group_table = check.mapping(data, "follow_up_groups")

    def parts(section: str) -> dict[str, tuple[Part, ...]]:
        table = check.mapping(data, section)
        out = {}
        for name, items in table.items():
            if not isinstance(items, list) or not items:
                check.fail(table, name, f"'{name}' needs a list of parts")
            seq: list[Part] = []
            for i, item in enumerate(items):
                if isinstance(item, str):
                    seq.append(item)
                elif isinstance(item, dict) and len(item) == 1:
                    (key, value), = item.items()
                    if key == "follow_up":
                        if value not in group_table:
                            check.fail(items, i, f"'{name}' follows up with unknown group '{value}' "
                                                 f"(groups: {', '.join(group_table)})")
                        seq.append(FollowUp(str(value)))
                    elif key in domain.actions and key != domain.other_action:
                        seq.append(make_template(check, domain, known, items, i, value, key, f"{name}/{len(seq)}"))
                    else:
                        check.fail(items, i, f"'{key}' is neither an action of {domain.name} nor 'follow_up'")
                else:
                    check.fail(items, i, "a part is the words between phrases, {ACTION: template} or {follow_up: GROUP}")
            out[str(name)] = tuple(seq)
        return out

    commands, follow_ups = parts("commands"), parts("follow_ups")
    groups = {g: tuple(check.strings(group_table, g)) for g in group_table}
    for g, members in groups.items():
        for m in members:
            if m not in follow_ups:
                check.fail(group_table, g, f"follow-up group '{g}' names '{m}', which is not under follow_ups")
    cat_table = check.mapping(data, "categories")
    categories = {}
    for cat, weights in cat_table.items():
        if not isinstance(weights, dict) or not weights:
            check.fail(cat_table, cat, f"category '{cat}' needs command types with weights")
        for t, w in weights.items():
            if t not in commands or isinstance(w, bool) or not isinstance(w, (int, float)) or w <= 0:
                check.fail(weights, t, f"'{t}: {w}' is not a command type under commands with a positive weight")
        categories[str(cat)] = {str(t): float(w) for t, w in weights.items()}
    grammar = Grammar(domain=domain, lexicon=lexicon, commands={}, other=(), connectives=("",),
                      prefixes=("",), fillers=("",))
    return CompetitionGrammar(grammar, frozenset(mentions), categories, commands, follow_ups, groups,
                              frozenset(distinct))


class CompetitionSampler:
    """Official commands over an arena; the same seed gives the same commands."""

    def __init__(self, competition: CompetitionGrammar, arena: Arena, seed: int = 0,
                 config: SamplerConfig = COMPETITION_SAMPLING):
        self.competition = competition
        self.rng = random.Random(seed)
        self.sampler = Sampler(competition.grammar, arena, seed=self.rng.randrange(2 ** 31),
                               config=config, tracked=competition.mentions)

    def _flat(self, seq: tuple[Part, ...], depth: int = 0) -> list:
        if depth > 8:
            raise ValueError("follow-ups nest more than 8 deep: a group leads back to itself")
        out = []
        for p in seq:
            if isinstance(p, FollowUp):
                name = self.rng.choice(self.competition.groups[p.group])
                out += self._flat(self.competition.follow_ups[name], depth + 1)
            else:
                out.append(p)
        return out

    def command(self, ident: str = "", command_type: str = "") -> CompetitionCommand:
        if not command_type:
            table = self.competition.categories[self.rng.choice(sorted(self.competition.categories))]
            names = sorted(table)
            command_type = self.rng.choices(names, weights=[table[n] for n in names])[0]
        for _ in range(MAX_TRIES):
            parts = self._flat(self.competition.commands[command_type])
            instruction, mentions = self.sampler.compose(parts, ident)
            said = [" ".join(instruction.tokens[a:b]) for a, b, name in mentions if name in self.competition.distinct]
            if len(said) == len(set(said)):
                break
        return CompetitionCommand(command_type, instruction, tuple(mentions))
