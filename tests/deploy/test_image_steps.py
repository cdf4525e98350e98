"""The image's steps, outside Docker (no Docker engine runs here): the build stage's wheel, whose
build generates the gRPC stubs, the runtime stage's install into a fresh environment without
extras (hence without torch and grpcio-tools), then `bodyformer serve` from it over the model
store the image bakes in, configured through the environment as the image and the chart configure it.

Keep in step with the Dockerfile. It reuses pip's cache; from a warm cache it takes about a
minute on two cores.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import urllib.request
import venv
import zipfile
from pathlib import Path

import grpc
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc

from deploykit import ROOT, copy_build_sources, free_port, stop, wait_http


def healthcheck_command() -> list[str]:
    """The exec-form command of the Dockerfile's HEALTHCHECK."""
    text = (ROOT / "Dockerfile").read_text().replace("\\\n", " ")
    (line,) = [line for line in text.splitlines() if line.startswith("HEALTHCHECK ")]
    return json.loads(line.split(" CMD ", 1)[1])


def has_model(store: Path) -> bool:
    return any(p.parent.parent.name != "text-encoders" for p in store.glob("*/*/model.json"))


@pytest.mark.slow
def test_runtime_install_serves_without_extras(tmp_path):
    # Build stage: a clean copy of the sources, built into a wheel in pip's isolated build
    # environment, where grpcio-tools ([build-system] requires) generates the gRPC stubs.
    src = copy_build_sources(tmp_path / "src")
    wheels = tmp_path / "wheels"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--disable-pip-version-check",
                            "--no-deps", "--wheel-dir", str(wheels), str(src)],
                           capture_output=True, text=True, timeout=900)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    (wheel,) = wheels.glob("bodyformer-*.whl")
    assert "service/_generated/gesture_pb2_grpc.py" in zipfile.ZipFile(wheel).namelist()
    assert not (src / "service" / "_generated").exists(), "the stubs belong in the wheel, not the sources"
    # The runtime gets the versions this environment tested (and pip's cache holds).
    frozen = subprocess.run([sys.executable, "-m", "pip", "freeze", "--exclude-editable"],
                            capture_output=True, text=True, check=True).stdout
    constraints = tmp_path / "constraints.txt"
    constraints.write_text("\n".join(line for line in frozen.splitlines()
                                     if "==" in line and not line.lower().startswith("bodyformer")))

    # Runtime stage: a fresh environment, the project without extras, not editable.
    env_dir = tmp_path / "runtime"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    install = subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                              "--constraint", str(constraints), str(wheel)],
                             capture_output=True, text=True, timeout=900)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    # The runtime has no torch, and no grpcio-tools (the stubs came in the wheel); the
    # Dockerfile's install step checks the same.
    for module, package in (("torch", "torch"), ("grpc_tools", "grpcio-tools")):
        probe = subprocess.run([str(python), "-c", f"import importlib.util as u; print(u.find_spec({module!r}) is None)"],
                               capture_output=True, text=True, check=True)
        assert probe.stdout.strip() == "True", f"{package} got into the runtime dependencies"
    # Every file of the packages made it into the wheel (static files need package-data).
    site = next((env_dir / "lib").glob("python3*/site-packages"))
    missing = [str(path.relative_to(src)) for package in ("bodyformer", "service")
               for path in sorted((src / package).rglob("*"))
               if path.is_file() and not (site / path.relative_to(src)).exists()]
    assert not missing, f"not installed (add them to [tool.setuptools.package-data] in pyproject.toml): {missing}"
    shutil.rmtree(src)  # the installed service must not lean on the source tree

    # The image's configuration: ENV, and the baked-in store (COPY model_store/ /models/).
    store = ROOT / "model_store"
    port, grpc_port = free_port(), free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("BODYFORMER_")}
    env.update(BODYFORMER_HOST="127.0.0.1", BODYFORMER_PORT=str(port), BODYFORMER_GRPC_HOST="127.0.0.1",
               BODYFORMER_GRPC_PORT=str(grpc_port), BODYFORMER_MODEL_STORE=str(store),
               NUMBA_CACHE_DIR=str(tmp_path / "numba-cache"), PYTHONDONTWRITEBYTECODE="1")
    workdir = tmp_path / "home"
    workdir.mkdir()
    proc = subprocess.Popen([str(env_dir / "bin" / "bodyformer"), "serve"], cwd=workdir, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        base = f"http://127.0.0.1:{port}"
        assert wait_http(f"{base}/v2/health/live", proc, seconds=120) == 200
        with urllib.request.urlopen(f"{base}/v2/health/live", timeout=5) as answer:
            assert json.load(answer)["live"] is True
        # Ready only with a model in the store; the image's HEALTHCHECK asks this path.
        want = 200 if has_model(store) else 503
        assert wait_http(f"{base}/v2/health/ready", proc, seconds=120, want=(want,)) == want
        # The image's HEALTHCHECK command itself, with this environment's python.
        check = healthcheck_command()
        assert check[0] == "python"
        result = subprocess.run([str(python), *check[1:]], env=env, capture_output=True, text=True, timeout=30)
        assert result.returncode == (0 if want == 200 else 1), result.stderr
        with grpc.insecure_channel(f"127.0.0.1:{grpc_port}") as channel:
            status = health_pb2_grpc.HealthStub(channel).Check(health_pb2.HealthCheckRequest(service=""), timeout=10)
        assert status.status == (health_pb2.HealthCheckResponse.SERVING if want == 200
                                 else health_pb2.HealthCheckResponse.NOT_SERVING)
    finally:
        stop(proc)
    # uvicorn re-raises the SIGTERM it caught once it has shut down cleanly, so a clean stop
    # reads as -SIGTERM (or 0 with older uvicorn); anything else is a crash.
    assert proc.returncode in (0, -signal.SIGTERM), proc.stderr.read()[-3000:] if proc.stderr else ""
