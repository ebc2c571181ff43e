"""bench dialogue: scripted exchanges (data/dialogue/DOMAIN.jsonl: an instruction, the robot's
question, the person's answers, the commands the skills must get and, where it matters, the
outcome) through the real
gpsr_executive with sim_skills on a private master, and how well slot values ground."""
from __future__ import annotations

import json
import queue
import subprocess
import sys
import time
from pathlib import Path
from typing import Optional

from robot_nlu.evaluation.metrics import normalize_value
from robot_nlu.paths import data_dir, package_root
from robot_nlu.ros.master import private_node


def load_exchanges(path: Path) -> list[dict]:
    out = []
    for lineno, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if line.strip():
            row = json.loads(line)
            if not isinstance(row.get("instruction"), str) or not isinstance(row.get("answers"), list) \
                    or not isinstance(row.get("dispatched"), list):
                raise ValueError(f"{path}:{lineno}: an exchange needs instruction, answers and dispatched")
            out.append(row)
    return out


def _as_done(logged: dict) -> dict:
    """What a skill got, as the script writes it: a pronoun's value is what it refers to."""
    slots = {k: normalize_value(logged["referents"].get(k) or v) for k, v in logged["slots"].items()}
    return {"action": logged["action"], "slots": slots, "grounded": logged.get("grounded", {})}


def _matches(expected: list, got: list) -> bool:
    if len(expected) != len(got):
        return False
    for e, g in zip(expected, got):
        slots = {k: normalize_value(v) for k, v in e["slots"].items()}
        if e["action"] != g["action"] or slots != g["slots"]:
            return False
        if any(g["grounded"].get(k) != v for k, v in e.get("grounded", {}).items()):
            return False
    return True


def _drain(q: queue.Queue) -> list:
    out = []
    while not q.empty():
        out.append(q.get())
    return out


def run_exchanges(exchanges: list[dict], model: str, timeout: float = 30.0) -> list[dict]:
    import rospy
    from std_msgs.msg import String
    scripts = package_root() / "scripts"
    with private_node("robot_nlu_dialogue_bench") as env:
        procs = [subprocess.Popen([sys.executable, str(scripts / "sim_skills")], env=env),
                 subprocess.Popen([sys.executable, str(scripts / "gpsr_executive"), "_mode:=in_process",
                                   f"_model:={model}", "_answer_timeout:=8.0"], env=env)]
        results, says, skills = queue.Queue(), queue.Queue(), queue.Queue()
        subs = [rospy.Subscriber("/gpsr_executive/result", String, lambda m: results.put(json.loads(m.data))),
                rospy.Subscriber("/gpsr_executive/say", String, lambda m: says.put(m.data)),
                rospy.Subscriber("/sim_skills/log", String, lambda m: skills.put(json.loads(m.data)))]
        pub = rospy.Publisher("/gpsr_executive/instruction", String, queue_size=10)
        try:
            deadline = time.monotonic() + 120
            while pub.get_num_connections() == 0 or any(s.get_num_connections() == 0 for s in subs):
                if time.monotonic() > deadline or any(p.poll() is not None for p in procs):
                    raise RuntimeError("gpsr_executive or sim_skills did not come up")
                time.sleep(0.1)
            rospy.wait_for_service("/skills/meet", timeout=60)
            time.sleep(0.5)
            return [_one(ex, pub, results, says, skills, timeout, String) for ex in exchanges]
        finally:
            for s in subs:
                s.unregister()
            for p in procs:
                p.terminate()
            for p in procs:
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()


def _one(ex, pub, results, says, skills, timeout, String) -> dict:
    for q in (results, says, skills):
        _drain(q)
    pub.publish(String(data=ex["instruction"]))
    answers, asked, result = list(ex["answers"]), [], None
    deadline = time.monotonic() + timeout
    while result is None and time.monotonic() < deadline:
        try:
            result = results.get(timeout=0.05)
            break
        except queue.Empty:
            pass
        try:
            said = says.get_nowait()
        except queue.Empty:
            continue
        if said.endswith("?"):
            asked.append(said)
            if answers:
                pub.publish(String(data=answers.pop(0)))
    time.sleep(0.3)  # the last skill's log
    got = [_as_done(d) for d in _drain(skills)]
    ok = result is not None and _matches(ex["dispatched"], got) \
        and result["outcome"] == ex.get("outcome", result["outcome"])
    return {"id": ex.get("id", ""), "instruction": ex["instruction"], "completed": ok, "questions": asked,
            "question_as_scripted": (not ex.get("question") and not asked)
            or bool(asked and ex.get("question") and ex["question"] in asked[0]),
            "outcome": result["outcome"] if result else "no result", "dispatched": got,
            "expected": ex["dispatched"]}


def bench_dialogue(model: str, path: Optional[str] = None, grounding_count: int = 2000) -> dict:
    from robot_nlu.evaluation.grounding import grounding_accuracy
    exchanges = load_exchanges(Path(path) if path else data_dir() / "dialogue" / "gpsr.jsonl")
    t0 = time.perf_counter()
    runs = run_exchanges(exchanges, model)
    seconds = time.perf_counter() - t0
    n = len(runs)
    return {"model": model, "exchanges": n, "completed": sum(r["completed"] for r in runs),
            "completed_share": round(sum(r["completed"] for r in runs) / max(1, n), 4),
            "questions_per_exchange": round(sum(len(r["questions"]) for r in runs) / max(1, n), 3),
            "questions_as_scripted": sum(r["question_as_scripted"] for r in runs),
            "seconds": round(seconds, 1),
            "grounding": grounding_accuracy(model, grounding_count),
            "failures": [r for r in runs if not r["completed"]]}
