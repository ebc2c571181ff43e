"""The other-check: real requests it learns to refuse (SLURP, by scenario), the boundary it
draws on held-out scenarios, and the band of doubt in which the robot asks first."""
import json

import numpy as np
import pytest

from robot_nlu.data.domain import load_domain
from robot_nlu.data.slurp import load_slurp, scenarios_of
from robot_nlu.nlu.rejection import ASK_SHARE, TARGET_ACCEPTANCE, OtherRejector, acceptance_threshold
from robot_nlu.training.config import TrainConfig
from robot_nlu.training.examples import said_by_people, slurp_splits

GPSR, FBM3 = load_domain("gpsr"), load_domain("fbm3")


def test_slurp_lines_are_out_of_domain_unless_listed_as_robot_commands():
    lines = {line.instruction.text: line for line in load_slurp(GPSR)}
    assert len(lines) > 1900 and len(scenarios_of(list(lines.values()))) == 18
    order = lines["order me chinese food"]
    assert (order.scenario, [c.action for c in order.instruction.commands]) == ("takeaway", ["other"])
    assert order.instruction.tags == ["O"] * 4 and order.instruction.spans == [(0, 4)]
    time = lines["tell me what time it is"].instruction
    assert [(c.action, c.slot_values()) for c in time.commands] == [
        ("tell", {"what_to_tell": "what time it is", "person": "me"})]
    assert time.tags == ["O", "B-person", "B-what_to_tell", "I-what_to_tell", "I-what_to_tell", "I-what_to_tell"]
    # tell has no FBM3 frame; a wish for a coffee is BRINGING there
    fbm3 = {line.instruction.text: line.instruction for line in load_slurp(FBM3)}
    assert [c.action for c in fbm3["tell me what time it is"].commands] == ["OTHER"]
    assert fbm3["can i have an espresso please"].commands[0].slot_values() == {"theme": "an espresso"}


def test_training_leaves_whole_scenarios_out_for_calibration_and_scoring():
    cfg = TrainConfig(domain="gpsr")
    cfg.data.slurp_repeat, cfg.data.slurp_calibrate, cfg.data.slurp_test = 2, ["music", "alarm"], ["cooking"]
    splits = slurp_splits(cfg, GPSR)
    by_id = {line.instruction.id: line.scenario for line in load_slurp(GPSR)}
    assert {by_id[i.id] for i in splits["train"]}.isdisjoint({"music", "alarm", "cooking"})
    assert len(splits["train"]) == 2 * len(splits["slurp_train"])
    assert {by_id[i.id] for i in splits["dev"]} == {"music", "alarm"}
    assert {by_id[i.id] for i in splits["test_slurp"]} == {"cooking"}
    # The band of doubt knows which calibration phrases people said, one flag per command.
    # The same calibration lines read again: equal text and ids, other objects, not said in dev.
    copies = [line.instruction for line in load_slurp(GPSR) if line.scenario == "music"][:3]
    assert {i.id for i in copies} <= {i.id for i in splits["dev"]}
    flags = said_by_people(copies + splits["dev"], splits["dev"])
    assert len(flags) == sum(len(i.commands) for i in copies + splits["dev"])
    assert not flags[:sum(len(i.commands) for i in copies)].any() and flags[-1]
    cfg.data.slurp_test = ["music"]
    with pytest.raises(ValueError, match="both name music"):
        slurp_splits(cfg, GPSR)
    cfg.data.slurp_test = ["weddings"]
    with pytest.raises(ValueError, match="'weddings' is no SLURP scenario"):
        slurp_splits(cfg, GPSR)


def scores_of(margins, n_actions=3):
    """Detector score rows whose best in-domain score beats `other` by each margin."""
    rows = np.full((len(margins), n_actions + 1), -10.0)
    rows[:, 0], rows[:, n_actions] = margins, 0.0
    return rows


def test_the_margin_method_moves_the_boundary_until_few_requests_of_held_out_kinds_pass():
    # Out-of-domain requests whose `other` score is second by a little: the plain class
    # decision accepts a fifth of them; the calibrated cut lets at most its target through,
    # and accepts every in-domain phrase above it.
    inside, outside = np.linspace(1.0, 6.0, 200), np.linspace(-3.0, 0.8, 100)
    is_other = np.r_[np.zeros(200, bool), np.ones(100, bool)]
    scores = scores_of(np.r_[inside, outside])
    cut = acceptance_threshold(np.r_[inside, outside], is_other)
    assert (outside > cut).mean() <= TARGET_ACCEPTANCE and 0.7 < cut < 0.8
    rejector = OtherRejector(3, "margin").fit(scores, is_other)
    accepted = ~rejector.reject(scores)
    assert accepted[~is_other].all() and accepted[is_other].mean() <= TARGET_ACCEPTANCE
    assert OtherRejector(3, "class").fit(scores, is_other).reject(scores)[is_other].mean() < 0.8


def test_the_band_of_doubt_asks_about_few_sure_decisions_and_survives_saving(tmp_path):
    rng = np.random.default_rng(0)
    inside, outside = rng.normal(3.0, 1.5, 400), rng.normal(-3.0, 1.5, 400)
    is_other = np.r_[np.zeros(400, bool), np.ones(400, bool)]
    scores = scores_of(np.r_[inside, outside])
    rejector = OtherRejector(3, "class").fit(scores, is_other)
    low, high = rejector.band
    assert low < 0 < high
    acceptance = rejector.acceptance(scores)
    asked = rejector.unsure(acceptance)
    assert asked[~is_other & (acceptance > 0)].mean() <= ASK_SHARE + 0.01
    assert asked[is_other & (acceptance <= 0)].mean() <= ASK_SHARE + 0.01
    rejector.save(tmp_path)
    again = OtherRejector.load(tmp_path)
    assert again.band == rejector.band and again.unsure(acceptance).tolist() == asked.tolist()
    meta = json.loads((tmp_path / "rejector.json").read_text())
    meta["band"] = [0.5, 1.0]  # not around the boundary
    (tmp_path / "rejector.json").write_text(json.dumps(meta))
    with pytest.raises(ValueError, match="'band' two numbers"):
        OtherRejector.load(tmp_path)


def test_the_band_asks_about_few_of_what_people_said_though_generated_phrases_are_surer():
    rng = np.random.default_rng(1)
    generated, people = rng.normal(8.0, 1.5, 1500), rng.normal(3.0, 1.5, 60)
    outside = rng.normal(-4.0, 1.5, 400)
    acceptance = np.r_[generated, people, outside]
    is_other = np.r_[np.zeros(1560, bool), np.ones(400, bool)]
    said = np.r_[np.zeros(1500, bool), np.ones(60, bool), np.zeros(400, bool)]
    scores = scores_of(acceptance)
    careless = OtherRejector(3, "class").fit(scores, is_other)
    rejector = OtherRejector(3, "class").fit(scores, is_other, said=said)
    accepted_people = people[people > 0]

    def asked(r):
        return float(r.unsure(accepted_people).mean())
    assert asked(careless) > 0.5 and asked(rejector) <= ASK_SHARE + 0.02
    assert rejector.band[0] == careless.band[0]  # people said no out-of-domain phrase here
    # A handful said is no evidence: the band stays as all phrases draw it.
    few = said & (np.cumsum(said) <= 5)
    assert OtherRejector(3, "class").fit(scores, is_other, said=few).band == careless.band


def test_the_band_refuses_without_asking_what_people_asked_for_out_of_the_repertoire():
    # Real requests lie nearer the cut than generated out-of-domain phrases.
    rng = np.random.default_rng(2)
    inside, generated, requests = rng.normal(5.0, 1.5, 800), rng.normal(-8.0, 1.5, 800), rng.normal(-1.0, 0.5, 60)
    acceptance = np.r_[inside, generated, requests]
    is_other = np.r_[np.zeros(800, bool), np.ones(860, bool)]
    said = np.r_[np.zeros(1600, bool), np.ones(60, bool)]
    scores = scores_of(acceptance)
    careless = OtherRejector(3, "class").fit(scores, is_other)
    rejector = OtherRejector(3, "class").fit(scores, is_other, said=said)
    refused = requests[requests <= 0]
    assert careless.unsure(refused).mean() > 0.5
    assert rejector.band[0] > careless.band[0] and rejector.unsure(refused).mean() <= ASK_SHARE + 0.02
    assert rejector.band[1] == careless.band[1]


def test_plain_commands_are_said_with_every_word_of_the_arena():
    from robot_nlu.data.arena import load_arena
    from robot_nlu.experiments.refusal import load_plain_forms, plain_commands
    lists = load_arena("default").lists()
    said = plain_commands(["put the {object} on the {placement}"], lists)["put the {object} on the {placement}"]
    assert len(said) == len(lists["object"])
    assert said[0] == f"put the {lists['object'][0]} on the {lists['placement'][0]}"
    assert said[1] == f"put the {lists['object'][1]} on the {lists['placement'][1 % len(lists['placement'])]}"
    for domain in ("gpsr", "fbm3"):
        assert plain_commands(load_plain_forms(domain), lists)
    with pytest.raises(ValueError, match="no arena list 'spaceship'"):
        plain_commands(["fly the {spaceship}"], lists)
    assert plain_commands(["follow {name}"], {**lists, "name": ()}) == {}  # an arena without people


def test_bench_refusal_says_how_often_plain_commands_are_refused_or_asked_about(tiny):
    from robot_nlu.experiments.refusal import bench_refusal, refusal_markdown
    path, _, _ = tiny
    plain = bench_refusal(str(path))["plain"]
    assert plain["all"]["commands"] == sum(r["commands"] for form, r in plain.items() if form != "all") > 0
    forms = [r for form, r in plain.items() if form != "all"]
    for share in ("refused", "asked"):
        weighted = sum(r[share] * r["commands"] for r in forms) / plain["all"]["commands"]
        assert abs(plain["all"][share] - weighted) < 1e-3 and 0 <= plain["all"][share] <= 1
    assert "| `find the {object}` |" in refusal_markdown({"model": "m", "slurp": {}, "slurp_by_role": {},
                                                           "commands": {}, "plain": plain})
