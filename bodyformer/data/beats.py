"""Beat gestures: small forearm strokes on the stressed syllables of the speech.

Between trigger phrases the demo corpus used to give the body nothing the voice predicts, so
the audio features carried no information and speech without words froze the body. Human beat
gestures fall on stressed syllables and pitch accents; here a beat is a quick flexion of the
elbow (and a little of the wrist) timed on each energy onset of the speech. The flexion axis of
each elbow is the capture's own: the main axis its rotation turns about across the gesture clips.
Which arm beats, and how strongly, is drawn per utterance, so the beats vary in style as well as
following the voice.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks
from scipy.spatial.transform import Rotation

from bodyformer.speech.words import Word

BEAT_JOINTS = (("LowerArm_L", "Hand_L"), ("LowerArm_R", "Hand_R"))  # (elbow, wrist) per side
_ENVELOPE_HOP_S = 0.01
_MIN_SPACING_S = 0.3  # beats come at most about three a second
_PULSE_WIDTH_S = 0.11  # a beat rises and falls over about 0.4 s
_WRIST_SHARE = 0.35  # of the elbow's angle


@dataclass(frozen=True)
class BeatStyle:
    """One utterance's beats: which arms (left, right) and the elbow's peak angle in degrees."""

    arms: tuple[bool, bool]
    degrees: float


def stress_times(audio: np.ndarray, rate: int, words: list[Word], threshold: float = 0.25) -> np.ndarray:
    """Seconds of the speech's energy onsets inside words: peaks of the rising log-energy envelope
    at least `_MIN_SPACING_S` apart, the weakest (below `threshold` of the strongest) dropped."""
    hop = int(rate * _ENVELOPE_HOP_S)
    frames = len(audio) // hop
    if frames < 3 or not words:
        return np.zeros(0)
    energy = np.log1p(1e3 * np.sqrt((audio[:frames * hop].reshape(frames, hop) ** 2).mean(axis=1)))
    rise = np.clip(np.diff(energy, prepend=energy[0]), 0, None)
    rise = np.convolve(rise, np.ones(5) / 5, mode="same")
    inside = np.zeros(frames, dtype=bool)
    for word in words:
        inside[int(word.start / _ENVELOPE_HOP_S):int(np.ceil(word.end / _ENVELOPE_HOP_S))] = True
    rise = np.where(inside, rise, 0.0)
    if rise.max() <= 0:
        return np.zeros(0)
    peaks, _ = find_peaks(rise, height=threshold * rise.max(), distance=int(_MIN_SPACING_S / _ENVELOPE_HOP_S))
    return peaks * _ENVELOPE_HOP_S


def flexion_axes(rotations: list[np.ndarray], rests: list[np.ndarray]) -> np.ndarray:
    """The main local axis [3] a joint turns about, signed so that its usual turn is positive.
    rotations: per clip the joint's local rotations [F,3,3]; rests: per clip its rest rotation [3,3]."""
    turns = np.concatenate([Rotation.from_matrix(np.swapaxes(rest, -1, -2) @ r).as_rotvec()
                            for r, rest in zip(rotations, rests)])  # [sum F, 3]
    _, _, vt = np.linalg.svd(turns, full_matrices=False)
    axis = vt[0]
    return axis if (turns @ axis).mean() >= 0 else -axis


def draw_beat_style(rng: np.random.Generator) -> BeatStyle:
    """Right arm, left arm or both (right-handed speakers beat with the right hand more often)."""
    arms = ((False, True), (True, False), (True, True))[int(rng.choice(3, p=(0.45, 0.25, 0.3)))]
    return BeatStyle(arms=arms, degrees=float(rng.uniform(10.0, 22.0)))


def beat_angles(times: np.ndarray, num_frames: int, fps: float, rng: np.random.Generator) -> np.ndarray:
    """[F] radians: a smooth pulse per beat, each with its own strength (0.6 to 1.0 of the peak)."""
    t = np.arange(num_frames) / fps
    strengths = rng.uniform(0.6, 1.0, size=len(times))
    pulses = strengths[:, None] * np.exp(-0.5 * ((t[None, :] - times[:, None]) / _PULSE_WIDTH_S) ** 2)
    return pulses.max(axis=0) if len(times) else np.zeros(num_frames)


def add_beats(rotations: np.ndarray, joint_names: list[str], axes: dict[str, np.ndarray],
              pulse: np.ndarray, style: BeatStyle) -> np.ndarray:
    """Local rotations [F,J,3,3] with a beat pulse [F] (0..1) turned about the elbows' and wrists'
    flexion axes, on the arms `style` picks, peaking at `style.degrees` at the elbow."""
    out = rotations.copy()
    index = {name: j for j, name in enumerate(joint_names)}
    angle = pulse * np.radians(style.degrees)  # [F]
    for beats, joints in zip(style.arms, BEAT_JOINTS):
        for joint, share in zip(joints, (1.0, _WRIST_SHARE)):
            if beats and joint in index and joint in axes:
                turn = Rotation.from_rotvec(share * angle[:, None] * axes[joint][None, :]).as_matrix()
                out[:, index[joint]] = out[:, index[joint]] @ turn
    return out
