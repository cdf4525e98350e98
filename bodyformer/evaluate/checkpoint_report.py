"""`bodyformer evaluate --checkpoints`: the validation figures of the checkpoints a run kept, as a
table (CHECKPOINTS.md, checkpoints.json) and a plot of each figure against the training epoch."""
from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CHECKPOINTS_FILE = "CHECKPOINTS.md"
CHECKPOINTS_PLOT = "checkpoints.png"
# (figure, column title, scale for the table): what the plot and the table show, in this order
SHOWN = (("choice_score", "choice score", 1.0), ("val_fgd", "FGD", 1.0), ("val_fgd_ratio", "FGD / Unmatch, train", 1.0),
         ("val_semantic_trained", "semantic, trained %", 100.0), ("val_semantic_held_out", "semantic, held-out %", 100.0),
         ("val_stroke_found", "stroke found %", 100.0), ("val_onset_ms", "onset (ms)", 1.0),
         ("val_onset_lag_ms", "onset lag (ms)", 1.0),
         ("val_speed_ratio_NS", "speed NS / GT", 1.0), ("val_speed_ratio_SS", "speed SS / GT", 1.0),
         ("val_speed_ratio_LS", "speed LS / GT", 1.0), ("val_jerk_ratio", "jerk / GT", 1.0),
         ("val_diversity_mm", "diversity (mm)", 1.0),
         ("val_raised_hand_s", "raised hand (s)", 1.0))


def write_checkpoint_report(out_dir: Path, rows: list[dict], notes: list[str], others: list[dict] = ()) -> Path:
    """`rows`: one per checkpoint, each with "checkpoint" (a path), "epoch" and its figures (from
    checkpoint_figures), in training order; the lowest choice score is marked as the choice.
    `others`: exported models scored alike for comparison, each with "checkpoint" (its name)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    best = min(rows, key=lambda row: row["choice_score"])
    shown = [(key, title, scale) for key, title, scale in SHOWN if any(key in row for row in rows)]
    lines = ["# Checkpoints on validation", "", *notes, "",
             f"Chosen (lowest choice score): **{best['checkpoint']}** (epoch {best['epoch']}).", "",
             "| checkpoint | epoch | " + " | ".join(title for _, title, _ in shown) + " |",
             "| --- | --- |" + " --- |" * len(shown)]
    for row in [*rows, *others]:
        name = f"**{row['checkpoint']}**" if row is best else row["checkpoint"]
        cells = [_cell(row.get(key), scale) for key, _, scale in shown]
        lines.append(f"| {name} | {row.get('epoch', '-')} | " + " | ".join(cells) + " |")
    lines += ["", f"![figures against the epoch]({CHECKPOINTS_PLOT})", ""]
    _plot(rows, shown, out_dir / CHECKPOINTS_PLOT)
    (out_dir / "checkpoints.json").write_text(json.dumps({"checkpoints": rows, "others": list(others)}, indent=2,
                                                         default=float))
    path = out_dir / CHECKPOINTS_FILE
    path.write_text("\n".join(lines))
    return path


def _cell(value: float | None, scale: float) -> str:
    return "n/a" if value is None or math.isnan(value) else f"{value * scale:.{1 if scale != 1.0 else 2}f}"


def _plot(rows: list[dict], shown: list[tuple[str, str, float]], path: Path) -> None:
    columns = 4
    lines = math.ceil(len(shown) / columns)
    figure, axes = plt.subplots(lines, columns, figsize=(3.2 * columns, 2.4 * lines), squeeze=False)
    epochs = [row["epoch"] for row in rows]
    for axis, (key, title, scale) in zip(axes.ravel(), shown):
        axis.plot(epochs, [row.get(key, math.nan) * scale for row in rows], marker="o")
        axis.set_title(title, fontsize=9)
        axis.set_xlabel("epoch", fontsize=8)
        axis.tick_params(labelsize=7)
    for axis in axes.ravel()[len(shown):]:
        axis.axis("off")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
