"""Diversity: how far apart N samples for the same speech are."""
from __future__ import annotations

import numpy as np

from bodyformer.evaluate.maje import CM_TO_MM


def diversity(samples: np.ndarray, to_mm: float = CM_TO_MM) -> float:
    """Mean pairwise joint-position distance between samples, in millimetres.

    samples: positions [N, T, J, 3]; each pair (i < j) contributes its mean Euclidean joint
    distance over frames and joints (the MAJE of one sample against the other).
    """
    samples = np.asarray(samples, dtype=np.float64)
    count = samples.shape[0]
    if count < 2:
        raise ValueError("diversity needs at least two samples")
    total = 0.0
    for i in range(count):
        # [N-i-1, T, J] distances of sample i to every later sample
        total += np.linalg.norm(samples[i + 1:] - samples[i], axis=-1).mean(axis=(1, 2)).sum()
    return float(total / (count * (count - 1) / 2) * to_mm)
