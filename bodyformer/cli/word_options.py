"""`--words` and `--words-format`, read as the service reads them (any format, repaired to fit the
audio), for `generate` and `features`; each repair is a line on stderr."""
from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable
from pathlib import Path

from bodyformer.speech.word_formats import WORD_FORMATS


def add_word_arguments(parser: argparse.ArgumentParser, words: argparse._ActionsContainer | None = None) -> None:
    """`--words FILE` (in `words`, a mutually exclusive group, where given) and `--words-format NAME`."""
    (words or parser).add_argument("--words", type=Path, help="word timings in any format the service reads (README)")
    parser.add_argument("--words-format", choices=WORD_FORMATS, help="the format of --words; default: detected")


def print_repairs(warnings: Iterable[str]) -> None:
    """What was repaired in the word timings, one line each on stderr (the service's warnings)."""
    for warning in warnings:
        print(f"word timings: {warning}", file=sys.stderr)
