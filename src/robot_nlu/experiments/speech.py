"""``bench speech``: gold sentences said by espeak-ng, transcribed, and parsed: WER, real-time
factor, the time from the end of an utterance to its commands, and the parser's scores on what
was heard beside its scores on the text."""
from __future__ import annotations

import statistics
import time
from pathlib import Path

VOICES = (("en-us", 150, 0.0), ("en-gb", 170, 0.0), ("en-us", 130, 0.01))


def bench_speech(gold_files: list[str], models: dict[str, str], limit: int = 0, voices=VOICES,
                 engine: str = "whisper") -> dict:
    """Synthesise gold sentences with espeak-ng, transcribe them, and score WER, real-time
    factor and the parser on the transcripts next to the parser on the text. The recogniser
    runs on one thread, as the latency target counts it: from the end of an utterance to its
    commands is recognition and parsing, over all sentences and over those of three commands."""
    import tempfile
    from dataclasses import replace

    import robot_nlu
    from robot_nlu.data.arena import load_arena
    from robot_nlu.data.records import read_jsonl
    from robot_nlu.evaluation.harness import evaluate_parser
    from robot_nlu.experiments.speech_grid import median_seconds
    from robot_nlu.speech.asr import load_audio, make_asr, synthesize, word_error_rate
    from robot_nlu.speech.prompts import command_prompt
    asr = make_asr(engine, prompt=command_prompt(load_arena("default")), threads=1)
    out = {"engine": asr.name, "voices": [list(v) for v in voices]}
    with tempfile.TemporaryDirectory() as tmp:
        for gold_file in gold_files:
            gold = read_jsonl(gold_file)[: limit or None]
            domain = "fbm3" if gold and gold[0].commands and gold[0].commands[0].action.isupper() else "gpsr"
            parser = robot_nlu.open(models[domain])
            refs, hyps, rtf, heard, seconds = [], [], [], [], []
            for k, ins in enumerate(gold):
                voice, speed, noise = voices[k % len(voices)]
                wav = synthesize(ins.text, Path(tmp) / f"{k}.wav", voice=voice, speed=speed, noise=noise, seed=k)
                audio = load_audio(str(wav))
                t0 = time.perf_counter()
                t = asr.transcribe(audio)
                parser.parse(t.text or " ")
                seconds.append(time.perf_counter() - t0)
                refs.append(ins.text)
                hyps.append(t.text)
                rtf.append(t.real_time_factor)
                heard.append(replace(ins, text=t.text or " "))
            out[Path(gold_file).stem] = {
                "sentences": len(gold), "wer": round(word_error_rate(refs, hyps), 4),
                "real_time_factor_median": round(statistics.median(rtf), 4),
                "latency_p50_s": median_seconds(seconds),
                "latency_p50_3_commands_s": median_seconds([s for s, g in zip(seconds, gold) if len(g.commands) >= 3]),
                "text": evaluate_parser(parser, gold).summary(),
                "speech": evaluate_parser(parser, heard).summary(),
                "examples": [{"said": r, "heard": h} for r, h in list(zip(refs, hyps))[:5]]}
    return out
