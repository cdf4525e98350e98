"""`bodyformer evaluate`: score a model, its ablations and the baselines on a corpus's test split."""
from __future__ import annotations

import argparse
from pathlib import Path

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
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--split", default="test")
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
    ablations = {name: model_generator(model, args) for name, model in args.ablation}
    seeds = {name: model_generator(model, args) for name, model in args.seed_run}
    if args.without_words:
        ablations[f"{args.name}, speech without words"] = model_generator(args.model, args, with_words=False)
    config = EvaluationConfig(corpus=args.corpus, out=args.out, num_samples=args.num_samples, seed=args.seed,
                              split=args.split, limit=args.limit, fgd_stem=args.fgd or DEFAULT_STEM)
    report = run_evaluation(config, (args.name, model_generator(args.model, args)), ablations, seeds=seeds)
    print(f"wrote {report}")
    return 0
