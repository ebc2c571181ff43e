"""The report's quick mode: every table, plots, peers, in about a minute."""
import json

import pytest

from robot_nlu.experiments.report import Size, run_report

# Smaller than the CLI's quick mode: this checks the report's shape, not the models' scores.
TINY = Size(train=150, dev=40, test=60, hidden=16, epochs=1, repeats=1, w2v_generated=500, lr=0.01, w2v_epochs=1)


def test_quick_report_has_every_table_and_the_peers(tmp_path):
    for module in ("spacy", "matplotlib", "sklearn_crfsuite"):
        pytest.importorskip(module, reason="the report's peers and plots (requirements.txt, not -noetic)")
    results = run_report(tmp_path, quick=True, domains=("gpsr",), progress=False, size=TINY)
    text = (tmp_path / "README.md").read_text()
    for heading in ("Word vectors", "approach 1", "RNN vs LSTM", "LSTM / DLSTM / BLSTM / DBLSTM", "Peers"):
        assert heading in text
    for key in ("vectors", "approach", "cell", "architecture"):
        assert (tmp_path / f"gpsr_{key}.png").stat().st_size > 1000
    tables = results["tables"]["gpsr"]
    assert set(tables["architecture"]) == {"LSTM", "DLSTM", "BLSTM", "DBLSTM 2x8", "DBLSTM 2x16"}
    assert all(0.0 <= r["action"][0] <= 1.0 for r in tables["vectors"].values())
    peers = results["peers"]["gpsr"]
    ours = "robot_nlu, LSTM family, joint (same data)"
    separate = "robot_nlu, LSTM family, the paper's separate networks (same data)"
    paper = "the paper's final configuration (LSTM 1x16 action, DBLSTM 2x16 slots, GloVe)"
    minilm = "robot_nlu, MiniLM family, joint (same data)"
    assert {ours, separate, paper, minilm, "crf+logreg", "spacy textcat+ner",
            "robot_nlu, shipped models/gpsr (trained on its own larger split, scored here)"} <= set(peers)
    # The generalisation table: every system on real commands and the held-out thirds.
    assert "### Generalisation" in text
    for row in peers.values():
        assert {"gpsr_dev", "huric_rockin1", "test_templates", "test_vocab"} <= set(row)
    # The paper's figure of each row beside ours, and a sentence on where we agree.
    assert "| one-hot | " in text and " | 0.826 | " in text and "| DBLSTM 2x16 | " in text
    assert "the paper" in text.split("### Word vectors")[1].split("###")[0]
    assert peers["crf+logreg"]["phrase_level"]["action_accuracy"] > 0.5
    assert peers[ours]["train_seconds"] > 0 and 0.0 <= peers[ours]["phrase_level"]["slot_f1"] <= 1.0
    assert "Produced by `python -m robot_nlu report`" in text
    assert json.loads((tmp_path / "results.json").read_text())["mode"] == "quick"
