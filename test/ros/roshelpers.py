"""What the ROS tests share: talking to a running executive or parse service, stopping nodes."""
import contextlib

import rospy


@contextlib.contextmanager
def parse_service(env, folder, name):
    """A persistent proxy of ``/NAME/parse``, served by an nlu_server on ``folder`` for the block."""
    from robot_nlu.ros.master import start_nlu_server
    from robot_nlu.srv import Parse
    proc = start_nlu_server(env, folder, f"__name:={name}")
    try:
        rospy.wait_for_service(f"/{name}/parse", timeout=60)
        yield rospy.ServiceProxy(f"/{name}/parse", Parse, persistent=True)
    finally:
        proc.terminate()
        proc.wait(10)


class Executive:
    """Talks to a running gpsr_executive as a person and a referee would: instructions in,
    cancels, and what comes back (results, what the robot says, what the skills did)."""

    def __init__(self, name="/gpsr_executive", skills_log="/sim_skills/log"):
        import json
        import queue

        from std_msgs.msg import Empty, String
        self.results, self.says, self.skills = queue.Queue(), queue.Queue(), queue.Queue()
        self._subs = [rospy.Subscriber(f"{name}/result", String, lambda m: self.results.put(json.loads(m.data))),
                      rospy.Subscriber(f"{name}/say", String, lambda m: self.says.put(m.data)),
                      rospy.Subscriber(skills_log, String, lambda m: self.skills.put(json.loads(m.data)))]
        self.pub = rospy.Publisher(f"{name}/instruction", String, queue_size=10)
        self.cancel_pub = rospy.Publisher(f"{name}/cancel", Empty, queue_size=1)
        self._String, self._Empty = String, Empty

    def wait_until_up(self, procs=(), timeout=90):
        import time
        deadline = time.monotonic() + timeout
        while self.pub.get_num_connections() == 0 or self.cancel_pub.get_num_connections() == 0 \
                or any(s.get_num_connections() == 0 for s in self._subs[:2]):
            assert time.monotonic() < deadline, "gpsr_executive did not come up"
            assert all(p.poll() is None for p in procs), "a node died at start"
            time.sleep(0.1)
        time.sleep(0.3)

    def drain(self):
        out = {}
        for key in ("results", "says", "skills"):
            q, out[key] = getattr(self, key), []
            while not q.empty():
                out[key].append(q.get())
        return out

    def publish(self, text):
        self.pub.publish(self._String(data=text))

    def say(self, text, timeout=60):
        """The result of one instruction, with nothing left over from before."""
        self.drain()
        self.publish(text)
        return self.results.get(timeout=timeout)

    def cancel(self):
        self.cancel_pub.publish(self._Empty())

    def close(self):
        for s in self._subs:
            s.unregister()


def stop(procs):
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(15)
        except Exception:  # noqa: BLE001 - a hung node is killed, the test goes on
            p.kill()


class Plant:
    """Unpickling this writes the marker file: the proof that code ran."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        import os
        return (os.system, (f"touch {self.marker}",))


def send_container_init(node, path, states, marker):
    """What smach_viewer's "set initial state" sends, with a pickled Plant as the userdata."""
    import base64
    import pickle
    import time

    from robot_nlu.ros.introspection import smach_msgs_classes
    msgs = smach_msgs_classes()
    pub = rospy.Publisher(f"{node}/smach/container_init", msgs["SmachContainerInitialStatusCmd"], queue_size=1)
    deadline = time.monotonic() + 10
    while pub.get_num_connections() == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert pub.get_num_connections() > 0, f"{node} does not listen on container_init"
    data = base64.b64encode(pickle.dumps({"commands": Plant(marker)}, 2)).decode("ascii")
    pub.publish(msgs["SmachContainerInitialStatusCmd"](path=path, initial_states=states, local_data=data))
    time.sleep(1.0)
    pub.unregister()
