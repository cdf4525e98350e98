"""Helpers for the deployment tests (a module of its own, like tests/service/servicekit.py:
several test folders have a conftest.py, so `from conftest import` would be ambiguous): the
tools (helm, hadolint, kubernetes-validate), the chart render, a clean copy of the build's sources,
a free port, a server process.

The tools come from deploy/install-tools.sh. Missing, a test skips on a developer's machine
and fails under CI (CI=true), so CI cannot go green without having run them.
"""
from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from toolcheck import tool_unavailable

ROOT = Path(__file__).resolve().parents[2]
CHART = ROOT / "deploy" / "helm" / "bodyformer"
MANIFESTS = ROOT / "deploy" / "manifests" / "bodyformer.yaml"
VENV_BIN = Path(sys.executable).parent
# The Kubernetes version the manifests are validated against (kubernetes-validate ships its schemas).
KUBERNETES_VERSION = "1.33.0"


def tool(name: str) -> str:
    """The path of a tool from .venv/bin (where install-tools.sh puts them) or PATH."""
    path = VENV_BIN / name
    if path.exists():
        return str(path)
    found = shutil.which(name)
    if found:
        return found
    tool_unavailable(f"{name} is not installed: bash deploy/install-tools.sh")


# What a build of the package reads (the Dockerfile's build stage copies the same): setup.py and
# proto/ make the gRPC stubs.
BUILD_SOURCES = ["pyproject.toml", "setup.py", "README.md", "proto", "bodyformer", "service"]


def copy_build_sources(dest: Path) -> Path:
    """A clean copy of BUILD_SOURCES in `dest`: no caches, and no stubs from an earlier install."""
    dest.mkdir(parents=True)
    for name in BUILD_SOURCES:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "_generated"))
        else:
            shutil.copy2(source, dest / name)
    return dest


def helm_template(*args: str) -> str:
    """`helm template` of the chart, as deploy/render.sh runs it (release name bodyformer)."""
    result = subprocess.run([tool("helm"), "template", "bodyformer", str(CHART),
                             "--kube-version", KUBERNETES_VERSION, *args],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout


def documents(text: str) -> list[dict]:
    return [doc for doc in yaml.safe_load_all(text) if doc]


def by_kind(docs: list[dict], kind: str) -> list[dict]:
    return [doc for doc in docs if doc["kind"] == kind]


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def export_model(store: Path) -> None:
    """A tiny random model version in `store`, so that the server gets ready (needs torch)."""
    from modelkit import export_random_model

    export_random_model(store / "tiny" / "1", name="tiny")  # TINY config: quick to export and load


def wait_http(url: str, proc: subprocess.Popen, seconds: float = 120, want=(200,)) -> int:
    """Polls `url` until it answers a status in `want`; returns the last status seen."""
    import urllib.error
    import urllib.request
    deadline, status = time.monotonic() + seconds, None
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            _, err = proc.communicate()
            pytest.fail(f"the server exited ({proc.returncode}):\n{err[-4000:]}")
        try:
            with urllib.request.urlopen(url, timeout=5) as answer:
                status = answer.status
        except urllib.error.HTTPError as error:
            status = error.code
        except OSError:
            status = None
        if status in want:
            return status
        time.sleep(0.2)
    return status


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
