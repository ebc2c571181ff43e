"""smach as the executive gets it: the real one where installed, else the fork."""
from robot_nlu.ros.smach_compat import import_smach


def test_state_machine_userdata_and_introspection_queries():
    smach = import_smach()
    sm = smach.StateMachine(outcomes=["end"])
    sm.userdata.x = 1
    with sm:
        smach.StateMachine.add("ONE", smach.CBState(lambda ud: "next", outcomes=["next"]), transitions={"next": "TWO"})
        smach.StateMachine.add("TWO", smach.CBState(lambda ud: "end", outcomes=["end"]))
    assert sm.execute() == "end"
    assert set(sm.get_children()) == {"ONE", "TWO"}
    assert ("next", "ONE", "TWO") in list(sm.get_internal_edges())


def test_introspection_messages_are_noetics_smach_msgs():
    """Against the .msg text recorded from noetic-devel, not against the module's own
    definitions: a changed field type changes the md5sum and smach_viewer would not connect."""
    import genpy.dynamic
    from std_msgs.msg import Header

    from robot_nlu.paths import package_root
    from robot_nlu.ros.introspection import MD5, smach_msgs_classes
    header = "\n" + "=" * 80 + "\nMSG: std_msgs/Header\n" + Header._full_text
    recorded = {}
    for path in sorted((package_root() / "test" / "data" / "smach_msgs").glob("*.msg")):
        text = path.read_text() + (header if "Header header" in path.read_text() else "")
        recorded[path.stem] = genpy.dynamic.generate_dynamic(f"smach_msgs/{path.stem}", text)[
            f"smach_msgs/{path.stem}"]._md5sum
    ours = {name: cls._md5sum for name, cls in smach_msgs_classes().items()}
    assert recorded == ours == MD5
    try:
        from smach_msgs import msg as installed
    except ImportError:
        return
    assert {name: getattr(installed, name)._md5sum for name in ours} == ours
