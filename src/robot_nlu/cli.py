"""``python -m robot_nlu …``: argument parsing only; the work is done by the library."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .yamlfile import ConfigError


def _grammar_and_arena(args):
    from .arena import load_arena
    from .domain import load_domain
    from .generator.grammar import load_grammar
    domain = load_domain(args.domain)
    return load_grammar(domain, getattr(args, "grammar", None)), load_arena(args.arena)


def cmd_generate(args) -> int:
    from .generator.dataset import format_statistics, generate, statistics
    from .generator.sampler import SamplerConfig
    from .types import write_jsonl
    grammar, arena = _grammar_and_arena(args)
    t0 = time.perf_counter()
    data = generate(grammar, arena, args.count, args.seed, SamplerConfig(noise_rate=args.noise),
                    prefix=f"{args.domain}/gen")
    elapsed = time.perf_counter() - t0
    if args.out == "-":
        for ins in data:
            sys.stdout.write(json.dumps(ins.to_json(), ensure_ascii=False) + "\n")
    else:
        write_jsonl(args.out, data)
    print(f"generated {len(data)} instructions in {elapsed:.2f} s "
          f"({len(data) / max(elapsed, 1e-9):,.0f}/s)", file=sys.stderr)
    print(format_statistics(statistics(data)), file=sys.stderr)
    return 0


def cmd_dataset(args) -> int:
    from .generator.dataset import DatasetConfig, build_splits, format_statistics, statistics, write_splits
    from .generator.sampler import SamplerConfig
    grammar, arena = _grammar_and_arena(args)
    cfg = DatasetConfig(train=args.train, dev=args.dev, test=args.test, seed=args.seed,
                        sampler=SamplerConfig(noise_rate=args.noise))
    splits = build_splits(grammar, arena, cfg)
    write_splits(splits, args.out)
    for name, data in splits.items():
        print(f"== {name}\n{format_statistics(statistics(data))}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m robot_nlu", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    g = sub.add_parser("generate", help="sample annotated instructions (gold JSONL + token fields)")
    g.add_argument("--domain", default="gpsr")
    g.add_argument("--arena", default="default", help="arena name, YAML file or CompetitionTemplate folder")
    g.add_argument("--grammar", help="grammar YAML (default: config/grammars/DOMAIN.yaml)")
    g.add_argument("--count", type=int, default=1000)
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--noise", type=float, default=0.0, help="ASR-like noise rate on short words")
    g.add_argument("--out", default="-", help="output JSONL file, - for stdout")
    g.set_defaults(func=cmd_generate)

    d = sub.add_parser("dataset", help="write train/dev/test splits with held-out vocabulary and templates")
    d.add_argument("--domain", default="gpsr")
    d.add_argument("--arena", default="default")
    d.add_argument("--grammar")
    d.add_argument("--train", type=int, default=20000)
    d.add_argument("--dev", type=int, default=2000)
    d.add_argument("--test", type=int, default=3000)
    d.add_argument("--seed", type=int, default=13)
    d.add_argument("--noise", type=float, default=0.0)
    d.add_argument("--out", required=True, help="output folder")
    d.set_defaults(func=cmd_dataset)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ConfigError, FileNotFoundError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
