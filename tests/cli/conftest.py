"""Runs `bodyformer` as a user does: the installed command in a subprocess, from a directory
outside the checkout, with no store or default model set in the environment."""
from __future__ import annotations

import os
import subprocess

import pytest

from clikit import BODYFORMER, UNSET


@pytest.fixture
def bodyformer(tmp_path):
    """bodyformer(*args, env={...}) -> CompletedProcess, run in a fresh directory outside the checkout."""
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()

    def run(*args: str, env: dict[str, str] | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
        environment = {k: v for k, v in os.environ.items() if k not in UNSET} | (env or {})
        return subprocess.run([str(BODYFORMER), *args], cwd=cwd, env=environment, capture_output=True, text=True,
                              timeout=timeout)

    run.cwd = cwd
    return run
