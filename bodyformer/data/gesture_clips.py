"""The gesture clips of the Bandai Namco capture: load, resample, find each one's rest and stroke.

A clip's stroke is the span where its hands, forearms and head move fast (FK positions); the
slow frames before it are its rest pose. Every clip is turned to face the same way, with its
hips over the origin at rest, so that a gesture from one clip blends into an idle base made
from another's rest pose without sliding or turning.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import FPS
from bodyformer.data.lexicon import clip_class
from bodyformer.motion.bvh import read_bvh
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.resample import resample_bvh
from bodyformer.motion.rotations import axis_rotation
from bodyformer.motion.skeleton import Skeleton, select_joints

LICENCE = "CC BY-NC 4.0 (Bandai Namco Research Motion Dataset)"
SPEED_JOINTS = ("Head", "LowerArm_L", "LowerArm_R", "Hand_L", "Hand_R")
_LATERAL_JOINTS = ("UpperLeg_L", "UpperLeg_R")  # their difference points to the body's left
_HIPS = "Hips"
_UP = 1  # Y is up in this capture
_SMOOTH_S = 0.25  # speed smoothing window
_REST_SPEED = 40.0  # cm/s, summed over SPEED_JOINTS: slower is resting
_ACTIVE_FRACTION = 0.15  # a frame is active above this fraction of the clip's peak speed, too
_HANDS_DOWN_CM = 5.0  # a rest pose with both hands below hips height + this is a usable idle pose


@dataclass(frozen=True)
class Motion:
    """Local rotations [F, J, 3, 3] and translations [F, J, 3] (BVH position channels)."""

    rotations: np.ndarray
    translations: np.ndarray

    @property
    def num_frames(self) -> int:
        return len(self.rotations)

    def slice(self, start: int, stop: int) -> Motion:
        return Motion(self.rotations[start:stop], self.translations[start:stop])


@dataclass(frozen=True)
class GestureClip:
    name: str  # the file's stem, e.g. dataset-1_bow_happy_001
    gesture: str  # the lexicon's class
    content: str  # the capture's content name, e.g. wave-left-hand
    style: str  # e.g. dataset-1/happy
    motion: Motion  # at FPS, facing +X lateral, hips over the origin at rest
    stroke: tuple[int, int]  # frames [start, stop)
    rest_frame: int  # the calmest frame outside the stroke
    hands_down: bool  # the rest pose is calm and hangs the arms: usable as an idle pose

    @property
    def seconds(self) -> float:
        return self.motion.num_frames / FPS


@dataclass(frozen=True)
class ClipLibrary:
    skeleton: Skeleton
    clips: tuple[GestureClip, ...]

    @property
    def styles(self) -> tuple[str, ...]:
        return tuple(sorted({clip.style for clip in self.clips}))

    def of_class(self, gesture: str) -> list[GestureClip]:
        return [clip for clip in self.clips if clip.gesture == gesture]


def parse_clip_name(stem: str) -> tuple[str, str, str] | None:
    """"dataset-2_wave-left-hand_normal_003" -> ("wave-left-hand", "dataset-2/normal", take)."""
    parts = stem.split("_")
    if len(parts) != 4 or not parts[0].startswith("dataset-"):
        return None
    dataset, content, style, take = parts
    return content, f"{dataset}/{style}", take


def load_clips(source: str | Path, names: list[str] | None = None, max_take: int | None = None) -> ClipLibrary:
    """Every gesture clip under `source` (a folder of clips, or a clone of the dataset's repository,
    searched recursively), optionally only the named stems or takes up to `max_take`, sorted by name."""
    paths = sorted(Path(source).rglob("*.bvh"), key=lambda p: p.name)
    if names is not None:
        paths = [p for p in paths if p.stem in set(names)]
    skeleton, clips = None, []
    for path in paths:
        parsed = parse_clip_name(path.stem)
        gesture = clip_class(parsed[0]) if parsed else None
        if gesture is None or (max_take is not None and not (parsed[2].isdigit() and int(parsed[2]) <= max_take)):
            continue
        bvh = read_bvh(path)
        if skeleton is None:
            skeleton = bvh.skeleton
        elif bvh.skeleton.names != skeleton.names:
            raise ValueError(f"{path.name}: its skeleton differs from the other clips'")
        bvh = resample_bvh(bvh, FPS)
        motion = Motion(bvh.rotations(), bvh.translations())
        clips.append(_analyse(skeleton, path.stem, gesture, parsed[0], parsed[1], motion))
    if skeleton is None:
        raise FileNotFoundError(f"no gesture clips (dataset-N_<content>_<style>_NNN.bvh) in {source}")
    return ClipLibrary(skeleton, tuple(clips))


def joint_speed(skeleton: Skeleton, motion: Motion, fps: float,
                joints: tuple[str, ...] = SPEED_JOINTS) -> np.ndarray:
    """Summed speed [F] (cm/s) of the named joints' FK positions; frame 0 copies frame 1."""
    positions = forward_kinematics(skeleton, motion.rotations, motion.translations[:, 0], motion.translations)
    chosen = positions[:, select_joints(skeleton, joints)]  # [F, K, 3]
    speed = np.linalg.norm(np.diff(chosen, axis=0), axis=-1).sum(axis=1) * fps  # [F-1]
    return np.concatenate([speed[:1], speed]) if len(speed) else np.zeros(len(chosen))


def find_stroke(speed: np.ndarray, fps: float) -> tuple[int, int]:
    """[start, stop) from the first to the last active frame of the smoothed speed.

    The captures are cut tightly around the gesture, so the stroke often spans most of the clip;
    a slow hold inside it (the bottom of a bow) belongs to it.
    """
    width = max(1, int(round(_SMOOTH_S * fps)))
    smooth = np.convolve(speed, np.ones(width) / width, mode="same")
    threshold = max(_REST_SPEED, _ACTIVE_FRACTION * np.percentile(smooth, 95))
    active = np.flatnonzero(smooth > threshold)
    if len(active) == 0:
        return 0, len(speed)
    return int(active[0]), int(active[-1]) + 1


def _analyse(skeleton: Skeleton, name: str, gesture: str, content: str, style: str, motion: Motion) -> GestureClip:
    speed = joint_speed(skeleton, motion, FPS)
    stroke = find_stroke(speed, FPS)
    # The calmest frame outside the stroke (or at either end) is the clip's rest pose.
    candidates = np.unique(np.r_[0:stroke[0], stroke[1]:motion.num_frames, 0, motion.num_frames - 1])
    rest_frame = int(candidates[np.argmin(speed[candidates])])
    motion = _face_forward(skeleton, motion, rest_frame)
    positions = forward_kinematics(skeleton, motion.rotations[rest_frame], motion.translations[rest_frame, 0],
                                   motion.translations[rest_frame])
    hands = positions[select_joints(skeleton, ("Hand_L", "Hand_R")), _UP]
    hips = positions[select_joints(skeleton, (_HIPS,))[0], _UP]
    calm = speed[rest_frame] < _REST_SPEED
    return GestureClip(name=name, gesture=gesture, content=content, style=style, motion=motion,
                       stroke=stroke, rest_frame=rest_frame,
                       hands_down=bool(calm and (hands < hips + _HANDS_DOWN_CM).all()))


def _face_forward(skeleton: Skeleton, motion: Motion, rest_frame: int) -> Motion:
    """Turn the clip about the vertical so its rest pose's left points along +X, hips at x=z=0."""
    rotations, translations = motion.rotations.copy(), motion.translations.copy()
    positions = forward_kinematics(skeleton, rotations[rest_frame], translations[rest_frame, 0],
                                   translations[rest_frame])
    left, right = select_joints(skeleton, _LATERAL_JOINTS)
    lateral = positions[left] - positions[right]
    turn = axis_rotation(np.arctan2(lateral[2], lateral[0]), _UP)  # maps lateral onto the X-Y plane
    rotations[:, 0] = turn @ rotations[:, 0]
    translations[:, 0] = translations[:, 0] @ turn.T
    hips = turn @ positions[select_joints(skeleton, (_HIPS,))[0]]
    shift = hips.copy()
    shift[_UP] = 0.0  # keep the height
    translations[:, 0] -= shift
    return Motion(rotations, translations)
