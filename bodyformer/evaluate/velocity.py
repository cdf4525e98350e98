"""Summed joint velocity norm per speaking mode (the paper's table 3), and the same sum for the
second and third differences (acceleration and jerk): a generator can reach the ground truth's
velocity by jitter, which only those show."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bodyformer.constants import MODE_NAMES


@dataclass(frozen=True)
class ModeVelocity:
    """Mean and standard deviation of the per-frame summed velocity norm, per mode."""

    mean: tuple[float, ...]  # one per MODE_NAMES entry; nan where a mode has no frames
    std: tuple[float, ...]
    frames: tuple[int, ...]


def summed_velocity_norm(positions: np.ndarray) -> np.ndarray:
    """Sum over joints of each joint's displacement norm from the previous frame.

    positions [..., T, J, 3] -> [..., T-1]; frame t's value is |p(t+1) - p(t)| summed over
    joints, in the skeleton's unit per frame (cm per frame at 20 fps for the demo corpus).
    """
    return summed_difference_norm(positions, 1)


def summed_difference_norm(positions: np.ndarray, order: int) -> np.ndarray:
    """Sum over joints of the norm of each joint's `order`-th difference over frames: positions
    [..., T, J, 3] -> [..., T-order], in the skeleton's unit per frame^order (1: velocity,
    2: acceleration, 3: jerk)."""
    difference = np.diff(np.asarray(positions, dtype=np.float64), n=order, axis=-3)  # [..., T-order, J, 3]
    return np.linalg.norm(difference, axis=-1).sum(axis=-1)


def mean_difference_norm(samples: list[np.ndarray], order: int) -> float:
    """`summed_difference_norm` averaged over every frame of every sample of every sequence
    (samples[i]: positions [..., T_i, J, 3])."""
    values = np.concatenate([summed_difference_norm(s, order).ravel() for s in samples])
    return float(values.mean()) if values.size else float("nan")


def velocity_per_mode(velocities: list[np.ndarray], modes: list[np.ndarray]) -> ModeVelocity:
    """Pool per-frame summed velocities of many sequences by the mode of each frame.

    velocities[i]: [..., T_i - 1] from `summed_velocity_norm` (leading sample axes allowed);
    modes[i]: [T_i] mode labels; a velocity frame takes the mode of the frame it leads to.
    """
    pooled: list[list[np.ndarray]] = [[] for _ in MODE_NAMES]
    for velocity, mode in zip(velocities, modes):
        mode = np.asarray(mode)[1:]
        velocity = np.asarray(velocity).reshape(-1, mode.shape[0])  # [samples, T-1]
        for index in range(len(MODE_NAMES)):
            pooled[index].append(velocity[:, mode == index].ravel())
    values = [np.concatenate(parts) if parts else np.zeros(0) for parts in pooled]
    return ModeVelocity(
        mean=tuple(float(v.mean()) if v.size else float("nan") for v in values),
        std=tuple(float(v.std()) if v.size else float("nan") for v in values),
        frames=tuple(int(v.size) for v in values),
    )
