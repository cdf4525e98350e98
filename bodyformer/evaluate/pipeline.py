"""`bodyformer evaluate` end to end: corpus -> measures -> systems -> report."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import FPS
from bodyformer.evaluate.evaluation import (
    evaluate_system,
    ground_truth_result,
    ground_truth_segment_accuracy,
    train_classifier,
)
from bodyformer.evaluate.fgd import DEFAULT_STEM, FGD, FGDConfig
from bodyformer.evaluate.generators import MotionGenerator, mean_pose_generator, unmatched_generator
from bodyformer.evaluate.ground_truth import EvaluationRecording, load_split
from bodyformer.evaluate.report import write_report
from bodyformer.evaluate.semantic import GestureClassifier

NOISE_CM = 5.0  # the "real versus noise" sanity check adds this much white noise to real motion


@dataclass(frozen=True)
class EvaluationConfig:
    corpus: Path
    out: Path
    num_samples: int = 4
    seed: int = 0
    split: str = "test"
    limit: int | None = None  # evaluate only the first recordings of the split (quick runs)
    fgd_stem: Path = DEFAULT_STEM  # <stem>.pt and <stem>.json; trained and written if missing
    fgd_epochs: int = 15


def load_or_train_fgd(stem: Path, train: list[EvaluationRecording], epochs: int, log=print) -> FGD:
    """The cached FGD autoencoder if it was trained on this skeleton, else a new one, saved."""
    names = list(train[0].skeleton.names)
    meta = Path(stem).with_suffix(".json")
    if meta.exists() and json.loads(meta.read_text()).get("joint_names") == names:
        return FGD.load(stem)
    log(f"training the FGD autoencoder on {len(train)} train recordings -> {stem}.pt")
    fgd = FGD.train([r.ground_truth_positions for r in train], FGDConfig(num_joints=len(names)), epochs=epochs)
    fgd.save(stem, extra={"joint_names": names, "train_recordings": len(train), "epochs": epochs})
    return fgd


def sanity_figures(fgd: FGD, classifier: GestureClassifier | None, train: list[EvaluationRecording],
                   test: list[EvaluationRecording], seed: int) -> dict[str, float]:
    """Figures that show the measures themselves work on this corpus."""
    rng = np.random.default_rng(seed)
    real_test = [r.ground_truth_positions for r in test]
    noisy = [p + rng.normal(scale=NOISE_CM, size=p.shape) for p in real_test]
    figures = {
        "FGD, real train vs real test motion": fgd.distance([r.ground_truth_positions for r in train], real_test),
        f"FGD, real test motion vs the same + {NOISE_CM:g} cm white noise": fgd.distance(real_test, noisy),
    }
    if classifier is not None:
        figures["classifier accuracy on the test split's true stroke spans"] = ground_truth_segment_accuracy(
            classifier, test)
    if len(real_test) >= 2:
        # real motion against the real motion of other recordings: about the floor a generator can
        # reach at this test size (Unmatch sits below it only because it reuses the test motion)
        half = len(real_test) // 2
        figures["FGD, one half of the test recordings vs the other half"] = fgd.distance(real_test[:half],
                                                                                       real_test[half:])
    return figures


def run_evaluation(config: EvaluationConfig, model: tuple[str, MotionGenerator],
                   ablations: dict[str, MotionGenerator] | None = None, log=print,
                   seeds: dict[str, MotionGenerator] | None = None) -> Path:
    """Evaluate the model, its other training seeds, its ablations and the baselines; returns the
    report's path. Semantic accuracy is measured only on a corpus with gesture labels."""
    test = load_split(config.corpus, config.split, config.limit)
    train = load_split(config.corpus, "train")
    labelled = all(r.gestures is not None for r in train + test)
    log(f"{len(test)} {config.split} and {len(train)} train recordings"
        + ("" if labelled else "; no gesture labels, so no semantic accuracy"))
    fgd = load_or_train_fgd(config.fgd_stem, train, config.fgd_epochs, log)
    classifier = train_classifier(train, config.seed) if labelled else None
    truth = ground_truth_result(test, fgd, classifier)
    generators = {model[0]: model[1], **(seeds or {}), **(ablations or {}),
                  "Unmatch": unmatched_generator(test), "Unmatch, train motion": unmatched_generator(test, train),
                  "Mean pose": mean_pose_generator(train)}
    systems = []
    for name, generate in generators.items():
        log(f"evaluating {name}")
        systems.append(evaluate_system(name, generate, test, fgd, classifier, config.num_samples, config.seed))
    notes = [f"Corpus `{config.corpus}`, split `{config.split}`: {len(test)} recordings, "
             f"{sum(r.num_frames for r in test) / FPS / 60:.1f} min; {config.num_samples} samples each "
             f"(seeds from {config.seed}, each recording its own).",
             "Positions come from forward kinematics of the rotations on each recording's frame-0 "
             "translations (the model makes no root motion). The demo skeleton is in centimetres; "
             "MAJE and diversity are reported in millimetres.",
             "Unmatch: the real motion of other test recordings paired with this speech (the paper's "
             "baseline); its FGD is low because it is the test motion itself, reordered. Unmatch, train "
             "motion: real train-split motion paired with this speech, the FGD a generator reaches by "
             "replaying real motion it has seen. Mean pose: the train split's mean pose, held still."]
    return write_report(config.out, systems, truth, test, sanity_figures(fgd, classifier, train, test, config.seed),
                        notes, seeds=1 + len(seeds or {}))
