"""Frozen poses and which hand gestures: two failures the paper's measures do not see.

A model that stops moving between gestures, or keeps a hand raised long after a gesture ended,
can still score a fair FGD and velocity. `longest_holds` finds the longest such hold outside any
labelled gesture; `handedness` says which hand each sample raises for the gestures that can be
made with either hand (the demo corpus merges left-, right- and both-handed waves and raise-ups
into one class each, so a model whose samples differ in style should use both).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bodyformer.constants import FPS
from bodyformer.data.genea_reader import GestureFrames
from bodyformer.motion.skeleton import Skeleton

_UP = 1  # Y is up in the demo corpus's skeleton
HAND_NAMES = (("Hand_L", "LeftHand"), ("Hand_R", "RightHand"))  # (left, right): Bandai, then GENEA names
SHOULDER_NAMES = (("UpperArm_L", "LeftArm"), ("UpperArm_R", "RightArm"))
STILL_CM_PER_S = 1.0  # both hands slower than this: the body holds its pose
ONE_HANDED_CLASSES = ("wave", "raise-up")
RAISED_CM = 15.0  # a hand counts as used when it rises this far above its resting height
_GESTURE_MARGIN_S = 0.5  # around a stroke, when a label gives no clip span


@dataclass(frozen=True)
class Holds:
    still_s: float  # longest run with both hands still, outside gesture spans
    raised_s: float  # longest run with a hand above its shoulder, outside gesture spans


def _joint(skeleton: Skeleton, candidates: tuple[str, ...]) -> int | None:
    return next((skeleton.names.index(n) for n in candidates if n in skeleton.names), None)


def hand_joints(skeleton: Skeleton) -> list[int] | None:
    """The joint indices of the left and right hand (HAND_NAMES), or None where either is missing."""
    hands = [_joint(skeleton, names) for names in HAND_NAMES]
    return None if None in hands else hands


def gesture_free_frames(labels: tuple[GestureFrames, ...] | None, num_frames: int) -> np.ndarray:
    """[T] True outside every labelled gesture (its clip, or its stroke with a margin)."""
    free = np.ones(num_frames, dtype=bool)
    margin = int(_GESTURE_MARGIN_S * FPS)
    for label in labels or ():
        start, end = label.clip if label.clip is not None else (label.stroke[0] - margin, label.stroke[1] + margin)
        free[max(start, 0):max(end, 0)] = False
    return free


def _longest_run(mask: np.ndarray) -> int:
    best = run = 0
    for value in mask:
        run = run + 1 if value else 0
        best = max(best, run)
    return best


def hand_speed(positions: np.ndarray, skeleton: Skeleton, fps: int = FPS) -> np.ndarray:
    """[..., T-1, 2] speed (the skeleton's unit per second) of the left and right hand between
    consecutive frames of positions [..., T, J, 3]."""
    hands = hand_joints(skeleton)
    if hands is None:
        raise ValueError("the skeleton has no hands named " + " or ".join(n for names in HAND_NAMES for n in names))
    return np.linalg.norm(np.diff(positions[..., hands, :], axis=-3), axis=-1) * fps


def longest_holds(positions: np.ndarray, skeleton: Skeleton, free: np.ndarray) -> Holds:
    """The longest holds of one sample's positions [T,J,3] (cm) over the frames `free` [T] allows;
    nan where the skeleton has no recognisable hands."""
    hands = hand_joints(skeleton)
    shoulders = [_joint(skeleton, names) for names in SHOULDER_NAMES]
    if hands is None or None in shoulders:
        return Holds(float("nan"), float("nan"))
    speed = hand_speed(positions, skeleton).max(axis=-1)  # [T-1]
    still = np.r_[False, speed < STILL_CM_PER_S] & free
    raised = (positions[:, hands, _UP] > positions[:, shoulders, _UP]).any(axis=-1) & free
    return Holds(still_s=_longest_run(still) / FPS, raised_s=_longest_run(raised) / FPS)


def hands_used(positions: np.ndarray, skeleton: Skeleton, span: tuple[int, int]) -> str:
    """'left', 'right', 'both' or 'none': which hands rise RAISED_CM above their height at the
    span's start (before the stroke) during the span [start, end) of positions [T,J,3]."""
    hands = hand_joints(skeleton)
    if hands is None:
        return "none"
    start, end = span
    height = positions[start:end, hands, _UP]  # [S,2]
    if len(height) == 0:
        return "none"
    up = (height.max(axis=0) - height[0]) > RAISED_CM
    return {(True, True): "both", (True, False): "left", (False, True): "right"}.get(tuple(bool(u) for u in up), "none")


def handedness(samples: dict[str, np.ndarray], labels: dict[str, tuple[GestureFrames, ...]],
               skeleton: Skeleton) -> dict[str, float | int]:
    """Over every one-handed-class gesture of the split and every sample [N,T,J,3] of its recording:
    the share of samples gesturing with the left, right or both hands (or none), and the share of
    gestures whose samples do not all use the same hand(s) (`varied`, needs N > 1)."""
    counts = {"left": 0, "right": 0, "both": 0, "none": 0}
    varied, gestures = 0, 0
    for recording_id, recording_labels in labels.items():
        for label in recording_labels:
            if label.gesture not in ONE_HANDED_CLASSES:
                continue
            start = max(label.stroke[0] - int(_GESTURE_MARGIN_S * FPS), 0)
            used = [hands_used(sample, skeleton, (start, label.stroke[1])) for sample in samples[recording_id]]
            for hand in used:
                counts[hand] += 1
            gestures += 1
            varied += len({u for u in used if u != "none"}) > 1
    total = sum(counts.values())
    shares = {hand: (count / total if total else float("nan")) for hand, count in counts.items()}
    return shares | {"varied": varied / gestures if gestures else float("nan"), "gestures": gestures}
