"""The `bodyformer` command.

Each subcommand lives in `bodyformer/cli/<name>_command.py` with `add_arguments(parser)` and
`run(args) -> int`. Command modules import their heavy dependencies (torch, onnxruntime)
inside `run`, so that `bodyformer serve` never imports torch and `--help` is instant.

An error, on the command line or while a command runs, is one line on stderr and exit status 2;
`--debug` (or BODYFORMER_DEBUG=1) raises it with its traceback instead.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys

from bodyformer.cli.errors import CommandError

DEBUG_ENV = "BODYFORMER_DEBUG"
TRAINING_EXTRA = {"torch", "transformers", "onnx", "onnxscript", "matplotlib"}

SUBCOMMANDS = {
    "features": "Compute the 59-d speech features, modes and mode times of an audio file",
    "corpus": "Build the demo speech-gesture corpus",
    "train": "Train a BodyFormer model (pre-training and cross-modal phases)",
    "recipe": "List the shipped recipes, or run one to reproduce a default model",
    "evaluate": "Evaluate a model on a corpus's test split and write a report",
    "export": "Export a trained checkpoint to a model version directory (ONNX)",
    "generate": "Generate gesture sequences for an audio file",
    "serve": "Start the REST and gRPC service",
    "bench": "Benchmark features and generation speed",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:
        """One line instead of argparse's usage block: the mistake and where the usage is."""
        self.exit(2, f"{self.prog}: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bodyformer", description="BodyFormer speech-to-gesture tools")
    debug_help = f"on an error, raise it with its traceback (also {DEBUG_ENV}=1)"
    parser.add_argument("--debug", action="store_true", help=debug_help)
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, summary in SUBCOMMANDS.items():
        module = importlib.import_module(f"bodyformer.cli.{name}_command")
        sub = subparsers.add_parser(name, help=summary, description=summary)
        # after the command as well as before it; SUPPRESS keeps the subparser from resetting it
        sub.add_argument("--debug", action="store_true", default=argparse.SUPPRESS, help=debug_help)
        module.add_arguments(sub)
        sub.set_defaults(handler=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except Exception as error:
        if args.debug or os.environ.get(DEBUG_ENV) == "1":
            raise
        print(f"bodyformer {args.command}: {_one_line(error)}", file=sys.stderr)
        return 2


def _one_line(error: Exception) -> str:
    """What went wrong and, where the message alone cannot say it, how to see more."""
    from bodyformer.runtime.manifest import ModelFileError
    from bodyformer.runtime.store import ModelNotInStore

    if isinstance(error, ModuleNotFoundError) and error.name in TRAINING_EXTRA:
        return f"needs '{error.name}', which is in the training extra: .venv/bin/pip install -e '.[train]'"
    # ValueError covers the speech errors (AudioError, WordTimingError) and bad values
    expected = (CommandError, ModelFileError, ModelNotInStore, OSError, ValueError)
    text = " ".join(str(error).split()) or type(error).__name__
    if isinstance(error, expected):
        return text
    return f"{type(error).__name__}: {text} (--debug or {DEBUG_ENV}=1 shows the traceback)"


if __name__ == "__main__":
    sys.exit(main())
