"""Synthetic training windows: the data layer's TrainingWindows, with smooth motion."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.data.windows import TrainingWindows


def make_windows(clips: int = 3, per_clip: int = 4, frames: int = 16, joints: int = 3,
                 seed: int = 0) -> TrainingWindows:
    rng = np.random.default_rng(seed)
    n = clips * per_clip
    t = np.arange(frames, dtype=np.float32)
    motion = np.sin(0.3 * t[None, :, None] + rng.uniform(0, 6.28, size=(n, 1, 6 * joints))).astype(np.float32)
    return TrainingWindows(
        speech=rng.normal(size=(n, frames, 59)).astype(np.float32),
        mode=rng.integers(0, 3, size=(n, frames)).astype(np.int64),
        mode_time=np.tile(t, (n, 1)), motion=motion,
        joint_names=tuple(f"j{i}" for i in range(joints)), parents=np.arange(-1, joints - 1), fps=20,
        recording_ids=tuple(f"clip{c}" for c in range(clips) for _ in range(per_clip)),
        starts=np.tile(np.arange(per_clip) * frames, clips),
        gesture=np.tile(np.arange(frames) >= frames // 2, (n, 1)))


@pytest.fixture
def windows() -> TrainingWindows:
    return make_windows()


@pytest.fixture
def windows_factory():
    return make_windows
