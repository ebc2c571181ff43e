"""Parsing sends nothing anywhere and writes nothing but its output: every connect() of a
15-second parse is traced (strace), and none may leave the machine (only AF_UNIX, local
sockets, is allowed); its home folder stays empty."""
import os
import re
import shutil
import subprocess
import sys
import time

import pytest

from robot_nlu.paths import models_dir

pytestmark = pytest.mark.skipif(shutil.which("strace") is None, reason="needs strace (Debian's strace package)")


def _traced_parse(tmp_path, model: str, seconds: float):
    """strace's connect/sendto lines and the files written under HOME by `parse` fed one
    instruction every 0.1 s for ``seconds`` (ONNX Runtime's telemetry started after ~9 s)."""
    home = tmp_path / "home"
    home.mkdir()
    log = tmp_path / "strace.txt"
    env = {k: v for k, v in os.environ.items() if k != "ORT_DISABLE_TELEMETRY"}  # our code must set it
    env["HOME"] = str(home)
    proc = subprocess.Popen(["strace", "-f", "-qq", "-e", "trace=connect,sendto,sendmsg", "-o", str(log),
                             sys.executable, "-m", "robot_nlu", "parse", "--model", model],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            cwd=tmp_path)
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        proc.stdin.write(b"go to the kitchen, find a coke and bring it to mary\n")
        proc.stdin.flush()
        time.sleep(0.1)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err.decode(errors="replace")[-2000:]
    assert out.count(b"\n") > 50
    written = sorted(str(p.relative_to(home)) for p in home.rglob("*"))
    return log.read_text(), written


@pytest.mark.parametrize("family", ["joint", "minilm"])
def test_a_parse_opens_no_network_socket_and_writes_nothing_under_home(family, tmp_path, request):
    # the shipped default, and a bundle of the transformer family (its tokenizer and ONNX Runtime)
    folder = models_dir() / "gpsr" if family == "joint" else request.getfixturevalue("tiny_minilm")[0]
    trace, written = _traced_parse(tmp_path, str(folder), 15)
    calls = [line for line in trace.splitlines() if re.search(r"\b(connect|sendto|sendmsg)\(", line)]
    families = re.findall(r"sa_family=(AF_\w+)", "\n".join(calls))
    assert set(families) <= {"AF_UNIX"}, "\n".join(c for c in calls if "AF_UNIX" not in c)[:2000]
    assert written == []
