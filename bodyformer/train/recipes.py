"""The shipped recipes by name: each default model as the steps that made it (training runs, each
a schedule with its switches, then an export), so one command reproduces it (`bodyformer recipe`).

A step's `settings` are TrainConfig fields over its `config`'s schedule (train.config.TRAIN_CONFIGS),
as `bodyformer train --set` takes them. demo v10 and v11 share their training steps and differ only
in the export's prior.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TrainingStep:
    """One `bodyformer train` run, into RUN/<name>."""

    name: str
    config: str  # nn.config.MODEL_CONFIGS / train.config.TRAIN_CONFIGS key
    settings: dict[str, object]
    epochs: int
    epochs_pretrain: int | None = None  # None: the schedule's; a fine-tune has no pre-training
    init_from: str | None = None  # a fine-tune starts from this earlier step's last.pt


@dataclass(frozen=True)
class ExportStep:
    """The `bodyformer export` of the last step's best checkpoint."""

    prior: str  # export --prior
    prior_scale: float = 1.0
    style_prior_scale: float | None = None
    encoder_context_frames: int | None = None  # export --encoder-context-frames: live windows' length


@dataclass(frozen=True)
class Recipe:
    name: str
    summary: str
    model: str  # the model name it exports, model_store/<model>/<version>
    version: int
    steps: tuple[TrainingStep, ...]
    export: ExportStep
    threads: int = 1  # torch threads of the shipped run (the recipe reproduces it; --threads may change it)


# demo v9's whole run: small-v4's schedule with gesture-weighted frames, the word basis fitted on gesture
# classes, a style half of the latent and the decoder fed its own outputs by the end of the ramp
_V9_BASE = {"free_run_figures": True, "gesture_weight": 2.0, "word_pca_fit": "classes", "style_dims": 64,
            "motion_dropout_end": 0.0}
# demo v10's fine-tune of it: free-running rollouts, gesture frames weighed 3, a lower rate, no dropout
_V10_TUNE = {"free_run_figures": True, "free_run_every": 2, "gesture_weight": 3.0, "word_pca_fit": "classes",
             "style_dims": 64, "motion_dropout_start": 0.0, "motion_dropout_end": 0.0,
             "motion_dropout_fraction": 0.0, "lr": 3e-4, "warmup_fraction": 0.1, "rollout_windows": 2}
# demo v12: any voice (issue 39): the level-normalised front-end, and training on recording variants
_ANY_VOICE = {"speech_front_end": "level-normalised", "audio_variants": 4, "varied_audio": 0.5}
# demo v13: one default for the open issues: any voice (39), half the windows mirrored so that the latent
# chooses the hand (39), a quarter of the batches cut short as live streams' bounded windows are (43), and
# trigger phrases heard as their gesture tags in a third of the windows (41)
_V13 = _ANY_VOICE | {"mirrored": 0.5, "short_windows": 0.25, "tagged_words": 0.3}


def _steps(extra: dict[str, object]) -> tuple[TrainingStep, ...]:
    return (TrainingStep("base", "small-v4", _V9_BASE | extra, epochs=20, epochs_pretrain=3),
            TrainingStep("tuned", "small-v4", _V10_TUNE | extra, epochs=8, init_from="base"))


RECIPES = {recipe.name: recipe for recipe in (
    Recipe("demo-v10", "demo v9's run fine-tuned with rollouts; samples from the recordings' styles at 0.5",
           "demo", 10, _steps({}), ExportStep("styles", 0.5)),
    Recipe("demo-v11", "demo v10's weights; the style half of the latent sampled wider (1.0) than the rest (0.3)",
           "demo", 11, _steps({}), ExportStep("styles", 0.3, 1.0)),
    Recipe("demo-v12", "demo v11's recipe hearing any voice: the level-normalised front-end and recording variants",
           "demo", 12, _steps(_ANY_VOICE), ExportStep("styles", 0.3, 1.0), threads=2),
    Recipe("demo-v13", "demo v12's recipe, mirrored, cut short and tagged: the hand, live windows and gesture tags",
           "demo", 13, _steps(_V13), ExportStep("styles", 0.3, 1.0, encoder_context_frames=100), threads=2),
)}


def recipe(name: str) -> Recipe:
    if name not in RECIPES:
        raise ValueError(f"no recipe {name!r}; the recipes: {', '.join(RECIPES)}")
    return RECIPES[name]


def train_arguments(step: TrainingStep, corpus: str, run: str, seed: int, threads: int) -> list[str]:
    """`bodyformer train`'s arguments for one step of a recipe run into `run`."""
    arguments = ["--corpus", corpus, "--config", step.config, "--out", f"{run}/{step.name}",
                 "--epochs", str(step.epochs), "--threads", str(threads), "--seed", str(seed)]
    if step.epochs_pretrain is not None:
        arguments += ["--epochs-pretrain", str(step.epochs_pretrain)]
    if step.init_from is not None:
        arguments += ["--init-from", f"{run}/{step.init_from}/last.pt"]
    for key, value in step.settings.items():
        arguments += ["--set", f"{key}={str(value).lower() if isinstance(value, bool) else value}"]
    return arguments


def export_arguments(recipe: Recipe, corpus: str, run: str, out: str) -> list[str]:
    """`bodyformer export`'s arguments for the recipe's last step, into the version directory `out`."""
    last = recipe.steps[-1].name
    arguments = ["--checkpoint", f"{run}/{last}/best.pt", "--corpus", corpus, "--name", recipe.model, "--out", out,
                 "--prior", recipe.export.prior, "--prior-scale", str(recipe.export.prior_scale)]
    if recipe.export.style_prior_scale is not None:
        arguments += ["--style-prior-scale", str(recipe.export.style_prior_scale)]
    if recipe.export.encoder_context_frames is not None:
        arguments += ["--encoder-context-frames", str(recipe.export.encoder_context_frames)]
    return arguments
