"""The choice score training chooses its checkpoint on (`bodyformer train` hands the trainer these
figures: tests/test_layers.py holds train below evaluate)."""
import math

import pytest

from bodyformer.evaluate.checkpoint_figures import choice_score


def test_the_choice_score_adds_what_each_figure_misses():
    figures = {"val_fgd_ratio": 0.8, "val_speed_error": 0.3, "val_semantic_trained": 0.4,
               "val_semantic_held_out": 0.2, "val_stroke_found": 0.9, "val_onset_ms": 400.0}
    assert choice_score(figures) == pytest.approx(0.8 + 0.3 + (1 - 0.3) + (1 - 0.9) + 0.4)
    # no held-out phrasing in the split: the trained ones alone; no onset anywhere: a full second
    assert choice_score(figures | {"val_semantic_held_out": math.nan, "val_onset_ms": math.nan}) == \
        pytest.approx(0.8 + 0.3 + (1 - 0.4) + (1 - 0.9) + 1.0)
    # a corpus without gesture labels: FGD and speed only
    assert choice_score({"val_fgd_ratio": 0.8, "val_speed_error": 0.3}) == pytest.approx(1.1)
