"""A parser run over gold instructions end to end and scored: the one place that drives a
model for the metrics, so that metrics.py stays about commands only."""
from __future__ import annotations

from typing import Sequence

from robot_nlu.data.records import Instruction
from robot_nlu.evaluation.metrics import Metrics, aggregate, command_match_by_label, evaluate, score_all, scoring_for


def parse_each(parser, texts: Sequence[str]) -> tuple[list, list]:
    """(commands, phrase spans) of each text; one the parser refuses predicts nothing."""
    preds, spans = [], []
    for text in texts:
        try:
            utt = parser.read(text)
            preds.append(utt.commands)
            spans.append(utt.offsets())
        except ValueError:
            preds.append([])
            spans.append([])
    return preds, spans


def evaluate_parser(parser, gold: Sequence[Instruction], strict: bool = False) -> Metrics:
    """``parser``: our Parser or anything with its ``read`` and ``domain`` (the peers). An instruction it refuses counts as predicting nothing."""
    preds, spans = parse_each(parser, [ins.text for ins in gold])
    return evaluate(gold, preds, scoring_for(parser.domain, strict), spans)


def evaluate_parser_by_label(parser, gold: Sequence[Instruction], labels: Sequence[Sequence[str]],
                             strict: bool = False) -> tuple[Metrics, dict[str, tuple[int, int]]]:
    """``evaluate_parser`` and (commands right, commands) per label, a label per gold command."""
    preds, spans = parse_each(parser, [ins.text for ins in gold])
    scores = score_all(gold, preds, scoring_for(parser.domain, strict), spans)
    return aggregate(scores), command_match_by_label(scores, labels)
