"""A corpus split as evaluation recordings: audio, words, ground-truth motion, modes, gestures."""
from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import soundfile

from bodyformer.constants import FPS
from bodyformer.motion.bvh import read_bvh
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.skeleton import Skeleton
from bodyformer.speech.modes import speaking_modes
from bodyformer.speech.words import Word, parse_words


@dataclass(frozen=True)
class GestureLabel:
    """One gesture the corpus placed on a trigger phrase, with its spans in seconds."""

    gesture: str
    phrase: str
    held_out: bool  # the phrasing never occurs in the train split
    phrase_span: tuple[float, float]
    stroke_span: tuple[float, float]


@dataclass(frozen=True)
class Recording:
    id: str
    audio: np.ndarray  # float32 [S], mono, at the corpus rate
    rate: int
    words: list[Word]
    skeleton: Skeleton
    rotations: np.ndarray  # [T, J, 3, 3] ground-truth local rotations at FPS
    translations: np.ndarray  # [J, 3] local translations of frame 0, used for every frame
    mode: np.ndarray  # [T] speaking mode from the word timings
    gestures: tuple[GestureLabel, ...]

    @property
    def num_frames(self) -> int:
        return self.rotations.shape[0]

    def positions(self, rotations: np.ndarray) -> np.ndarray:
        """FK positions [..., T, J, 3] of rotations [..., T, J, 3, 3] on this recording's body.

        Ground truth and generated motion both get frame 0's translations (root included):
        the model makes rotations only, so the metrics compare poses, not root travel.
        """
        return forward_kinematics(self.skeleton, rotations, self.translations[0], self.translations)

    @cached_property
    def ground_truth_positions(self) -> np.ndarray:
        """[T, J, 3], computed once: every measure compares against it."""
        return self.positions(self.rotations)


def load_split(root: Path, split: str, limit: int | None = None) -> list[Recording]:
    """The recordings of `<root>/<split>/` in id order, with gestures from `<root>/labels.json`."""
    root = Path(root)
    labels = _labels(root)
    paths = sorted((root / split).glob("*.bvh"))[:limit]
    if not paths:
        raise FileNotFoundError(f"{root / split}: no .bvh recordings")
    return [_recording(path, labels.get(path.stem, ())) for path in paths]


def _recording(bvh_path: Path, gestures: tuple[GestureLabel, ...]) -> Recording:
    bvh = read_bvh(bvh_path)
    if bvh.fps != FPS:
        raise ValueError(f"{bvh_path}: {bvh.fps} fps, the evaluation expects {FPS}")
    audio, rate = soundfile.read(bvh_path.with_suffix(".wav"), dtype="float32", always_2d=True)
    words = parse_words(bvh_path.with_suffix(".tsv").read_text(), bvh_path.with_suffix(".tsv").name)
    mode, _ = speaking_modes(words, bvh.num_frames, FPS)
    return Recording(id=bvh_path.stem, audio=audio.mean(axis=1), rate=rate, words=words,
                     skeleton=bvh.skeleton, rotations=bvh.rotations(),
                     translations=bvh.translations()[0], mode=mode, gestures=gestures)


def _labels(root: Path) -> dict[str, tuple[GestureLabel, ...]]:
    path = root / "labels.json"
    if not path.exists():
        return {}
    found: dict[str, list[GestureLabel]] = {}
    for entry in json.loads(path.read_text())["gestures"]:  # the demo builder's format
        found.setdefault(entry["recording"], []).append(GestureLabel(
            gesture=entry["class"], phrase=entry["phrase"], held_out=bool(entry["held_out"]),
            phrase_span=(entry["phrase_start"], entry["phrase_end"]),
            stroke_span=(entry["stroke_start"], entry["stroke_end"])))
    return {key: tuple(value) for key, value in found.items()}
