"""The run directory's logs: every record in log.jsonl, one row per epoch and split in epochs.csv."""
from __future__ import annotations

import csv
import json
from pathlib import Path

EPOCH_COLUMNS = ("phase", "epoch", "split", "step", "lr", "loss", "msm", "mmm", "mse", "magnitude",
                 "kl", "kl_window", "kl_weight", "motion_dropout", "sampled_share", "metric", "speech_only_mse",
                 "free_speed_NS", "free_speed_SS", "free_speed_LS", "free_diversity", "free_speed_error",
                 "free_metric",
                 # evaluate.checkpoint_figures: whole validation recordings, where free_run_figures asks
                 "val_fgd", "val_fgd_ratio", "val_semantic_trained", "val_semantic_held_out", "val_stroke_found",
                 "val_onset_ms", "val_onset_lag_ms", "val_speed_ratio_NS", "val_speed_ratio_SS", "val_speed_ratio_LS",
                 "val_speed_error", "val_jerk_ratio", "val_diversity_mm", "val_raised_hand_s", "choice_score",
                 "frames_per_second", "seconds")


class RunLog:
    def __init__(self, run_dir: Path, enabled: bool = True):
        self.enabled = enabled  # only rank 0 writes
        self.jsonl = Path(run_dir) / "log.jsonl"
        self.csv = Path(run_dir) / "epochs.csv"

    def record(self, **fields) -> None:
        if not self.enabled:
            return
        with self.jsonl.open("a") as f:
            f.write(json.dumps(fields) + "\n")

    def epoch(self, **fields) -> None:
        """An epoch summary goes to both files; columns it lacks stay empty in the CSV."""
        if not self.enabled:
            return
        self.record(kind="epoch", **fields)
        new = not self.csv.exists()
        with self.csv.open("a", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=EPOCH_COLUMNS, extrasaction="ignore")
            if new:
                writer.writeheader()
            writer.writerow({k: fields.get(k, "") for k in EPOCH_COLUMNS})
