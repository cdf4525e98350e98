"""Both phases end to end on synthetic windows: logs, checkpoints, resume, ablations."""
from __future__ import annotations

import csv
import json

import pytest

import torch

from bodyformer.nn import MODEL_CONFIGS  # noqa: E402
from bodyformer.train.checkpoint import load_checkpoint, load_model  # noqa: E402
from bodyformer.train.config import TRAIN_CONFIGS  # noqa: E402
from bodyformer.train.data import training_data  # noqa: E402
from bodyformer.train.trainer import Trainer  # noqa: E402

torch.set_num_threads(1)


def _trainer(windows, run_dir, **changes):
    data = training_data(windows, val_fraction=0.34, seed=0)
    model_config = MODEL_CONFIGS["tiny"].with_(pose_dim=windows.motion.shape[-1], window=16)
    return Trainer(model_config, TRAIN_CONFIGS["tiny"].with_(**changes), data, run_dir)


def test_split_holds_out_whole_clips(windows):
    data = training_data(windows, val_fraction=0.34, seed=0)
    assert len(data.train) == 8 and len(data.val) == 4
    assert abs(float(data.train.speech.mean())) < 0.5  # normalised with the windows' statistics


def test_both_phases_log_and_checkpoint(windows, tmp_path):
    summary = _trainer(windows, tmp_path).fit()
    assert summary["phase"] == "crossmodal" and summary["epoch"] == 2
    records = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    steps = [r for r in records if r["kind"] == "step"]
    assert {"msm", "mmm"} <= set(steps[0]) and {"mse", "magnitude", "kl", "kl_weight"} <= set(steps[-1])
    rows = list(csv.DictReader((tmp_path / "epochs.csv").open()))
    assert [(r["phase"], r["split"]) for r in rows] == [("pretrain", "train"), ("pretrain", "val")] + \
        [("crossmodal", "train"), ("crossmodal", "val")] * 2
    assert float(rows[-1]["speech_only_mse"]) > 0.0  # the check for a decoder that only copies poses
    state = load_checkpoint(tmp_path / "last.pt")
    assert state["phase"] == "crossmodal" and state["epoch"] == 2 and state["joint_names"] == ["j0", "j1", "j2"]
    assert state["normalisation"]["motion_std"].shape == (18,)
    model, best = load_model(tmp_path / "best.pt")
    assert "optimizer" not in best and not model.training


def _phases(run_dir) -> list[str]:
    return [json.loads(line)["phase"] for line in (run_dir / "log.jsonl").read_text().splitlines()]


def test_resume_continues_where_it_stopped(windows, tmp_path):
    _trainer(windows, tmp_path, epochs=1).fit()
    first = load_checkpoint(tmp_path / "last.pt")
    pretrain_records = _phases(tmp_path).count("pretrain")
    summary = _trainer(windows, tmp_path, epochs=2).fit(resume=True)
    assert summary["epoch"] == 2 and summary["step"] == 2 * first["step"]
    assert _phases(tmp_path).count("pretrain") == pretrain_records  # pre-training was not run again
    epochs = [r["epoch"] for r in csv.DictReader((tmp_path / "epochs.csv").open()) if r["phase"] == "crossmodal"]
    assert epochs == ["1", "1", "2", "2"]


@pytest.mark.parametrize("changes", [{"pretrain": False}, {"pretrain_decoder": False}])
def test_pretraining_ablations(windows, tmp_path, changes):
    _trainer(windows, tmp_path, epochs=1, **changes).fit()
    records = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    pre = [r for r in records if r["phase"] == "pretrain" and r["kind"] == "step"]
    if not changes.get("pretrain", True):
        assert not pre
    else:
        assert pre and "mmm" not in pre[0]
