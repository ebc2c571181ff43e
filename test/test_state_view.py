"""The live view's model: what the introspection topics say, drawn and summed up, with the
network's pickled userdata read as plain values only."""
import base64
import pickle

from robot_nlu.executive.state_view import Container, StateView, layout_svg, plain_userdata


class Plant:
    """Unpickling this would write the marker file: the proof that code ran."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        import os
        return (os.system, (f"touch {self.marker}",))


def _pickled(value):
    return base64.b64encode(pickle.dumps(value, 2)).decode("ascii")


def test_plain_userdata_is_shown_in_short_form():
    shown = plain_userdata(_pickled({"instruction": "go to the kitchen", "scores": [0.5] * 200, "n": 3}))
    assert shown["instruction"] == '"go to the kitchen"' and shown["n"] == "3"
    assert len(shown["scores"]) <= 120 and shown["scores"].endswith("…")


def test_userdata_that_would_run_code_is_refused_not_loaded(tmp_path):
    marker = tmp_path / "pwned"
    shown = plain_userdata(_pickled({"commands": Plant(marker)}))
    assert list(shown) == ["(userdata)"] and "not shown" in shown["(userdata)"]
    assert not marker.exists()


def test_garbage_and_huge_userdata_are_said_to_be_so():
    assert "not shown" in plain_userdata("not base64 at all!")["(userdata)"]
    assert "not shown" in plain_userdata(_pickled(["a", "list"]))["(userdata)"]
    assert "not shown" in plain_userdata("A" * (3 << 20))["(userdata)"]


def test_the_view_draws_the_states_and_marks_the_active_one():
    view = StateView()
    view.on_structure("/ex", "/SM", ["Listen", "Split", "Done"], ["Listen", "Split", "Done"],
                      ["Split", "Done", "Listen"], ["heard", "split", "done"], ["preempted"])
    view.on_status("/ex", "/SM", ["Split"], _pickled({"instruction": "find a coke"}))
    container, = view.status()["containers"]
    assert container["path"] == "/ex:/SM" and container["active"] == ["Split"]
    assert container["active_ids"] == ["state1"] and container["userdata"] == {"instruction": '"find a coke"'}
    svg = view.svg("/ex:/SM")
    assert svg.startswith("<svg") and 'id="state1"' in svg and ">Split<" in svg and ">heard<" in svg
    assert view.svg("/ex:/SM") is svg  # laid out once per structure
    assert view.svg("/nobody:/SM") is None


def test_a_structure_change_is_a_new_version():
    view = StateView()
    view.on_structure("/ex", "/SM", ["A"], [], [], [], [])
    view.on_structure("/ex", "/SM", ["A"], [], [], [], [])
    assert view.status()["containers"][0]["version"] == 1
    view.on_structure("/ex", "/SM", ["A", "B"], ["A"], ["B"], ["go"], [])
    assert view.status()["containers"][0]["version"] == 2


def test_names_that_would_break_the_graph_are_quoted():
    svg = layout_svg(Container(path="p", children=['say "hi"\\', "B"], edges=[("go\n", 'say "hi"\\', "B")]).to_dot())
    assert svg.startswith("<svg") and "say &quot;hi&quot;" in svg


def test_a_small_pickle_of_shared_references_stays_small_and_fast():
    import time
    value = []
    for _ in range(7):  # ten references to the level below, seven levels: 10**7 leaves as text
        value = [value] * 10
    cyclic = []
    cyclic.append(cyclic)
    data = _pickled({"shared": value, "cyclic": cyclic, "huge": 10 ** 5000, "deep": [[[[[[[[1]]]]]]]]})
    assert len(data) < 4000  # the 5000-digit integer is most of it
    t0 = time.perf_counter()
    shown = plain_userdata(data)
    assert time.perf_counter() - t0 < 1.0
    assert all(len(v) <= 120 for v in shown.values()) and "…" in shown["cyclic"]
    assert "bit integer" in shown["huge"] and "…" in shown["deep"]


def test_the_active_state_follows_whatever_the_userdata_holds():
    view = StateView()
    view.on_structure("/ex", "/SM", ["A", "B"], ["A"], ["B"], ["go"], [])
    view.on_status("/ex", "/SM", ["A"], _pickled({"x": 1}))
    view.on_status("/ex", "/SM", ["B"], "garbage that is not base64 !")
    assert view.status()["containers"][0]["active"] == ["B"]
