"""The markdown metrics card that ships with every model bundle."""
from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path


def _fmt(v):
    return "n/a" if v is None else f"{v:.3f}"


def write_card(path: Path, domain: str, cfg, metrics: dict, command: str) -> None:
    lines = [f"# robot_nlu model card: {domain}", "",
             f"Trained by: `{command or '(library call)'}`", "",
             f"Training time: {metrics['train_seconds']} s on this machine; seed {cfg.seed}; "
             f"embeddings {cfg.embeddings}; approach {cfg.approach}; CRF {cfg.crf}; "
             f"rejection {cfg.rejection} -> {metrics.get('rejection_method', cfg.rejection)}.", "",
             "Data sizes: " + ", ".join(f"{k} {v}" for k, v in metrics["sizes"].items()), "",
             "## Scores (evaluator of shared/docs/annotation.md; sets never trained on)", "",
             "| set | instructions | instruction EM | action acc | command EM | slot F1 | OOD rejection | referent acc | split acc |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, m in metrics["sets"].items():
        lines.append(f"| {name} | {m['instructions']} | {_fmt(m['instruction_exact_match'])} | "
                     f"{_fmt(m['action_accuracy'])} | {_fmt(m['command_exact_match'])} | {_fmt(m['slot_f1'])} | "
                     f"{_fmt(m['ood_rejection'])} | {_fmt(m['referent_accuracy'])} | {_fmt(m['split_accuracy'])} |")
    lines += ["", "## Out-of-domain rejection on generated test phrases", "",
              "| method | accuracy | other recall | in-domain kept |", "|---|---|---|---|"]
    for method, r in metrics["rejection"].items():
        lines.append(f"| {method} | {_fmt(r['accuracy'])} | {_fmt(r['other_recall'])} | {_fmt(r['inside_kept'])} |")
    lines += ["", "## Config", "", "```json", json.dumps(asdict(cfg), indent=2), "```", ""]
    path.write_text("\n".join(lines))
