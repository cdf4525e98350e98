"""Train the `medium` network on one GPU within a time budget and export it beside the CPU default.

    .venv/bin/python scripts/train_gpu.py --corpus corpus/demo --minutes 10

1. Calibrates: one epoch of each phase (`bodyformer train --epochs-pretrain 1 --epochs 1`, free-running
   figures included), timed from its own epochs.csv.
2. Fits the whole run (demo v9's recipe, `--config medium-v4`, pre-training and cross-modal epochs in
   demo v9's 3 : 20) into what is left of the budget, and trains it on the calibration's windows.
3. Exports the best checkpoint as its own model (default `model_store/demo-medium/1`, demo v11's prior
   spread) and scores it on the validation split, so it can be compared with the CPU default's card.

The budget covers both training runs (steps 1 and 2); export and evaluation are timed apart. Never
run on a GPU by the project so far (no session was lent one): `--device cpu --config tiny --set
style_dims=16` is how the plumbing was checked.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

# demo v9's whole-run switches (docs/guides/training.md); the epochs are planned here
RECIPE = ["--set", "free_run_figures=true", "--set", "gesture_weight=2", "--set", "word_pca_fit=classes",
          "--set", "style_dims=64", "--set", "motion_dropout_end=0"]
PRETRAIN_SHARE = 3 / 23  # demo v9: 3 pre-training epochs of 23
FIGURE_ROUNDS = 4  # free-running figures (and a kept checkpoint) this many times in the cross-modal phase


def plan_epochs(seconds_left: float, pretrain_epoch: float, crossmodal_epoch: float,
                fixed: float) -> tuple[int, int, int]:
    """(pre-training epochs, cross-modal epochs, free_run_every): the most cross-modal epochs whose run
    fits `seconds_left`, with pre-training epochs in demo v9's share (at least one).

    `fixed` is what the calibration spent outside its two training epochs (start-up, validation, one
    round of free-running figures); each of the FIGURE_ROUNDS rounds is charged that much, which
    overestimates (start-up is paid once), so the plan errs short."""
    available = seconds_left - FIGURE_ROUNDS * fixed

    def pretrain_for(crossmodal: int) -> int:
        return max(1, round(crossmodal * PRETRAIN_SHARE / (1 - PRETRAIN_SHARE)))

    crossmodal = math.floor(available / crossmodal_epoch) if available > 0 else 0
    while crossmodal >= 1 and pretrain_for(crossmodal) * pretrain_epoch + crossmodal * crossmodal_epoch > available:
        crossmodal -= 1
    if crossmodal < 1:
        raise SystemExit(f"the budget leaves {seconds_left:.0f} s after calibration; one cross-modal epoch "
                         f"takes {crossmodal_epoch:.0f} s, a pre-training one {pretrain_epoch:.0f} s and the "
                         f"figures {FIGURE_ROUNDS} x {fixed:.0f} s: give more --minutes")
    return pretrain_for(crossmodal), crossmodal, max(1, math.ceil(crossmodal / FIGURE_ROUNDS))


def epoch_seconds(run: Path) -> dict[str, float]:
    """Mean training seconds of an epoch per phase, from RUN/epochs.csv."""
    with open(run / "epochs.csv", newline="") as rows:
        train = [r for r in csv.DictReader(rows) if r["split"] == "train" and r["seconds"]]
    return {phase: sum(float(r["seconds"]) for r in train if r["phase"] == phase) /
            max(1, sum(r["phase"] == phase for r in train)) for phase in ("pretrain", "crossmodal")}


def bodyformer(*args: str) -> float:
    """Run a bodyformer command (this interpreter's package); its wall seconds."""
    started = time.perf_counter()
    print("$ bodyformer " + " ".join(args), flush=True)
    subprocess.run([sys.executable, "-m", "bodyformer.cli", *args], check=True)
    return time.perf_counter() - started


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--corpus", type=Path, default=Path("corpus/demo"))
    parser.add_argument("--minutes", type=float, default=10.0, help="budget for both training runs")
    parser.add_argument("--config", default="medium-v4", help="nn.config.MODEL_CONFIGS name")
    parser.add_argument("--device", choices=("cuda", "cpu"), default="cuda")
    parser.add_argument("--runs", type=Path, default=Path("runs/gpu"), help="where the two runs go")
    parser.add_argument("--out", type=Path, default=Path("model_store/demo-medium/1"), help="version directory")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--licence", help="the licence your corpus puts on the model (default: the demo corpus's)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="more TrainConfig settings, after the recipe's (e.g. style_dims=16 for tiny)")
    args = parser.parse_args()

    if args.device == "cuda":
        import torch
        if not torch.cuda.is_available():
            raise SystemExit("no CUDA device: this script is for a GPU (--device cpu only checks the plumbing)")
        print(f"GPU: {torch.cuda.get_device_name(0)}")
    if not (args.corpus / "train").is_dir():
        raise SystemExit(f"{args.corpus} has no train/ split: build or point to a corpus first "
                         "(docs/guides/training.md)")
    common = ["--corpus", str(args.corpus), "--config", args.config, "--device", args.device,
              "--seed", str(args.seed), "--threads", str(os.cpu_count() or 1), *RECIPE,
              *(arg for setting in args.set for arg in ("--set", setting))]
    budget = 60 * args.minutes
    calibration, run = args.runs / "calibration", args.runs / "run"
    for stale in (calibration, run):
        shutil.rmtree(stale, ignore_errors=True)

    wall = bodyformer("train", *common, "--epochs-pretrain", "1", "--epochs", "1", "--set", "free_run_every=1",
                      "--out", str(calibration))
    seconds = epoch_seconds(calibration)
    fixed = max(0.0, wall - seconds["pretrain"] - seconds["crossmodal"])
    pretrain, crossmodal, every = plan_epochs(budget - wall, seconds["pretrain"], seconds["crossmodal"], fixed)
    print(f"calibration: {wall:.0f} s (an epoch: pre-training {seconds['pretrain']:.1f} s, cross-modal "
          f"{seconds['crossmodal']:.1f} s; the rest {fixed:.0f} s) -> {pretrain} + {crossmodal} epochs, "
          f"figures every {every}", flush=True)

    run.mkdir(parents=True)  # the calibration's windows and word PCA, so features are not made twice
    shutil.copytree(calibration / "windows", run / "windows")
    shutil.copyfile(calibration / "word_pca.npz", run / "word_pca.npz")
    trained = bodyformer("train", *common, "--epochs-pretrain", str(pretrain), "--epochs", str(crossmodal),
                         "--set", f"free_run_every={every}", "--out", str(run))
    print(f"training: {wall + trained:.0f} s of the {budget:.0f} s budget", flush=True)

    exported = bodyformer("export", "--checkpoint", str(run / "best.pt"), "--corpus", str(args.corpus),
                          "--out", str(args.out), "--prior", "styles", "--prior-scale", "0.3",
                          "--style-prior-scale", "1.0", *(["--licence", args.licence] if args.licence else []))
    report = args.runs / "val-report"
    scored = bodyformer("evaluate", "--model", str(args.out), "--corpus", str(args.corpus), "--split", "val",
                        "--out", str(report), "--threads", str(os.cpu_count() or 1))
    print(f"exported to {args.out} in {exported:.0f} s; validation report {report / 'REPORT.md'} in {scored:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
