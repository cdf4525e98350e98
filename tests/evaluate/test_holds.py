"""Longest holds outside gestures, and which hand the samples gesture with."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.constants import FPS
from bodyformer.data.genea_reader import GestureFrames
from bodyformer.evaluate.holds import gesture_free_frames, handedness, hands_used, longest_holds
from bodyformer.motion.skeleton import Skeleton

NAMES = ("Hips", "UpperArm_L", "Hand_L", "UpperArm_R", "Hand_R")
SKELETON = Skeleton(names=NAMES, parents=[-1, 0, 1, 0, 3], offsets=np.zeros((5, 3)),
                    channels=[("Xrotation", "Yrotation", "Zrotation")] * 5)
HAND_L, HAND_R = 2, 4


def _moving(frames: int, seed: int = 0) -> np.ndarray:
    """[T,5,3] cm: shoulders at 140 cm, hands hanging at 80 cm and moving 5 cm/frame."""
    rng = np.random.default_rng(seed)
    positions = np.zeros((frames, 5, 3))
    positions[:, [1, 3], 1] = 140.0
    positions[:, [HAND_L, HAND_R], 1] = 80.0
    positions[:, [HAND_L, HAND_R], 0] = np.cumsum(rng.choice([-5.0, 5.0], size=(frames, 2)), axis=0)
    return positions


def _label(gesture: str, stroke: tuple[int, int], clip: tuple[int, int] | None = None) -> GestureFrames:
    return GestureFrames(gesture=gesture, held_out=False, phrase=stroke, stroke=stroke, clip=clip)


def test_a_freeze_and_a_raised_hand_are_measured_outside_gestures_only():
    positions = _moving(20 * FPS)
    positions[2 * FPS:7 * FPS] = positions[2 * FPS]  # frozen for 5 s
    positions[10 * FPS:13 * FPS, HAND_R, 1] = 150.0  # right hand above its shoulder for 3 s
    holds = longest_holds(positions, SKELETON, np.ones(20 * FPS, dtype=bool))
    assert holds.still_s == pytest.approx(5.0, abs=0.1) and holds.raised_s == pytest.approx(3.0, abs=0.1)
    # the raised hand inside a labelled gesture's clip is no hold; the freeze outside it still is
    free = gesture_free_frames((_label("wave", (10 * FPS, 12 * FPS), clip=(9 * FPS, 14 * FPS)),), 20 * FPS)
    holds = longest_holds(positions, SKELETON, free)
    assert holds.still_s == pytest.approx(5.0, abs=0.1) and holds.raised_s == 0.0
    assert longest_holds(_moving(100), SKELETON, np.ones(100, dtype=bool)).still_s < 0.1


def test_handedness_tells_left_right_and_both_and_whether_samples_differ():
    base = _moving(6 * FPS)
    left, right, both = base.copy(), base.copy(), base.copy()
    for sample, hands in ((left, [HAND_L]), (right, [HAND_R]), (both, [HAND_L, HAND_R])):
        sample[2 * FPS:4 * FPS, hands, 1] += 40.0
    span = (FPS, 5 * FPS)
    assert [hands_used(s, SKELETON, span) for s in (left, right, both, base)] == ["left", "right", "both", "none"]
    labels = {"a": (_label("wave", (int(1.5 * FPS), 5 * FPS)), _label("bow", (int(1.5 * FPS), 5 * FPS)))}
    alike = handedness({"a": np.stack([left, left])}, labels, SKELETON)
    assert alike["left"] == 1.0 and alike["varied"] == 0.0 and alike["gestures"] == 1  # bow is not one-handed
    differ = handedness({"a": np.stack([left, right, both])}, labels, SKELETON)
    assert differ["varied"] == 1.0 and differ["right"] == pytest.approx(1 / 3)
