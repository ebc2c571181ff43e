"""nlu_server: the Parse service, one service per parser stage, and a text topic."""
from __future__ import annotations

import json

import rospy
from std_msgs.msg import String

import robot_nlu
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.nlu.bundle import BundleError
from robot_nlu.nlu.opening import arena_for
from robot_nlu.nlu.runtime import limit_malloc_arenas, tune_for_parsing
from robot_nlu.nlu.limits import STOPPING, preview
from robot_nlu.nlu.stages import LocalStages
from robot_nlu.paths import model_folder
from robot_nlu.ros.convert import bounded, bounded_message, parse_handler, safe_parse, too_big
from robot_nlu.ros.master_watch import watch_master
from robot_nlu.ros.stages import serve_stages
from robot_nlu.srv import Parse


def main():
    limit_malloc_arenas()
    rospy.init_node("robot_nlu")
    domain = rospy.get_param("~domain", "gpsr")
    model = model_folder(rospy.get_param("~model", ""), domain)
    extra = rospy.get_param("~extra_models", {})  # {"fbm3": "/path/to/models/fbm3"}
    threads = rospy.get_param("~threads", 1)
    tune_for_parsing(threads)
    models = {domain: model, **extra}
    try:
        arena = rospy.get_param("~arena", "")  # the robot's semantic map; "none": no grounding
        parsers = {}
        for d, path in models.items():
            found, note = arena_for(arena, path)
            parsers[d] = robot_nlu.open(path, arena=found, threads=threads)
            rospy.loginfo("robot_nlu: %s slots grounded: %s", d, note)
    except (BundleError, ConfigError) as exc:
        rospy.logfatal("robot_nlu cannot start: %s", exc)
        raise SystemExit(1)
    stages = LocalStages(parsers, domain)
    rospy.Service("~parse", bounded(Parse), parse_handler(stages.parse))
    serve_stages(stages)
    pub = rospy.Publisher("~commands", String, queue_size=10)

    def on_text(msg: String):
        # Topic-based robots get the same answer as the service, as JSON; a text over the
        # limit is answered with its prefix, never parsed or echoed whole.
        try:
            if too_big(msg):
                commands, ok, error = [], False, too_big(msg)
            else:
                commands, ok, error = safe_parse(stages.parse, msg.data)
            pub.publish(String(data=json.dumps({"text": preview(msg.data), "ok": ok, "error": error,
                                                "commands": [c.to_json() for c in commands]})))
        except STOPPING:
            raise
        except BaseException as exc:  # noqa: B036 - the subscriber thread must live on
            rospy.logerr("robot_nlu: could not answer on ~commands: %s", preview(repr(exc)))
    rospy.Subscriber("~text", bounded_message(String), on_text, queue_size=10)
    watch_master()
    rospy.loginfo("robot_nlu ready: %s on %s (domains: %s)", rospy.resolve_name("~parse"), model,
                  ", ".join(sorted(parsers)))
    rospy.spin()
