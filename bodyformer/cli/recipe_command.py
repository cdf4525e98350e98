"""`bodyformer recipe`: the shipped recipes by name (train.recipes), listed, or run step by step
(each training step as `bodyformer train` runs it, then the export) to reproduce a default model."""
from __future__ import annotations

import argparse
from pathlib import Path

from bodyformer.cli.errors import CommandError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("name", nargs="?", help="the recipe to run (without it: list the recipes)")
    parser.add_argument("--corpus", type=Path, help="the corpus to train on (the demo corpus: corpus/demo)")
    parser.add_argument("--out", type=Path, help="run directory: one folder a step, then the export in model/")
    parser.add_argument("--export-to", type=Path,
                        help="version directory to export into (default: OUT/model/<model>/<version>)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, help="torch CPU threads (default: the shipped run's)")
    parser.add_argument("--dry-run", action="store_true", help="print each step's command instead of running it")


def run(args: argparse.Namespace) -> int:
    from bodyformer.train.recipes import RECIPES, export_arguments, recipe, train_arguments

    if args.name is None:
        for entry in RECIPES.values():
            print(f"{entry.name:10s} {entry.model} v{entry.version}: {entry.summary}")
        return 0
    try:
        chosen = recipe(args.name)
    except ValueError as error:
        raise CommandError(str(error)) from None
    if args.corpus is None or args.out is None:
        raise CommandError(f"running {chosen.name} needs --corpus and --out")
    out = args.export_to or args.out / "model" / chosen.model / str(chosen.version)
    threads = args.threads or chosen.threads
    commands = [("train", train_arguments(step, str(args.corpus), str(args.out), args.seed, threads))
                for step in chosen.steps]
    commands.append(("export", export_arguments(chosen, str(args.corpus), str(args.out), str(out))))
    for name, arguments in commands:
        print(" ".join(["bodyformer", name, *arguments]), flush=True)
        if not args.dry_run:
            _run_subcommand(name, arguments)
    return 0


def _run_subcommand(name: str, arguments: list[str]) -> None:
    """A step as the command line runs it, so a recipe's step and the command it prints are one."""
    from bodyformer.cli import build_parser

    step = build_parser().parse_args([name, *arguments])
    status = step.handler(step)
    if status:
        raise CommandError(f"bodyformer {name} stopped with status {status}")
