"""What happens on a real robot: the NLU dies, a referee cancels, a skill server is missing,
hangs or answers nonsense, a person says "it" with nothing before it, instructions pile up."""
import json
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
                       "  find: {type: service, name: /skills_odd/find, timeout: 5}\n"
                       "  follow: {type: service, name: /skills_odd/follow, timeout: 5}\n")
    hanging = missing.parent / "hanging.yaml"
    hanging.write_text("timeout: 30\nactions:\n  motion: {type: action, name: /skills/motion}\n"
                       "  find: {type: service, name: /skills/find, timeout: 2}\n")
    # A skill of the wrong type where the executive expects robot_nlu/Execute.
    from std_srvs.srv import Trigger, TriggerResponse
    odd = rospy.Service("/skills_odd/find", Trigger, lambda req: TriggerResponse(True, "nonsense"))
    from robot_nlu.srv import Execute

    def dies(req):
        raise RuntimeError("the skill's process fell over")
    dying = rospy.Service("/skills_odd/follow", Execute, dies)
    nlu = _nlu(ros_env)
    procs = [_node(ros_env, "sim_skills", "__name:=sim_life", "_seconds:=0.0"),
             _node(ros_env, "gpsr_executive", "__name:=exec_life", "_nlu:=/nlu_life", "_call_wait:=8.0",
                   "_queue_size:=2", "_answer_timeout:=2.0", "_call_timeout:=3.0"),
             _node(ros_env, "gpsr_executive", "__name:=exec_gone", "_nlu:=/nlu_life", f"_dispatch:={missing}"),
             _node(ros_env, "gpsr_executive", "__name:=exec_hang", "_nlu:=/nlu_life", f"_dispatch:={hanging}")]
    ex, gone = Executive("/exec_life", "/sim_life/log"), Executive("/exec_gone", "/sim_life/log")
    hang = Executive("/exec_hang", "/sim_life/log")
    for e in (ex, gone, hang):
        e.wait_until_up(procs)
    rospy.wait_for_service("/skills/find", timeout=30)
    state = {"nlu": nlu, "ex": ex, "gone": gone, "hang": hang, "procs": procs, "env": ros_env}
    yield state
    for e in (ex, gone, hang):
        e.close()
    odd.shutdown()
    dying.shutdown()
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
    # find is a service skill, called from a worker so that the state machine can leave it
    result, = _cancel_during(ex, ["find a coke and bring it to me"], skill_seconds=3.0, after=1.4)
    assert result["outcome"] == "preempted", result
    assert [(d["action"], d["outcome"]) for d in result["done"]] == [("find", "preempted")]  # take never started
    _alive(life)


def _hang(actions):
    rospy.set_param("/sim_life/hang", actions)


def test_a_service_skill_that_never_answers_fails_after_its_timeout_and_the_next_instruction_runs(life):
    hang = life["hang"]
    _hang(["find"])
    try:
        hang.drain()
        t0 = time.monotonic()
        hang.publish("find a coke")
        hang.publish("go to the kitchen")
        first = hang.results.get(timeout=30)
        took = time.monotonic() - t0
        second = hang.results.get(timeout=30)
    finally:
        _hang([])
    print(f"hung service skill given up after {took:.2f} s (timeout 2 s)")
    assert first["outcome"] == "failed" and "find timed out after 2 s" in first["error"], first
    assert 1.9 < took < 6
    assert second["outcome"] == "succeeded" and second["instruction"] == "go to the kitchen", second
    says = hang.drain()["says"]
    assert "I could not find the coke. It took too long." in says, says
    assert not any("Error" in s or "Exception" in s or "/skills" in s for s in says), says
    _alive(life)


def _cancelled_after(ex, text, seconds):
    """The result of ``text`` cancelled ``seconds`` after it was said, and how long the
    cancel took to end it."""
    ex.drain()
    ex.publish(text)
    time.sleep(seconds)
    t0 = time.monotonic()
    ex.cancel()
    result = ex.results.get(timeout=20)
    return result, time.monotonic() - t0


def test_a_cancel_preempts_a_hanging_service_skill_within_a_second(life):
    hang = life["hang"]
    _hang(["find"])
    try:
        result, took = _cancelled_after(hang, "find a coke", 1.0)
    finally:
        _hang([])
    print(f"cancel during a hanging service skill: preempted in {took:.3f} s")
    assert result["outcome"] == "preempted", result
    assert took <= 1.0
    assert hang.say("go to the kitchen")["outcome"] == "succeeded"


def test_a_skill_that_answers_nonsense_or_dies_in_the_call_is_a_failed_command(life):
    gone = life["gone"]
    for text in ("find a coke", "follow mary"):
        result = gone.say(text, timeout=30)
        assert result["outcome"] == "failed" and "the skill failed" in result["error"], result
    _alive(life)


def test_a_hung_nlu_is_not_understood_after_its_timeout_and_a_cancel_stops_the_wait(life):
    ex, nlu = life["ex"], life["nlu"]
    nlu.send_signal(signal.SIGSTOP)  # alive and connected, answering nothing
    try:
        result, took = _cancelled_after(ex, "go to the kitchen", 0.5)
        print(f"cancel while the NLU hangs: preempted in {took:.3f} s")
        assert result["outcome"] == "preempted" and took <= 1.0, result
        # the given-up call still hangs: the next one is refused at once, not piled on
        t0 = time.monotonic()
        result = ex.say("find a coke", timeout=30)
        assert result["outcome"] == "not_understood" and "still busy" in result["error"], result
        assert time.monotonic() - t0 < 2
    finally:
        nlu.send_signal(signal.SIGCONT)
    time.sleep(1.0)
    assert ex.say("find a coke", timeout=30)["outcome"] == "succeeded"
    nlu.send_signal(signal.SIGSTOP)
    try:
        t0 = time.monotonic()
        result = ex.say("find a coke", timeout=30)
        took = time.monotonic() - t0
    finally:
        nlu.send_signal(signal.SIGCONT)
    assert result["outcome"] == "not_understood" and "did not answer within 3 s" in result["error"], result
    assert 2.5 < took < 8
    time.sleep(1.0)
    assert ex.say("find a coke", timeout=30)["outcome"] == "succeeded"
    _alive(life)


def test_a_cancel_stops_the_wait_for_a_missing_skill_server(life):
    gone = life["gone"]
    result, took = _cancelled_after(gone, "go to the kitchen", 1.5)
    assert result["outcome"] == "preempted", result
    assert took < 5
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
    assert "My queue is full, please tell me again when I am done." in ex.drain()["says"]


def test_a_burst_while_busy_gets_one_busy_sentence_a_second_and_every_drop_is_published(life):
    ex = life["ex"]
    _skill_seconds(4.0)
    try:
        ex.drain()
        ex.publish("go to the bedroom")
        time.sleep(0.8)
        t0 = time.monotonic()
        for _ in range(100):
            ex.publish("go to the kitchen")
            time.sleep(0.005)  # within the publisher's and subscriber's queues
        burst = time.monotonic() - t0
        time.sleep(1.0)
        ex.cancel()
        time.sleep(1.0)
        heard = ex.drain()
    finally:
        _skill_seconds(0.0)
    seconds = int(burst) + 1
    says = heard["says"]
    assert 1 <= says.count("I am busy, I will do that next.") <= seconds, says
    assert 1 <= says.count("My queue is full, please tell me again when I am done.") <= seconds, says
    full = says.index("My queue is full, please tell me again when I am done.")
    assert "I am busy, I will do that next." not in says[full:full + 2]
    dropped = [r for r in heard["results"] if r["outcome"] == "dropped"]
    assert len(dropped) >= 90 and all("already waiting" in r["error"] for r in dropped)  # the queue holds 2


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


@pytest.mark.parametrize("text", ["i lost my wallet, find it in the bedroom",
                                  "i lost my keys, look for my keys in the bedroom"])
def test_a_statement_the_next_command_speaks_of_is_not_refused(life, text):
    ex = life["ex"]
    ex.drain()
    result = ex.say(text)
    assert result["outcome"] == "succeeded", result
    time.sleep(0.5)
    heard = ex.drain()
    assert [s["action"] for s in heard["skills"]] == ["find"]
    assert not any("cannot do that" in s for s in heard["says"]), heard["says"]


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


def test_megabytes_on_the_instruction_topic_are_refused_without_being_unpacked(life):
    ex = life["ex"]
    t0 = time.monotonic()
    result = ex.say("go to the kitchen " * 600_000, timeout=30)  # 10.8 MB
    assert result["outcome"] == "not_understood" and "request too large" in result["error"], result["error"]
    assert time.monotonic() - t0 < 10 and len(json.dumps(result)) < 10_000
    assert "Sorry, I did not understand that." in ex.says.get(timeout=5)
    time.sleep(1.1)  # the robot says it once a second at most
    result = ex.say("find the coke " * 400, timeout=30)  # 5,600 characters: within the bytes, over the limit
    assert result["outcome"] == "not_understood" and "too long" in result["error"], result["error"]
    assert len(result["instruction"]) <= 4100 and result["instruction"].endswith("(5600 characters)")
    assert "Sorry, I did not understand that." in ex.says.get(timeout=5)
    assert ex.say("go to the kitchen")["outcome"] == "succeeded"
    _alive(life)


def test_an_answer_over_the_instruction_limit_is_not_read_and_introspection_stays_small(life):
    from robot_nlu.ros.introspection import smach_msgs_classes
    statuses = []
    sub = rospy.Subscriber("/exec_life/smach/container_status", smach_msgs_classes()["SmachContainerStatus"],
                           lambda m: statuses.append(len(m.local_data)))
    ex = life["ex"]
    try:
        ex.drain()
        ex.publish("bring it to me")
        question = ex.says.get(timeout=20)
        while not question.endswith("?"):
            question = ex.says.get(timeout=20)
        ex.publish("the milk " * 5000)  # 45,000 characters: a bounded message, an answer over the limit
        result = ex.results.get(timeout=30)
        time.sleep(2.5)  # a heartbeat of the introspection
    finally:
        sub.unregister()
    assert result["outcome"] in ("clarify", "succeeded") and ex.drain()["skills"] == [], result
    assert all(len(turn.get("person", "")) <= 200 for turn in result["dialogue"]), result["dialogue"]
    assert statuses and max(statuses) < 60_000
    _alive(life)
