"""Service benchmarks: round trips, concurrent clients, hostile requests and nlu_server's
memory, each on a private master."""
from __future__ import annotations

import contextlib
import itertools
import random
import threading
import time
from typing import Callable

from robot_nlu.evaluation.hostile import hostile_lines
from robot_nlu.evaluation.timing import INSTRUCTIONS
from robot_nlu.evaluation.timing import summary as _summary
from robot_nlu.ros.master import private_node, start_nlu_server

AFTER_CALLS = 10000  # bench ros reads nlu_server's RSS after start and after this many calls


def _rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


@contextlib.contextmanager
def served_nlu(model: str, node: str):
    """nlu_server with ``model`` on a private master, and this process a node there; yields
    the server's process. rospy allows one node per process, so one of these per process."""
    import rospy
    with private_node(node) as env:
        server = start_nlu_server(env, model)
        try:
            for name in ("parse", "split", "classify", "check_other", "fill_slots"):
                rospy.wait_for_service(f"/robot_nlu/{name}", timeout=120)
            yield server
        finally:
            server.terminate()
            server.wait(10)


def bench_ros(model: str, repeats: int = 300) -> dict:
    import rospy

    from robot_nlu.srv import Parse
    texts = INSTRUCTIONS[3]
    t0 = time.perf_counter()
    with served_nlu(model, "robot_nlu_bench") as server:
        out = {"model": model, "server_start_seconds": round(time.perf_counter() - t0, 2),
               "nlu_server_rss_mb_after_start": round(_rss_mb(server.pid), 1)}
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
        calls = len(texts) + 2 * repeats + sum(max(20, repeats // c) * c for c in (1, 4, 16))
        for i in range(max(0, AFTER_CALLS - calls)):
            persistent(text=texts[i % len(texts)], domain="")
        out[f"nlu_server_rss_mb_after_{max(calls, AFTER_CALLS)}_calls"] = round(_rss_mb(server.pid), 1)
    return out


def bench_soak(model: str, count: int = 100000, clients: int = 2) -> dict:
    """``count`` parses over the service from ``clients`` persistent clients as fast as they
    go: errors (must be 0), latency per tenth of the run (drift) and nlu_server memory."""
    import rospy

    from robot_nlu.srv import Parse
    texts = [t for n in (1, 2, 3, 4) for t in INSTRUCTIONS[n]]
    with served_nlu(model, "robot_nlu_soak") as server:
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
    return out


def _hostile_number(rng: random.Random) -> float:
    return rng.choice([float("nan"), float("inf"), float("-inf"), 1e38, -1e38, 0.0, rng.uniform(-50, 50),
                       rng.uniform(0, 1)])


def hostile_requests(rng: random.Random, labels: int, text: Callable[[], str]) -> dict:
    """One hostile request for each stage service and the parse service, as keyword arguments;
    ``text()`` gives the next hostile text (the lines of ``bench hostile``, as ROS strings)."""
    def phrases():
        if rng.random() < 0.02:
            return ["find the milk"] * rng.choice([1000, 100_000])
        if rng.random() < 0.05:
            return ["milk " * rng.choice([500, 20_000])]
        return [text() for _ in range(rng.randint(0, 6))]
    n = rng.randint(0, 5) if rng.random() < 0.9 else rng.choice([40, 10_000])
    scores = [_hostile_number(rng) for _ in range(n * labels + rng.choice([0, 0, 0, 1, -1]) if n else 0)]
    def offsets(k: int) -> list[int]:
        return [rng.choice([0, 1, 2, 3, 5, 149, 150, 10_000, 2**32 - 1]) for _ in range(k)]

    def phrases_or_spans() -> dict:
        """The older form (phrases alone) or the text with its spans, a spans' count or bounds wrong."""
        if rng.random() < 0.5:
            return {"phrases": phrases()}
        k = rng.randint(0, 6) if rng.random() < 0.95 else rng.choice([40, 10_000])
        return {"text": text() or "go to the kitchen", "starts": offsets(k),
                "ends": offsets(max(0, k + rng.choice([0, 0, 0, 1, -1])))}
    asked = phrases_or_spans()
    k = len(asked.get("phrases", asked.get("starts", [])))
    return {
        "parse": {"text": text(), "domain": rng.choice(["", "", "gpsr", "klingon", "\x00"])},
        "split": {"text": text(), "domain": ""},
        "classify": {**phrases_or_spans(), "domain": ""},
        "check_other": {"scores": scores, "phrases": max(0, n + rng.choice([0, 0, 1, -1])), "domain": ""},
        "fill_slots": {**asked, "actions": [rng.choice(["motion", "find", "other", "MOTION", ""]) for _ in range(k)],
                       "confidences": [_hostile_number(rng) for _ in range(k)], "domain": ""},
    }


def bench_hostile_services(model: str, count: int = 2000, seed: int = 0) -> dict:
    """``count`` hostile requests to each of nlu_server's services (oversized, non-finite,
    malformed, garbage text): every one must be answered (no exception on the client, the
    server alive at the end); prints p99 per service and the server's memory before and after."""
    import rospy

    from robot_nlu.srv import CheckOther, Classify, FillSlots, Parse, Split
    types = {"parse": Parse, "split": Split, "classify": Classify, "check_other": CheckOther, "fill_slots": FillSlots}
    rng = random.Random(seed)
    # A ROS string is UTF-8: the lines' invalid bytes arrive as U+FFFD, as the CLI reads them.
    lines = itertools.cycle([line.decode("utf-8", "replace") for line in hostile_lines(max(1, count) * 4, seed)[0]])
    with served_nlu(model, "robot_nlu_hostile") as server:
        proxies = {name: rospy.ServiceProxy(f"/robot_nlu/{name}", srv, persistent=True) for name, srv in types.items()}
        labels = len(proxies["classify"](phrases=["go to the kitchen"], domain="").labels)
        rss_start = _rss_mb(server.pid)
        out = {"model": model, "requests_per_service": count, "seed": seed, "server_rss_mb_start": round(rss_start, 1)}
        ms = {name: [] for name in types}
        refused = {name: 0 for name in types}
        failures = []
        for i in range(count):
            for name, kwargs in hostile_requests(rng, labels, lambda: next(lines)).items():
                s = time.perf_counter()
                try:
                    resp = proxies[name](**kwargs)
                    refused[name] += not resp.ok
                    if resp.ok == bool(resp.error):
                        failures.append(f"{name} #{i}: ok={resp.ok} error={resp.error!r}")
                except Exception as exc:  # noqa: BLE001 - counted: every request must be answered
                    failures.append(f"{name} #{i}: {exc!r}")
                    proxies[name] = rospy.ServiceProxy(f"/robot_nlu/{name}", types[name], persistent=True)
                ms[name].append((time.perf_counter() - s) * 1000)
        out.update({name: {**_summary(ms[name]), "refused": refused[name]} for name in types})
        out["unanswered"] = len(failures)
        out["failures"] = failures[:20]
        out["server_alive"] = server.poll() is None
        out["server_rss_mb_end"] = round(_rss_mb(server.pid), 1) if out["server_alive"] else 0.0
        out["server_rss_growth_mb"] = round(out["server_rss_mb_end"] - rss_start, 1)
    return out
