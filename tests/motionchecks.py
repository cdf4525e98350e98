"""Checks on generated motion that several test folders share."""
import numpy as np


def assert_joins_without_seams(rotations: np.ndarray, starts: list[int], seed_frames: int) -> None:
    """Rotations [N,T,J,3,3] decoded in windows beginning at `starts` (the first left out): the frame
    steps inside each overlap, where one window hands over to the next, are no faster than elsewhere."""
    N, T = rotations.shape[:2]
    speed = np.linalg.norm(np.diff(rotations, axis=1).reshape(N, T - 1, -1), axis=-1)  # [N,T-1]
    seams = np.unique(np.concatenate([np.arange(s - 1, s + seed_frames) for s in starts]))
    elsewhere = np.setdiff1d(np.arange(T - 1), seams)
    assert speed[:, seams].mean() < 1.25 * speed[:, elsewhere].mean()
    assert speed[:, seams].max() < 1.5 * np.percentile(speed[:, elsewhere], 99)
