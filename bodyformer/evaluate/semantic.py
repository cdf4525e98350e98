"""Semantic gesture accuracy: does the model make the gesture its trigger phrase calls for?

A classifier is trained on the openings of ground-truth gesture strokes (their first
STROKE_OPENING_FRAMES, plus rest segments as `none`) of the train split; around each trigger phrase
of the test split it slides candidates of that length over the generated motion and keeps the most
confident gesture: its class and its start (the onset).
A speed threshold for the onset was tried first; idle sway crossed it before the stroke began, so
even the ground truth scored 54%. Until 2026-12-18 each class was tried at its own median stroke
length (1.5 to 3.3 s); candidates of different lengths do not compare, and on the demo3 test split
the ground truth itself scored 46% / 62% (trained / held-out phrasings, mean over classifier seeds
0 to 4). With one length for every class it scores 79% / 70% there (validation: 74% / 73%, against
65% / 71%).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from bodyformer.evaluate.velocity import summed_velocity_norm

NONE = "none"  # the class of rest segments, and the label when no stroke starts
SEGMENT_FRAMES = 16  # every segment is resampled to this many frames before classifying
SEARCH_STEP = 2  # frames between the starts of candidate strokes
MIN_CONFIDENCE = 0.5  # a gesture is detected where its class probability reaches this
# candidates and training strokes are a stroke's first 2.5 s, and in the winning candidate the stroke
# starts where speed first reaches ONSET_FRACTION of its peak: both chosen on the ground truth of the
# demo3 validation split (lengths 40 to 70 frames, fractions 0.1 to 0.4), where 50 frames recognised
# about as many strokes as the longer ones and placed onsets nearest the labelled stroke starts; a
# tenth of the peak puts the ground truth's onset error at 290 ms (a quarter: 322 ms)
STROKE_OPENING_FRAMES = 50
ONSET_FRACTION = 0.1
JITTER_FRACTION = 0.15  # training strokes are also shown with ends moved by up to this of their length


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
    onset: int | None  # frame where the stroke starts; None when no gesture was detected


def segment_features(positions: np.ndarray, start: int, end: int) -> np.ndarray:
    """Pose and velocity of frames [start, end) resampled to SEGMENT_FRAMES, flattened.

    Positions are taken relative to the segment's first frame's mean joint, so a gesture is
    recognised by its shape, not by where the body stands.
    """
    clip = np.asarray(positions[start:end], dtype=np.float64)  # [t, J, 3]
    if clip.shape[0] < 2:
        raise ValueError(f"segment [{start}, {end}) has fewer than 2 frames")
    clip = (clip - clip[0].mean(axis=0)).reshape(clip.shape[0], -1)  # [t, J*3]
    index = np.linspace(0.0, clip.shape[0] - 1, SEGMENT_FRAMES)  # linear interpolation in time
    below = np.minimum(index.astype(int), clip.shape[0] - 2)
    weight = (index - below)[:, None]
    resampled = clip[below] * (1.0 - weight) + clip[below + 1] * weight  # [SEGMENT_FRAMES, J*3]
    velocity = np.diff(resampled, axis=0) * (SEGMENT_FRAMES / clip.shape[0])  # per source frame
    return np.concatenate([resampled.ravel(), velocity.ravel()])


class GestureClassifier:
    """Multinomial logistic regression on `segment_features` of stroke openings."""

    def __init__(self, classes: list[str], weight: np.ndarray, bias: np.ndarray,
                 mean: np.ndarray, std: np.ndarray, opening_frames: int) -> None:
        self.classes = classes
        self.weight, self.bias = weight, bias  # [D, K], [K]
        self.mean, self.std = mean, std  # feature standardisation, [D]
        self.opening_frames = opening_frames  # how much of a stroke is classified, from its start

    @classmethod
    def fit(cls, segments: list[Segment], steps: int = 400, weight_decay: float = 1e-2,
            seed: int = 0) -> "GestureClassifier":
        """Fit on `segments`: whole gesture strokes (cut here to their openings) and rest segments.

        The opening is STROKE_OPENING_FRAMES, or the longest class median stroke length where strokes
        are shorter: past that a candidate would hold mostly what follows the stroke.
        """
        torch.manual_seed(seed)
        classes = sorted({s.label for s in segments})
        medians = [np.median([s.end - s.start for s in segments if s.label == name]) for name in classes
                   if name != NONE]
        opening_frames = int(min(STROKE_OPENING_FRAMES, max(medians, default=STROKE_OPENING_FRAMES)))
        segments = [s if s.label == NONE else _opening(s, opening_frames) for s in segments]
        # jittered copies: the detector's candidates rarely start exactly where a stroke does
        shown = [*segments, *_jittered(segments, np.random.default_rng(seed))]
        x = np.stack([segment_features(s.positions, s.start, s.end) for s in shown])
        y = torch.tensor([classes.index(s.label) for s in shown])
        mean, std = x.mean(axis=0), x.std(axis=0) + 1e-6
        features = torch.tensor((x - mean) / std, dtype=torch.float32)
        linear = torch.nn.Linear(features.shape[1], len(classes))
        optimiser = torch.optim.Adam(linear.parameters(), lr=1e-2, weight_decay=weight_decay)
        for _ in range(steps):
            loss = torch.nn.functional.cross_entropy(linear(features), y)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        return cls(classes, linear.weight.detach().numpy().T.astype(np.float64),
                   linear.bias.detach().numpy().astype(np.float64), mean, std, opening_frames)

    def _logits(self, features: np.ndarray) -> np.ndarray:
        return ((features - self.mean) / self.std) @ self.weight + self.bias  # [M, K]

    def _log_odds(self, features: np.ndarray) -> np.ndarray:
        """log(p / (1 - p)) of every class, [M, K]: unlike p it does not saturate at 1, so the
        candidate that fits a stroke best still stands out among candidates that all fit."""
        logits = self._logits(features)
        others = np.stack([np.logaddexp.reduce(np.delete(logits, k, axis=1), axis=1)
                           for k in range(logits.shape[1])], axis=1)
        return logits - others

    def predict(self, features: np.ndarray) -> list[str]:
        """Class names for feature rows [M, D]."""
        return [self.classes[i] for i in self._logits(features).argmax(axis=1)]

    def classify(self, positions: np.ndarray, start: int) -> str:
        """The class of the stroke that starts at frame `start`, judged on its opening."""
        span = _opening_span(start, self.opening_frames, positions.shape[0])
        return self.predict(segment_features(positions, *span)[None])[0]

    def detect(self, positions: np.ndarray, search_start: int, search_end: int) -> Detection:
        """The most confident gesture among candidate strokes that start in [search_start, search_end).

        Candidates are `opening_frames` long and start every SEARCH_STEP frames. The class with the
        highest log-odds wins if its probability reaches MIN_CONFIDENCE. A linear classifier also likes
        candidates that hold only part of the stroke, so the onset is found inside the winning
        candidate: its first frame whose summed joint speed reaches ONSET_FRACTION of the candidate's
        peak. Where no class is confident enough, nothing was gestured.
        """
        total = positions.shape[0]
        starts = range(max(search_start, 0), min(search_end, total - 2), SEARCH_STEP)
        if not starts:
            return Detection(NONE, None)
        spans = [_opening_span(start, self.opening_frames, total) for start in starts]
        log_odds = self._log_odds(np.stack([segment_features(positions, s, e) for s, e in spans]))  # [M, K]
        if NONE in self.classes:
            log_odds[:, self.classes.index(NONE)] = -np.inf
        row, column = np.unravel_index(int(np.argmax(log_odds)), log_odds.shape)
        if log_odds[row, column] < np.log(MIN_CONFIDENCE / (1.0 - MIN_CONFIDENCE)):
            return Detection(NONE, None)
        start, end = spans[row]
        speed = summed_velocity_norm(positions[start:end])  # [end - start - 1]
        onset = start + int(np.argmax(speed >= ONSET_FRACTION * speed.max()))
        return Detection(self.classes[column], onset)


def _opening_span(start: int, frames: int, total: int) -> tuple[int, int]:
    """Frames [start, end) of the `frames`-long opening of a stroke that starts at `start`, within a
    sequence of `total` frames, at least two of them."""
    start = min(start, total - 2)
    return start, max(min(start + frames, total), start + 2)


def _opening(segment: Segment, frames: int) -> Segment:
    """The segment's opening, past its end where it is shorter (the candidates are all that long)."""
    return Segment(segment.positions, *_opening_span(segment.start, frames, segment.positions.shape[0]),
                   segment.label)


def _jittered(segments: list[Segment], rng: np.random.Generator, copies: int = 4) -> list[Segment]:
    """Gesture strokes with start and end each moved by up to JITTER_FRACTION of the stroke's length,
    kept inside the clip."""
    out = []
    for segment in segments:
        if segment.label == NONE:
            continue
        total = segment.positions.shape[0]
        reach = max(int(JITTER_FRACTION * (segment.end - segment.start)), 1)
        for _ in range(copies):
            start, end = np.array([segment.start, segment.end]) + rng.integers(-reach, reach + 1, size=2)
            start = int(np.clip(start, 0, total - 2))
            end = int(np.clip(end, start + 2, total))
            out.append(Segment(segment.positions, start, end, segment.label))
    return out
