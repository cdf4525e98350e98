"""scripts/train_gpu.py's plan: the epochs it picks fit the budget its calibration measured."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "train_gpu.py"
spec = importlib.util.spec_from_file_location("train_gpu", SCRIPT)
train_gpu = importlib.util.module_from_spec(spec)
spec.loader.exec_module(train_gpu)


def planned_seconds(pretrain: int, crossmodal: int, every: int, pretrain_epoch: float, crossmodal_epoch: float,
                    fixed: float) -> float:
    """What the run costs if each round of figures costs as much as the calibration's rest."""
    rounds = -(-crossmodal // every)  # the last epoch always gets figures; ceil(crossmodal / every) rounds
    return pretrain * pretrain_epoch + crossmodal * crossmodal_epoch + rounds * fixed


@pytest.mark.parametrize("left, pretrain_epoch, crossmodal_epoch, fixed", [
    (540.0, 4.0, 12.0, 20.0),  # a GPU about 20x this machine's 2 cores
    (540.0, 30.0, 90.0, 60.0),  # a slow one: a few epochs
    (3600.0, 1.0, 2.0, 5.0),  # an hour on a fast one: many epochs
    (300.0, 50.0, 60.0, 10.0),  # pre-training epochs nearly as long as cross-modal ones: one of each still fits
])
def test_the_plan_fits_the_budget_in_demo_v9s_proportions(left, pretrain_epoch, crossmodal_epoch, fixed):
    pretrain, crossmodal, every = train_gpu.plan_epochs(left, pretrain_epoch, crossmodal_epoch, fixed)
    assert planned_seconds(pretrain, crossmodal, every, pretrain_epoch, crossmodal_epoch, fixed) <= left
    assert -(-crossmodal // every) <= train_gpu.FIGURE_ROUNDS
    assert pretrain >= 1 and crossmodal >= 1
    # demo v9 trained 3 + 20: the pre-training share stays near 3 / 23
    if crossmodal >= 20:
        assert pretrain / (pretrain + crossmodal) == pytest.approx(3 / 23, abs=0.02)
    # and the budget is used: two more cross-modal epochs would not have fitted (one may, where the
    # pre-training count rounds down)
    assert planned_seconds(pretrain, crossmodal + 2, every, pretrain_epoch, crossmodal_epoch, fixed) > left - fixed


def test_a_budget_too_small_for_one_epoch_says_what_it_needs():
    expected = "one cross-modal epoch takes 90 s, a pre-training one 30 s.*give more --minutes"
    with pytest.raises(SystemExit, match=expected):
        train_gpu.plan_epochs(100.0, 30.0, 90.0, 60.0)
