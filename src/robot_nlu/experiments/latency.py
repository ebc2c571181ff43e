"""``bench latency``: in-process parse latency of a bundle, what the parse imported, the
process's memory, the parse command's throughput, and the model card's section on speed."""
from __future__ import annotations

import json
import resource
import sys
import time
from pathlib import Path

from robot_nlu.evaluation.timing import INSTRUCTIONS, summary
from robot_nlu.experiments.parse_input import bench_parse_input

# What a parse should not need: seen in sys.modules after parsing, it is reported.
HEAVY_MODULES = ("torch", "transformers", "sklearn", "scipy", "seqeval", "spacy", "gensim", "matplotlib", "robot_nlu.training")


def rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _latencies(parse, repeats: int) -> dict:
    out = {}
    for n, texts in INSTRUCTIONS.items():
        for t in texts:
            parse(t)  # warm-up
        ms = []
        for i in range(repeats):
            t = texts[i % len(texts)]
            s = time.perf_counter()
            parse(t)
            ms.append((time.perf_counter() - s) * 1000)
        out[f"{n}_commands"] = summary(ms)
    return out


def _card_training_seconds(model: str):
    """The default model's training time, as its metrics card recorded it."""
    try:
        return json.loads((Path(model) / "metrics.json").read_text()).get("train_seconds")
    except (OSError, ValueError):
        return None


def bundle_mb(model: str) -> float:
    """The size of a bundle's files on disk."""
    return round(sum(f.stat().st_size for f in Path(model).iterdir() if f.is_file()) / 2**20, 1)


def latency_card(result: dict) -> str:
    """``bench latency``'s numbers as the model card's section "Speed and size"."""
    rows = [f"| {n} | {result[f'{n}_commands']['p50_ms']} | {result[f'{n}_commands']['p99_ms']} |" for n in INSTRUCTIONS]
    return "\n".join([
        f"Measured on the bundle as shipped, {time.strftime('%Y-%m-%d')}, by `python -m robot_nlu bench latency "
        f"--model {result['model']} --card` on {result['threads']} thread(s) ({result['backend']}).", "",
        "| commands in the instruction | parse p50 ms | p99 ms |", "|---|---|---|", *rows, "",
        f"Load {result['load_seconds']} s; the parsing process's peak resident memory {result['rss_mb']} MB; "
        f"bundle {result['bundle_mb']} MB on disk; training {result['training_seconds']} s (above)."])


def bench_latency(model: str, repeats: int = 200, threads: int = 1, peers: bool = False,
                  backend: str = "auto", cli_lines: int = 2000) -> dict:
    """In-process parse latency on ``backend`` (``inference.BACKENDS``), with the modules the
    parse imported and the process's RSS; with ``peers``, the spaCy and CRF peers (trained
    here on generated data) are timed in the same run and reported as ratios to ours."""
    import robot_nlu
    t0 = time.perf_counter()
    parser = robot_nlu.open(model, backend=backend, threads=threads)
    load_s = time.perf_counter() - t0
    out = {"model": model, "threads": threads, "backend": parser.backend,
           "load_seconds": round(load_s, 3), "training_seconds": _card_training_seconds(model),
           "bundle_mb": bundle_mb(model)}
    out.update(_latencies(parser.parse, repeats))
    out["rss_mb"] = round(rss_mb(), 1)
    out["heavy_imports"] = sorted(m for m in HEAVY_MODULES if m in sys.modules)
    if cli_lines:
        out["parse_input"] = bench_parse_input(model, cli_lines)
    if peers:
        from robot_nlu.experiments.peers import CrfPeer, SpacyPeer
        from robot_nlu.nlu.runtime import tune_for_parsing
        from robot_nlu.training.config import DataConfig, EmbeddingsConfig, TrainConfig
        from robot_nlu.training.trainer import Trainer
        tune_for_parsing(threads)  # the peers' torch, once the trainer loaded it
        cfg = TrainConfig(domain=parser.domain.name, data=DataConfig(train=2000, dev=100, test=100),
                          embeddings=EmbeddingsConfig(kind="onehot", cap=0))
        tr = Trainer(cfg, progress=False)
        for peer in (CrfPeer(parser).fit(tr.phrases["train"], tr.slot_tags),
                     SpacyPeer(parser).fit(tr.phrases["train"], tr.slot_tags, epochs=4)):
            lat = _latencies(peer.parse, repeats)
            out[f"peer {peer.name}"] = {k: {**v, "ratio_to_ours_p50": round(v["p50_ms"] / out[k]["p50_ms"], 2),
                                            "ratio_to_ours_mean": round(v["mean_ms"] / out[k]["mean_ms"], 2)}
                                        for k, v in lat.items()}
    return out
