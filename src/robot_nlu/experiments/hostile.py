"""``bench hostile``: hostile lines (evaluation.hostile) through the parse command, each run in
a process of its own as a user runs it, and its output checked line by line."""
from __future__ import annotations

import os
import subprocess
import tempfile
import time
from pathlib import Path

from robot_nlu.evaluation.hostile import check_parse_output, hostile_lines
from robot_nlu.evaluation.timing import summary
from robot_nlu.experiments.runs import robot_nlu_command

# A strict stdio encoding (as under a strict locale), and the C.UTF-8 locale.
STRICT_ENV = {"LC_ALL": "C", "LANG": "C", "PYTHONCOERCECLOCALE": "0", "PYTHONUTF8": "0",
              "PYTHONIOENCODING": "ascii:strict"}
UTF8_ENV = {"LC_ALL": "C.UTF-8", "LANG": "C.UTF-8"}


def _parse_process(model: str, extra: list[str], env: dict, stdin, stderr):
    return subprocess.Popen(robot_nlu_command("parse", "--model", model, *extra),
                            stdin=stdin, stdout=subprocess.PIPE, stderr=stderr,
                            env={**os.environ, **env})


def _parse_run_summary(lines, out: bytes, rc: int, stderr_file, ms: list[float], seconds: float, env) -> dict:
    stderr_file.seek(0)
    err = stderr_file.read().decode("utf-8", errors="replace")
    return {"env": " ".join(f"{k}={v}" for k, v in env.items()), "exit_code": rc,
            "tracebacks": err.count("Traceback"), "stderr_tail": err[-300:], "seconds": round(seconds, 2),
            **check_parse_output(lines, out),
            "per_line_ms": summary(ms) if ms else None}


def bench_hostile(model: str, count: int = 10000, seed: int = 0) -> dict:
    """Hostile lines through ``parse --input FILE`` (strict stdio encoding) and through stdin
    (C.UTF-8), each in a subprocess as a user runs it. Per-line time: from --input, the gaps
    between output lines; through stdin, a line written and its answer read, one at a time."""
    lines, made = hostile_lines(count, seed)
    out = {"model": model, "lines": count, "seed": seed, "kinds": made,
           "input_bytes": sum(len(line) + 1 for line in lines)}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "hostile.txt"
        path.write_bytes(b"".join(line + b"\n" for line in lines))
        with tempfile.TemporaryFile() as err:
            t0 = time.perf_counter()
            rows, stamps = [], []
            with _parse_process(model, ["--input", str(path)], STRICT_ENV, subprocess.DEVNULL, err) as proc:
                for row in proc.stdout:
                    rows.append(row)
                    stamps.append(time.perf_counter())
            rc = proc.returncode
            gaps = [(b - a) * 1000 for a, b in zip(stamps, stamps[1:])]
            out["input_file"] = _parse_run_summary(lines, b"".join(rows), rc, err, gaps,
                                                   time.perf_counter() - t0, STRICT_ENV)
        with tempfile.TemporaryFile() as err:
            t0 = time.perf_counter()
            rows, ms = [], []
            with _parse_process(model, [], UTF8_ENV, subprocess.PIPE, err) as proc:
                for line in lines:
                    s = time.perf_counter()
                    proc.stdin.write(line + b"\n")
                    proc.stdin.flush()
                    row = proc.stdout.readline()
                    if not row:  # the process ended early: what is missing counts against it
                        break
                    ms.append((time.perf_counter() - s) * 1000)
                    rows.append(row)
                proc.stdin.close()
                rows.append(proc.stdout.read())
            rc = proc.returncode
            out["stdin"] = _parse_run_summary(lines, b"".join(rows), rc, err, ms[1:],
                                              time.perf_counter() - t0, UTF8_ENV)
    return out
