"""`bodyformer train`: fill the two config dataclasses from the command line, load the corpus's
training windows and run both phases. Under `torchrun --nproc_per_node K` it trains data-parallel."""
from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path
from typing import TYPE_CHECKING

from bodyformer.cli.errors import CommandError
from bodyformer.nn.config import MODEL_CONFIGS
from bodyformer.runtime.store import DEFAULT_TEXT_ENCODER, STORE_ENV, store_path

if TYPE_CHECKING:
    from bodyformer.train.trainer import CheckpointScoring


def add_arguments(parser: argparse.ArgumentParser) -> None:
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--corpus", type=Path, help="corpus directory (GENEA-like layout, train and val splits)")
    source.add_argument("--windows", type=Path,
                        help="directory of saved TrainingWindows (train.npz, val.npz), e.g. RUN_DIR/windows")
    parser.add_argument("--config", choices=tuple(MODEL_CONFIGS), default="small",
                        help="model and schedule size (nn.config.MODEL_CONFIGS, train.config.TRAIN_CONFIGS)")
    parser.add_argument("--out", type=Path, required=True, help="run directory: logs and checkpoints")
    parser.add_argument("--epochs-pretrain", type=int, help="phase-1 epochs (intra-modal pre-training)")
    parser.add_argument("--epochs", type=int, help="phase-2 epochs (cross-modal learning)")
    parser.add_argument("--batch-size", type=int)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="any TrainConfig field (train/config.py), e.g. --set scheduled_sampling=1.0; repeatable")
    parser.add_argument("--resume", action="store_true", help="continue from RUN_DIR/last.pt, with its configs")
    parser.add_argument("--init-from", type=Path, metavar="CHECKPOINT",
                        help="fine-tune: start from a trained run's weights (its last.pt, best.pt or epoch-NNN.pt) "
                             "and its network, and run the cross-modal phase only, under this command's schedule")
    parser.add_argument("--seed", type=int)
    parser.add_argument("--device", choices=("cpu", "cuda"), help="default: cuda when available")
    parser.add_argument("--threads", type=int, default=2, help="torch CPU threads per process")
    parser.add_argument("--text-encoder", type=Path, default=None,
                        help=f"text encoder directory (default: {DEFAULT_TEXT_ENCODER} in ${STORE_ENV}, "
                             "else in the project's model_store/)")
    parser.add_argument("--word-pca", type=Path, help="word PCA .npz (default: <corpus>/word_pca.npz, "
                                                      "fitted on the train split when missing)")
    ablations = parser.add_argument_group("ablations (paper sec. 4.4)")
    ablations.add_argument("--no-mpe", action="store_true", help="global positional embedding only")
    ablations.add_argument("--no-pretrain", action="store_true", help="skip intra-modal pre-training")
    ablations.add_argument("--no-decoder-pretrain", action="store_true", help="pre-train the encoder only")
    ablations.add_argument("--no-audio", action="store_true", help="zero the log-mel columns")
    ablations.add_argument("--no-words", action="store_true", help="zero the word-vector columns")


def _resumed_state(args: argparse.Namespace) -> dict | None:
    """The configs of the run being resumed (RUN_DIR/last.pt), or None for a new run."""
    from bodyformer.train.checkpoint import load_checkpoint

    last = args.out / "last.pt"
    return load_checkpoint(last) if args.resume and last.exists() else None


def _initial_state(args: argparse.Namespace) -> dict | None:
    """The checkpoint a fine-tuning run (--init-from) starts from, or None."""
    from bodyformer.train.checkpoint import load_checkpoint

    if args.init_from is None:
        return None
    if args.resume:
        raise CommandError("--resume continues RUN_DIR/last.pt, which already holds the fine-tuned weights: "
                           "drop --init-from")
    try:
        return load_checkpoint(args.init_from)
    except (FileNotFoundError, ValueError) as error:
        raise CommandError(f"--init-from {args.init_from}: {error}") from None


def _train_config(args: argparse.Namespace, resumed: dict | None):
    """The schedule, resolved before the windows are made: its word_pca_fit decides their word columns."""
    from bodyformer.train.config import TRAIN_CONFIGS, TrainConfig

    if resumed is not None:
        train_config = TrainConfig.from_dict(resumed["train_config"])
    else:
        train_config = TRAIN_CONFIGS[args.config].with_(
            pretrain=not args.no_pretrain, pretrain_decoder=not args.no_decoder_pretrain)
    overrides = {"epochs_pretrain": args.epochs_pretrain, "epochs": args.epochs, "batch_size": args.batch_size,
                 "seed": args.seed}
    train_config = train_config.with_(**{k: v for k, v in overrides.items() if v is not None})
    if args.set and resumed is not None:
        raise CommandError("--set does not apply to --resume: the run continues with the configs it started with")
    if args.set:
        try:
            train_config = train_config.with_settings(args.set)
        except ValueError as error:
            raise CommandError(f"--set {error}") from None
    return train_config


def _model_config(args: argparse.Namespace, resumed: dict | None, pose_dim: int, window: int):
    from bodyformer.nn import BodyFormerConfig

    if resumed is not None:
        model_config = BodyFormerConfig.from_dict(resumed["model_config"])
    else:
        model_config = MODEL_CONFIGS[args.config].with_(
            pose_dim=pose_dim, window=window, use_mpe=not args.no_mpe, use_audio=not args.no_audio,
            use_words=not args.no_words)
    if model_config.pose_dim != pose_dim:
        raise CommandError(f"the corpus has pose_dim {pose_dim}, the run in {args.out} {model_config.pose_dim}: "
                           "train into a new --out, or resume on the corpus it was started on")
    return model_config


def run(args: argparse.Namespace) -> int:
    import numpy as np
    import torch
    import torch.distributed as dist

    from bodyformer.train.checkpoint import trained_weights
    from bodyformer.train.corpus import prepare_run_data
    from bodyformer.train.trainer import Trainer, setup_distributed, teardown_distributed

    torch.set_num_threads(args.threads)
    device = args.device or ("cuda" if torch.cuda.is_available() else "cpu")
    text_encoder = args.text_encoder or store_path() / DEFAULT_TEXT_ENCODER
    ddp = setup_distributed(device)
    try:
        if ddp.world_size > 1 and not ddp.is_main:
            dist.barrier()  # rank 0 computes the features and windows first; the others read its files
        resumed, initial = _resumed_state(args), _initial_state(args)
        train_config = _train_config(args, resumed)
        if initial is not None:  # the weights are trained: no intra-modal phase
            train_config = train_config.with_(pretrain=False)
        data = prepare_run_data(args.out, MODEL_CONFIGS[args.config].window, args.corpus, args.windows,
                                text_encoder, args.word_pca, train_config.val_fraction,
                                seed=0, progress=ddp.is_main, word_pca_fit=train_config.word_pca_fit,
                                front_end=train_config.speech_front_end, audio_variants=train_config.audio_variants)
        if ddp.world_size > 1 and ddp.is_main:
            dist.barrier()
        window = data.train.speech.shape[1]
        model_config = _model_config(args, resumed or initial, data.train.motion.shape[-1], window)
        scoring = _checkpoint_scoring(args, train_config) if ddp.is_main else None
        trainer = Trainer(model_config, train_config, data, args.out, ddp, scoring)
        if initial is not None:
            trainer.model.load_state_dict(trained_weights(initial))
        if ddp.is_main:
            print(f"bodyformer train: {trainer.model.num_parameters() / 1e6:.2f}M parameters, "
                  f"{len(data.train)} training / {len(data.val)} validation windows of {window} frames, "
                  f"{ddp.world_size} x {device}")
            started_from = {"init_from": str(args.init_from)} if initial is not None else {}
            # a rerun of the same command on other library versions drifts apart after a few epochs
            # (docs/lab/training-trials.md, demo v9's base run again): the versions say which to compare
            software = {"python": platform.python_version(), "torch": torch.__version__, "numpy": np.__version__,
                        "device": device, "threads": args.threads}
            (args.out / "config.json").write_text(json.dumps(
                {"model": model_config.to_dict(), "train": train_config.to_dict()} | started_from
                | {"software": software}, indent=2))
        summary = trainer.fit(resume=args.resume)
        if ddp.is_main:
            print(json.dumps(summary, indent=2))
    finally:
        teardown_distributed(ddp)
    return 0


def _checkpoint_scoring(args: argparse.Namespace, train_config) -> CheckpointScoring | None:
    """How free-running epochs are scored where the config asks (free_run_figures): their checkpoints
    exported and sampled over whole validation recordings, as `bodyformer evaluate` does. The trainer
    gets it from here, so training never imports evaluation."""
    from bodyformer.evaluate.checkpoint_figures import ValidationRecordings, checkpoint_figures

    if not train_config.free_run_figures:
        return None
    if args.corpus is None:
        raise CommandError("free_run_figures scores whole validation recordings: train with --corpus, not --windows")
    if not train_config.free_run_every:
        raise CommandError("free_run_figures scores the free-running epochs: set free_run_every too (e.g. 3)")
    try:
        validation = ValidationRecordings.load(args.corpus, num_samples=train_config.free_run_samples)
    except FileNotFoundError as error:
        raise CommandError(f"free_run_figures: {error}") from None

    def score(state: dict) -> dict[str, float]:
        # seeds as `bodyformer evaluate` draws them by default, so its figures agree
        return checkpoint_figures(state, validation, args.out / "word_pca.npz", train_config.free_run_prior_scale,
                                  train_config.free_run_samples)

    return score
