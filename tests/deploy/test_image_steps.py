"""The image's steps, outside Docker (no Docker engine runs here): the build stage's stub
generation and wheel, the runtime stage's install into a fresh environment without extras
(hence without torch), then `bodyformer serve` from it over the model store the image bakes in,
configured through the environment as the image and the chart configure it.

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
from pathlib import Path

import grpc
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc

from deploykit import ROOT, free_port, stop, wait_http

# service/protos.py's build stamps: they only mean something beside proto/, never installed.
STAMPS = {"gesture.proto.sha256", ".lock"}
# What the Dockerfile's build stage copies (COPY lines), proto/ included for the stubs.
COPIED = ["pyproject.toml", "README.md", "proto", "bodyformer", "service"]


def healthcheck_command() -> list[str]:
    """The exec-form command of the Dockerfile's HEALTHCHECK."""
    text = (ROOT / "Dockerfile").read_text().replace("\\\n", " ")
    (line,) = [line for line in text.splitlines() if line.startswith("HEALTHCHECK ")]
    return json.loads(line.split(" CMD ", 1)[1])


def has_model(store: Path) -> bool:
    return any(p.parent.parent.name != "text-encoders" for p in store.glob("*/*/model.json"))


@pytest.mark.slow
def test_runtime_install_serves_without_extras(tmp_path):
    # Build stage: a clean copy of the sources, the gRPC stubs generated into it.
    src = tmp_path / "src"
    src.mkdir()
    for name in COPIED:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "_generated"))
        else:
            shutil.copy2(source, src / name)
    subprocess.run([sys.executable, "-c", "from service import protos; protos.generate()"], cwd=src, check=True)
    assert (src / "service" / "_generated" / "gesture_pb2.py").exists()
    # The Dockerfile pins grpcio and protobuf to the generator's versions with `pip freeze`;
    # the generator here is this environment's grpcio-tools, so its versions are the constraints.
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
                              "--constraint", str(constraints), str(src)],
                             capture_output=True, text=True, timeout=900)
    assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
    # The runtime has no torch (the Dockerfile's install step checks the same).
    probe = subprocess.run([str(python), "-c", "import importlib.util as u; print(u.find_spec('torch') is None)"],
                           capture_output=True, text=True, check=True)
    assert probe.stdout.strip() == "True", "torch got into the runtime dependencies"
    # Every file of the packages made it into the wheel (static files need package-data).
    site = next((env_dir / "lib").glob("python3*/site-packages"))
    missing = [str(path.relative_to(src)) for package in ("bodyformer", "service")
               for path in sorted((src / package).rglob("*"))
               if path.is_file() and path.name not in STAMPS and not (site / path.relative_to(src)).exists()]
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
