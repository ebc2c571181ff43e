"""How torch should run on a robot's CPU when parsing one instruction at a time."""
from __future__ import annotations


def tune_for_parsing(threads: int = 1) -> None:
    """One thread (the robot's other nodes keep their cores), and torch's native CPU kernels
    instead of oneDNN's: for the few short phrases of one instruction the oneDNN convolution
    and RNN set-up cost more than the arithmetic (measured with `bench latency`)."""
    import torch
    torch.set_num_threads(max(1, int(threads)))
    torch.backends.mkldnn.enabled = False
