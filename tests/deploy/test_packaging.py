"""Packaging: grpcio-tools builds the gRPC stubs and is no runtime dependency, and an editable
install (what `make venv` runs) generates the stubs into the source tree it imports from.
test_image.py checks the wheel's stubs and files, and the runtime without extras, in the image."""
from __future__ import annotations

import hashlib
import subprocess
import tomllib
import venv

import pytest
from packaging.requirements import Requirement

from deploykit import ROOT, copy_build_sources

PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


def names(requirements: list[str]) -> set[str]:
    return {Requirement(line).name.lower() for line in requirements}


def test_grpcio_tools_builds_and_never_runs():
    assert "grpcio-tools" in names(PYPROJECT["build-system"]["requires"])
    assert "grpcio-tools" not in names(PYPROJECT["project"]["dependencies"])
    assert "grpcio-tools" not in names(PYPROJECT["project"]["optional-dependencies"]["train"])


def test_the_runtime_needs_what_the_stubs_were_generated_for():
    """Generated code refuses an older grpcio or protobuf than its generator's, so the runtime's
    minimum grpcio is the pinned generator's version."""
    (tools,) = [Requirement(r) for r in PYPROJECT["build-system"]["requires"] if r.startswith("grpcio-tools")]
    (pinned,) = [spec.version for spec in tools.specifier if spec.operator == "=="]
    (grpcio,) = [Requirement(r) for r in PYPROJECT["project"]["dependencies"] if Requirement(r).name == "grpcio"]
    assert str(grpcio.specifier) == f">={pinned}"


@pytest.mark.slow
def test_editable_install_generates_the_stubs(tmp_path):
    src = copy_build_sources(tmp_path / "src")
    env_dir = tmp_path / "env"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    # --no-deps: the build alone is under test; its own requirements come into pip's build environment
    install = subprocess.run([str(env_dir / "bin" / "python"), "-m", "pip", "install", "--quiet",
                              "--disable-pip-version-check", "--no-deps", "-e", str(src)],
                             capture_output=True, text=True, timeout=600)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    generated = src / "service" / "_generated"
    assert {"__init__.py", "gesture_pb2.py", "gesture_pb2_grpc.py"} <= {p.name for p in generated.iterdir()}
    proto = src / "proto" / "bodyformer" / "v1" / "gesture.proto"
    assert (generated / "gesture.proto.sha256").read_text().strip() == hashlib.sha256(proto.read_bytes()).hexdigest()
    assert "from . import gesture_pb2" in (generated / "gesture_pb2_grpc.py").read_text()
