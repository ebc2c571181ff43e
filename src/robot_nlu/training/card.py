"""The markdown metrics card that ships with every model bundle."""
from __future__ import annotations

import json
from dataclasses import asdict

from robot_nlu.nlu.family import family_named
from robot_nlu.nlu.rejection import ASK_SHARE, FEWEST_SAID
from robot_nlu.training.config import TrainConfig, member_seed
from robot_nlu.training.scores import TrainMetrics



def _fmt(v):
    return "n/a" if v is None else f"{v:.3f}"


def _row(*cells) -> str:
    return "| " + " | ".join(map(str, cells)) + " |"


def _real_data_line(cfg: TrainConfig, sizes: dict) -> str:
    if not cfg.data.real:
        return "Real commands in training: none (generated data only)."
    return (f"Real commands in training: {sizes.get('real_train', 0)} distinct from {', '.join(cfg.data.real)}, "
            f"each {cfg.data.real_repeat} times; {sizes.get('test_real', 0)} more held out for early stopping, "
            "the other-check's calibration and the test_real scores.")


def _templates_line(cfg: TrainConfig) -> str:
    share = cfg.data.heldout_templates
    if share:
        return (f"Held-out templates: {share * 100:g} % of the plain templates of each action and of `other`, "
                "drawn by the seed, never trained on (test_templates).")
    return ("Held-out templates: none; this bundle learns every template of its grammar. How a form never "
            "seen carries over is measured by `python -m robot_nlu bench draws --config CONFIG`, which "
            "trains this config once per seed holding some out.")


def _slurp_line(cfg: TrainConfig, sizes: dict) -> str:
    d = cfg.data
    if not d.slurp_repeat:
        return "Real requests to a voice assistant (SLURP): none."
    return (f"Real requests to a voice assistant (SLURP, CC BY 4.0): {sizes.get('slurp_train', 0)} lines in "
            f"training, each {d.slurp_repeat} times, of every scenario but these, left out of it: "
            f"{', '.join(d.slurp_calibrate) or 'none'} (in dev: where the other-check and its band are "
            f"calibrated), {', '.join(d.slurp_test) or 'none'} (test_slurp: scored only).")


def _said_clause(sizes: dict) -> str:
    if not sizes.get("dev_said"):
        return ""
    return (f", of all phrases and of the {sizes['dev_said']} instructions people said alone "
            f"(on a side with at least {FEWEST_SAID} of their phrases)")


def _band_lines(metrics: TrainMetrics) -> list[str]:
    b = metrics.band
    if not b:
        return []
    return ["", "## Band of doubt", "",
            f"Where the other-check's acceptance ({metrics.rejection_method}) lies between {b['low']:.3f} and "
            f"{b['high']:.3f}, the command carries `closest` and the executive asks a yes/no question before it "
            f"acts or refuses. It is drawn on the calibration phrases (dev), so that the robot asks about "
            f"at most {ASK_SHARE:.0%} of the sure decisions of each side{_said_clause(metrics.sizes)}. "
            f"On the generated test phrases: {_fmt(b['asked_inside'])} of the in-domain and "
            f"{_fmt(b['asked_outside'])} of the out-of-domain phrases are asked about, and "
            f"{_fmt(b['errors_asked'])} of the other-check's wrong decisions."]


def _members(cfg: TrainConfig) -> str:
    count = cfg.training.members
    if count == 1:
        return ""
    seeds = ", ".join(str(member_seed(cfg.seed, k)) for k in range(count))
    return f", {count} networks trained from seeds {seeds} on the same data, their outputs averaged"


def render_card(domain: str, cfg: TrainConfig, metrics: TrainMetrics, command: str) -> str:
    # Unset settings left out, as the config file wrote them.
    embeddings = {k: v for k, v in asdict(cfg.embeddings).items() if v is not None}
    lines = [f"# robot_nlu model card: {domain}", "",
             f"Trained by: `{command or '(library call)'}`", "",
             f"Training time: {metrics.train_seconds} s on this machine; seed {cfg.seed}; "
             f"embeddings {embeddings}; family {cfg.family} ({family_named(cfg.family).summary}){_members(cfg)}; "
             f"approach {cfg.approach}; CRF {cfg.crf}; "
             f"rejection {cfg.rejection} -> {metrics.rejection_method}.", "",
             "Data sizes: " + ", ".join(f"{k} {v}" for k, v in metrics.sizes.items()), "",
             _templates_line(cfg), "", _real_data_line(cfg, metrics.sizes), "", _slurp_line(cfg, metrics.sizes), "",
             "## Scores (evaluator of docs/annotation.md; sets never trained on)", "",
             "False rejection: gold in-domain commands the other-check called out of domain; false "
             "acceptance: gold out-of-domain commands given an action.", "",
             "| set | instructions | instruction EM | action acc | command EM | slot F1 | OOD rejection | referent acc "
             "| split acc | false rejection | false acceptance |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, m in metrics.sets.items():
        lines.append(_row(name, m.instructions, *map(_fmt, m.headline() + (m.false_rejection, m.false_acceptance))))
    lines += ["", "## Out-of-domain rejection on generated test phrases", "",
              "| method | accuracy | other recall | in-domain kept |", "|---|---|---|---|"]
    for method, r in metrics.rejection.items():
        lines.append(_row(method, _fmt(r.accuracy), _fmt(r.other_recall), _fmt(r.inside_kept)))
    lines += _band_lines(metrics)
    lines += ["", "## Config", "", "```json", json.dumps(asdict(cfg), indent=2), "```", ""]
    return "\n".join(lines)
