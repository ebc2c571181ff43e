"""The whole loop on a private master: nlu_server, gpsr_executive and sim_skills."""
import subprocess
import sys
import time

import numpy as np
import pytest
import rospy
from roshelpers import Executive, send_container_init, stop
from std_msgs.msg import Empty, String

import robot_nlu
from robot_nlu.paths import models_dir, package_root
from robot_nlu.ros.executive import STATES
from robot_nlu.ros.introspection import MD5
from robot_nlu.ros.master import start_nlu_server
from robot_nlu.nlu.stages import LocalStages
from robot_nlu.ros.stages import RemoteStages

SCRIPTS = package_root() / "scripts"
MODEL = models_dir() / "gpsr"
EXEC = "/gpsr_executive"


def _start(ros_env, name, *args):
    return subprocess.Popen([sys.executable, str(SCRIPTS / name), *args], env=ros_env)


@pytest.fixture(scope="module")
def loop(ros_env, ros_node):
    procs = [start_nlu_server(ros_env, MODEL, "__name:=nlu_exec"),
             _start(ros_env, "sim_skills"),
             _start(ros_env, "gpsr_executive", "_nlu:=/nlu_exec", "_mode:=remote", "_asr:=true")]
    ex = Executive(EXEC)
    ex.wait_until_up(procs)
    rospy.wait_for_service("/skills/meet", timeout=30)
    yield {"say": ex.say, "skills": ex.skills, "says": ex.says, "cancel": ex.cancel_pub, "results": ex.results,
           "pub": ex.pub, "procs": procs}
    ex.close()
    stop(procs)


def _drain(q):
    out = []
    while not q.empty():
        out.append(q.get())
    return out


@pytest.mark.golden
def test_instruction_runs_end_to_end_through_the_skills(loop):
    rospy.set_param("/sim_skills/fail", [])
    rospy.set_param("/sim_skills/seconds", 0.0)
    result = loop["say"]("go to the kitchen, find a coke and bring it to mary")
    assert result["outcome"] == "succeeded", result
    assert [c["action"] for c in result["commands"]] == ["motion", "find", "take"]
    done = _drain(loop["skills"])
    assert [d["action"] for d in done] == ["motion", "find", "take"]
    assert done[2]["referents"] == {"object": "coke"}


def test_failing_skill_is_reported_and_the_machine_loops(loop):
    rospy.set_param("/sim_skills/fail", ["find"])
    try:
        result = loop["say"]("go to the kitchen and find the milk")
        assert result["outcome"] == "failed" and "find failed" in result["error"]
        assert [d["outcome"] for d in result["done"]] == ["succeeded", "failed"]
    finally:
        rospy.set_param("/sim_skills/fail", [])
    assert loop["say"]("go to the kitchen")["outcome"] == "succeeded"


def test_out_of_domain_goes_to_clarification_not_to_a_skill(loop):
    result = loop["say"]("what is the capital of france")
    assert result["outcome"] == "clarify"
    assert _drain(loop["skills"]) == []
    assert "cannot" in loop["says"].get(timeout=10)


def test_empty_instruction_is_not_understood(loop):
    result = loop["say"]("   ")
    assert result["outcome"] == "not_understood" and "empty" in result["error"]


def test_preemption_cancels_the_running_skill(loop):
    rospy.set_param("/sim_skills/seconds", 5.0)
    try:
        for q in (loop["results"], loop["skills"]):
            _drain(q)
        loop["pub"].publish(String(data="go to the bedroom"))
        time.sleep(1.5)
        loop["cancel"].publish(Empty())
        result = loop["results"].get(timeout=30)
        assert result["outcome"] == "preempted", result
    finally:
        rospy.set_param("/sim_skills/seconds", 0.0)
    assert loop["say"]("go to the kitchen")["outcome"] == "succeeded"


def test_introspection_topics_carry_the_states_and_transitions(loop):
    from robot_nlu.ros.introspection import smach_msgs_classes
    msgs = smach_msgs_classes()
    assert {n: c._md5sum for n, c in msgs.items()} == MD5
    structure = rospy.wait_for_message(f"{EXEC}/smach/container_structure", msgs["SmachContainerStructure"], 10)
    assert set(STATES) <= set(structure.children)
    edges = set(zip(structure.outcomes_from, structure.internal_outcomes, structure.outcomes_to))
    assert ("Listen", "heard", "Split") in edges and ("CheckOther", "checked", "FillSlots") in edges
    seen = set()
    sub = rospy.Subscriber(f"{EXEC}/smach/container_status", msgs["SmachContainerStatus"],
                           lambda m: seen.update(m.active_states))
    time.sleep(0.5)
    loop["say"]("go to the kitchen")
    time.sleep(0.5)
    sub.unregister()
    assert {"Split", "Classify", "CheckOther", "FillSlots", "Dispatch"} <= seen


def test_stages_local_and_remote_give_what_parser_parse_gives(loop):
    from robot_nlu.data.arena import load_arena
    from robot_nlu.nlu.runtime import tune_for_parsing
    tune_for_parsing(1)  # as nlu_server runs: the same kernels, so the same floating point
    parser = robot_nlu.open(MODEL).ground_in(load_arena("default"))  # nlu_server grounds in the model's arena
    local = LocalStages({"gpsr": parser}, "gpsr")
    remote = RemoteStages("/nlu_exec", timeout=10)
    for text in ["go to the kitchen, find the milk and bring it to me", "meet sophia at the sofa and guide her",
                 "turn off the radio and follow me"]:
        results = []
        for stages in (local, remote):
            _, offsets = stages.split(text)
            _, scores = stages.classify(text, offsets)
            d = stages.check_other(scores)
            commands = stages.fill_slots(text, offsets, d.actions, d.confidences, closest=d.closest)
            results.append(([c.to_json() for c in commands],
                            np.round(scores, 3).tolist()))
        assert results[0] == results[1], text
        assert results[0][0] == [c.to_json() for c in parser.parse(text)], text


@pytest.mark.golden
def test_spoken_instruction_from_a_wav_file(loop, tmp_path):
    from robot_nlu.speech.asr import synthesize
    wav = synthesize("go to the kitchen", tmp_path / "say.wav")
    audio = rospy.Publisher(f"{EXEC}/audio_file", String, queue_size=1)
    deadline = time.monotonic() + 30
    while audio.get_num_connections() == 0 and time.monotonic() < deadline:
        time.sleep(0.1)
    _drain(loop["results"])
    audio.publish(String(data=str(wav)))
    result = loop["results"].get(timeout=60)
    assert result["outcome"] == "succeeded", result
    assert [c["action"] for c in result["commands"]] == ["motion"]
    assert result["commands"][0]["slots"][0]["value"] == "kitchen"


def test_the_executive_ignores_a_pickled_container_init(loop, tmp_path):
    send_container_init(EXEC, "/GPSR", ["Dispatch"], tmp_path / "pwned")
    assert not (tmp_path / "pwned").exists()
    assert loop["say"]("go to the kitchen")["outcome"] == "succeeded"


def _exchange(loop, text, answers, timeout=30):
    """The result of an instruction whose questions get ``answers``, and the questions."""
    _drain(loop["results"])
    _drain(loop["says"])
    _drain(loop["skills"])
    loop["pub"].publish(String(data=text))
    asked = []
    for answer in answers:
        said = loop["says"].get(timeout=timeout)
        while not said.endswith("?"):  # what it does meanwhile ("I will go to the kitchen.")
            said = loop["says"].get(timeout=timeout)
        asked.append(said)
        loop["pub"].publish(String(data=answer))
    return loop["results"].get(timeout=timeout), asked


@pytest.mark.golden
def test_the_robot_asks_what_to_bring_and_brings_what_it_is_told(loop):
    result, asked = _exchange(loop, "bring it to me", ["the milk"])
    assert asked == ["What should I bring?"]
    assert result["outcome"] == "succeeded", result
    done = _drain(loop["skills"])
    assert [(d["action"], d["slots"]) for d in done] == [("take", {"object": "milk", "person": "me"})]
    assert done[0]["grounded"] == {"object": "object:milk"}
    assert [turn for turn in result["dialogue"]] == [{"robot": "What should I bring?"}, {"person": "the milk"}]


@pytest.mark.golden
def test_a_place_not_in_the_arena_is_asked_about_and_later_pronouns_follow_the_answer(loop):
    result, asked = _exchange(loop, "go to the blorp, take it and bring it to me", ["the kitchen", "the apple"])
    assert asked[0].startswith("I do not know the blorp.") and asked[1] == "What should I pick up?"
    assert result["outcome"] == "succeeded", result
    done = _drain(loop["skills"])
    assert [d["action"] for d in done] == ["motion", "grasp", "take"]
    assert done[0]["slots"] == {"destination": "kitchen"} and done[2]["referents"] == {"object": "apple"}


def test_two_answers_it_cannot_use_end_in_clarify_and_nothing_runs(loop):
    result, asked = _exchange(loop, "bring it to me", ["hmm", "uh"])
    assert asked[1].startswith("Sorry, I did not get that.")
    assert result["outcome"] == "clarify" and "could not use the answer" in result["error"], result
    assert _drain(loop["skills"]) == []
