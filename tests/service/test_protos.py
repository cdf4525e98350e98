"""The gRPC stubs are build output, read at import and never written then: importing every service
module writes no file, and stubs that are missing or older than the proto fail the import with
what to run. Each case imports a copy of the sources in a fresh interpreter."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
IMPORT_ALL = ("import importlib, pkgutil, service; "
              "[importlib.import_module(m.name) for m in pkgutil.walk_packages(service.__path__, 'service.')]")


def files(tree: Path) -> dict[str, int]:
    return {str(p.relative_to(tree)): p.stat().st_mtime_ns for p in sorted(tree.rglob("*"))}


def sources(tmp_path: Path, stubs: bool = True) -> Path:
    """A copy of the packages and the proto, with this checkout's stubs or none."""
    copy = tmp_path / "src"
    for name in ("bodyformer", "service", "proto"):
        shutil.copytree(ROOT / name, copy / name,
                        ignore=shutil.ignore_patterns("__pycache__", *(() if stubs else ("_generated",))))
    return copy


# -c puts the working directory, the copy, first on sys.path; the editable install's finder goes,
# since it would fall back to this checkout for whatever the copy lacks.
_COPY_ONLY = ("import sys; sys.meta_path[:] = [f for f in sys.meta_path "
              "if not getattr(f, '__module__', '').startswith('__editable__')]; ")


def run_python(code: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run([sys.executable, "-c", _COPY_ONLY + code], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("stubs", [True, False], ids=["with stubs", "without stubs"])
def test_importing_the_service_writes_no_files(tmp_path, stubs):
    copy = sources(tmp_path, stubs)
    before = files(copy)
    result = run_python(IMPORT_ALL, copy)
    assert (result.returncode == 0) == stubs, result.stderr[-3000:]
    assert files(copy) == before


def test_missing_stubs_say_how_to_make_them(tmp_path):
    result = run_python("import service.grpc_server", sources(tmp_path, stubs=False))
    assert "ImportError: the gRPC stubs" in result.stderr and "are missing" in result.stderr
    assert "pip install -e ." in result.stderr


def test_stubs_older_than_the_proto_are_refused(tmp_path):
    copy = sources(tmp_path)
    proto = copy / "proto" / "bodyformer" / "v1" / "gesture.proto"
    proto.write_text(proto.read_text() + "\n// changed after the stubs were generated\n")
    result = run_python("import service.protos", copy)
    assert "are older than" in result.stderr and "pip install -e ." in result.stderr
