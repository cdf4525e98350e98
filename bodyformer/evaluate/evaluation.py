"""Run every generator over a test split and collect the figures the report shows."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from bodyformer.constants import FPS
from bodyformer.data.genea_reader import GestureFrames
from bodyformer.evaluate.beat_alignment import BeatAlignment, beat_figures
from bodyformer.evaluate.diversity import diversity
from bodyformer.evaluate.fgd import FGD
from bodyformer.evaluate.generators import MotionGenerator
from bodyformer.evaluate.ground_truth import EvaluationRecording
from bodyformer.evaluate.holds import Holds, gesture_free_frames, handedness, longest_holds
from bodyformer.evaluate.maje import maje
from bodyformer.evaluate.semantic import NONE, GestureClassifier, Segment
from bodyformer.evaluate.velocity import ModeVelocity, mean_difference_norm, summed_velocity_norm, velocity_per_mode

GROUND_TRUTH = "Ground truth"
# where a stroke may start, from its phrase's start: a little before (anticipation) or after (delay)
SEARCH_BEFORE_S = 0.5
SEARCH_AFTER_S = 1.0
NEUTRAL_GAP_S = 1.0  # rest segments for the `none` class keep this far from any stroke


@dataclass(frozen=True)
class SemanticScore:
    accuracy_trained: float  # on phrasings seen in training; nan without such gestures
    accuracy_held_out: float
    onset_error_ms: float  # mean |detected onset - phrase start| where an onset was found
    onset_lag_ms: float  # median of (detected onset - phrase start): positive where strokes come late
    detected: float  # fraction of (gesture, sample) pairs where any stroke started
    count_trained: int
    count_held_out: int


@dataclass
class SystemResult:
    """The figures of one system (the model, a baseline, an ablation or the ground truth)."""

    name: str
    maje_mm: float
    fgd: float
    velocity: ModeVelocity
    acceleration: float  # summed over joints, mean over frames (cm/frame^2), every mode
    jerk: float  # the same for the third difference (cm/frame^3)
    diversity_mm: float  # nan for the ground truth (one sample)
    semantic: SemanticScore | None  # None: the corpus has no gesture labels
    holds: Holds  # the longest of any sample of any recording
    handedness: dict[str, float | int] | None  # None: the corpus has no gesture labels
    beat: BeatAlignment  # BC against the recording's own audio, and against another recording's
    samples: dict[str, np.ndarray] = field(repr=False, default_factory=dict)  # id -> [N, T, J, 3]


def train_classifier(train: list[EvaluationRecording], seed: int = 0) -> GestureClassifier:
    """Fit the gesture classifier on the train split's strokes and on rest segments between them."""
    rng = np.random.default_rng(seed)
    segments: list[Segment] = []
    for recording in train:
        positions = recording.ground_truth_positions
        busy = np.zeros(recording.num_frames, dtype=bool)
        for label in recording.gesture_frames or ():
            start, end = _stroke(label, recording.num_frames)
            segments.append(Segment(positions, start, end, label.gesture))
            gap = int(NEUTRAL_GAP_S * FPS)
            busy[max(start - gap, 0):end + gap] = True
        segments.extend(_rest_segments(positions, busy, rng))
    if not any(s.label != NONE for s in segments):
        raise ValueError("the train split has no labelled gestures to learn from (labels.json names none "
                         "of its recordings)")
    return GestureClassifier.fit(segments, seed=seed)


def _rest_segments(positions: np.ndarray, busy: np.ndarray, rng: np.random.Generator,
                   length: int = 2 * FPS, per_recording: int = 2) -> list[Segment]:
    starts = [s for s in range(0, len(busy) - length) if not busy[s:s + length].any()]
    chosen = rng.choice(starts, size=min(per_recording, len(starts)), replace=False) if starts else []
    return [Segment(positions, int(s), int(s) + length, NONE) for s in chosen]


def _stroke(label: GestureFrames, total: int) -> tuple[int, int]:
    """The stroke's frames, at least two of them (segment_features needs two)."""
    start = min(label.stroke[0], total - 2)
    return start, max(label.stroke[1], start + 2)


def semantic_score(classifier: GestureClassifier, test: list[EvaluationRecording],
                   samples: dict[str, np.ndarray]) -> SemanticScore:
    """Label what each sample does around each trigger phrase of the test split."""
    hits: dict[bool, list[bool]] = {False: [], True: []}
    onset_lags, detections = [], []
    for recording in test:
        for label in recording.gestures:
            phrase_start = label.phrase_span[0]
            lo = int((phrase_start - SEARCH_BEFORE_S) * FPS)
            hi = int((phrase_start + SEARCH_AFTER_S) * FPS)
            for positions in samples[recording.id]:
                found = classifier.detect(positions, lo, hi)
                hits[label.held_out].append(found.label == label.gesture)
                detections.append(found.onset is not None)
                if found.onset is not None:
                    onset_lags.append((found.onset / FPS - phrase_start) * 1000.0)
    return SemanticScore(
        accuracy_trained=_mean(hits[False]), accuracy_held_out=_mean(hits[True]),
        onset_error_ms=_mean(np.abs(onset_lags)),
        onset_lag_ms=float(np.median(onset_lags)) if onset_lags else math.nan, detected=_mean(detections),
        count_trained=len(hits[False]), count_held_out=len(hits[True]))


def ground_truth_segment_accuracy(classifier: GestureClassifier, test: list[EvaluationRecording]) -> float:
    """The classifier's accuracy on the test split's true strokes, each from its labelled start (its own
    sanity figure)."""
    right = []
    for recording in test:
        positions = recording.ground_truth_positions
        for label in recording.gesture_frames:
            start, _ = _stroke(label, recording.num_frames)
            right.append(classifier.classify(positions, start) == label.gesture)
    return _mean(right)


def _mean(values: list) -> float:
    return float(np.mean(values)) if len(values) else float("nan")


def evaluate_system(name: str, generate: MotionGenerator, test: list[EvaluationRecording], fgd: FGD,
                    classifier: GestureClassifier | None, num_samples: int, seed: int) -> SystemResult:
    """Sample `num_samples` motions per test recording and score them against the ground truth.
    Recording i gets seeds seed + i N ... seed + i N + N - 1: every sample of the split draws its own
    noise (with one seed for all, a mixture prior would show the split only N of its components)."""
    samples = {}
    for index, recording in enumerate(test):
        rotations = generate(recording, num_samples, seed + index * num_samples)
        if rotations.shape[:2] != (num_samples, recording.num_frames):
            raise ValueError(f"{name} gave {rotations.shape[:2]} for {recording.id}, "
                             f"expected ({num_samples}, {recording.num_frames})")
        samples[recording.id] = recording.positions(rotations)  # [N, T, J, 3]
    return score(name, samples, test, fgd, classifier)


def score(name: str, samples: dict[str, np.ndarray], test: list[EvaluationRecording], fgd: FGD,
          classifier: GestureClassifier | None) -> SystemResult:
    """All figures of one system from its positions [N, T, J, 3] per test recording; no semantic
    score without a classifier (a corpus without gesture labels)."""
    truth = {r.id: r.ground_truth_positions for r in test}
    many = next(iter(samples.values())).shape[0] > 1
    return SystemResult(
        name=name,
        maje_mm=float(np.mean([maje(samples[r.id], truth[r.id]) for r in test])),
        fgd=fgd.distance(list(truth.values()), [s for r in test for s in samples[r.id]]),
        velocity=velocity_per_mode([summed_velocity_norm(samples[r.id]) for r in test], [r.mode for r in test]),
        acceleration=mean_difference_norm(list(samples.values()), 2),
        jerk=mean_difference_norm(list(samples.values()), 3),
        diversity_mm=float(np.mean([diversity(samples[r.id]) for r in test])) if many else float("nan"),
        semantic=None if classifier is None else semantic_score(classifier, test, samples),
        holds=_longest_holds(samples, test),
        handedness=None if classifier is None else handedness(
            samples, {r.id: r.gesture_frames for r in test}, test[0].skeleton),
        beat=beat_figures(samples, test), samples=samples)


def _longest_holds(samples: dict[str, np.ndarray], test: list[EvaluationRecording]) -> Holds:
    """The longest holds outside gesture spans over every sample of every recording (a corpus
    without labels: over all frames)."""
    holds = [longest_holds(sample, r.skeleton, gesture_free_frames(r.gesture_frames, r.num_frames))
             for r in test for sample in samples[r.id]]
    return Holds(still_s=max(h.still_s for h in holds), raised_s=max(h.raised_s for h in holds))


def ground_truth_result(test: list[EvaluationRecording], fgd: FGD,
                        classifier: GestureClassifier | None) -> SystemResult:
    """The ground truth scored like a system: MAJE 0 and FGD 0 by construction; its velocity,
    semantic detection and onset error are the references for the others."""
    return score(GROUND_TRUTH, {r.id: r.ground_truth_positions[None] for r in test}, test, fgd, classifier)
