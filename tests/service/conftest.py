"""Shared fixtures: a real model store (export_random_model), real speech, real servers.

Each server is the real app (uvicorn + grpc.aio in its lifespan) on free loopback ports, run on
a thread of the test process; tests talk to it over HTTP and gRPC like any client. The helpers
they use are in servicekit.py.
"""
from __future__ import annotations

import json
import shutil
from contextlib import contextmanager
from pathlib import Path

import pytest
import soundfile as sf

from servicekit import SPEECH, Gate, LiveServer, Speech, export_model, settings_for

@pytest.fixture(scope="session")
def speech() -> Speech:
    """espeak-ng speech with exact word timings (tests/fixtures/speech/, see make_fixtures.py)."""
    path = SPEECH / "speech_16k.wav"
    info = sf.info(str(path))
    tsv = (SPEECH / "words.tsv").read_text().split("\n")
    words = [{"word": w, "start": float(s), "end": float(e)}
             for s, e, w in (line.split("\t") for line in tsv if line.strip())]
    return Speech(path.read_bytes(), json.dumps(words), info.frames / info.samplerate, info.samplerate)


@pytest.fixture(scope="session")
def model_store(tmp_path_factory) -> Path:
    store = tmp_path_factory.mktemp("model_store")
    export_model(store)
    return store


@pytest.fixture()
def store_copy(model_store: Path, tmp_path: Path) -> Path:
    """A private copy of the store, for tests that add, remove or break versions."""
    return Path(shutil.copytree(model_store, tmp_path / "model_store", symlinks=True))


@pytest.fixture(scope="session")
def server(model_store: Path):
    """The shared server: default settings over the shared store, ready."""
    live = LiveServer(settings_for(model_store))
    live.wait_ready()
    yield live
    live.stop()


@pytest.fixture()
def make_server():
    """A factory for servers with their own store or settings; stopped after the test."""
    started: list[LiveServer] = []

    def make(store: Path, wait: str | None = "ready", **overrides) -> LiveServer:
        live = LiveServer(settings_for(store, **overrides))
        started.append(live)
        if wait == "ready":
            live.wait_ready()
        elif wait == "loaded":
            live.wait_loaded()
        return live

    yield make
    for live in started:
        live.stop()


@pytest.fixture()
def gate():
    @contextmanager
    def hold(live: LiveServer):
        held = Gate()
        models = [v.model for e in live.dataplane.registry.entries() for v in e.versions.values() if v.model]
        for model in models:
            def gated(*args, _features=model.features, **kwargs):
                held.entered.set()
                held._open.wait(30)
                return _features(*args, **kwargs)
            model.features = gated  # an instance attribute shadows the method
        try:
            yield held
        finally:
            held.release()
            for model in models:
                del model.features
    return hold
