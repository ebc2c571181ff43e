"""What the benchmarks share: robot_nlu's command line in a process of its own, other bundles
benched beside the first, and the result printed and written as JSON."""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path


def robot_nlu_command(*args: str) -> list[str]:
    """``python -m robot_nlu ARGS`` on this interpreter, as a user runs it."""
    return [sys.executable, "-m", "robot_nlu", *args]


def beside(what: str, models: list[str], repeats: int, extra: tuple = ()) -> dict:
    """``bench WHAT`` of other bundles (``extra``: the options they share with the first), each
    in a process of its own, so that one model's memory is not counted in another's; their
    JSON results by model."""
    from robot_nlu.paths import model_folder
    out = {}
    for model in map(model_folder, models):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "result.json"
            run = subprocess.run(robot_nlu_command("bench", what, "--model", model, "--repeats", str(repeats),
                                                   "--json", str(path), *extra),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if run.returncode != 0:
                raise ValueError(f"bench {what} --model {model} failed: {run.stderr.strip().splitlines()[-1:]}")
            out[model] = json.loads(path.read_text())
    return out


def print_json(result: dict, out: str | None = None) -> None:
    text = json.dumps(result, indent=2)
    print(text)
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(text + "\n")
