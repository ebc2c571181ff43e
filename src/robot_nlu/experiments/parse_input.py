"""The parse command's throughput: ``python -m robot_nlu parse --input FILE`` as a user runs
it, per line with the start-up subtracted (part of ``bench latency``)."""
from __future__ import annotations

import subprocess
import tempfile
import time
from pathlib import Path

from robot_nlu.evaluation.timing import INSTRUCTIONS
from robot_nlu.experiments.runs import robot_nlu_command


def bench_parse_input(model: str, lines: int = 2000) -> dict:
    """``python -m robot_nlu parse --input FILE`` (as a user runs it, grounding in the model's
    arena included) over ``lines`` three-command lines and over one: the cost per line with
    the start-up subtracted."""
    texts = INSTRUCTIONS[3]
    with tempfile.TemporaryDirectory() as tmp:
        seconds = {}
        for n in (1, lines):
            path = Path(tmp) / f"{n}.txt"
            path.write_text("".join(texts[i % len(texts)] + "\n" for i in range(n)), encoding="utf-8")
            t0 = time.perf_counter()
            subprocess.run(robot_nlu_command("parse", "--model", model, "--input", str(path)),
                           check=True, stdout=subprocess.DEVNULL)
            seconds[n] = time.perf_counter() - t0
    return {"lines": lines, "startup_seconds": round(seconds[1], 3), "total_seconds": round(seconds[lines], 3),
            "per_line_ms": round((seconds[lines] - seconds[1]) * 1000 / (lines - 1), 3)}
