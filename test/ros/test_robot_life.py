"""What happens on a real robot: the NLU dies, a referee cancels, a skill server is missing,
a person says "it" with nothing before it, instructions pile up (issue 14)."""
import signal
import subprocess
import sys
import time

import pytest
import rospy
from roshelpers import Executive, stop

from robot_nlu.paths import models_dir, package_root
from robot_nlu.ros.master import start_nlu_server

SCRIPTS = package_root() / "scripts"
MODEL = models_dir() / "gpsr"


def _node(ros_env, name, *args, **kw):
    return subprocess.Popen([sys.executable, str(SCRIPTS / name), *args], env=ros_env, **kw)


def _nlu(ros_env):
    proc = start_nlu_server(ros_env, MODEL, "__name:=nlu_life")
    rospy.wait_for_service("/nlu_life/fill_slots", timeout=60)
    return proc


@pytest.fixture(scope="module")
def life(ros_env, ros_node, tmp_path_factory):
    missing = tmp_path_factory.mktemp("dispatch") / "missing.yaml"
    missing.write_text("timeout: 30\nactions:\n  motion: {type: action, name: /skills_gone/motion}\n"
                       "  find: {type: service, name: /skills_gone/find}\n")
    nlu = _nlu(ros_env)
    procs = [_node(ros_env, "sim_skills", "__name:=sim_life", "_seconds:=0.0"),
             _node(ros_env, "gpsr_executive", "__name:=exec_life", "_nlu:=/nlu_life", "_call_wait:=8.0",
                   "_queue_size:=2", "_answer_timeout:=2.0"),
             _node(ros_env, "gpsr_executive", "__name:=exec_gone", "_nlu:=/nlu_life", f"_dispatch:={missing}")]
    ex, gone = Executive("/exec_life", "/sim_life/log"), Executive("/exec_gone", "/sim_life/log")
    ex.wait_until_up(procs)
    gone.wait_until_up(procs)
    rospy.wait_for_service("/skills/find", timeout=30)
    state = {"nlu": nlu, "ex": ex, "gone": gone, "procs": procs, "env": ros_env}
    yield state
    ex.close()
    gone.close()
    stop(procs + [state["nlu"]])


def _skill_seconds(seconds):
    rospy.set_param("/sim_life/seconds", seconds)


def _alive(life):
    assert all(p.poll() is None for p in life["procs"]), "a node died"


def test_an_instruction_in_the_nlu_respawn_gap_waits_for_it(life):
    ex = life["ex"]
    life["nlu"].send_signal(signal.SIGKILL)
    life["nlu"].wait(10)
    ex.drain()
    ex.publish("find a coke")
    time.sleep(1.0)
    life["nlu"] = _nlu(life["env"])  # what roslaunch's respawn does
    result = ex.results.get(timeout=60)
    assert result["outcome"] == "succeeded", result
    _alive(life)


def test_a_dead_nlu_is_not_understood_and_the_executive_lives_on(life):
    ex = life["ex"]
    life["nlu"].send_signal(signal.SIGKILL)
    life["nlu"].wait(10)
    result = ex.say("find a coke", timeout=60)
    assert result["outcome"] == "not_understood", result
    assert "did not answer" in result["error"]
    assert "did not understand" in ex.says.get(timeout=10)
    _alive(life)
    life["nlu"] = _nlu(life["env"])
    assert ex.say("find a coke")["outcome"] == "succeeded"


def _cancel_during(ex, texts, skill_seconds, after):
    """Says ``texts`` (0.1 s apart) while every skill takes ``skill_seconds``, cancels ``after``
    seconds later; the results of all of them."""
    _skill_seconds(skill_seconds)
    try:
        ex.drain()
        for text in texts:
            ex.publish(text)
            time.sleep(0.1)
        time.sleep(after)
        ex.cancel()
        return [ex.results.get(timeout=30) for _ in texts]
    finally:
        _skill_seconds(0.0)


def test_a_cancel_during_a_skill_returns_to_listen(life):
    ex = life["ex"]
    result, = _cancel_during(ex, ["go to the bedroom"], skill_seconds=4.0, after=1.4)
    assert result["outcome"] == "preempted", result
    time.sleep(1.0)
    _alive(life)
    assert ex.say("go to the kitchen")["outcome"] == "succeeded"


def test_a_cancel_during_a_service_skill_stops_the_instruction_there(life):
    ex = life["ex"]
    # find is a service skill: it cannot be interrupted
    result, = _cancel_during(ex, ["find a coke and bring it to me"], skill_seconds=3.0, after=1.4)
    assert result["outcome"] == "preempted", result
    assert [d["action"] for d in result["done"]] == ["find"]  # take never started
    _alive(life)


def test_a_cancel_stops_the_wait_for_a_missing_skill_server(life):
    gone = life["gone"]
    gone.drain()
    gone.publish("go to the kitchen")
    time.sleep(1.5)
    t0 = time.monotonic()
    gone.cancel()
    result = gone.results.get(timeout=20)
    assert result["outcome"] == "preempted", result
    assert time.monotonic() - t0 < 5
    _alive(life)
    assert gone.say("   ")["outcome"] == "not_understood"  # and it listens again


def test_a_cancel_clears_the_queue_so_nothing_runs_twice(life):
    ex = life["ex"]
    results = _cancel_during(ex, ["go to the bedroom"] * 3, skill_seconds=3.0, after=1.0)  # the referee repeats himself
    assert [r["outcome"] for r in results] == ["preempted"] * 3
    assert sum("before it started" in r["error"] for r in results) == 2
    time.sleep(1.5)
    assert ex.results.empty()
    assert ex.drain()["skills"] == []  # the running one was cancelled, the repeats never started


def test_a_full_queue_drops_and_says_so(life):
    ex = life["ex"]
    _skill_seconds(2.0)
    try:
        ex.drain()
        texts = ["go to the bedroom", "go to the kitchen", "go to the bathroom", "go to the garage"]
        for text in texts:
            ex.publish(text)
            time.sleep(0.2)
        results = [ex.results.get(timeout=60) for _ in texts]
    finally:
        _skill_seconds(0.0)
    dropped = [r for r in results if r["outcome"] == "dropped"]
    assert [r["instruction"] for r in dropped] == ["go to the garage"]
    assert sorted(r["outcome"] for r in results) == ["dropped"] + ["succeeded"] * 3
    time.sleep(0.5)
    assert any("dropped: go to the garage" in s for s in ex.drain()["says"])


@pytest.mark.parametrize("text, word", [("bring it", '"it"'), ("go there", '"there"'),
                                        ("please guide him to the exit", '"him"')])
def test_a_pointing_word_with_nothing_before_it_is_asked_about(life, text, word):
    # The robot asks what it means; with no answer in ~answer_timeout it gives up, saying why.
    ex = life["ex"]
    result = ex.say(text)
    assert result["outcome"] == "clarify", result
    assert word in result["error"]
    time.sleep(0.5)
    heard = ex.drain()
    assert heard["skills"] == []
    assert any(word in s for s in heard["says"])


def test_a_result_carries_only_its_own_instruction(life):
    ex = life["ex"]
    assert ex.say("go to the kitchen and find the milk")["commands"]
    result = ex.say("   ")
    assert result["outcome"] == "not_understood"
    assert result["commands"] == [] and result["done"] == [] and result["instruction"] == "   "


def test_a_clean_shutdown_does_not_look_like_a_forgotten_node(ros_env, ros_node, tmp_path):
    own = tmp_path / "bye.yaml"
    own.write_text("actions:\n  meet: {type: service, name: /skills_bye/meet}\n")
    proc = _node(ros_env, "sim_skills", "__name:=sim_bye", f"_dispatch:={own}",
                 stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    rospy.wait_for_service("/skills_bye/meet", timeout=30)
    time.sleep(2.5)  # past one watchdog period
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=20)
    assert "forgotten" not in out + err
