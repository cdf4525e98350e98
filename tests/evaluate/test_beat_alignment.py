"""Beat alignment (BC) on cases whose answer is known."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.constants import FPS
from bodyformer.evaluate.beat_alignment import (
    SIGMA_S,
    beat_alignment,
    beat_scores,
    hand_speed,
    looped,
    motion_beats,
)
from bodyformer.motion.skeleton import Skeleton

SKELETON = Skeleton(names=("Hips", "Hand_L", "Hand_R"), parents=[-1, 0, 0], offsets=np.zeros((3, 3)),
                    channels=[("Xrotation", "Yrotation", "Zrotation")] * 3)


def pausing_hands(pauses: np.ndarray, seconds: float, peak_cm_per_s: float = 60.0) -> np.ndarray:
    """[T, 3, 3] positions whose hands swing along X and come to rest exactly at the times `pauses`
    (s): between two pauses the speed rises as a sine bump to `peak_cm_per_s` and falls to 0."""
    frames = int(seconds * FPS) + 1
    t = (np.arange(frames - 1) + 0.5) / FPS  # when each speed sample is measured
    edges = np.concatenate([[0.0], pauses, [seconds]])
    speed = np.zeros_like(t)
    for start, stop in zip(edges[:-1], edges[1:]):
        inside = (t > start) & (t < stop)
        speed[inside] = peak_cm_per_s * np.sin(np.pi * (t[inside] - start) / (stop - start))
    x = np.concatenate([[0.0], np.cumsum(speed / FPS)])  # [T]
    positions = np.zeros((frames, 3, 3))
    positions[:, 1, 0] = x
    positions[:, 2, 0] = -x
    return positions


def test_bc_is_one_on_the_beats_and_falls_with_the_distance():
    beats = np.array([1.0, 2.0, 3.5])
    assert beat_alignment(beats, beats) == pytest.approx(1.0)
    assert beat_alignment(beats + SIGMA_S, beats) == pytest.approx(np.exp(-0.5))
    assert beat_alignment(beats + 0.4, beats + 5.0) < 1e-6  # far from every beat
    assert beat_alignment(beats, np.array([])) == 0.0  # motion without a beat
    assert np.isnan(beat_alignment(np.array([]), beats))  # audio without an onset: nothing to align


def test_the_beats_of_a_swinging_hand_are_its_pauses():
    pauses = np.array([0.8, 1.6, 2.5, 3.3, 4.2])
    speed = hand_speed(pausing_hands(pauses, 5.0), SKELETON)
    assert speed.shape == (100, 2) and speed.max() == pytest.approx(60.0, rel=0.05)
    found = motion_beats(speed)
    # both hands pause at once: every pause twice, each within one speed sample (1 / FPS) of it
    assert len(found) == 2 * len(pauses)
    assert np.abs(found.reshape(-1, 2) - pauses[:, None]).max() <= 1 / FPS
    assert beat_alignment(pauses, found) > 0.9


def test_still_or_trembling_hands_have_no_beats():
    rng = np.random.default_rng(0)
    still = np.zeros((101, 3, 3))
    trembling = still + rng.normal(scale=0.02, size=still.shape)  # about 0.5 cm/s of jitter
    assert motion_beats(hand_speed(still, SKELETON)).size == 0
    assert motion_beats(hand_speed(trembling, SKELETON)).size == 0


def test_the_control_scores_the_motion_against_the_next_recordings_audio():
    pauses = [np.array([0.8, 1.6, 2.5, 3.3, 4.2]), np.array([0.5, 1.9, 3.0, 4.6])]
    beats = [[motion_beats(hand_speed(pausing_hands(p, 5.0), SKELETON))] for p in pauses]
    scores = beat_scores(beats, pauses, [5.0, 5.0])
    assert scores.score > 0.9
    expected = np.mean([beat_alignment(pauses[1], beats[0][0]), beat_alignment(pauses[0], beats[1][0])])
    assert scores.control == pytest.approx(expected) and scores.control < 0.5
    assert np.isnan(beat_scores(beats[:1], pauses[:1], [5.0]).control)  # one recording: no other audio


def test_looped_onsets_cover_the_motion():
    assert looped(np.array([0.2, 1.0]), 1.5, 4.0).tolist() == pytest.approx([0.2, 1.0, 1.7, 2.5, 3.2])
