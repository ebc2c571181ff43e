"""``bench parse-soak``: distinct parses in one process for minutes, and how its resident
memory grows once warm."""
from __future__ import annotations

import os
import random
import time


def _current_rss_mb() -> float:
    """This process's resident memory now (not its peak), from /proc."""
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


def soak_instructions(domain, seed: int = 0):
    """Endless distinct instructions: generated ones, each with a made-up word put in (a name
    no cache has seen), so that every cache keyed by words meets new keys all along."""
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.generator.dataset import generate
    from robot_nlu.data.generator.grammar import load_grammar
    rng = random.Random(seed)
    texts = [ins.text for ins in generate(load_grammar(domain), load_arena("default"), 2000, seed)]
    letters = "bcdfghjklmnpqrstvwxz"
    while True:
        words = rng.choice(texts).split()
        new = "".join(rng.choice(letters) + rng.choice("aeiou") for _ in range(rng.randint(2, 4)))
        words.insert(rng.randint(0, len(words)), new)
        yield " ".join(words)


def bench_parse_soak(model: str, seconds: float = 600, warmup: float = 60, seed: int = 0) -> dict:
    """Distinct parses in this process for ``warmup`` seconds, then for ``seconds`` more: the
    resident memory after the warm-up, every minute of the run, and its growth (within 5 MB
    when every cache is bounded)."""
    import robot_nlu
    from robot_nlu.nlu.runtime import tune_for_parsing
    tune_for_parsing(1)
    parser = robot_nlu.open(model, arena="")
    texts = soak_instructions(parser.domain, seed)
    parses = 0

    def run_for(limit: float) -> None:
        nonlocal parses
        end = time.monotonic() + limit
        while time.monotonic() < end:
            parser.parse(next(texts))
            parses += 1
    run_for(warmup)
    warm_parses, start = parses, _current_rss_mb()
    samples = []
    t0 = time.monotonic()
    while time.monotonic() - t0 < seconds:
        run_for(min(60.0, seconds - (time.monotonic() - t0)))
        samples.append(round(_current_rss_mb(), 1))
    end = _current_rss_mb()
    return {"model": model, "warmup_seconds": warmup, "seconds": seconds, "warmup_parses": warm_parses,
            "parses": parses - warm_parses, "rss_mb_after_warmup": round(start, 1),
            "rss_mb_per_minute": samples, "rss_mb_end": round(end, 1),
            "rss_growth_mb": round(end - start, 1), "rss_growth_max_mb": round(max(samples + [end]) - start, 1)}
