"""Blender's Python for tests (bpy from PyPI in .venv-blender: `make venv-blender`), and the test
avatars tests/runtime/blender_rigs.py builds with it. On sys.path through tests/conftest.py."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

from toolcheck import tool_unavailable

ROOT = Path(__file__).resolve().parents[1]
BLENDER_PYTHON = Path(os.environ.get("BODYFORMER_BLENDER_PYTHON", ROOT / ".venv-blender" / "bin" / "python"))


def build_rigs(out: Path) -> Path:
    """mixamo.glb, unreal.glb, rigify.glb and shape.glb in `out`, each an armature with a skinned mesh."""
    if not BLENDER_PYTHON.exists():
        tool_unavailable(f"no Blender Python at {BLENDER_PYTHON}: make venv-blender")
    done = subprocess.run([str(BLENDER_PYTHON), str(ROOT / "tests" / "runtime" / "blender_rigs.py"), str(out)],
                          capture_output=True, text=True, timeout=300)
    assert "BLENDER_RIGS_DONE" in done.stdout, done.stdout[-2000:] + done.stderr[-2000:]
    return out
