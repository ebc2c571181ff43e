"""Shared fixtures: a tiny GPSR bundle trained once per test session (seconds, not minutes)."""
import pytest
import torch

import robot_nlu
from robot_nlu.paths import config_dir
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.train import train


def _trained(tmp_path_factory, config: str):
    """A bundle trained from config/train/CONFIG.yaml on one thread, its metrics and its parser."""
    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp(config.replace("-", "_")) / "gpsr"
    cfg = TrainConfig.load(config_dir() / "train" / f"{config}.yaml", domain="gpsr")
    cfg.training.threads = 1
    metrics = train(cfg, out, progress=False, command="test")
    return out, metrics, robot_nlu.open(out)


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    return _trained(tmp_path_factory, "tiny")


@pytest.fixture(scope="session")
def tiny_joint(tmp_path_factory):
    """The same, in the joint architecture (one encoder, three heads)."""
    return _trained(tmp_path_factory, "tiny-joint")


@pytest.fixture(scope="session")
def tiny_minilm(tmp_path_factory):
    """The MiniLM family: the pretrained transformer under the joint heads, a few hundred instructions."""
    pytest.importorskip("transformers")
    pytest.importorskip("onnxruntime")
    return _trained(tmp_path_factory, "tiny-minilm")
