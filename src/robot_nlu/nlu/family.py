"""Encoder families: the kinds of network a bundle may hold, each one module of
``robot_nlu.families`` that says how its networks are built from a bundle, saved into one,
trained and exported for parsing. Nothing outside a family's module tests its name: the
loader, the trainer and the model card ask the family for what differs.

Adding a family is one new module in ``robot_nlu/families/`` defining ``FAMILY`` (an
instance of a ``Family`` subclass), and its training configs (``family: NAME``). The modules
are found by listing that package: the names a bundle or a config may give are exactly the
modules shipped there, so no file can make the loader import anything else.
"""
from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

PACKAGE = "robot_nlu.families"
# The most networks one bundle may average (``training.members``): every one of them reads
# every request, so the parse time grows with their number.
MAX_MEMBERS = 9


def member_key(member: int) -> str:
    """The name of an averaged network, in a bundle's weights and in training: ``joint``,
    then ``joint.1``, ``joint.2``, ... (one network is named as before ensembles were)."""
    return f"joint.{member}" if member else "joint"


def member_keys(count: int) -> list[str]:
    return [member_key(k) for k in range(count)]


@dataclass
class BuildParts:
    """What a family builds its networks from: the bundle's checked contents and the parts
    every family shares (the domain, the featurizer, the pretrained rows, the weights)."""
    folder: Path
    contents: dict          # file name -> the checked bytes the manifest lists
    config: dict            # config.json
    vocab: dict             # vocab.json
    domain: object
    featurizer: object
    pretrained: object
    weights: dict           # network name -> parameter name -> array
    backend: str
    threads: int
    encoder: Callable       # (config name, state) -> a checked recurrent InferenceEncoder
    network: Callable       # (weights key) -> that network's arrays, or BundleError


class Family:
    """One encoder family. Subclasses set ``name``, ``summary`` and ``files`` and implement
    the methods; a family that shares another's heads subclasses it (minilm: joint's)."""
    name = ""
    summary = ""            # what the model card says the family is
    files: dict = {}        # bundle files it writes beyond those every bundle has -> the most bytes of each

    def named_by(self, settings: dict) -> bool:
        """Whether a config that gives no ``family`` (a bundle's config.json or a training
        config written before families had names) means this one."""
        return False

    members = False         # whether it trains and parses with several networks averaged

    def check(self, cfg) -> Optional[str]:
        """What is wrong with a training config for this family, or None."""
        problem = self.members_problem(cfg.training.members)
        return f"training.members {problem}" if problem else None

    def members_problem(self, count) -> Optional[str]:
        """What is wrong with ``count`` networks averaged in one bundle of this family (a
        training config's or a bundle's), or None."""
        if not isinstance(count, int) or isinstance(count, bool) or not 1 <= count <= MAX_MEMBERS:
            return f"{count!r:.20} is not a whole number from 1 to {MAX_MEMBERS}"
        if count > 1 and not self.members:
            return f"{count}: this family trains one set of networks"
        return None

    def build(self, parts: BuildParts):
        """The parser's networks (``nlu.networks``) from a bundle."""
        raise NotImplementedError

    def save(self, networks, out: Path) -> tuple[dict, dict, list]:
        """(the arrays of each network, config.json's fields of this family, the files it
        wrote into ``out`` itself)."""
        raise NotImplementedError

    def trainer_encoder(self, trainer, name: str, override: Optional[dict] = None):
        """The torch encoder of the network ``name`` for training; the config's recurrent one
        unless the family has its own."""
        return trainer.recurrent_encoder(name, override)

    def train(self, trainer, cfg):
        """(networks, rejector, learning curves, raw action scores of the test phrases)."""
        raise NotImplementedError


def families() -> dict[str, Family]:
    """Every family shipped in ``robot_nlu.families``, by name."""
    package = importlib.import_module(PACKAGE)
    out = {}
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
        family = getattr(importlib.import_module(f"{PACKAGE}.{info.name}"), "FAMILY", None)
        if isinstance(family, Family):
            out[family.name] = family
    return out


def family_named(name: str) -> Family:
    known = families()
    if name not in known:
        raise ValueError(f"unknown encoder family {str(name)[:100]!r} (this robot_nlu has {', '.join(known)})")
    return known[name]


def family_of(settings: dict) -> Family:
    """The family a bundle's config.json (or a stored training config) names: its ``family``,
    else the one whose older settings it has."""
    if "family" in settings:
        return family_named(settings["family"])
    for family in families().values():
        if family.named_by(settings):
            return family
    raise ValueError("the config names no encoder family this robot_nlu has")
