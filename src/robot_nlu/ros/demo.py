"""`make demo`: the shipped model in the whole ROS loop, on a private master.

Starts launch/demo.launch (nlu_server, gpsr_executive with introspection, sim_skills), feeds a
few spoken-style GPSR instructions, prints each parsed command and what the simulated robot
did, and shuts everything down.
"""
from __future__ import annotations

import json
import os
import queue
import shutil
import subprocess
import sys
import time
from pathlib import Path

from robot_nlu.paths import models_dir

# (what the person says, what they answer if the robot asks)
INSTRUCTIONS = [
    ("go to the kitchen, find a coke and bring it to mary", ""),
    ("robot please meet sophia at the sofa and guide her to the exit", ""),
    ("um could you take the towel from the bathroom to the bedroom", ""),
    ("i lost my wallet, find it in the bedroom", ""),
    ("tell me how many drinks there are on the shelf", ""),
    ("what is the capital of france", ""),
    ("bring me the milk from the kitchen tabel", ""),
    ("bring it to me", "the milk"),
    ("go to the blorp", "the living room"),
]


def _fmt(cmd: dict) -> str:
    slots = ", ".join(f"{s['name']}={s['value']}" + (f" -> {s['referent']}" if s["referent"] else "")
                      + (f" [{s['grounded']}]" if s.get("grounded") else "") for s in cmd["slots"])
    return f"{cmd['action']}({slots})"


def _result_answering(results, says, pub, String, answer: str, timeout: float = 60.0) -> dict:
    """The instruction's result; a question the robot asks meanwhile gets ``answer``."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            return results.get(timeout=0.05)
        except queue.Empty:
            pass
        while not says.empty():
            said = says.get()
            if said.endswith("?") and answer:
                print(f'  robot    "{said}"\n  person   "{answer}"')
                pub.publish(String(data=answer))
                answer = ""
    raise TimeoutError(f"no result in {timeout:g} s")


def run_demo(args) -> int:
    from robot_nlu.nlu.bundle import BundleError, check_bundle
    model = Path(args.model) if args.model else models_dir() / "gpsr"
    try:
        check_bundle(model)
    except BundleError as exc:
        print(f"demo: {exc}", file=sys.stderr)
        return 1
    if not shutil.which("roslaunch"):
        print("demo: roslaunch not found; run `make demo` (it sets up and sources the workspace)", file=sys.stderr)
        return 1
    import rospy
    from std_msgs.msg import String

    from robot_nlu.ros.master import private_node
    from robot_nlu.srv import Parse
    with private_node("robot_nlu_demo") as env:
        # The form a user types: roslaunch finds the package through ROS_PACKAGE_PATH.
        launch = subprocess.Popen(["roslaunch", "robot_nlu", "demo.launch", f"model:={model}"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            results, skills, says = queue.Queue(), queue.Queue(), queue.Queue()
            rospy.Subscriber("/gpsr_executive/result", String, lambda m: results.put(json.loads(m.data)))
            rospy.Subscriber("/gpsr_executive/say", String, lambda m: says.put(m.data))
            rospy.Subscriber("/sim_skills/log", String, lambda m: skills.put(json.loads(m.data)))
            pub = rospy.Publisher("/gpsr_executive/instruction", String, queue_size=10)
            t0 = time.monotonic()
            rospy.wait_for_service("/robot_nlu/parse", timeout=120)
            while pub.get_num_connections() == 0:
                if time.monotonic() - t0 > 120 or launch.poll() is not None:
                    print("demo: gpsr_executive did not come up", file=sys.stderr)
                    return 1
                time.sleep(0.1)
            time.sleep(0.5)
            print(f"demo.launch up in {time.monotonic() - t0:.1f} s: nlu_server ({model}), gpsr_executive, sim_skills\n")

            parse = rospy.ServiceProxy("/robot_nlu/parse", Parse, persistent=True)
            text = INSTRUCTIONS[0][0]
            t = time.perf_counter()
            resp = parse(text=text, domain="")
            print(f"$ rosservice call /robot_nlu/parse \"text: '{text}'\"   "
                  f"({(time.perf_counter() - t) * 1000:.1f} ms)")
            print(f"  ok: {resp.ok}; " + "; ".join(
                _fmt({"action": c.action, "slots": [{"name": s.name, "value": s.value, "referent": s.referent,
                                                     "grounded": s.grounded} for s in c.slots]})
                for c in resp.commands) + "\n")

            for text, answer in INSTRUCTIONS:
                for q in (skills, says):
                    while not q.empty():
                        q.get()
                print(f'person: "{text}"')
                pub.publish(String(data=text))
                result = _result_answering(results, says, pub, String, answer)
                time.sleep(0.2)
                for cmd in result["commands"]:
                    print(f"  parsed   {_fmt(cmd)}   [{cmd['confidence']:.2f}] \"{cmd['phrase']}\"")
                while not skills.empty():
                    s = skills.get()
                    what = ", ".join(f"{k}={s['referents'].get(k, v)}" for k, v in s["slots"].items())
                    print(f"  robot    {s['action']}({what}) -> {'done' if s['success'] else 'FAILED'}")
                print(f"  outcome  {result['outcome']}" + (f": {result['error']}" if result["error"] else "") + "\n")
        finally:
            os.killpg(launch.pid, 15)
            try:
                launch.wait(20)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, 9)
    return 0
