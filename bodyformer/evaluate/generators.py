"""What the evaluator evaluates: anything that turns a recording's speech into rotations.

A `MotionGenerator` is called as `generate(recording, num_samples, seed)` and returns local
rotations [N, T, J, 3, 3] with T = recording.num_frames. The model (an exported version
directory or a torch checkpoint) and the baselines all go through this one interface.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from bodyformer.evaluate.corpus import Recording

if TYPE_CHECKING:
    from bodyformer.speech.features import SpeechFeatures

MotionGenerator = Callable[[Recording, int, int], np.ndarray]


def fit_length(rotations: np.ndarray, frames: int) -> np.ndarray:
    """Crop or repeat-last-frame rotations [..., t, J, 3, 3] to `frames` frames.

    Features and BVH can differ by a frame of rounding; a shorter source is cycled so an
    unmatched recording still moves for the whole length.
    """
    t = rotations.shape[-4]
    index = np.arange(frames) % t if t < frames - 1 else np.minimum(np.arange(frames), t - 1)
    return rotations[..., index, :, :, :]


def runtime_generator(model_dir: Path, temperature: float = 1.0) -> MotionGenerator:
    """An exported model version directory, run by the onnxruntime GestureModel."""
    from bodyformer.runtime.model import GestureModel

    model = GestureModel(Path(model_dir))
    model.load()

    def generate(recording: Recording, num_samples: int, seed: int) -> np.ndarray:
        features = model.features(recording.audio, recording.words)
        generation = model.generate(features, num_samples, seed, temperature)
        return fit_length(np.asarray(generation.rotations), recording.num_frames)

    return generate


def unmatched_generator(recordings: list[Recording]) -> MotionGenerator:
    """The paper's Unmatch baseline: real motion of other recordings, paired with this speech.

    Sample k of recording i is the ground truth of recording i + 1 + k (cyclically).
    """
    if len(recordings) < 2:
        raise ValueError("the unmatched baseline needs at least two recordings")
    order = {r.id: i for i, r in enumerate(recordings)}

    def generate(recording: Recording, num_samples: int, seed: int) -> np.ndarray:
        i = order[recording.id]
        others = [recordings[(i + 1 + k) % len(recordings)] for k in range(num_samples)]
        return np.stack([fit_length(o.rotations, recording.num_frames) for o in others])

    return generate


def mean_rotations(recordings: list[Recording]) -> np.ndarray:
    """The mean pose [J, 3, 3]: per-joint mean matrix projected back onto the rotations (SVD)."""
    total = sum(r.rotations.sum(axis=0) for r in recordings)  # [J, 3, 3]
    u, _, vt = np.linalg.svd(total)
    fix = np.ones_like(total[..., 0])  # [J, 3]: flip the last axis where U V^T is a reflection
    fix[:, -1] = np.sign(np.linalg.det(u @ vt))
    return (u * fix[:, None, :]) @ vt


def mean_pose_generator(train: list[Recording]) -> MotionGenerator:
    """A still body in the train split's mean pose, for every frame and every sample."""
    pose = mean_rotations(train)

    def generate(recording: Recording, num_samples: int, seed: int) -> np.ndarray:
        return np.broadcast_to(pose, (num_samples, recording.num_frames, *pose.shape)).copy()

    return generate


def checkpoint_generator(path: Path, featurize: Callable[[Recording], "SpeechFeatures"],
                         temperature: float = 1.0, seed_frames: int = 20) -> MotionGenerator:
    """A torch training checkpoint, sampled window by window like the runtime does.

    `featurize` gives the recording's speech features (the checkpoint holds no text encoder
    or word PCA). Each window after the first starts `seed_frames` before the previous one
    ends and continues from its last poses; every window reuses the same seed, so sample k
    keeps its noise vector for the whole recording.
    """
    import torch

    from bodyformer.motion.rotations import sixd_to_matrix
    from bodyformer.train.checkpoint import load_model
    from bodyformer.train.data import Normalisation

    model, state = load_model(Path(path))
    stats = Normalisation.from_tensors(state["normalisation"])
    window = model.config.window
    if not 0 <= seed_frames < window:
        raise ValueError(f"seed_frames {seed_frames} must be below the window {window}")

    def generate(recording: Recording, num_samples: int, seed: int) -> np.ndarray:
        features = featurize(recording)
        speech = torch.as_tensor((features.features - stats.speech_mean) / stats.speech_std, dtype=torch.float32)
        mode = torch.as_tensor(features.mode, dtype=torch.long)
        mode_time = torch.as_tensor(features.mode_time, dtype=torch.float32)
        T = speech.shape[0]
        poses = torch.zeros(num_samples, T, model.config.pose_dim)  # [N, T, 6J], normalised
        start, seeded = 0, 0
        while True:
            stop = min(start + window, T)
            window_poses = [model.sample(speech[start:stop], mode[start:stop], mode_time[start:stop], 1,
                                         temperature, torch.Generator().manual_seed(seed + k),
                                         poses[k, start:start + seeded] if seeded else None)
                            for k in range(num_samples)]  # one call a sample: sample k uses seed + k
            poses[:, start:stop] = torch.cat(window_poses)  # [N, stop - start, 6J]
            if stop == T:
                break
            start, seeded = stop - seed_frames, seed_frames
        sixd = poses.numpy() * stats.motion_std + stats.motion_mean
        rotations = sixd_to_matrix(sixd.reshape(num_samples, T, -1, 6))  # [N, T, J, 3, 3]
        return fit_length(rotations, recording.num_frames)

    return generate
