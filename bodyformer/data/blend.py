"""Placing one motion inside another with a crossfade: slerp for rotations, lerp for translations."""
from __future__ import annotations

import numpy as np

from bodyformer.data.gesture_clips import Motion
from bodyformer.motion.rotations import matrix_to_quaternion, quaternion_to_matrix, slerp


def fade_weights(num_frames: int, fade: int, fade_out: int | None = None) -> np.ndarray:
    """[num_frames] weights rising 0 -> 1 over `fade` frames and falling back over the last
    `fade_out` (default `fade`), smoothstep."""
    k = np.arange(num_frames, dtype=np.float64)
    fade_out = fade if fade_out is None else fade_out
    ramp = np.minimum(np.minimum((k + 1) / (fade + 1), (num_frames - k) / (fade_out + 1)), 1.0)
    return ramp * ramp * (3 - 2 * ramp)  # zero velocity at both ends of the fade


def crossfade(base: Motion, insert: Motion, start: int, fade: int, fade_out: int | None = None) -> Motion:
    """`base` with `insert` placed from frame `start` on, faded in over `fade` frames and out over
    `fade_out` (default `fade`).

    Frames of `insert` that fall outside `base` are dropped (the weights still fade as if they
    were there, so a gesture cut at a recording's end stays continuous).
    """
    weights = fade_weights(insert.num_frames, fade, fade_out)
    first, stop = max(start, 0), min(start + insert.num_frames, base.num_frames)
    if stop <= first:
        return base
    inner = slice(first - start, stop - start)
    w = weights[inner]  # [n]
    q0 = matrix_to_quaternion(base.rotations[first:stop])  # [n, J, 4]
    q1 = matrix_to_quaternion(insert.rotations[inner])
    rotations, translations = base.rotations.copy(), base.translations.copy()
    rotations[first:stop] = quaternion_to_matrix(slerp(q0, q1, w[:, None]))
    translations[first:stop] = (1 - w[:, None, None]) * base.translations[first:stop] \
        + w[:, None, None] * insert.translations[inner]
    return Motion(rotations, translations)
