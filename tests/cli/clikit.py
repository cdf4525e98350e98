"""Helpers for the CLI tests: `bodyformer` run as a user runs it (conftest.py's fixture) and the
one-line error check."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
BODYFORMER = Path(sys.executable).parent / "bodyformer"
UNSET = ("BODYFORMER_MODEL_STORE", "BODYFORMER_DEFAULT_MODEL", "BODYFORMER_DEBUG")


def one_line_error(result: subprocess.CompletedProcess) -> str:
    """The error of a failed command, checked to be one line, exit 2 and no traceback."""
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]
