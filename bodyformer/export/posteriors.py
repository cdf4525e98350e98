"""The posteriors q(eta | y) of a run's training windows, for a prior fitted after training
(`export --prior styles`, which needs to know each window's recording)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from bodyformer.data.windows import NormalisationStats, TrainingWindows
from bodyformer.export.styles import MIRRORED
from bodyformer.motion.mirror import Mirror
from bodyformer.nn import BodyFormer
from bodyformer.train.config import TrainConfig
from bodyformer.train.data import WindowDataset
from bodyformer.train.objectives import window_posteriors

BATCH = 64


def run_window_posteriors(model: BodyFormer, state: dict, windows_file: Path, mirror: Mirror | None = None
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(mu, logvar) [K,d] of the K windows in `windows_file` (TrainingWindows, as `bodyformer train`
    keeps them in <run>/windows/train.npz), normalised as training does (WindowDataset, with the
    checkpoint `state`'s statistics), and the recording id of each [K]. With the `mirror` of a run
    trained on mirrored windows (TrainConfig.mirrored), each window's mirror image follows, its
    recording named `<id>` + MIRRORED: a recording's manner with the other hand is a style of its own."""
    windows = TrainingWindows.load(windows_file)
    if windows.motion.shape[-1] != model.config.pose_dim:
        raise ValueError(f"{windows_file}: windows of {windows.motion.shape[-1]} pose channels, the model has "
                         f"{model.config.pose_dim}: not the windows this checkpoint was trained on")
    stats = NormalisationStats(**{name: np.asarray(v) for name, v in state["normalisation"].items()})
    dataset = WindowDataset(windows.speech, windows.mode, windows.mode_time, windows.motion, windows.gesture, stats,
                            mirror=mirror)
    motions = [dataset.motion] + ([dataset.mirrored_motion(dataset.motion)] if mirror is not None else [])
    batches = [{"motion": motion[i:i + BATCH], "mode": dataset.mode[i:i + BATCH],
                "mode_time": dataset.mode_time[i:i + BATCH]} for motion in motions for i in range(0, len(dataset), BATCH)]
    mu, logvar = window_posteriors(model.eval(), batches, TrainConfig.from_dict(state.get("train_config", {})))
    ids = np.asarray(windows.recording_ids)
    return mu.numpy(), logvar.numpy(), np.concatenate([ids] + ([np.char.add(ids, MIRRORED)] if mirror is not None else []))
