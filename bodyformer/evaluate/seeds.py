"""Figures over training seeds: one recipe trained with different seeds differs by more than most
effects (demo v4's two seeds of one recipe: FGD 86 and 104 on validation), so a recipe's figure is
the mean and range over its seeds, each seed listed beside it."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bodyformer.constants import MODE_NAMES
from bodyformer.evaluate.evaluation import SystemResult


@dataclass(frozen=True)
class SeedSpread:
    figure: str
    values: tuple[float, ...]  # one per seed, in the order given; nan where not measured

    @property
    def mean(self) -> float:
        finite = [v for v in self.values if not math.isnan(v)]
        return float(np.mean(finite)) if finite else math.nan

    @property
    def low(self) -> float:
        return min((v for v in self.values if not math.isnan(v)), default=math.nan)

    @property
    def high(self) -> float:
        return max((v for v in self.values if not math.isnan(v)), default=math.nan)


def _figures(s: SystemResult) -> dict[str, float]:
    figures = {"FGD": s.fgd, "diversity (mm)": s.diversity_mm, "MAJE (mm)": s.maje_mm}
    figures |= {f"velocity {mode} (cm/frame)": v for mode, v in zip(MODE_NAMES, s.velocity.mean)}
    figures |= {"acceleration (cm/frame²)": s.acceleration, "jerk (cm/frame³)": s.jerk}
    if s.semantic is not None:
        figures |= {"semantic accuracy, trained phrasings (%)": 100 * s.semantic.accuracy_trained,
                    "semantic accuracy, held-out phrasings (%)": 100 * s.semantic.accuracy_held_out,
                    "stroke found (%)": 100 * s.semantic.detected,
                    "onset error (ms)": s.semantic.onset_error_ms, "onset lag (ms)": s.semantic.onset_lag_ms}
    figures |= {"beat alignment (BC)": s.beat.score, "BC, another recording's audio": s.beat.control}
    figures |= {"longest still hold (s)": s.holds.still_s, "longest raised hand (s)": s.holds.raised_s}
    if s.handedness is not None:
        figures["samples differ in hand (%)"] = 100 * s.handedness["varied"]
    return figures


def seed_spreads(seeds: list[SystemResult]) -> list[SeedSpread]:
    """Each figure of the given systems (the same recipe, one per training seed) across them."""
    per_seed = [_figures(s) for s in seeds]
    return [SeedSpread(figure, tuple(float(f[figure]) for f in per_seed)) for figure in per_seed[0]]
