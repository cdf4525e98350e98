"""The evaluation report: markdown tables in the paper's formats, PNG plots, and the same figures
as JSON for scripts."""
from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; the evaluator runs on headless machines
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bodyformer.constants import FPS, MODE_NAMES  # noqa: E402
from bodyformer.evaluate.beat_alignment import BEAT_PROMINENCE_CM_PER_S, BEAT_WINDOW_S, SIGMA_S  # noqa: E402
from bodyformer.evaluate.evaluation import SystemResult  # noqa: E402
from bodyformer.evaluate.ground_truth import EvaluationRecording  # noqa: E402
from bodyformer.evaluate.holds import ONE_HANDED_CLASSES, RAISED_CM, STILL_CM_PER_S  # noqa: E402
from bodyformer.evaluate.seeds import seed_spreads  # noqa: E402

REPORT_FILE = "REPORT.md"
RESULTS_FILE = "results.json"
SEMANTIC_NOT_MEASURED = "not measured: the corpus has no gesture labels"
VELOCITY_PLOT = "velocity_per_mode.png"
TRAJECTORY_PLOT = "trajectories.png"
TRAJECTORY_JOINTS = ("Hand_R", "Hand_L")  # the demo corpus's gestures are made with the hands
_UP = 1  # Y is up in the demo corpus's skeleton


def _number(value: float, digits: int = 2) -> str:
    return "n/a" if value is None or math.isnan(value) else f"{value:.{digits}f}"


def _percent(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{100 * value:.1f}%"


def write_report(out_dir: Path, systems: list[SystemResult], truth: SystemResult,
                 test: list[EvaluationRecording], sanity: dict[str, float], notes: list[str],
                 seeds: int = 1) -> Path:
    """Write REPORT.md, its plots and results.json into out_dir; `systems` come first as the model
    then others. With `seeds` > 1 the first `seeds` systems are one recipe's training seeds, and
    the report adds each figure's mean and range over them."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    plot_velocity(truth, systems, out_dir / VELOCITY_PLOT)
    plot_trajectories(truth, systems[0], test, out_dir / TRAJECTORY_PLOT)
    lines = ["# BodyFormer evaluation", "", *notes, ""]
    spreads = seed_spreads(systems[:seeds]) if seeds > 1 else []
    if spreads:
        lines += _seeds_section(systems[:seeds], spreads)
    lines += ["## MAJE, FGD and diversity (paper tables 1-2)", "",
              "| system | MAJE (mm) | FGD | diversity (mm) |", "| --- | --- | --- | --- |"]
    for s in [truth, *systems]:
        lines.append(f"| {s.name} | {_number(s.maje_mm)} | {_number(s.fgd)} | {_number(s.diversity_mm)} |")
    lines += ["", "## Summed velocity norm per speaking mode (paper table 3)", "",
              "Mean ± standard deviation over frames of the sum over joints of each joint's "
              f"displacement per frame (cm per frame at {FPS} fps).", "",
              "| system | " + " | ".join(MODE_NAMES) + " |", "| --- |" + " --- |" * len(MODE_NAMES)]
    for s in [truth, *systems]:
        cells = [f"{_number(m)} ± {_number(d)}" for m, d in zip(s.velocity.mean, s.velocity.std)]
        lines.append(f"| {s.name} | " + " | ".join(cells) + " |")
    lines += ["", f"![velocity per mode]({VELOCITY_PLOT})", ""]
    lines += _smoothness_section([truth, *systems])
    lines += ["", "## Beat alignment (BEAT's BC; not measured in the paper)", ""]
    lines += _beat_section([truth, *systems])
    lines += ["", "## Semantic gesture accuracy (not measured in the paper)", ""]
    lines += _semantic_section([truth, *systems])
    lines += ["", "## Holds and handedness (not measured in the paper)", ""]
    lines += _holds_section([truth, *systems])
    lines += ["", "## Sanity checks of the measures", "", "| check | value |", "| --- | --- |"]
    lines += [f"| {key} | {_number(value, 3)} |" for key, value in sanity.items()]
    lines += ["", f"![joint trajectories]({TRAJECTORY_PLOT})", ""]
    path = out_dir / REPORT_FILE
    path.write_text("\n".join(lines))
    results = {"systems": [_system_figures(s) for s in [truth, *systems]],
               "over_seeds": {"seeds": [s.name for s in systems[:seeds]] if spreads else [],
                              "figures": {x.figure: {"mean": _finite(x.mean), "min": _finite(x.low),
                                                     "max": _finite(x.high), "per_seed": [_finite(v) for v in x.values]}
                                          for x in spreads}},
               "sanity": {key: _finite(value) for key, value in sanity.items()}, "notes": notes}
    (out_dir / RESULTS_FILE).write_text(json.dumps(results, indent=1) + "\n")
    return path


def _seeds_section(seeds: list[SystemResult], spreads) -> list[str]:
    lines = [f"## Over {len(seeds)} training seeds of one recipe", "",
             "The same recipe trained with different seeds: each figure's mean and range, then each seed's.", "",
             "| figure | mean | range | " + " | ".join(s.name for s in seeds) + " |",
             "| --- | --- | --- |" + " --- |" * len(seeds)]
    for x in spreads:
        lines.append(f"| {x.figure} | {_number(x.mean, 1)} | {_number(x.low, 1)} to {_number(x.high, 1)} | "
                     + " | ".join(_number(v, 1) for v in x.values) + " |")
    return lines + [""]


def _semantic_section(everyone: list[SystemResult]) -> list[str]:
    if everyone[0].semantic is None:
        return [f"{SEMANTIC_NOT_MEASURED.capitalize()} (no `labels.json`, which the demo corpus builder "
                "writes), so no gesture is known to be called for by the speech."]
    lines = ["A classifier trained on the train split's true strokes (and rest segments) slides "
             "over each sample from 0.5 s before to 1.0 s after each trigger phrase starts, with "
             "candidates as long as the strokes' openings it was trained on (2.5 s); the most confident "
             "gesture (probability 0.5 or more) is the detection, its onset the first frame of the "
             "candidate whose speed reaches a tenth of the candidate's peak. Accuracy counts (gesture, "
             "sample) pairs whose detection is the placed gesture; onset error is the mean |stroke onset - phrase start|, and onset lag the "
             "median of (stroke onset - phrase start): positive where strokes come late. The detector "
             "itself misplaces some onsets by a second or more, which the mean feels and the median not.", "",
             "| system | accuracy, trained phrasings | accuracy, held-out phrasings | stroke found | "
             "onset error (ms) | onset lag (ms) |", "| --- | --- | --- | --- | --- | --- |"]
    for s in everyone:
        m = s.semantic
        lines.append(f"| {s.name} | {_percent(m.accuracy_trained)} (n={m.count_trained}) | "
                     f"{_percent(m.accuracy_held_out)} (n={m.count_held_out}) | {_percent(m.detected)} | "
                     f"{_number(m.onset_error_ms, 0)} | {_number(m.onset_lag_ms, 0)} |")
    return lines


def _smoothness_section(everyone: list[SystemResult]) -> list[str]:
    """everyone[0] is the ground truth, the jerk ratio's reference."""
    truth = everyone[0]
    lines = ["## Acceleration and jerk (not measured in the paper)", "",
             "The same sum over joints for the second and third differences of positions over frames, "
             "averaged over every frame: motion that reaches the ground truth's velocity by jitter shows here "
             "as a multiple of the ground truth's jerk.", "",
             "| system | acceleration (cm/frame²) | jerk (cm/frame³) | jerk, x ground truth |",
             "| --- | --- | --- | --- |"]
    for s in everyone:
        lines.append(f"| {s.name} | {_number(s.acceleration)} | {_number(s.jerk)} | {_number(s.jerk / truth.jerk)} |")
    return lines


def _beat_section(everyone: list[SystemResult]) -> list[str]:
    lines = [f"For each audio onset (librosa's detector on the 16 kHz audio), exp(-d² / 2σ²) with "
             f"σ = {SIGMA_S:g} s and d the time to the nearest kinematic beat: a local minimum of either hand's "
             f"speed with a prominence of {BEAT_PROMINENCE_CM_PER_S:g} cm/s within {BEAT_WINDOW_S:g} s; the mean "
             "over onsets, samples and recordings (parameters: bodyformer/evaluate/beat_alignment.py). Motion with many "
             "minima scores high whatever it hears, so each system is also scored against another recording's "
             "audio (recording i against recording i + 1's, looped to its length): only a score above that "
             "control says the beats follow the speech.", "",
             "| system | BC | BC, another recording's audio | BC / ground truth's |", "| --- | --- | --- | --- |"]
    truth = everyone[0].beat.score
    for s in everyone:
        lines.append(f"| {s.name} | {_number(s.beat.score, 3)} | {_number(s.beat.control, 3)} | "
                     f"{_number(s.beat.score / truth)} |")
    return lines


def _holds_section(everyone: list[SystemResult]) -> list[str]:
    lines = [f"The longest hold is the longest run, in any sample, of both hands slower than {STILL_CM_PER_S:g} "
             "cm/s (still) or of a hand above its shoulder (raised), outside every labelled gesture's "
             "clip. Handedness: for the gestures made with either hand (" + ", ".join(ONE_HANDED_CLASSES) +
             f"), which hands rise {RAISED_CM:g} cm or more in each sample, and the share of gestures whose "
             "samples do not all use the same hands.", "",
             "| system | longest still hold (s) | longest raised hand (s) | left / right / both / none | "
             "samples differ in hand |", "| --- | --- | --- | --- | --- |"]
    for s in everyone:
        hands = s.handedness
        shares = ("n/a" if hands is None else
                  " / ".join(_percent(hands[k]) for k in ("left", "right", "both", "none")) + f" (n={hands['gestures']})")
        varied = "n/a" if hands is None or math.isnan(s.diversity_mm) else _percent(hands["varied"])
        lines.append(f"| {s.name} | {_number(s.holds.still_s, 1)} | {_number(s.holds.raised_s, 1)} | {shares} | {varied} |")
    return lines


def _finite(value: float) -> float | None:
    """JSON has no NaN: a figure that could not be computed is null."""
    return None if isinstance(value, float) and math.isnan(value) else value


def _system_figures(s: SystemResult) -> dict:
    velocity = {mode: {"mean": _finite(mean), "std": _finite(std), "frames": frames}
                for mode, mean, std, frames in zip(MODE_NAMES, s.velocity.mean, s.velocity.std, s.velocity.frames)}
    semantic = (SEMANTIC_NOT_MEASURED if s.semantic is None
                else {key: _finite(value) for key, value in asdict(s.semantic).items()})
    hands = None if s.handedness is None else {key: _finite(value) for key, value in s.handedness.items()}
    return {"name": s.name, "maje_mm": _finite(s.maje_mm), "fgd": _finite(s.fgd),
            "diversity_mm": _finite(s.diversity_mm), "velocity": velocity,
            "acceleration": _finite(s.acceleration), "jerk": _finite(s.jerk), "semantic": semantic,
            "longest_hold_s": {"still": _finite(s.holds.still_s), "raised": _finite(s.holds.raised_s)},
            "handedness": hands,
            "beat_alignment": {"score": _finite(s.beat.score), "control": _finite(s.beat.control)}}


def plot_velocity(truth: SystemResult, systems: list[SystemResult], path: Path) -> None:
    """Grouped bars: one group per mode, one bar (with a std whisker) per system."""
    everyone = [truth, *systems]
    width = 0.8 / len(everyone)
    fig, ax = plt.subplots(figsize=(1.5 + 1.2 * len(everyone), 4))
    x = np.arange(len(MODE_NAMES))
    for i, s in enumerate(everyone):
        ax.bar(x + (i - (len(everyone) - 1) / 2) * width, np.nan_to_num(s.velocity.mean), width,
               yerr=np.nan_to_num(s.velocity.std), capsize=3, label=s.name)
    ax.set_xticks(x, MODE_NAMES)
    ax.set_ylabel(f"summed velocity norm (cm/frame, {FPS} fps)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_trajectories(truth: SystemResult, model: SystemResult, test: list[EvaluationRecording],
                      path: Path) -> None:
    """Hand heights of the model's N samples against the ground truth, trigger phrases shaded."""
    recording = next((r for r in test if r.gestures), test[0])
    joints = [recording.skeleton.names.index(n) for n in TRAJECTORY_JOINTS if n in recording.skeleton.names]
    joints = joints or [recording.skeleton.num_joints - 1]
    seconds = np.arange(recording.num_frames) / FPS
    fig, axes = plt.subplots(len(joints), 1, figsize=(10, 2.5 * len(joints)), sharex=True, squeeze=False)
    for ax, joint in zip(axes[:, 0], joints):
        for k, sample in enumerate(model.samples[recording.id]):
            ax.plot(seconds, sample[:, joint, _UP], lw=0.8, alpha=0.7, label=f"{model.name} {k}")
        ax.plot(seconds, truth.samples[recording.id][0, :, joint, _UP], "k", lw=1.6, label="ground truth")
        for label in recording.gestures or ():
            ax.axvspan(*label.phrase_span, color="orange", alpha=0.2)
            ax.text(label.phrase_span[0], ax.get_ylim()[1], label.gesture, fontsize=7, va="top")
        ax.set_ylabel(f"{recording.skeleton.names[joint]} height (cm)")
    axes[0, 0].set_title(f"{recording.id}: shaded = trigger phrases")
    axes[0, 0].legend(fontsize=7, ncol=4, loc="lower right")
    axes[-1, 0].set_xlabel("seconds")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
