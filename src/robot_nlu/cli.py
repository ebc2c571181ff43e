"""``python -m robot_nlu …``: argument parsing only; the work is done by the library."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import robot_nlu
from robot_nlu.data.yamlfile import ConfigError
from robot_nlu.nlu.limits import STOPPING


def _grammar_and_arena(args):
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.domain import load_domain
    from robot_nlu.data.generator.grammar import load_grammar
    domain = load_domain(args.domain)
    return load_grammar(domain, getattr(args, "grammar", None)), load_arena(args.arena)


def cmd_generate(args) -> int:
    from robot_nlu.data.generator.dataset import format_statistics, generate, statistics
    from robot_nlu.data.generator.sampler import SamplerConfig
    from robot_nlu.data.records import write_jsonl
    t0 = time.perf_counter()
    if args.competition:
        from dataclasses import replace

        from robot_nlu.data.arena import load_arena
        from robot_nlu.data.domain import load_domain
        from robot_nlu.data.generator.competition import COMPETITION_SAMPLING, CompetitionSampler, load_competition
        domain = load_domain(args.domain)
        sampler = CompetitionSampler(load_competition(domain, args.grammar), load_arena(args.arena), args.seed,
                                     replace(COMPETITION_SAMPLING, noise_rate=args.noise))
        data = []
        for i in range(args.count):
            command = sampler.command()
            command.instruction.id = f"{args.domain}/competition/{i:06d}/{command.type}"
            data.append(command.instruction)
    else:
        grammar, arena = _grammar_and_arena(args)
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
    from robot_nlu.data.generator.dataset import (DatasetConfig, build_splits, format_statistics, statistics,
                                                  write_splits)
    from robot_nlu.data.generator.sampler import SamplerConfig
    grammar, arena = _grammar_and_arena(args)
    cfg = DatasetConfig(train=args.train, dev=args.dev, test=args.test, seed=args.seed,
                        sampler=SamplerConfig(noise_rate=args.noise))
    splits = build_splits(grammar, arena, cfg)
    write_splits(splits, args.out)
    for name, data in splits.items():
        print(f"== {name}\n{format_statistics(statistics(data))}")
    return 0


def _default_model(domain: str) -> str:
    from robot_nlu.paths import models_dir
    return str(models_dir() / domain)


def cmd_train(args) -> int:
    from dataclasses import replace

    from robot_nlu.data.records import read_jsonl
    from robot_nlu.paths import config_dir
    from robot_nlu.training.config import TrainConfig
    from robot_nlu.training.train import train
    config = args.config or str(config_dir() / "train" / f"{args.domain or 'gpsr'}.yaml")
    cfg = TrainConfig.load(config, domain=args.domain, arena=args.arena, seed=args.seed)
    if args.train_size:
        cfg.data = replace(cfg.data, train=args.train_size)
    if args.epochs:
        cfg.training = replace(cfg.training, epochs=args.epochs)
    if args.heldout_templates is not None:
        cfg.data = replace(cfg.data, heldout_templates=args.heldout_templates)
    if args.eval is None:
        from robot_nlu.data.domain import load_domain
        from robot_nlu.evaluation.devsets import real_dev_sets
        gold = real_dev_sets(load_domain(cfg.domain))
    else:
        gold = {Path(f).stem: read_jsonl(f) for f in args.eval}
    command = args.record_command or "python -m robot_nlu " + " ".join(args.argv)
    metrics = train(cfg, args.out, progress=not args.quiet, command=command, evaluate_on=gold)
    print(f"trained {cfg.domain} in {metrics.train_seconds} s -> {args.out}")
    print(_score_table(metrics.sets))
    return 0


_SCORE_COLUMNS = ("instr EM", "action", "cmd EM", "slot F1", "OOD rej", "referent", "split")  # headline() order


def _score_table(sets: dict) -> str:
    """One row of headline scores per named set of ``Metrics``."""
    width = max([len(n) for n in sets] + [4])
    lines = [f"{'set':<{width}} {'n':>5} " + " ".join(f"{c:>9}" for c in _SCORE_COLUMNS)]
    for name, m in sets.items():
        vals = " ".join(f"{'n/a':>9}" if v is None else f"{v:>9.3f}" for v in m.headline())
        lines.append(f"{name:<{width}} {m.instructions:>5} {vals}")
    return "\n".join(lines)


def cmd_evaluate(args) -> int:
    from robot_nlu.data.records import read_jsonl
    from robot_nlu.evaluation.harness import evaluate_parser, evaluate_parser_by_label
    from robot_nlu.nlu.runtime import tune_for_parsing
    from robot_nlu.training.heldout import default_sets
    tune_for_parsing(1)
    parser = robot_nlu.open(args.model)
    if args.gold:
        sets, traces = {Path(f).stem: read_jsonl(f) for f in args.gold}, {}
    else:
        sets, traces = default_sets(args.model, parser.domain)
    results, by_template = {}, {}
    for name, gold in sets.items():
        if name in traces:
            results[name], by_template[name] = evaluate_parser_by_label(parser, gold, traces[name], args.strict)
        else:
            results[name] = evaluate_parser(parser, gold, strict=args.strict)
    print(_score_table(results))
    for name, m in results.items():
        print(f"\n== {name}: per slot")
        for slot, s in m.per_slot.items():
            print(f"  {slot:<14} precision {s.precision:.3f} recall {s.recall:.3f} support {s.support}")
        print(f"== {name}: false rejection {_rate(m.false_rejection)}, false acceptance {_rate(m.false_acceptance)}")
        print(f"== {name}: action confusion (gold -> predicted)")
        for (gold_a, pred_a), count in m.confusion.items():
            if gold_a != pred_a:
                print(f"  {gold_a} -> {pred_a}: {count}")
        if name in by_template:
            print(f"== {name}: command EM per held-out template, worst first (its kin in training carry it over, or not)")
            for tid, (right, n) in sorted(by_template[name].items(), key=lambda kv: (kv[1][0] / kv[1][1], kv[0])):
                print(f"  {tid:<14} {right / n:.3f}  ({right} of {n})")
        print(f"== {name}: {len(m.failures)} failing instructions" + (" (first 25)" if len(m.failures) > 25 else ""))
        for f in m.failures[:25]:
            print(f"  {f.id}: {f.text}\n    gold: {_cfr(f.gold)}\n    pred: {_cfr(f.predicted)}")
    if args.json:
        out = {name: m.to_json() for name, m in results.items()}
        for name, tally in by_template.items():
            out[name]["by_template"] = {tid: {"right": r, "commands": n} for tid, (r, n) in sorted(tally.items())}
        Path(args.json).write_text(json.dumps(out, indent=2))
    if args.failures:
        with open(args.failures, "w", encoding="utf-8") as fh:
            for name, m in results.items():
                templates = {ins.id: ids for ins, ids in zip(sets[name], traces.get(name, ()))}
                for f in m.failures:
                    row = {"set": name, "id": f.id, "text": f.text, "gold": _cfr(f.gold),
                           "predicted": _cfr(f.predicted), "gold_commands": f.gold,
                           "predicted_commands": f.predicted}
                    if f.id in templates:
                        row["templates"] = templates[f.id]
                    fh.write(json.dumps(row, ensure_ascii=False) + "\n")
        print(f"\n{sum(len(m.failures) for m in results.values())} failing instructions -> {args.failures}")
    return 0


def _rate(value) -> str:
    return "n/a" if value is None else f"{value:.3f}"


def _cfr(gold_commands: list) -> str:
    from robot_nlu.data.records import Command
    from robot_nlu.speech.fbm3 import cfr
    return cfr([Command.from_gold(c) for c in gold_commands])


def cmd_parse(args) -> int:
    from robot_nlu.nlu.lines import input_lines, json_line, parse_line
    from robot_nlu.nlu.runtime import tune_for_parsing
    from robot_nlu.speech.fbm3 import cfr
    if sys.stdin is None and not args.input:
        raise ValueError("no input: stdin is closed; give --input FILE")
    source = open(args.input, "rb") if args.input else sys.stdin.buffer  # before the slow load
    with source:
        tune_for_parsing(1)
        model = args.model or _default_model(args.domain)
        parser = robot_nlu.open(model, arena=args.arena or "")
        # UTF-8 out whatever the locale: the text came in as UTF-8 (or U+FFFD where it was not).
        if hasattr(sys.stdout, "reconfigure"):
            sys.stdout.reconfigure(encoding="utf-8", errors="replace")
        for text in input_lines(source):
            commands, out = parse_line(parser, text)
            sys.stdout.write((cfr(commands) if args.format == "cfr" else json_line(out)) + "\n")
            sys.stdout.flush()
    return 0


def _speech_grid(args) -> dict:
    from robot_nlu.experiments import speech_grid
    from robot_nlu.paths import data_dir
    gold = args.gold or [str(data_dir() / "gpsr_dev.jsonl"), str(data_dir() / "fbm3_huric_rockin1.jsonl")]
    settings = [speech_grid.Recogniser.parse(a) for a in args.asr]
    result = speech_grid.run_grid(gold, {"gpsr": _default_model("gpsr"), "fbm3": _default_model("fbm3")}, settings,
                                  args.voices or (), args.conditions or speech_grid.CONDITIONS, args.limit,
                                  progress=lambda line: print(line, file=sys.stderr, flush=True))
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        for s in settings:
            name = s.label.replace("/", "-").replace("+", "-")
            (out / f"{name}.md").write_text(speech_grid.table(result["rows"], s.label) + "\n")
            speech_grid.plot(result["rows"], s.label, out / f"{name}.png")
    return result


def cmd_bench(args) -> int:
    from robot_nlu.experiments.runs import beside, print_json
    count = args.count or {"hostile": 10000, "hostile-ros": 2000, "competition": 1000}.get(args.what, 100000)
    seed = 0 if args.seed is None else args.seed
    if args.what == "dialogue":
        from robot_nlu.ros.dialogue_bench import bench_dialogue
        result = bench_dialogue(args.model or _default_model("gpsr"), (args.gold or [None])[0])
    elif args.what == "refusal":
        from robot_nlu.experiments.refusal import bench_refusal, refusal_markdown
        result = bench_refusal(args.model or _default_model(args.domain), args.gold or [])
        print(refusal_markdown(result))
    elif args.what == "competition":
        from robot_nlu.experiments.competition import bench_competition
        result = bench_competition(args.model or _default_model("gpsr"), count, args.seed, args.arena)
    elif args.what == "generator":
        from robot_nlu.experiments.generator import bench_generator
        result = bench_generator(count, args.domain)
    elif args.what == "hostile":
        from robot_nlu.experiments.hostile import bench_hostile
        result = bench_hostile(args.model or _default_model(args.domain), count, seed)
    elif args.what == "latency":
        from robot_nlu.experiments.latency import bench_latency, latency_card
        result = bench_latency(args.model or _default_model(args.domain), args.repeats, args.threads,
                               peers=args.peers, backend=args.backend)
        if args.card:
            from robot_nlu.nlu.bundle import write_card_section
            write_card_section(result["model"], "Speed and size", latency_card(result))
        if args.beside:
            result = {"models": {result["model"]: result, **beside("latency", args.beside, args.repeats, (
                "--threads", str(args.threads), "--backend", args.backend, *(["--card"] if args.card else [])))}}
    elif args.what == "draws":
        if not args.config:
            raise SystemExit("bench draws needs --config (a training config, e.g. config/train/gpsr.yaml)")
        from robot_nlu.experiments.draws import bench_draws
        result = bench_draws(args.config, args.seeds, keep=args.keep)
    elif args.what == "int8":
        from robot_nlu.experiments.int8 import bench_int8
        result = bench_int8(args.repeats)
    elif args.what == "split":
        from robot_nlu.experiments.split import bench_split
        result = bench_split(args.model or _default_model(args.domain), args.gold or [])
    elif args.what == "speech":
        from robot_nlu.experiments.speech import bench_speech
        result = bench_speech(args.gold or [], {"gpsr": _default_model("gpsr"), "fbm3": _default_model("fbm3")},
                              limit=args.limit, engine=args.engine)
    elif args.what == "speech-grid":
        result = _speech_grid(args)
    elif args.what == "vad":
        from robot_nlu.data.records import read_jsonl
        from robot_nlu.experiments.vad import bench_vad
        from robot_nlu.paths import data_dir
        gold = read_jsonl(args.gold[0] if args.gold else data_dir() / "gpsr_dev.jsonl")[: args.limit or 12]
        result = bench_vad([g.text for g in gold])
    elif args.what == "hostile-ros":
        from robot_nlu.ros.service_bench import bench_hostile_services
        result = bench_hostile_services(args.model or _default_model(args.domain), count, seed)
    elif args.what == "parse-soak":
        from robot_nlu.experiments.parse_soak import bench_parse_soak
        result = bench_parse_soak(args.model or _default_model(args.domain), args.minutes * 60, args.warmup, seed)
        print(f"RSS growth after warm-up: {result['rss_growth_mb']:+.1f} MB "
              f"(max {result['rss_growth_max_mb']:+.1f} MB) over {result['parses']} distinct parses "
              f"in {args.minutes:g} min", file=sys.stderr)
    elif args.what == "soak":
        from robot_nlu.ros.service_bench import bench_soak
        result = bench_soak(args.model or _default_model(args.domain), count)
    else:
        from robot_nlu.ros.service_bench import bench_ros
        result = bench_ros(args.model or _default_model(args.domain), args.repeats)
        if args.beside:
            result = {"models": {result["model"]: result, **beside("ros", args.beside, args.repeats)}}
    print_json(result, args.json)
    return 0


def cmd_embeddings(args) -> int:
    from robot_nlu.training import word_vectors as et
    if args.action == "train":
        t0 = time.perf_counter()
        sentences = et.corpus(args.generated, args.seed)
        print(f"corpus: {et.sentences_stats(sentences)} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
        t0 = time.perf_counter()
        if args.method == "word2vec":
            emb = et.train_word2vec(sentences, dim=args.dim or 100, epochs=args.epochs or 5, seed=args.seed)
        else:
            emb = et.train_glove(sentences, dim=args.dim or 300, epochs=args.epochs or 25, seed=args.seed,
                                 progress=not args.quiet)
        Path(args.out).mkdir(parents=True, exist_ok=True)
        emb.save(args.out)
        print(f"trained {args.method} ({len(emb.vocab) - 1} words x {emb.dim}) in "
              f"{time.perf_counter() - t0:.1f} s -> {args.out}")
        print(json.dumps(et.intrinsic(emb), indent=2))
        return 0
    rows = {}
    for kind, path in [("onehot", None), ("glove", None)] + [("file", p) for p in args.paths or []]:
        emb, seconds = et.timed_load(kind, path)
        rows[path or kind] = {"load_seconds": round(seconds, 3), **et.intrinsic(emb)}
    from robot_nlu.experiments.runs import print_json
    print_json(rows, args.json)
    return 0


def cmd_fbm3(args) -> int:
    from robot_nlu.data.arena import load_arena
    from robot_nlu.speech import fbm3
    from robot_nlu.speech.asr import make_asr
    from robot_nlu.speech.prompts import command_prompt
    parser = robot_nlu.open(args.model or _default_model("fbm3"))
    asr = make_asr(args.engine, prompt=command_prompt(load_arena(args.arena)))
    n = fbm3.run(parser, asr, args.audio, args.out, progress=not args.quiet)
    print(f"{n} files -> {args.out}", file=sys.stderr)
    return 0


def cmd_report(args) -> int:
    from robot_nlu.experiments.report import rerun_peers, run_report
    out = args.out or ("reports/quick" if not args.full else "reports")
    if args.peers_only:
        results = rerun_peers(out, tuple(args.domains), command="python -m robot_nlu " + " ".join(sys.argv[1:]))
        print(f"report ({results['mode']}, peers again in {results['peers_rerun']['seconds']} s) -> {out}/README.md")
        return 0
    results = run_report(out, quick=not args.full, domains=tuple(args.domains), progress=not args.quiet,
                         peers=not args.no_peers, command="python -m robot_nlu " + " ".join(sys.argv[1:]))
    print(f"report ({results['mode']}, {results['seconds']} s) -> {out}/README.md")
    return 0


def cmd_demo(args) -> int:
    from robot_nlu.ros.demo import run_demo
    return run_demo(args)


def _share(text: str) -> float:
    """argparse type: a share from 0 up to (not including) 1."""
    value = float(text)
    if not 0 <= value < 1:
        raise argparse.ArgumentTypeError(f"must be from 0 up to (not including) 1, got {value}")
    return value


def _at_least(low: int):
    """argparse type: a whole number of at least ``low`` (as the training config requires)."""
    def whole(text: str) -> int:
        value = int(text)
        if value < low:
            raise argparse.ArgumentTypeError(f"must be at least {low}, got {value}")
        return value
    whole.__name__ = "whole number"  # argparse's message: "invalid whole number value: 'x'"
    return whole


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m robot_nlu", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    g = sub.add_parser("generate", help="sample annotated instructions (gold JSONL + token fields)")
    g.add_argument("--domain", default="gpsr")
    g.add_argument("--arena", default="default", help="arena name, YAML file or CompetitionTemplate folder")
    g.add_argument("--grammar", help="grammar YAML (default: config/grammars/DOMAIN.yaml, with --competition "
                                     "DOMAIN_competition.yaml)")
    g.add_argument("--competition", action="store_true",
                   help="the official RoboCup@Home generator's command types, as written (GPSR)")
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

    t = sub.add_parser("train", help="train a model bundle (generates its data)")
    t.add_argument("--config", help="training YAML (default: config/train/DOMAIN.yaml)")
    t.add_argument("--domain", help="gpsr or fbm3 (overrides the config)")
    t.add_argument("--arena", help="arena name, YAML or CompetitionTemplate folder (overrides the config)")
    t.add_argument("--seed", type=_at_least(0))
    t.add_argument("--train-size", type=_at_least(1), help="training instructions (overrides the config)")
    t.add_argument("--epochs", type=_at_least(1))
    t.add_argument("--heldout-templates", type=_share, metavar="SHARE",
                   help="share of each action's templates never trained on, scored as test_templates "
                        "(overrides the config; 0 learns every template)")
    t.add_argument("--eval", nargs="*", help="gold JSONL files to score the bundle on, never trained on "
                                               "(default: the domain's real dev sets; none: --eval alone)")
    t.add_argument("--out", required=True)
    t.add_argument("--quiet", action="store_true", help="no progress bars")
    t.add_argument("--record-command", help=argparse.SUPPRESS)
    t.set_defaults(func=cmd_train)

    e = sub.add_parser("evaluate", help="score a bundle on gold JSONL files")
    e.add_argument("--model", required=True)
    e.add_argument("--gold", nargs="+", help="gold JSONL files (default: the domain's real dev sets and the "
                                             "bundle's held-out-template split)")
    e.add_argument("--failures", help="write every failing instruction, set by set, to this JSONL file")
    e.add_argument("--strict", action="store_true", help="compare spans as they are (no article/preposition dropping)")
    e.add_argument("--json", help="also write the results as JSON here")
    e.set_defaults(func=cmd_evaluate)

    r = sub.add_parser("parse", help="one instruction per input line -> one JSON (or CFR) line each")
    r.add_argument("--model", help="bundle folder (default: models/DOMAIN)")
    r.add_argument("--domain", default="gpsr")
    r.add_argument("--format", choices=("jsonl", "cfr"), default="jsonl")
    r.add_argument("--arena", help="ground slot values in this arena (name, YAML or CompetitionTemplate folder; "
                                   "default: the model's; none: no grounding)")
    r.add_argument("--input", help="input file (default: stdin)")
    r.set_defaults(func=cmd_parse)

    b = sub.add_parser("bench", help="benchmarks that print numbers (also as JSON with --json)")
    b.add_argument("what", choices=("generator", "latency", "split", "speech", "speech-grid", "vad", "ros", "soak",
                                    "parse-soak", "hostile", "hostile-ros", "competition", "dialogue", "int8", "draws",
                                    "refusal"))
    b.add_argument("--limit", type=int, default=0, help="speech: at most this many sentences per gold file")
    b.add_argument("--engine", choices=("whisper", "pocketsphinx"), default="whisper", help="speech: recogniser")
    b.add_argument("--domain", default="gpsr")
    b.add_argument("--model")
    b.add_argument("--count", type=int, help="generator: instructions, soak: parses (100000); hostile: lines (10000); "
                                              "hostile-ros: requests per service (2000)")
    b.add_argument("--seed", type=int, help="hostile: seed of the lines (0); competition: of the commands (2027)")
    b.add_argument("--arena", help="competition: arena of the commands (default: the bundle's; a "
                                   "CompetitionTemplate folder works)")
    b.add_argument("--repeats", type=int, default=300)
    b.add_argument("--minutes", type=float, default=10.0,
                   help="parse-soak: minutes of distinct parses after the warm-up (10)")
    b.add_argument("--warmup", type=float, default=60.0, help="parse-soak: seconds of warm-up (60)")
    b.add_argument("--threads", type=int, default=1, help="torch threads for in-process parsing")
    b.add_argument("--beside", nargs="*", metavar="MODEL",
                   help="latency, ros: measure these bundles too, in the same run (e.g. models/gpsr-separate)")
    b.add_argument("--card", action="store_true",
                   help="latency: also write the numbers into the bundle's METRICS.md (section \"Speed and size\")")
    b.add_argument("--peers", action="store_true", help="latency: also time the spaCy and CRF peers (ratios)")
    b.add_argument("--backend", choices=("auto", "onnx", "numpy"), default="auto",
                   help="latency: how the networks run (auto: ONNX Runtime where installed, else numpy)")
    b.add_argument("--gold", nargs="*", help="split, refusal: gold JSONL files to score on; dialogue: the exchanges "
                                             "(default data/dialogue/gpsr.jsonl)")
    b.add_argument("--config", help="draws: the training config to train once per seed")
    b.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3],
                   help="draws: one training per seed, each its own draw of held-out templates (1 2 3)")
    b.add_argument("--keep", help="draws: keep the bundles under this folder (seed<N>/)")
    b.add_argument("--voices", nargs="*", help="speech-grid: test voices (default all five: espeak-ng festival-slt "
                                               "piper-joe festival-kal festival-ked)")
    b.add_argument("--conditions", nargs="*", help="speech-grid: clean noise reverb noise+reverb (default all)")
    b.add_argument("--asr", nargs="*", default=["tiny.en:commands"],
                   help="speech-grid: recogniser settings MODEL[:none|words|hotwords|commands][+2nd][+Ns|+whole][+nN][+bN] "
                        "(tiny.en:commands; +10s a 10 s window, +b2 a beam of 2)")
    b.add_argument("--out", help="speech-grid: also write a markdown table and a plot per recogniser here")
    b.add_argument("--json", help="also write the result here")
    b.set_defaults(func=cmd_bench)

    w = sub.add_parser("embeddings", help="train word vectors offline, or compare them")
    w.add_argument("action", choices=("train", "bench"))
    w.add_argument("--method", choices=("word2vec", "glove"), default="word2vec")
    w.add_argument("--dim", type=int)
    w.add_argument("--epochs", type=int)
    w.add_argument("--generated", type=int, default=20000, help="generated commands added to the corpus")
    w.add_argument("--seed", type=int, default=1)
    w.add_argument("--out", help="train: folder for the vectors (use in a training config as kind: file)")
    w.add_argument("--paths", nargs="*", help="bench: folders of vectors we trained")
    w.add_argument("--json")
    w.add_argument("--quiet", action="store_true")
    w.set_defaults(func=cmd_embeddings)

    f = sub.add_parser("fbm3", help="FBM3 runner: WAV folder -> file.wav|transcription|CFR lines")
    f.add_argument("--model", help="bundle folder (default: models/fbm3)")
    f.add_argument("--audio", required=True, help="folder of .wav files")
    f.add_argument("--out", required=True)
    f.add_argument("--arena", default="default", help="arena whose words bias the recogniser")
    f.add_argument("--engine", choices=("whisper", "pocketsphinx"), default="whisper")
    f.add_argument("--quiet", action="store_true")
    f.set_defaults(func=cmd_fbm3)

    q = sub.add_parser("report", help="rerun the paper's experiments and write a markdown report with plots")
    q.add_argument("--out", help="folder (default: reports/quick, or reports with --full)")
    q.add_argument("--full", action="store_true", help="the paper's sizes (about an hour); default is quick mode")
    q.add_argument("--domains", nargs="+", default=["gpsr", "fbm3"])
    q.add_argument("--no-peers", action="store_true")
    q.add_argument("--peers-only", action="store_true",
                   help="train the peers and the generalisation table again on the split of the report in --out, "
                        "keeping its paper tables")
    q.add_argument("--quiet", action="store_true")
    q.set_defaults(func=cmd_report)

    m = sub.add_parser("demo", help="parse a few spoken-style instructions through the ROS service")
    m.add_argument("--model", help="bundle folder (default: models/gpsr)")
    m.set_defaults(func=cmd_demo)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    if getattr(args, "model", None):  # --model gpsr-minilm: the shipped bundle of that name
        from robot_nlu.paths import model_folder
        args.model = model_folder(args.model)
    try:
        return args.func(args)
    except BrokenPipeError:  # `parse | head -1`: the reader has what it wanted
        sys.stderr.close()
        return 0
    except (ConfigError, ValueError) as exc:  # BundleError is a ValueError
        return _fail(str(exc))
    except OSError as exc:  # an input or output path: say which and why, not a traceback
        return _fail(f"{exc.filename}: {exc.strerror}" if exc.filename else str(exc))
    except STOPPING:
        raise
    except BaseException as exc:  # noqa: B036 - a bug or native code's panic: one line, not a traceback
        return _fail(f"internal error: {type(exc).__name__}: {(str(exc).splitlines() or [''])[0][:300]}")


def _fail(message: str) -> int:
    print(f"robot_nlu: error: {message}", file=sys.stderr)
    return 2
