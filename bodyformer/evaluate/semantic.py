"""Semantic gesture accuracy: does the model make the gesture its trigger phrase calls for?

A classifier is trained on ground-truth gesture strokes (plus rest segments as `none`) of the
train split; around each trigger phrase of the test split it finds where the generated motion
starts moving (the stroke onset, from summed joint speed) and labels the stroke that follows.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from bodyformer.evaluate.velocity import summed_velocity_norm

NONE = "none"  # the class of rest segments, and the label when no stroke starts
SEGMENT_FRAMES = 16  # every segment is resampled to this many frames before classifying
ONSET_FRACTION = 0.25  # onset: summed speed first reaches this fraction of a typical stroke peak
STROKE_QUANTILES = (25, 50, 75)  # stroke lengths tried after an onset: gestures differ in length


@dataclass(frozen=True)
class Segment:
    """Frames [start, end) of one sequence of joint positions [T, J, 3], with its class."""

    positions: np.ndarray
    start: int
    end: int
    label: str


@dataclass(frozen=True)
class Detection:
    label: str
    onset: int | None  # frame where the stroke starts; None when nothing moved


def segment_features(positions: np.ndarray, start: int, end: int) -> np.ndarray:
    """Pose and velocity of frames [start, end) resampled to SEGMENT_FRAMES, flattened.

    Positions are taken relative to the segment's first frame's mean joint, so a gesture is
    recognised by its shape, not by where the body stands.
    """
    clip = np.asarray(positions[start:end], dtype=np.float64)  # [t, J, 3]
    if clip.shape[0] < 2:
        raise ValueError(f"segment [{start}, {end}) has fewer than 2 frames")
    clip = clip - clip[0].mean(axis=0)
    source = np.linspace(0.0, 1.0, clip.shape[0])
    target = np.linspace(0.0, 1.0, SEGMENT_FRAMES)
    flat = clip.reshape(clip.shape[0], -1)  # [t, J*3]
    resampled = np.stack([np.interp(target, source, column) for column in flat.T], axis=1)
    velocity = np.diff(resampled, axis=0) * (SEGMENT_FRAMES / clip.shape[0])  # per source frame
    return np.concatenate([resampled.ravel(), velocity.ravel()])


class GestureClassifier:
    """Multinomial logistic regression on `segment_features`, with stroke statistics."""

    def __init__(self, classes: list[str], weight: np.ndarray, bias: np.ndarray,
                 mean: np.ndarray, std: np.ndarray, stroke_frames: tuple[int, ...], onset_speed: float) -> None:
        self.classes = classes
        self.weight, self.bias = weight, bias  # [D, K], [K]
        self.mean, self.std = mean, std  # feature standardisation, [D]
        self.stroke_frames = stroke_frames  # quartiles of the training strokes' lengths
        self.onset_speed = onset_speed  # summed joint speed (unit per frame) that marks an onset

    @classmethod
    def fit(cls, segments: list[Segment], steps: int = 400, weight_decay: float = 1e-2,
            seed: int = 0) -> "GestureClassifier":
        torch.manual_seed(seed)
        classes = sorted({s.label for s in segments})
        x = np.stack([segment_features(s.positions, s.start, s.end) for s in segments])
        y = torch.tensor([classes.index(s.label) for s in segments])
        mean, std = x.mean(axis=0), x.std(axis=0) + 1e-6
        features = torch.tensor((x - mean) / std, dtype=torch.float32)
        linear = torch.nn.Linear(features.shape[1], len(classes))
        optimiser = torch.optim.Adam(linear.parameters(), lr=1e-2, weight_decay=weight_decay)
        for _ in range(steps):
            loss = torch.nn.functional.cross_entropy(linear(features), y)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        strokes = [s for s in segments if s.label != NONE]
        peaks = [summed_velocity_norm(s.positions[s.start:s.end]).max() for s in strokes]
        return cls(classes, linear.weight.detach().numpy().T.astype(np.float64),
                   linear.bias.detach().numpy().astype(np.float64), mean, std,
                   stroke_frames=tuple(int(q) for q in np.percentile([s.end - s.start for s in strokes],
                                                                      STROKE_QUANTILES)),
                   onset_speed=float(ONSET_FRACTION * np.median(peaks)))

    def _probabilities(self, features: np.ndarray) -> np.ndarray:
        logits = ((features - self.mean) / self.std) @ self.weight + self.bias  # [M, K]
        logits = logits - logits.max(axis=1, keepdims=True)
        return np.exp(logits) / np.exp(logits).sum(axis=1, keepdims=True)

    def predict(self, features: np.ndarray) -> list[str]:
        """Class names for feature rows [M, D]."""
        return [self.classes[i] for i in self._probabilities(features).argmax(axis=1)]

    def classify(self, positions: np.ndarray, start: int, end: int) -> str:
        return self.predict(segment_features(positions, start, end)[None])[0]

    def detect(self, positions: np.ndarray, search_start: int, search_end: int) -> Detection:
        """Find the first stroke onset in frames [search_start, search_end) and label it.

        The onset is the first frame whose summed joint speed reaches `onset_speed`; the
        stroke after it is tried at each of `stroke_frames` lengths (clipped to the sequence)
        and the most confident label wins.
        """
        speed = summed_velocity_norm(positions)  # [T-1], frame t: motion from t to t+1
        search_start = max(search_start, 0)
        moving = np.flatnonzero(speed[search_start:search_end] >= self.onset_speed)
        if moving.size == 0:
            return Detection(NONE, None)
        onset = search_start + int(moving[0])
        ends = sorted({min(onset + length, positions.shape[0]) for length in self.stroke_frames})
        ends = [end for end in ends if end - onset >= 2]
        if not ends:
            return Detection(NONE, None)
        probabilities = self._probabilities(np.stack([segment_features(positions, onset, e) for e in ends]))
        _, best = np.unravel_index(probabilities.argmax(), probabilities.shape)
        return Detection(self.classes[best], onset)
