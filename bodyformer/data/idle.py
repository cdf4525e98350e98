"""The idle base: a standing rest pose from the capture, kept alive by slow, small sway.

Not-speaking and neutral speech time show this motion. The sway is a sum of a few slow
sinusoids per joint axis (0.05-0.4 Hz, a degree or two), so it looks like breathing and weight
shifts, never like a gesture. While the speaker talks a small, faster component (0.5-1.2 Hz,
mostly head and forearms) is added: talking people move a little, but not in a way the words predict.
"""
from __future__ import annotations

import numpy as np

from bodyformer.motion.rotations import axis_rotation

# Joint-name fragment -> (sway amplitude, extra amplitude while speaking), degrees RMS per axis.
_AMPLITUDES: dict[str, tuple[float, float]] = {
    "Hips": (0.5, 0.0), "Spine": (0.7, 0.1), "Chest": (0.7, 0.1), "Neck": (1.0, 0.3), "Head": (1.4, 0.6),
    "Shoulder": (0.6, 0.1), "UpperArm": (1.5, 0.3), "LowerArm": (1.6, 0.6), "Hand": (1.8, 0.8),
}
_SWAY_HZ = (0.05, 0.4)
_SPEAKING_HZ = (0.5, 1.2)
_COMPONENTS = 3
_WEIGHT_SHIFT_CM = 0.8  # root sway in the horizontal plane


def idle_motion(rest: np.ndarray, joint_names: list[str], num_frames: int, fps: float,
                rng: np.random.Generator, speaking: np.ndarray | None = None,
                up_axis: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Local rotations [F, J, 3, 3] around `rest` [J, 3, 3], and a root offset [F, 3] (cm).

    `speaking` [F] in 0..1 scales the small speaking component (None: silent throughout).
    """
    t = np.arange(num_frames) / fps
    rotations = np.broadcast_to(rest, (num_frames, *rest.shape)).copy()
    envelope = np.zeros(num_frames) if speaking is None else np.asarray(speaking, dtype=np.float64)
    for j, name in enumerate(joint_names):
        amplitude = _joint_amplitude(name)
        if amplitude is None:
            continue
        sway, talk = amplitude
        angles = np.radians(sway * _smooth_noise(rng, t, _SWAY_HZ, 3)
                            + talk * envelope[:, None] * _smooth_noise(rng, t, _SPEAKING_HZ, 3))  # [F, 3]
        delta = axis_rotation(angles[:, 0], 0) @ axis_rotation(angles[:, 1], 1) @ axis_rotation(angles[:, 2], 2)
        rotations[:, j] = rotations[:, j] @ delta
    offset = _WEIGHT_SHIFT_CM * _smooth_noise(rng, t, (0.04, 0.15), 3)
    offset[:, up_axis] = 0.0  # sway sideways and forwards, never up
    return rotations, offset


def _joint_amplitude(name: str) -> tuple[float, float] | None:
    for fragment, amplitude in _AMPLITUDES.items():
        if name.startswith(fragment):
            return amplitude
    return None


def _smooth_noise(rng: np.random.Generator, t: np.ndarray, band: tuple[float, float], channels: int) -> np.ndarray:
    """[len(t), channels] sums of random sinusoids in `band` Hz, unit RMS per channel."""
    freqs = np.exp(rng.uniform(np.log(band[0]), np.log(band[1]), size=(_COMPONENTS, channels)))
    phases = rng.uniform(0, 2 * np.pi, size=(_COMPONENTS, channels))
    weights = rng.uniform(0.5, 1.0, size=(_COMPONENTS, channels))
    weights /= np.sqrt((weights ** 2).sum(axis=0) / 2)  # each sinusoid has RMS w/sqrt(2)
    return np.einsum("kc,tkc->tc", weights, np.sin(2 * np.pi * freqs * t[:, None, None] + phases))
