"""The settings of an encoder (recurrent, or the pretrained transformer), apart from the
framework that trains it, so that configs are read and parsers built without importing torch."""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Optional

CELL_NAMES = ("rnn", "lstm", "gru")


def _settings(record: type, d: Optional[dict], what: str) -> dict:
    """``d`` as keyword arguments of the dataclass ``record``; a key it lacks is a ValueError."""
    d = dict(d or {})
    unknown = set(d) - set(record.__dataclass_fields__)
    if unknown:
        raise ValueError(f"unknown {what} settings: {', '.join(sorted(unknown))}")
    return d


@dataclass
class EncoderConfig:
    cell: str = "lstm"
    layers: int = 1
    hidden: int = 256
    bidirectional: bool = True
    word_dim: int = 64        # learned word vectors (the paper's one-hot input); 0 = none
    char_dim: int = 16        # character CNN, for words never seen; 0 = none
    char_filters: int = 48
    dropout: float = 0.2

    @classmethod
    def from_dict(cls, d: Optional[dict]) -> "EncoderConfig":
        cfg = cls(**_settings(cls, d, "encoder"))
        if cfg.cell not in CELL_NAMES:
            raise ValueError(f"unknown cell {cfg.cell!r} (known: {', '.join(CELL_NAMES)})")
        return cfg

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class TransformerConfig:
    """How the pretrained transformer is fine-tuned and shipped."""
    lr: float = 5e-5            # its own learning rate: the heads learn at ``training.lr``
    dropout: float = 0.1        # on the word states the heads read
    per_channel: bool = True    # int8 weights scaled per output channel (closer to float32)

    @classmethod
    def from_dict(cls, d: Optional[dict]) -> "TransformerConfig":
        return cls(**_settings(cls, d, "transformer"))

    def to_dict(self) -> dict:
        return asdict(self)
