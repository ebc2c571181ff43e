"""``bench split``: the learned splitter against the dependency (spaCy) splitter, by split
accuracy and end to end."""
from __future__ import annotations

import time
from pathlib import Path


def bench_split(model: str, gold_files: list[str], generated: int = 600, seed: int = 99) -> dict:
    """Split accuracy and end-to-end scores of the learned and the dependency splitter."""
    import robot_nlu
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.generator.dataset import generate
    from robot_nlu.data.generator.grammar import load_grammar
    from robot_nlu.data.records import read_jsonl
    from robot_nlu.evaluation.harness import evaluate_parser
    from robot_nlu.nlu.splitting import DependencySplitter
    parser = robot_nlu.open(model)
    sets = {"generated": generate(load_grammar(parser.domain), load_arena("default").split(0.2, 1)[1],
                                  generated, seed, prefix="bench")}
    for f in gold_files:
        sets[Path(f).stem] = read_jsonl(f)
    dependency = DependencySplitter()
    out = {}
    for name, splitter in (("learned", None), ("dependency", dependency)):
        parser.use_splitter(splitter)
        for set_name, gold in sets.items():
            t0 = time.perf_counter()
            m = evaluate_parser(parser, gold)
            out[f"{name}/{set_name}"] = {
                "split_accuracy": round(m.split_accuracy, 4),
                "instruction_exact_match": round(m.instruction_exact_match, 4),
                "referent_accuracy": None if m.referent_accuracy is None else round(m.referent_accuracy, 4),
                "ms_per_instruction": round((time.perf_counter() - t0) * 1000 / len(gold), 2)}
    parser.use_splitter(None)
    return out
