"""`--model` and `--store`, the same in every command that takes a model (runtime.store's rules)."""
from __future__ import annotations

import argparse
from pathlib import Path

from bodyformer.runtime.store import DEFAULT_ALIAS, STORE_ENV, resolve_model

STORE_HELP = f"model store (default: ${STORE_ENV}, else the project's model_store/)"


def add_model_arguments(parser: argparse.ArgumentParser, default: str | None = DEFAULT_ALIAS,
                        what: str = "the model") -> None:
    """`--model NAME|NAME@VERSION|default|DIR` and `--store DIR`."""
    parser.add_argument("--model", default=default,
                        help=f"{what}: a name in the store (its highest version), NAME@VERSION, 'default' "
                             "(BODYFORMER_DEFAULT_MODEL, else the first by name) or a version directory "
                             f"(default: {default or 'the default model'})")
    add_store_argument(parser)


def add_store_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--store", type=Path, default=None, help=STORE_HELP)


def model_directory(args: argparse.Namespace, ref: str | Path | None = None) -> Path:
    """The version directory of `ref` (default: args.model, else the default model) in args.store."""
    return resolve_model(ref or args.model or DEFAULT_ALIAS, args.store)
