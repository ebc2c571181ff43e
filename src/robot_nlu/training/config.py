"""The training config (config/train/*.yaml) as records, and the checks that refuse a wrong
setting with its file, line and key before any data is generated."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Optional

from robot_nlu.data.generator.dataset import HELDOUT_TEMPLATES
from robot_nlu.data.yamlfile import Checker, load_mapping
from robot_nlu.nlu.encoder_config import CELL_NAMES, EncoderConfig, TransformerConfig
from robot_nlu.nlu.family import MAX_MEMBERS, families, family_named, family_of
from robot_nlu.nlu.rejection import METHODS


@dataclass
class DataConfig:
    """How many instructions each generated split gets, how noisy they are, and which real
    commands join them."""
    train: int = 20000
    dev: int = 2000
    test: int = 3000
    # The share of each action's plain templates never trained on, scored as test_templates
    # (drawn by the seed). 0 learns every template; ``bench draws`` then still measures how a
    # template never seen carries over, on trainings of the same config that hold some out.
    heldout_templates: float = HELDOUT_TEMPLATES
    noise: float = 0.02
    typos: float = 0.0
    # Real commands in HuRIC form: "huric" (data/huric/train.jsonl) or a file. A share of them
    # (``real_dev``) is held out for early stopping and calibrating the other-check, and scored
    # as test_real; the rest is repeated ``real_repeat`` times in training, so that a few hundred
    # real commands count beside thousands of generated ones.
    real: list = field(default_factory=list)
    real_repeat: int = 1
    real_dev: float = 0.15
    # Commands of the official RoboCup@Home generator's types (config/grammars/
    # gpsr_competition.yaml), as many as this share of ``train`` (and of ``dev``) besides them,
    # and a test_competition split; 0 leaves them out (FBM3 has none).
    competition: float = 0.0
    # Real requests to a home voice assistant (SLURP, data/slurp/), mostly out of domain, each
    # line ``slurp_repeat`` times in training (0 leaves them out), but for whole scenarios left
    # out of it: ``slurp_calibrate`` joins dev, where the other-check is calibrated and its
    # band of doubt drawn, ``slurp_test`` is scored only (test_slurp). A rejection that holds on
    # scenarios it never saw is what holds on a request nobody foresaw.
    slurp_repeat: int = 0
    slurp_calibrate: list = field(default_factory=list)
    slurp_test: list = field(default_factory=list)


@dataclass
class EmbeddingsConfig:
    kind: str = "glove"          # onehot, glove, or file (vectors we trained, at ``path``)
    cap: int = 50000
    path: Optional[str] = None


@dataclass
class TrainingConfig:
    epochs: int = 6
    batch_size: int = 64
    lr: float = 0.002
    patience: int = 2
    word_dropout: float = 0.1
    min_count: int = 2
    threads: int = 2
    # Epochs of one network instead of ``epochs`` ("splitter", "detector", "tagger"): each
    # converges at its own pace, and a training budget is spent where it still helps.
    network_epochs: dict = field(default_factory=dict)
    # Networks of the joint family trained alike but from their own seeds, whose outputs the
    # parser averages (families/joint.py): one training's start and batch order move the real
    # sets by points, which an average is meant to even out (docs/evaluation.md measures it).
    members: int = 1


def member_seed(seed: int, member: int) -> int:
    """The seed of the ensemble's member ``member`` (``TrainingConfig.members``; 0: the training's own).
    Trainings of seeds 1000 apart share members' seeds; repeated trainings use seeds 1, 2, 3, ..."""
    return seed + 1000 * member


def _default_models() -> dict[str, EncoderConfig]:
    return {"splitter": EncoderConfig(hidden=96), "detector": EncoderConfig(hidden=128),
            "tagger": EncoderConfig(hidden=128), "encoder": EncoderConfig(hidden=128, layers=2)}


# How a config written before encoder families had names said which one it meant: the
# family whose ``named_by`` accepts these settings (nlu/family.py).
OLDER_FAMILY_SETTINGS = ("architecture", "encoder")


@dataclass
class TrainConfig:
    domain: str = "gpsr"
    arena: str = "default"
    seed: int = 1
    data: DataConfig = field(default_factory=DataConfig)
    embeddings: EmbeddingsConfig = field(default_factory=EmbeddingsConfig)
    approach: int = 1            # 1: one tagger, disallowed slots dropped; 2: one tagger per action
    crf: bool = False
    rejection: str = "auto"      # svm (the paper's), svm_scores, class (explicit other label), or auto
    # The encoder family (robot_nlu/families/): separate, the paper's networks, each with its
    # encoder of ``models``; joint, one recurrent encoder (``models.encoder``) under three heads;
    # minilm, the pretrained transformer (``transformer``) under those heads.
    family: str = "separate"
    models: dict[str, EncoderConfig] = field(default_factory=_default_models)
    transformer: TransformerConfig = field(default_factory=TransformerConfig)
    training: TrainingConfig = field(default_factory=TrainingConfig)

    @classmethod
    def load(cls, path: str | Path, **overrides) -> "TrainConfig":
        data, check = load_mapping(path, "a training config")
        older = [k for k in OLDER_FAMILY_SETTINGS if k in data]
        if older and "family" not in data:
            try:
                named = family_of({k: data[k] for k in older}).name
            except ValueError:
                check.fail(data, older[0], f"{', '.join(f'{k}: {data[k]}' for k in older)} names no encoder "
                           f"family; set family: one of {', '.join(families())}")
            data = {**{k: v for k, v in data.items() if k not in older}, "family": named}
        cfg = cls.from_dict(_merged(check, data, SETTINGS, asdict(cls())))
        problem = family_named(cfg.family).check(cfg)
        if problem:
            check.fail(data, "family", f"family {cfg.family}: {problem}")
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        return cfg

    @classmethod
    def from_dict(cls, d: dict) -> "TrainConfig":
        """The inverse of ``asdict``: a config from its plain-dict form (config.json's train_config)."""
        if "family" not in d:  # stored before families had names
            d = {**{k: v for k, v in d.items() if k not in OLDER_FAMILY_SETTINGS}, "family": family_of(d).name}
        return cls(**{**d, "data": DataConfig(**d["data"]), "embeddings": EmbeddingsConfig(**d["embeddings"]),
                      # a config stored before the joint architecture has no "encoder": the default's
                      "models": {**_default_models(),
                                 **{name: EncoderConfig.from_dict(m) for name, m in d["models"].items()}},
                      "transformer": TransformerConfig.from_dict(d.get("transformer")),
                      "training": TrainingConfig(**d["training"])})


# What each setting may be: (type, test, what the message says it must be).
def _whole(low: int):
    return (int, lambda v: v >= low, f"a whole number, at least {low}")


def _one_of(*values):
    return (type(values[0]), lambda v: v in values, "one of " + ", ".join(map(str, values)))


_SHARE = (float, lambda v: 0 <= v < 1, "a number from 0 up to (not including) 1")
_TEXT = (str, lambda v: bool(v.strip()), "a non-empty string")
_SCENARIOS = (list, lambda v: all(isinstance(x, str) and x.strip() for x in v), "a list of SLURP scenarios")
_FLAG = (bool, lambda v: True, "true or false")
_ENCODER = {"cell": _one_of(*CELL_NAMES), "layers": _whole(1), "hidden": _whole(1), "bidirectional": _FLAG,
            "word_dim": _whole(0), "char_dim": _whole(0), "char_filters": _whole(1), "dropout": _SHARE}
SETTINGS = {
    "domain": _TEXT, "arena": _TEXT, "seed": _whole(0), "approach": _one_of(1, 2), "crf": _FLAG,
    "rejection": _one_of(*METHODS, "auto"),
    "family": (str, lambda v: v in families(), "an encoder family of robot_nlu/families/"),
    "transformer": {"lr": (float, lambda v: v > 0, "a number above 0"), "dropout": _SHARE, "per_channel": _FLAG},
    "data": {"train": _whole(1), "dev": _whole(1), "test": _whole(1), "heldout_templates": _SHARE,
             "noise": (float, lambda v: 0 <= v <= 1, "a number from 0 to 1"),
             "typos": (float, lambda v: 0 <= v <= 1, "a number from 0 to 1"),
             "real": (list, lambda v: all(isinstance(x, str) and x.strip() for x in v),
                      "a list of real-data files (or \"huric\")"),
             "real_repeat": _whole(1), "real_dev": _SHARE,
             "competition": (float, lambda v: 0 <= v <= 1, "a share from 0 to 1"),
             "slurp_repeat": _whole(0), "slurp_calibrate": _SCENARIOS, "slurp_test": _SCENARIOS},
    "embeddings": {"kind": _one_of("onehot", "glove", "file"), "cap": _whole(0), "path": _TEXT},
    "models": {name: _ENCODER for name in ("splitter", "detector", "tagger", "encoder")},
    "training": {"epochs": _whole(1), "batch_size": _whole(1), "lr": (float, lambda v: v > 0, "a number above 0"),
                 "patience": _whole(1), "word_dropout": _SHARE, "min_count": _whole(1), "threads": _whole(1),
                 "members": (int, lambda v: 1 <= v <= MAX_MEMBERS, f"a whole number from 1 to {MAX_MEMBERS}"),
                 "network_epochs": {name: _whole(1) for name in ("splitter", "detector", "tagger", "joint")}},
}


def _merged(check: Checker, mapping: dict, rules: dict, default: dict, where: str = "") -> dict:
    """``default`` updated with a config mapping, each value checked against its rule."""
    out = dict(default)
    for key, value in mapping.items():
        name = f"{where}.{key}" if where else str(key)
        rule = rules.get(key)
        if rule is None:
            check.fail(mapping, key, f"unknown training setting '{name}' (known: {', '.join(rules)})")
        if isinstance(rule, dict):
            if not isinstance(value, dict):
                check.fail(mapping, key, f"'{name}' must be a mapping")
            out[key] = _merged(check, value, rule, out.get(key) or {}, name)
        else:
            out[key] = _checked(check, mapping, key, rule, name)
    return out


def _checked(check: Checker, mapping: dict, key, rule: tuple, name: str):
    kind, test, must_be = rule
    value = mapping[key]
    if kind is float and isinstance(value, str):  # YAML 1.1 reads 1e-3 (no dot) as a string
        try:
            value = float(value)
        except ValueError:
            pass
    if kind is bool:
        fits = isinstance(value, bool)
    else:
        fits = not isinstance(value, bool) and isinstance(value, (int, float) if kind is float else kind)
    if not fits or not test(value):
        check.fail(mapping, key, f"'{name}' must be {must_be}, got {value!r}")
    return float(value) if kind is float else value
