"""``bench competition``: commands of the official GPSR command types parsed, and scored by
evaluation.competition (how much of their vocabulary lands in slots)."""
from __future__ import annotations

import time
from typing import Optional


def bench_competition(model: str, count: int = 1000, seed: Optional[int] = None,
                      arena: Optional[str] = None) -> dict:
    """``count`` commands of the official GPSR command types, parsed: how much of their
    vocabulary lands in slots, and instruction exact match against our annotation. The arena
    is the bundle's training arena unless named (a CompetitionTemplate folder works)."""
    import robot_nlu
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.generator.competition import CompetitionSampler, default_path, load_competition
    from robot_nlu.evaluation.competition import BENCH_SEED, score_competition
    from robot_nlu.evaluation.harness import parse_each
    from robot_nlu.nlu.bundle import train_config
    from robot_nlu.nlu.runtime import tune_for_parsing
    tune_for_parsing(1)
    parser = robot_nlu.open(model)
    seed = BENCH_SEED if seed is None else seed
    if not default_path(parser.domain).is_file():
        raise ValueError(f"{model} is a {parser.domain.name} model; the official command types are GPSR's "
                         f"(no {default_path(parser.domain)})")
    arena_name = arena or train_config(model).get("arena", "default")
    sampler = CompetitionSampler(load_competition(parser.domain), load_arena(arena_name), seed=seed)
    sampled = [sampler.command(f"competition/{i:05d}") for i in range(count)]
    t0 = time.perf_counter()
    predicted, spans = parse_each(parser, [s.instruction.text for s in sampled])
    seconds = time.perf_counter() - t0
    result = score_competition(sampled, predicted, spans, parser.domain).to_json()
    return {"model": model, "arena": str(arena_name), "seed": seed,
            "parse_ms_mean": round(1000 * seconds / max(1, count), 3), **result}
