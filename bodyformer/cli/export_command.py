"""`bodyformer export --checkpoint RUN/best.pt --out model_store/NAME/VERSION [--corpus DIR]`.

Writes a complete model version directory: ONNX graphs, prior, normalisation, word PCA, reference
skeleton, manifest and model card. The word PCA and skeleton come from the training corpus
(the run's own `word_pca.npz` beside the checkpoint, else `<corpus>/word_pca.npz`; the first BVH of
its train split) unless given one by one. The gesture tags' directions (gesture_tags.npz) are the run's
own beside the checkpoint, else those of a corpus with labelled trigger phrases in that word PCA's
space (data.gesture_directions).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from bodyformer.cli.errors import CommandError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--checkpoint", type=Path, required=True, help="a training checkpoint (best.pt)")
    parser.add_argument("--out", type=Path, required=True, help="version directory: model_store/NAME/VERSION")
    parser.add_argument("--name", help="model name (default: the folder above --out)")
    parser.add_argument("--corpus", type=Path, help="the training corpus: its word_pca.npz and a skeleton BVH")
    parser.add_argument("--word-pca", type=Path, help="word PCA .npz (default: the one the run trained with, "
                                                      "<checkpoint dir>/word_pca.npz, else <corpus>/word_pca.npz)")
    parser.add_argument("--skeleton", type=Path, help="a BVH with the model's joints (default: from --corpus)")
    parser.add_argument("--seed-frames", type=int, help="window overlap in frames (default: a tenth of the window)")
    parser.add_argument("--encoder-context-frames", type=int,
                        help="live streams decode in windows of this many frames, so a chunk's encoding hears at most "
                             "that many (for a run trained with short_windows; default: the whole window)")
    parser.add_argument("--prior-scale", type=float, default=1.0,
                        help="multiply the prior's standard deviation by this (chosen on validation), so that "
                             "temperature 1 samples the spread that served best; recorded in the manifest")
    parser.add_argument("--style-prior-scale", type=float,
                        help="the same for the latent's style half (its last style_dims dimensions, in runs trained "
                             "with --set style_dims), the rest keeping --prior-scale (default: --prior-scale)")
    parser.add_argument("--prior", choices=("gaussian", "full", "mixture", "styles"), default="gaussian",
                        help="what samples draw eta from: the checkpoint's (diagonal) Gaussian; or, from the training "
                             "windows' posteriors it was fitted to, their full-covariance Gaussian or their mixture "
                             "(checkpoints trained with prior_fit=aggregate since 2026-12-17); or a mixture with one "
                             "component per training recording, each its own style (from the run's windows, "
                             "<checkpoint dir>/windows/train.npz)")
    parser.add_argument("--training-data", default="", help="what the model was trained on, for the manifest")
    parser.add_argument("--licence", default=None,
                        help="the licence the training data puts on the model (default: the demo corpus's CC BY-NC 4.0)")


def run(args: argparse.Namespace) -> int:
    from bodyformer.export.version_dir import checkpoint_facts, model_prior, write_version_dir
    from bodyformer.motion.bvh import read_bvh
    from bodyformer.runtime.prior import full_gaussian_prior, mixture_prior
    from bodyformer.train.checkpoint import load_model, run_word_pca

    model, state = load_model(args.checkpoint)
    styles: tuple[dict, ...] = ()
    spread = _prior_spread(args.prior_scale, args.style_prior_scale, model.config.d_model,
                           state.get("train_config", {}).get("style_dims", 0))
    if args.prior == "gaussian":
        prior = model_prior(model)
    elif args.prior == "styles":
        prior, styles = _styles_prior(model, state, args.checkpoint.parent / "windows" / "train.npz", args.corpus)
    elif "posterior_mixture" not in state:
        raise CommandError(f"{args.checkpoint} holds no posterior_mixture (trained before 2026-12-17, or with "
                           "prior_fit=learned): export it with --prior gaussian")
    else:
        fit = mixture_prior if args.prior == "mixture" else full_gaussian_prior
        prior = fit(*(state["posterior_mixture"][k].numpy() for k in ("mu", "logvar")))
    word_pca = args.word_pca or run_word_pca(args.checkpoint, args.corpus)
    skeleton = args.skeleton or (min(args.corpus.glob("train/*.bvh"), default=None) if args.corpus else None)
    if word_pca is None or skeleton is None:
        raise CommandError("give --corpus (the training corpus), or both --word-pca and --skeleton")
    facts = checkpoint_facts(
        state, args.name or args.out.resolve().parent.name, word_pca, read_bvh(skeleton),
        training_data=args.training_data or (f"corpus {args.corpus}" if args.corpus else ""),
        evaluation={"best_val": state.get("best_val"), "prior": state.get("prior_fit", "learned"),
                    "prior_form": args.prior, "prior_scale": args.prior_scale,
                    **({"style_prior_scale": args.style_prior_scale} if args.style_prior_scale is not None else {})},
        seed_frames=args.seed_frames, encoder_context_frames=args.encoder_context_frames, style_dims=state.get("train_config", {}).get("style_dims", 0), styles=styles,
        gesture_tags=_gesture_tags(args.checkpoint, args.corpus, word_pca),
        **({"licence": args.licence} if args.licence else {}))
    manifest = write_version_dir(model, facts, args.out, prior=prior.scaled(spread))
    print(f"wrote {args.out}: {manifest.name} v{manifest.version}, {manifest.num_joints} joints, "
          f"window {manifest.window_frames} frames")
    return 0


def _gesture_tags(checkpoint: Path, corpus: Path | None, word_pca: Path):
    """The gesture tags' directions the run trained with (<checkpoint dir>/gesture_tags.npz), else the
    corpus's in `word_pca`'s space; None (and a line saying so) where neither has any."""
    from bodyformer.speech.gesture_tags import GESTURE_TAGS_FILE, GestureTags

    if (checkpoint.parent / GESTURE_TAGS_FILE).is_file():
        return GestureTags.load(checkpoint.parent / GESTURE_TAGS_FILE)
    if corpus is None:
        return None
    from bodyformer.data.gesture_directions import gesture_directions
    from bodyformer.runtime.store import DEFAULT_TEXT_ENCODER, store_path
    from bodyformer.speech.pca import WordPCA
    from bodyformer.speech.text_encoder import TextEncoder

    try:
        return gesture_directions(corpus, TextEncoder.load(store_path() / DEFAULT_TEXT_ENCODER), WordPCA.load(word_pca))
    except ValueError as error:
        print(f"no gesture tags: {error}")
        return None


def _prior_spread(scale: float, style_scale: float | None, latent_dim: int, style_dims: int) -> np.ndarray:
    """[d] what each latent dimension's spread is multiplied by: `scale`, the style half's `style_scale`."""
    for flag, value in (("--prior-scale", scale), ("--style-prior-scale", style_scale)):
        if value is not None and value <= 0:
            raise CommandError(f"{flag} {value}: must be positive")
    spread = np.full(latent_dim, scale, np.float32)
    if style_scale is not None:
        if not style_dims:
            raise CommandError("--style-prior-scale: this run has no style half (it was trained without "
                               "--set style_dims); use --prior-scale alone")
        spread[latent_dim - style_dims:] = style_scale
    return spread


def _styles_prior(model, state: dict, windows_file: Path, corpus: Path | None):
    """(the recording mixture, its styles named by the corpus's labels.json where --corpus has one)."""
    from bodyformer.export.posteriors import run_window_posteriors
    from bodyformer.export.styles import named_styles
    from bodyformer.runtime.prior import recording_mixture_prior

    if not windows_file.is_file():
        raise CommandError(f"{windows_file}: missing; --prior styles needs the windows the run trained on, which "
                           "bodyformer train keeps in <run>/windows/ beside its checkpoints")
    mirror = None
    if state.get("train_config", {}).get("mirrored", 0.0) > 0:  # the run trained on both hands
        from bodyformer.motion.mirror import Mirror
        from bodyformer.train.corpus import MIRROR_FILE

        mirror = Mirror.load(windows_file.parent.parent / MIRROR_FILE)
    try:
        mu, logvar, recordings = run_window_posteriors(model, state, windows_file, mirror)
        labels = corpus / "labels.json" if corpus is not None else None
        styles = named_styles(recordings, labels) if labels is not None and labels.is_file() else ()
        return recording_mixture_prior(mu, logvar, recordings), styles
    except ValueError as error:
        raise CommandError(str(error)) from None
