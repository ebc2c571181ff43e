"""The settings of one recurrent encoder, apart from the framework that trains it, so that
configs are read and parsers built without importing torch."""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Optional

CELL_NAMES = ("rnn", "lstm", "gru")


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
        d = dict(d or {})
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"unknown encoder settings: {', '.join(sorted(unknown))}")
        cfg = cls(**d)
        if cfg.cell not in CELL_NAMES:
            raise ValueError(f"unknown cell {cfg.cell!r} (known: {', '.join(CELL_NAMES)})")
        return cfg

    def to_dict(self) -> dict:
        return asdict(self)
