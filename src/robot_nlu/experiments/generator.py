"""``bench generator``: how fast the generator samples annotated instructions, and how varied
they come out."""
from __future__ import annotations

import time


def bench_generator(count: int = 100000, domain: str = "gpsr", seed: int = 0) -> dict:
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.domain import load_domain
    from robot_nlu.data.generator.dataset import generate
    from robot_nlu.data.generator.dataset import statistics as stats
    from robot_nlu.data.generator.grammar import load_grammar
    grammar = load_grammar(load_domain(domain))
    arena = load_arena("default")
    t0 = time.perf_counter()
    data = generate(grammar, arena, count, seed)
    seconds = time.perf_counter() - t0
    s = stats(data)
    return {"domain": domain, "instructions": count, "seconds": round(seconds, 2),
            "per_second": round(count / seconds), "unique_share": round(s["unique_share"], 4),
            "actions": s["actions"], "slots": s["slots"]}
