"""The instructions every parse time is measured on, by number of commands, and the summary
of a run of times (median, 99th percentile, mean)."""
from __future__ import annotations

import statistics

INSTRUCTIONS = {
    1: ["go to the kitchen", "bring me a coke from the fridge", "find alex in the office"],
    2: ["go to the living room and find the remote", "meet sophia at the sofa and guide her to the exit",
        "grab the banana and put it on the counter"],
    3: ["go to the kitchen, find the milk and bring it to me",
        "go to the hallway, meet noah and follow him",
        "find the cereal in the pantry, take it and deliver it to ava at the table"],
    4: ["go to the kitchen, find a coke, grasp it and bring it to mary",
        "navigate to the bedroom, look for the book, pick it up and place it on the desk",
        "go to the entrance, meet lucas, guide him to the kitchen and answer his question"],
}


def percentile(values, q: float):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def summary(ms: list[float]) -> dict:
    return {"p50_ms": round(statistics.median(ms), 3), "p99_ms": round(percentile(ms, 0.99), 3),
            "mean_ms": round(statistics.fmean(ms), 3), "n": len(ms)}
