"""``bench draws``: how much one held-out draw's score is worth, from one training config
trained once per seed."""
from __future__ import annotations

import statistics
import sys
from pathlib import Path
from typing import Optional


def bench_draws(config: str, seeds: list[int], keep: Optional[str] = None, progress: bool = False) -> dict:
    """One training config trained once per seed: each seed draws its own held-out templates (and
    its own generated data), so the spread of the held-out-template score over seeds says how much
    one draw's figure is worth. A config that learns every template (heldout_templates 0) is
    trained here holding out the generator's usual share, since a draw is what is measured.
    ``keep``: a folder for the bundles (seed<N>/), else they are dropped."""
    import tempfile
    from dataclasses import replace

    from robot_nlu.data.domain import load_domain
    from robot_nlu.data.generator.dataset import HELDOUT_TEMPLATES, heldout_template_ids
    from robot_nlu.data.generator.grammar import load_grammar
    from robot_nlu.evaluation.devsets import real_dev_sets
    from robot_nlu.training.config import TrainConfig
    from robot_nlu.training.examples import dataset_config
    from robot_nlu.training.train import train
    seeds = list(dict.fromkeys(seeds))
    runs = {}
    for seed in seeds:
        cfg = TrainConfig.load(config, seed=seed)
        share = cfg.data.heldout_templates or HELDOUT_TEMPLATES
        cfg.data = replace(cfg.data, heldout_templates=share)
        domain = load_domain(cfg.domain)
        data = dataset_config(cfg)
        held = heldout_template_ids(load_grammar(domain), data.heldout_templates, data.seed)
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(keep) / f"seed{seed}" if keep else Path(tmp) / "bundle"
            # The command that trains this one bundle again (bench draws is a loop over it).
            m = train(cfg, out, progress=progress, command=f"python -m robot_nlu train --config {config}"
                      f" --seed {seed} --heldout-templates {share} --out {out}", evaluate_on=real_dev_sets(domain))
        runs[seed] = {"train_seconds": m.train_seconds, "heldout_share": share, "held_out": sorted(held),
                      "sets": {name: s.summary() for name, s in m.sets.items()}}
        print(f"seed {seed}: {m.train_seconds} s, held-out templates instruction EM "
              f"{runs[seed]['sets']['test_templates']['instruction_exact_match']}", file=sys.stderr, flush=True)
    spread = {}
    for name in runs[seeds[0]]["sets"]:
        values = [runs[s]["sets"][name]["instruction_exact_match"] for s in seeds]
        spread[name] = {"mean": round(statistics.fmean(values), 4),
                        "sd": round(statistics.stdev(values), 4) if len(values) > 1 else 0.0,
                        "min": min(values), "max": max(values)}
    return {"config": str(config), "seeds": list(seeds), "instruction_exact_match": spread, "runs": runs}
