"""Service benchmarks: round trips, concurrent clients and nlu_server's memory, on a private master."""
from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

from ..bench import INSTRUCTIONS, _summary
from ..paths import package_root
from .master import private_master


def _rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


def bench_ros(model: str, repeats: int = 300) -> dict:
    import rospy

    from robot_nlu.srv import Parse
    texts = INSTRUCTIONS[3]
    with private_master() as env:
        os.environ.update(env)
        t0 = time.perf_counter()
        server = subprocess.Popen([sys.executable, str(package_root() / "scripts" / "nlu_server"),
                                   f"_model:={model}"], env=env)
        try:
            rospy.init_node("robot_nlu_bench", anonymous=True, disable_signals=True)
            rospy.wait_for_service("/robot_nlu/parse", timeout=120)
            out = {"model": model, "server_start_seconds": round(time.perf_counter() - t0, 2)}
            persistent = rospy.ServiceProxy("/robot_nlu/parse", Parse, persistent=True)
            for t in texts:
                persistent(text=t, domain="")
            for name, make in (("persistent", lambda: persistent),
                               ("non_persistent", lambda: rospy.ServiceProxy("/robot_nlu/parse", Parse))):
                ms = []
                for i in range(repeats):
                    proxy = make()
                    s = time.perf_counter()
                    proxy(text=texts[i % len(texts)], domain="")
                    ms.append((time.perf_counter() - s) * 1000)
                out[f"round_trip_3_commands_{name}"] = _summary(ms)
            for clients in (1, 4, 16):
                errors, done = [], [0]
                lock = threading.Lock()

                def work():
                    proxy = rospy.ServiceProxy("/robot_nlu/parse", Parse, persistent=True)
                    for i in range(max(20, repeats // clients)):
                        try:
                            t = texts[i % len(texts)]
                            r = proxy(text=t, domain="")
                            if not r.ok or " ".join(c.phrase for c in r.commands) == "":
                                errors.append(t)
                        except Exception as exc:  # noqa: BLE001 - counted, not fatal
                            errors.append(repr(exc))
                        with lock:
                            done[0] += 1
                threads = [threading.Thread(target=work) for _ in range(clients)]
                s = time.perf_counter()
                for th in threads:
                    th.start()
                for th in threads:
                    th.join()
                secs = time.perf_counter() - s
                out[f"throughput_{clients}_clients"] = {"requests": done[0], "per_second": round(done[0] / secs, 1),
                                                        "errors": len(errors)}
            out["nlu_server_rss_mb"] = round(_rss_mb(server.pid), 1)
            rospy.signal_shutdown("bench done")
            return out
        finally:
            server.terminate()
            server.wait(10)


def bench_soak(model: str, count: int = 100000, clients: int = 2) -> dict:
    """``count`` parses over the service from ``clients`` persistent clients as fast as they
    go: errors (must be 0), latency per tenth of the run (drift) and nlu_server memory."""
    import rospy

    from robot_nlu.srv import Parse
    texts = [t for n in (1, 2, 3, 4) for t in INSTRUCTIONS[n]]
    with private_master() as env:
        os.environ.update(env)
        server = subprocess.Popen([sys.executable, str(package_root() / "scripts" / "nlu_server"),
                                   f"_model:={model}"], env=env)
        try:
            rospy.init_node("robot_nlu_soak", anonymous=True, disable_signals=True)
            rospy.wait_for_service("/robot_nlu/parse", timeout=120)
            rss_start = _rss_mb(server.pid)
            per_client = count // clients
            lat = [[] for _ in range(clients)]
            errors = []

            def work(k):
                proxy = rospy.ServiceProxy("/robot_nlu/parse", Parse, persistent=True)
                for i in range(per_client):
                    s = time.perf_counter()
                    try:
                        r = proxy(text=texts[(i + k) % len(texts)], domain="")
                        if not r.ok or not r.commands:
                            errors.append(i)
                    except Exception as exc:  # noqa: BLE001 - counted
                        errors.append(repr(exc))
                    lat[k].append((time.perf_counter() - s) * 1000)
            t0 = time.perf_counter()
            threads = [threading.Thread(target=work, args=(k,)) for k in range(clients)]
            for th in threads:
                th.start()
            for th in threads:
                th.join()
            seconds = time.perf_counter() - t0
            merged = [x for series in zip(*lat) for x in series]
            tenth = max(1, len(merged) // 10)
            drift = [_summary(merged[i:i + tenth])["p50_ms"] for i in range(0, len(merged), tenth)][:10]
            out = {"model": model, "parses": len(merged), "clients": clients, "seconds": round(seconds, 1),
                   "per_second": round(len(merged) / seconds, 1), "errors": len(errors),
                   "latency": _summary(merged), "p50_ms_per_tenth": drift,
                   "server_rss_mb_start": round(rss_start, 1), "server_rss_mb_end": round(_rss_mb(server.pid), 1)}
            rospy.signal_shutdown("soak done")
            return out
        finally:
            server.terminate()
            server.wait(10)
