"""smach as the executive gets it: the real one where installed, else the patched fork."""
from robot_nlu.ros.smach_compat import import_smach


def test_concurrence_runs_on_this_python():
    smach = import_smach()

    class Count(smach.State):
        def __init__(self):
            super().__init__(outcomes=["done"], input_keys=["n"], output_keys=["n"])

        def execute(self, ud):
            return "done"

    cc = smach.Concurrence(outcomes=["ok", "bad"], default_outcome="bad",
                           outcome_map={"ok": {"A": "done", "B": "done"}})
    cc.userdata.n = 0
    with cc:
        smach.Concurrence.add("A", Count())
        smach.Concurrence.add("B", Count())
    assert cc.execute() == "ok"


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
