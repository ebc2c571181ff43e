"""The speech benchmark's parts: what it hears in each condition, and its recogniser settings."""
import numpy as np
import pytest

from robot_nlu.experiments.speech_grid import Recogniser, degrade, plot, table
from robot_nlu.experiments.synthetic_speech import SAMPLE_RATE
from robot_nlu.speech.prompts import command_prompt


def test_noise_is_mixed_at_ten_decibels_and_reverberation_lengthens_the_sound(tmp_path):
    t = np.arange(SAMPLE_RATE) / SAMPLE_RATE
    speech = (0.3 * np.sin(2 * np.pi * 220 * t)).astype(np.float32)
    babble = np.random.default_rng(0).normal(0, 0.1, SAMPLE_RATE * 3).astype(np.float32)
    pad = SAMPLE_RATE // 4
    clean = degrade(speech, "clean", 0, babble, tmp_path)
    assert np.allclose(clean[pad:pad + len(speech)], speech)
    for k in (0, 1):  # household noise, babble
        noisy = degrade(speech, "noise", k, babble, tmp_path)
        noise = noisy[pad:pad + len(speech)] - speech
        snr = 10 * np.log10(np.mean(speech ** 2) / np.mean(noise ** 2))
        assert abs(snr - 10) < 0.5
    reverb = degrade(speech, "reverb", 0, babble, tmp_path)
    assert len(reverb) > len(clean) and not np.allclose(reverb[pad:pad + len(speech)], speech)


def test_recogniser_settings_are_read_from_their_names():
    assert Recogniser.parse("base:commands+2nd") == Recogniser("base", "commands", True)
    assert Recogniser.parse("tiny.en") == Recogniser("tiny.en", "commands", False)
    assert Recogniser.parse("tiny.en:none").label == "tiny.en/none"
    assert Recogniser.parse("tiny.en:hotwords+30s") == Recogniser("tiny.en", "hotwords", False, "30s")
    assert Recogniser.parse("base+2nd+whole").label == "base/commands+2nd+whole"
    assert Recogniser.parse("tiny.en+2nd+n5") == Recogniser("tiny.en", "commands", True, "", 5)
    assert Recogniser.parse("base+10s+b2") == Recogniser("base", "commands", False, "10s", 1, 2)
    assert Recogniser.parse("base+10s+b2").label == "base/commands+10s+b2"
    assert Recogniser.parse("tiny.en+n9").label == "tiny.en/commands+n9+b9"  # the beam that runs
    assert Recogniser.parse("tiny.en+n5").label == "tiny.en/commands+n5"
    for wrong in ("tiny.en+3rd", "tiny.en+30s+whole", "tiny.en+n1", "tiny.en+whole+n5", "tiny.en+2nd+2nd",
                  "tiny.en+31s", "tiny.en+0s", "tiny.en+b0", "tiny.en+n5+b2", "tiny.en+10s+30s"):
        with pytest.raises(ValueError, match="MODEL"):
            Recogniser.parse(wrong)
    with pytest.raises(ValueError, match="no prompt"):
        Recogniser.parse("tiny.en:none+2nd")
    assert Recogniser.parse("tiny.en:hotwords+2nd").second_pass
    with pytest.raises(ValueError, match="MODEL"):
        Recogniser.parse("large:commands")


def test_the_prompt_is_example_commands_in_the_arenas_words():
    from robot_nlu.data.arena import load_arena
    arena = load_arena("default")
    prompt = command_prompt(arena, 3)
    assert prompt.count(".") == 3 and arena.rooms[0] in prompt and arena.objects[0] in prompt
    assert ", ".join(arena.rooms[:3]) not in prompt  # sentences, not a list of words


def test_the_table_puts_conditions_side_by_side():
    rows = [{"set": "gpsr_dev", "voice": "v", "condition": c, "recogniser": "tiny.en/commands", "wer": 0.1,
             "exact": 0.9, "action_accuracy": 1.0} for c in ("clean", "noise")]
    text = table(rows, "tiny.en/commands")
    assert "clean: WER / exact / action" in text and "| gpsr_dev | v | 0.100 / 0.900 / 1.000 | 0.100" in text


@pytest.mark.parametrize("n_sets", [1, 3])
def test_the_plot_has_a_panel_per_set_two_a_row(tmp_path, n_sets):
    pytest.importorskip("matplotlib", reason="the plot needs matplotlib (not in requirements-noetic.txt)")
    rows = [{"set": f"set{i}", "voice": v, "condition": c, "recogniser": "tiny.en/commands", "exact": 0.5}
            for i in range(n_sets) for v in ("espeak-ng", "piper-joe") for c in ("clean", "noise")]
    path = plot(rows, "tiny.en/commands", tmp_path / "grid.png")
    import matplotlib.image
    height, width = matplotlib.image.imread(path).shape[:2]
    panels_across, panel_rows = min(2, n_sets), -(-n_sets // 2)
    assert (width, height) == (540 * panels_across, 360 * panel_rows)  # 6 x 4 inches a panel, at 90 dpi
    with pytest.raises(ValueError, match="no rows of base/commands"):
        plot(rows, "base/commands", tmp_path / "none.png")
