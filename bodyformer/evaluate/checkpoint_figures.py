"""Validation figures of a training checkpoint, measured the way `bodyformer evaluate` measures a
served model: the checkpoint is exported to a temporary version directory and the runtime samples
whole validation recordings free-running.

Training chooses its checkpoint on `choice_score` of these figures (TrainConfig.free_run_figures);
`bodyformer evaluate --checkpoints` ranks the checkpoints a run kept. The teacher-forced loss, and
the free-running arm speed of a few windows, had kept improving while semantic accuracy and onset,
which they do not see, did not (demo v4's card, the long runs).
"""
from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

from bodyformer.constants import FPS, MODE_NAMES
from bodyformer.evaluate.evaluation import SystemResult, evaluate_system, ground_truth_result, train_classifier
from bodyformer.evaluate.fgd import DEFAULT_STEM, FGD
from bodyformer.evaluate.generators import runtime_generator, unmatched_generator
from bodyformer.evaluate.ground_truth import EvaluationRecording, load_split
from bodyformer.evaluate.pipeline import load_or_train_fgd
from bodyformer.evaluate.semantic import GestureClassifier
from bodyformer.evaluate.velocity import ModeVelocity
from bodyformer.export.version_dir import checkpoint_facts, model_prior, write_version_dir
from bodyformer.motion.bvh import BVH
from bodyformer.train.checkpoint import model_from_state


@dataclass(frozen=True)
class ValidationRecordings:
    """The recordings a checkpoint is scored on, with what scoring needs, loaded once per run."""

    recordings: list[EvaluationRecording]
    skeleton: BVH  # the first train recording's motion: the exported reference skeleton
    fgd: FGD
    classifier: GestureClassifier | None  # None: the corpus has no gesture labels
    unmatched_fgd: float  # "Unmatch, train motion" on these recordings: the FGD ratio's denominator
    truth_velocity: ModeVelocity  # the ground truth's speed per mode, the reference of the speed ratios
    truth_jerk: float  # the ground truth's summed jerk (evaluate.velocity), the jerk ratio's reference

    @classmethod
    def load(cls, corpus: Path, split: str = "val", limit: int | None = None, num_samples: int = 4,
             seed: int = 0, log=print) -> "ValidationRecordings":
        recordings = load_split(corpus, split, limit)
        train = load_split(corpus, "train")
        fgd = load_or_train_fgd(DEFAULT_STEM, train, epochs=15, log=log)
        labelled = all(r.gestures is not None for r in train + recordings)
        classifier = train_classifier(train, seed) if labelled else None
        unmatched = evaluate_system("Unmatch, train motion", unmatched_generator(recordings, train), recordings,
                                    fgd, None, num_samples, seed)
        truth = ground_truth_result(recordings, fgd, None)
        return cls(recordings, train[0].source.read_motion(FPS), fgd, classifier, unmatched.fgd, truth.velocity,
                   truth.jerk)


def checkpoint_figures(state: dict, validation: ValidationRecordings, word_pca: Path, prior_scale: float,
                       num_samples: int = 4, seed: int = 0) -> dict[str, float]:
    """Export a servable checkpoint state (with its sampling prior, as best.pt holds it) with its
    Gaussian prior scaled by `prior_scale`, as `bodyformer export --prior-scale` would, and score
    its samples of the validation recordings."""
    model = model_from_state(state)
    facts = checkpoint_facts(state, "checkpoint", word_pca, validation.skeleton)
    with tempfile.TemporaryDirectory(prefix="bodyformer-checkpoint-") as store:
        version = Path(store) / "checkpoint" / "1"
        write_version_dir(model, facts, version, prior=model_prior(model).scaled(prior_scale))
        return model_figures(version, validation, num_samples, seed)


def model_figures(model_dir: Path, validation: ValidationRecordings, num_samples: int = 4,
                  seed: int = 0) -> dict[str, float]:
    """The same figures for an exported version directory, e.g. the served model beside a run's
    checkpoints."""
    result = evaluate_system(str(model_dir), runtime_generator(model_dir), validation.recordings, validation.fgd,
                             validation.classifier, num_samples, seed)
    return figures(result, validation)


def figures(result: SystemResult, validation: ValidationRecordings) -> dict[str, float]:
    """The figures issue 13 sets targets on, named for the training log, and their `choice_score`."""
    speeds = {mode: result.velocity.mean[i] / validation.truth_velocity.mean[i] for i, mode in enumerate(MODE_NAMES)}
    out = {"val_fgd": result.fgd, "val_fgd_ratio": result.fgd / validation.unmatched_fgd,
           "val_diversity_mm": result.diversity_mm, "val_raised_hand_s": result.holds.raised_s,
           **{f"val_speed_ratio_{mode}": ratio for mode, ratio in speeds.items()},
           "val_speed_error": sum(abs(math.log(max(r, 1e-6))) for r in speeds.values()) / len(speeds),
           # logged, not scored: a speed reached by jitter shows as a jerk well above the capture's
           "val_jerk_ratio": result.jerk / validation.truth_jerk}
    if result.semantic is not None:
        s = result.semantic
        out |= {"val_semantic_trained": s.accuracy_trained, "val_semantic_held_out": s.accuracy_held_out,
                "val_stroke_found": s.detected, "val_onset_ms": s.onset_error_ms, "val_onset_lag_ms": s.onset_lag_ms}
    return out | {"choice_score": choice_score(out)}


def choice_score(figures: dict[str, float]) -> float:
    """Lower is better: the FGD ratio to real unmatched motion, plus the semantic accuracy missed
    (mean of trained and held-out phrasings), the strokes not found, the onset error in seconds and
    the mean |log| of the speed ratio to the capture per mode. Each term is about 0 to 1 for the
    models so far, so none dominates; without gesture labels only FGD and speed count."""
    score = figures["val_fgd_ratio"] + figures["val_speed_error"]
    if "val_semantic_trained" in figures:
        semantic = [v for v in (figures["val_semantic_trained"], figures["val_semantic_held_out"]) if v == v]
        score += 1.0 - (sum(semantic) / len(semantic) if semantic else 0.0)
        score += 1.0 - figures["val_stroke_found"]
        onset = figures["val_onset_ms"]
        score += (onset if onset == onset else 1000.0) / 1000.0  # no onset found anywhere: a full second
    return float(score)

