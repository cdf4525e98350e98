"""A corpus split loaded for evaluation: each recording's ground-truth motion at FPS, its words,
speaking modes and gesture labels, read through the corpus reader (data.genea_reader)."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from bodyformer.constants import AUDIO_RATE, FPS
from bodyformer.data.genea_reader import SPLITS, GestureFrames, GestureLabel, Recording, read_corpus
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.skeleton import Skeleton
from bodyformer.speech.modes import speaking_modes, voice_activity_modes
from bodyformer.speech.onsets import ONSET_RATE, audio_onsets
from bodyformer.speech.words import Word


@dataclass(frozen=True)
class EvaluationRecording:
    source: Recording  # where the files are; audio is read from it at each generator's rate
    words: list[Word] | None  # None: the corpus has no transcript for it
    skeleton: Skeleton
    rotations: np.ndarray  # [T, J, 3, 3] ground-truth local rotations at FPS
    translations: np.ndarray  # [J, 3] local translations of frame 0, used for every frame
    mode: np.ndarray  # [T] speaking mode from the word timings (from voice activity without them)

    @property
    def id(self) -> str:
        return self.source.id

    @property
    def gestures(self) -> tuple[GestureLabel, ...] | None:
        """None where the corpus has no gesture labels."""
        return self.source.gestures

    @property
    def gesture_frames(self) -> tuple[GestureFrames, ...] | None:
        return self.source.gesture_frames(self.num_frames, FPS)

    @property
    def num_frames(self) -> int:
        return self.rotations.shape[0]

    def read_audio(self, rate: int) -> np.ndarray:
        """Mono float32 audio at `rate` (the evaluated model's, not the corpus's)."""
        return self.source.read_audio(rate)

    def positions(self, rotations: np.ndarray) -> np.ndarray:
        """FK positions [..., T, J, 3] of rotations [..., T, J, 3, 3] on this recording's body.

        Ground truth and generated motion both get frame 0's translations (root included):
        the model makes rotations only, so the metrics compare poses, not root travel.
        """
        return forward_kinematics(self.skeleton, rotations, self.translations[0], self.translations)

    @cached_property
    def onsets(self) -> np.ndarray:
        """The audio's onset times (s), for beat alignment (evaluate.beat_alignment); computed once."""
        return audio_onsets(self.read_audio(ONSET_RATE), ONSET_RATE)

    @cached_property
    def ground_truth_positions(self) -> np.ndarray:
        """[T, J, 3], computed once: every measure compares against it."""
        return self.positions(self.rotations)


def load_split(root: Path, split: str, limit: int | None = None) -> list[EvaluationRecording]:
    """The first `limit` (default all) recordings of a split in id order, in any layout the corpus
    reader reads (demo, Trinity, Talking With Hands)."""
    recordings = read_corpus(root, split)[:limit]
    if not recordings:
        raise FileNotFoundError(
            f"{root}: no {split} recordings (a BVH and a WAV or FLAC per recording, with a folder named "
            f"for the split: train/val/test, trn/tst, ...); the splits are {', '.join(SPLITS)}")
    return [_load(recording) for recording in recordings]


def _load(recording: Recording) -> EvaluationRecording:
    bvh = recording.read_motion(FPS)
    words = recording.read_words()
    if words is None:
        mode, _ = voice_activity_modes(recording.read_audio(AUDIO_RATE), AUDIO_RATE, bvh.num_frames, FPS)
    else:
        mode, _ = speaking_modes(words, bvh.num_frames, FPS)
    return EvaluationRecording(source=recording, words=words, skeleton=bvh.skeleton, rotations=bvh.rotations(),
                               translations=bvh.translations()[0], mode=mode)
