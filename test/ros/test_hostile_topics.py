"""A hostile node on the robot's ROS network: 10 MB on the text topic, a request that makes
native code panic. Each gets a bounded answer, and the node serves the next one."""
import json
import sys
import time

import pytest
import rospy
from roshelpers import parse_service
from std_msgs.msg import String

from robot_nlu.nlu.limits import MAX_CHARS
from robot_nlu.ros.convert import bounded_message, safe_parse, too_big
from robot_nlu.srv import Split

sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent.parent))
from test_hostile_inputs import rust_panic  # noqa: E402


@pytest.fixture(scope="module")
def server(tiny, ros_env, ros_node):
    folder, _, _ = tiny
    with parse_service(ros_env, folder, "nlu_hostile") as proxy:
        yield proxy


def _answer_on_commands(text: str, timeout: float = 30) -> dict:
    got = []
    sub = rospy.Subscriber("/nlu_hostile/commands", String, lambda m: got.append(json.loads(m.data)))
    pub = rospy.Publisher("/nlu_hostile/text", String, queue_size=1)
    deadline = time.monotonic() + timeout
    while not got and time.monotonic() < deadline:
        if pub.get_num_connections():
            pub.publish(String(data=text))
            time.sleep(2)
        else:
            time.sleep(0.1)
    sub.unregister()
    pub.unregister()
    assert got, "no answer on ~commands"
    return got[0]


def test_megabytes_on_the_text_topic_get_a_bounded_answer_and_the_node_goes_on(server):
    answer = _answer_on_commands("find the milk " * 800_000)  # 11 MB
    assert not answer["ok"] and "too large" in answer["error"]
    assert len(answer["text"]) < 200
    again = _answer_on_commands("find the milk")
    assert again["ok"] and again["text"] == "find the milk"


def test_a_text_over_the_instruction_limit_is_refused_by_the_parse_and_stage_services(server):
    resp = server(text="milk " * (MAX_CHARS // 5 + 10), domain="")
    assert not resp.ok and resp.error.startswith("too long")
    split = rospy.ServiceProxy("/nlu_hostile/split", Split)(text="go " * 1000, domain="")
    assert not split.ok and "too long" in split.error
    assert server(text="go to the kitchen", domain="").ok


def test_a_subscribed_message_over_the_cap_is_not_unpacked():
    message = bounded_message(String, 1000)()
    buff = String(data="x" * 5000)
    import io
    out = io.BytesIO()
    buff.serialize(out)
    message.deserialize(out.getvalue())
    assert message.data == "" and "5004 bytes" in too_big(message)
    small = bounded_message(String, 1000)()
    out = io.BytesIO()
    String(data="find the milk").serialize(out)
    small.deserialize(out.getvalue())
    assert small.data == "find the milk" and not too_big(small)


def test_a_panic_in_native_code_is_an_error_answer_not_a_dead_handler():
    panic = rust_panic()

    def parse(text, domain):
        raise panic
    commands, ok, error = safe_parse(parse, "find the milk")
    assert commands == [] and not ok and error.startswith("internal error: PanicException")
    with pytest.raises(KeyboardInterrupt):  # a stop still stops
        safe_parse(lambda t, d: (_ for _ in ()).throw(KeyboardInterrupt()), "find the milk")


def test_stage_services_answer_a_panic_and_serve_the_next_request(ros_node, tiny):
    from robot_nlu.nlu.stages import LocalStages
    from robot_nlu.ros.stages import serve_stages
    _, _, parser = tiny
    panic = rust_panic()

    class Panicking(LocalStages):
        def split(self, text, domain=""):
            if "kaboom" in text:
                raise panic
            return super().split(text, domain)
    services = serve_stages(Panicking({"gpsr": parser}, "gpsr"))
    try:
        name = rospy.resolve_name("~split")
        rospy.wait_for_service(name, timeout=10)
        proxy = rospy.ServiceProxy(name, Split)
        resp = proxy(text="find the kaboom", domain="")
        assert not resp.ok and resp.error.startswith("internal error: PanicException")
        resp = proxy(text="go to the kitchen", domain="")
        assert resp.ok and resp.tokens
    finally:
        for s in services:
            s.shutdown()
