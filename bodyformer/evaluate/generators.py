"""What the evaluator evaluates: anything that turns a recording's speech into rotations.

A `MotionGenerator` is called as `generate(recording, num_samples, seed)` with an
`EvaluationRecording` and returns local rotations [N, T, J, 3, 3] with T = recording.num_frames.
The model (an exported version directory, sampled by the runtime as the service does) and the
baselines all go through this one interface.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from bodyformer.evaluate.ground_truth import EvaluationRecording

MotionGenerator = Callable[[EvaluationRecording, int, int], np.ndarray]


def fit_length(rotations: np.ndarray, frames: int) -> np.ndarray:
    """Crop or repeat-last-frame rotations [..., t, J, 3, 3] to `frames` frames.

    Features and BVH can differ by a frame of rounding; a shorter source is cycled so an
    unmatched recording still moves for the whole length.
    """
    t = rotations.shape[-4]
    index = np.arange(frames) % t if t < frames - 1 else np.minimum(np.arange(frames), t - 1)
    return rotations[..., index, :, :, :]


def runtime_generator(model_dir: Path, temperature: float = 1.0, with_words: bool = True) -> MotionGenerator:
    """An exported model version directory, run by the onnxruntime GestureModel on each recording's
    audio at the model's rate, with its word timings or (with_words False) as a request without any."""
    from bodyformer.runtime.model import GestureModel

    model = GestureModel(Path(model_dir))
    model.load()

    def generate(recording: EvaluationRecording, num_samples: int, seed: int) -> np.ndarray:
        features = model.features(recording.read_audio(model.manifest.audio_rate),
                                  recording.words if with_words else None)
        generation = model.generate(features, num_samples, seed, temperature)
        return fit_length(np.asarray(generation.rotations), recording.num_frames)

    return generate


def unmatched_generator(recordings: list[EvaluationRecording],
                        pool: list[EvaluationRecording] | None = None) -> MotionGenerator:
    """The paper's Unmatch baseline: real motion of other recordings, paired with this speech.

    Without `pool`, sample k of recording i is the ground truth of recording i + 1 + k (cyclically),
    as in the paper; its motion is then the evaluated split's own, reordered. With a pool (the train
    split), sample k of recording i is pool recording i * N + k (cyclically): real motion from
    outside the evaluated split, as a generator's is.
    """
    if pool is None and len(recordings) < 2:
        raise ValueError("the unmatched baseline needs at least two recordings")
    order = {r.id: i for i, r in enumerate(recordings)}

    def generate(recording: EvaluationRecording, num_samples: int, seed: int) -> np.ndarray:
        i = order[recording.id]
        if pool is None:
            others = [recordings[(i + 1 + k) % len(recordings)] for k in range(num_samples)]
        else:
            others = [pool[(i * num_samples + k) % len(pool)] for k in range(num_samples)]
        return np.stack([fit_length(o.rotations, recording.num_frames) for o in others])

    return generate


def mean_rotations(recordings: list[EvaluationRecording]) -> np.ndarray:
    """The mean pose [J, 3, 3]: per-joint mean matrix projected back onto the rotations (SVD)."""
    total = sum(r.rotations.sum(axis=0) for r in recordings)  # [J, 3, 3]
    u, _, vt = np.linalg.svd(total)
    fix = np.ones_like(total[..., 0])  # [J, 3]: flip the last axis where U V^T is a reflection
    fix[:, -1] = np.sign(np.linalg.det(u @ vt))
    return (u * fix[:, None, :]) @ vt


def mean_pose_generator(train: list[EvaluationRecording]) -> MotionGenerator:
    """A still body in the train split's mean pose, for every frame and every sample."""
    pose = mean_rotations(train)

    def generate(recording: EvaluationRecording, num_samples: int, seed: int) -> np.ndarray:
        return np.broadcast_to(pose, (num_samples, recording.num_frames, *pose.shape)).copy()

    return generate
