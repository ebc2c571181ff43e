"""How well slot values ground in the arena when the words come misspelt, as a recogniser
or a hurried typist gives them: generated instructions over the model's arena with one
letter wrong in each arena word a slot holds ("kitchen tabel"), grounded alone and through
the whole parse."""
from __future__ import annotations

import random
from collections import Counter

import robot_nlu
from robot_nlu.data.generator.dataset import generate
from robot_nlu.data.generator.grammar import load_grammar
from robot_nlu.data.generator.sampler import typo
from robot_nlu.data.iob import runs
from robot_nlu.nlu.opening import arena_for


def _misspelt(words: list[str], rng: random.Random) -> list[str] | None:
    long = [i for i, w in enumerate(words) if len(w) >= 4 and w.isalpha()]
    if not long:
        return None
    i = rng.choice(long)
    return words[:i] + [typo(words[i], rng)] + words[i + 1:]


def grounding_accuracy(model: str, count: int = 2000, seed: int = 7) -> dict:
    parser = robot_nlu.open(model)
    arena, note = arena_for("", model)
    if arena is None:
        return {"error": note}
    parser.ground_in(arena)
    grounder, rng = parser.grounder, random.Random(seed)
    alone, through = Counter(), Counter()
    for ins in generate(load_grammar(parser.domain), arena, count, seed):
        tokens = list(ins.tokens)
        wanted = []  # (command index, slot, entity) of each misspelt arena word
        for k, (a, b) in enumerate(ins.spans):
            for r in runs(ins.tags[a:b]):
                words = ins.tokens[a + r.start:a + r.end]
                truth = grounder.ground_value(r.name, " ".join(words))
                if truth.how not in ("exact", "category"):
                    continue
                bad = _misspelt(words, rng)
                if bad is None:
                    continue
                tokens[a + r.start:a + r.end] = bad
                got = grounder.ground_value(r.name, " ".join(bad)).entity
                alone["right" if got == truth.entity else "wrong" if got else "none"] += 1
                wanted.append((k, r.name, truth.entity))
        if not wanted:
            continue
        try:
            predicted = parser.parse(" ".join(tokens))
        except ValueError:
            predicted = []
        for k, slot, entity in wanted:
            same = k < len(predicted) and predicted[k].action == ins.commands[k].action
            got = next((s.grounded for s in predicted[k].slots if s.name == slot), "") if same else ""
            through["right" if got == entity else "wrong" if got else "none"] += 1

    def shares(c: Counter) -> dict:
        n = sum(c.values())
        return {"values": n, **{k: round(c[k] / max(1, n), 4) for k in ("right", "wrong", "none")}}
    return {"arena": note, "instructions": count, "seed": seed, "misspelt_alone": shares(alone),
            "misspelt_through_the_parse": shares(through)}
