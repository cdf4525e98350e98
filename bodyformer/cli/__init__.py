"""The `bodyformer` command.

Each subcommand lives in `bodyformer/cli/<name>_command.py` with `add_arguments(parser)` and
`run(args) -> int`. Command modules import their heavy dependencies (torch, onnxruntime)
inside `run`, so that `bodyformer serve` never imports torch and `--help` is instant.
"""
from __future__ import annotations

import argparse
import importlib
import sys

SUBCOMMANDS = {
    "features": "Compute the 59-d speech features, modes and mode times of an audio file",
    "corpus": "Build the demo speech-gesture corpus",
    "train": "Train a BodyFormer model (pre-training and cross-modal phases)",
    "evaluate": "Evaluate a model on a corpus's test split and write a report",
    "export": "Export a trained checkpoint to a model version directory (ONNX)",
    "generate": "Generate gesture sequences for an audio file",
    "serve": "Start the REST and gRPC service",
    "bench": "Benchmark features and generation speed",
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="bodyformer", description="BodyFormer speech-to-gesture tools")
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, summary in SUBCOMMANDS.items():
        try:
            module = importlib.import_module(f"bodyformer.cli.{name}_command")
        except ModuleNotFoundError as error:
            if error.name == f"bodyformer.cli.{name}_command":
                continue  # not built yet
            raise
        sub = subparsers.add_parser(name, help=summary, description=summary)
        module.add_arguments(sub)
        sub.set_defaults(handler=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except ModuleNotFoundError as error:
        if error.name in {"torch", "transformers", "onnx", "onnxscript", "matplotlib"}:
            print(f"bodyformer {args.command}: needs '{error.name}', which is in the training extra: "
                  ".venv/bin/pip install -e '.[train]'", file=sys.stderr)
            return 2
        raise


if __name__ == "__main__":
    sys.exit(main())
