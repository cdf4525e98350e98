"""What a test does when a tool it needs (a browser, Blender, the glTF validator, helm) is missing."""
from __future__ import annotations

import os

import pytest


def tool_unavailable(reason: str):
    """In CI (CI set) a missing tool is a failure, since `make test` installs every one; on a
    developer's machine the test skips, saying what to install."""
    if os.environ.get("CI"):
        pytest.fail(reason)
    pytest.skip(reason)
