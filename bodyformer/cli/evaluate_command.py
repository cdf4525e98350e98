"""`bodyformer evaluate`: score a model, its ablations and the baselines on a corpus's test split."""
from __future__ import annotations

import argparse
from pathlib import Path

from bodyformer.cli.errors import CommandError
from bodyformer.cli.model_option import add_model_arguments, model_directory


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_model_arguments(parser, what="the exported model to evaluate (export a checkpoint first with "
                                     "`bodyformer export`, so the figures are the served model's)")
    parser.add_argument("--corpus", required=True, type=Path,
                        help="corpus root with train and test splits in any layout `bodyformer train` reads: "
                             "the demo's train/ test/, or Trinity (Audio/ Motion/ Transcripts/) and Talking "
                             "With Hands (main-agent/{wav,bvh,tsv}/) folders under trn/ and tst/")
    parser.add_argument("--out", required=True, type=Path, help="report directory (REPORT.md and PNGs)")
    parser.add_argument("--num-samples", type=int, default=4, help="samples per test recording")
    parser.add_argument("--ablation", action="append", default=[], metavar="NAME=MODEL", type=parse_ablation,
                        help="another exported model (as --model) to evaluate beside the main one (repeatable)")
    parser.add_argument("--seed-run", action="append", default=[], metavar="NAME=MODEL", type=parse_ablation,
                        help="the main model's recipe trained with another seed (repeatable): the report adds "
                             "each figure's mean and range over the main model and these")
    parser.add_argument("--name", default="BodyFormer", help="the main model's name in the tables")
    parser.add_argument("--without-words", action="store_true",
                        help="also evaluate the main model sent the audio alone, as a request without word "
                             "timings (its speaking modes then come from voice activity)")
    parser.add_argument("--checkpoints", nargs="+", type=Path, metavar="CHECKPOINT",
                        help="instead of a model, training checkpoints (e.g. RUN/epoch-*.pt, which `bodyformer "
                             "train` keeps at each free-running epoch): each is exported with --prior-scale and "
                             "scored on the split (default val); writes CHECKPOINTS.md with the one to choose, "
                             "and a row for each --ablation model, scored alike")
    parser.add_argument("--prior-scale", type=float, default=0.35,
                        help="with --checkpoints: the prior's spread, as `bodyformer export --prior-scale`")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--split", default=None, help="the split to score (default: test; val with --checkpoints)")
    parser.add_argument("--limit", type=int, default=None, help="only the first N recordings of the split")
    parser.add_argument("--temperature", type=float, default=1.0)
    parser.add_argument("--fgd", type=Path, default=None,
                        help="FGD autoencoder stem (<stem>.pt/.json); trained there if missing "
                             "(default: the one kept with the evaluation code)")
    parser.add_argument("--threads", type=int, default=1,
                        help="torch CPU threads (more than the free cores slows small models down a lot)")


def parse_ablation(text: str) -> tuple[str, str]:
    name, sep, model = text.partition("=")
    if not sep or not name or not model:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME=MODEL")
    return name, model


def model_generator(model: str, args: argparse.Namespace, with_words: bool = True):
    """A MotionGenerator sampling an exported model (a reference as --model) with the runtime (onnxruntime)."""
    from bodyformer.evaluate.generators import runtime_generator

    return runtime_generator(model_directory(args, model), args.temperature, with_words)


def run(args: argparse.Namespace) -> int:
    import torch

    from bodyformer.evaluate.fgd import DEFAULT_STEM
    from bodyformer.evaluate.pipeline import EvaluationConfig, run_evaluation

    torch.set_num_threads(args.threads)
    if args.checkpoints:
        return _rank_checkpoints(args)
    ablations = {name: model_generator(model, args) for name, model in args.ablation}
    seeds = {name: model_generator(model, args) for name, model in args.seed_run}
    if args.without_words:
        ablations[f"{args.name}, speech without words"] = model_generator(args.model, args, with_words=False)
    config = EvaluationConfig(corpus=args.corpus, out=args.out, num_samples=args.num_samples, seed=args.seed,
                              split=args.split or "test", limit=args.limit, fgd_stem=args.fgd or DEFAULT_STEM)
    report = run_evaluation(config, (args.name, model_generator(args.model, args)), ablations, seeds=seeds)
    print(f"wrote {report}")
    return 0


def _rank_checkpoints(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from bodyformer.evaluate.checkpoint_figures import ValidationRecordings, checkpoint_figures, model_figures
    from bodyformer.evaluate.checkpoint_report import write_checkpoint_report
    from bodyformer.train.checkpoint import load_checkpoint, run_word_pca

    missing = [str(path) for path in args.checkpoints if not path.is_file()]
    if missing:
        raise CommandError(f"no such checkpoint: {', '.join(missing)}")
    if args.prior_scale <= 0:
        raise CommandError(f"--prior-scale {args.prior_scale}: must be positive")
    split = args.split or "val"
    try:
        validation = ValidationRecordings.load(args.corpus, split, args.limit, args.num_samples, args.seed)
    except FileNotFoundError as error:
        raise CommandError(str(error)) from None
    rows = []
    for path in tqdm(args.checkpoints, desc="checkpoints", unit="ckpt"):
        word_pca = run_word_pca(path, args.corpus)
        if word_pca is None:
            raise CommandError(f"{path}: no word_pca.npz beside it or in {args.corpus} (the run's PCA, which "
                               "`bodyformer train` writes into its run directory)")
        state = load_checkpoint(path)
        figures = checkpoint_figures(state, validation, word_pca, args.prior_scale, args.num_samples, args.seed)
        rows.append({"checkpoint": str(path), "epoch": state["epoch"], **figures})
    others = [{"checkpoint": name, **model_figures(model_directory(args, model), validation, args.num_samples,
                                                   args.seed)} for name, model in args.ablation]
    notes = [f"Corpus `{args.corpus}`, split `{split}`: {len(validation.recordings)} recordings, "
             f"{args.num_samples} samples each, prior spread x {args.prior_scale:g} "
             "(`bodyformer evaluate --checkpoints`; evaluate.checkpoint_figures defines the choice score)."]
    if others:
        notes.append("Rows without an epoch are exported models (`--ablation`), scored alike as they are exported.")
    report = write_checkpoint_report(args.out, rows, notes, others)
    best = min(rows, key=lambda row: row["choice_score"])
    print(f"wrote {report}; lowest choice score {best['choice_score']:.3f}: {best['checkpoint']}")
    return 0
