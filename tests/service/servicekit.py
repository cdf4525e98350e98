"""Helpers for the service tests: the speech fixture's type, model export, a live server,
request builders and a gate that holds requests in flight. Fixtures are in conftest.py."""
from __future__ import annotations

import json
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import grpc
import httpx
import uvicorn

from service.app import create_app
from service.settings import Settings

SPEECH = Path(__file__).parents[1] / "fixtures" / "speech"
MODEL = "demo"


@dataclass(frozen=True)
class Speech:
    wav: bytes
    words_json: str  # Whisper-style [{"word", "start", "end"}]
    seconds: float
    rate: int

    @property
    def words(self) -> list[dict]:
        return json.loads(self.words_json)


TEXT_ENCODERS = Path(__file__).parents[2] / "model_store" / "text-encoders"  # committed, shared


def export_model(store: Path, name: str = MODEL, version: int = 1) -> Path:
    """A real (tiny, random-weights) model version in `store`, with the shared text encoders."""
    from modelkit import export_random_model

    store.mkdir(parents=True, exist_ok=True)
    if not (store / "text-encoders").exists():
        (store / "text-encoders").symlink_to(TEXT_ENCODERS, target_is_directory=True)
    directory = store / name / str(version)
    export_random_model(directory, name=name)
    return directory


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class LiveServer:
    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.app = create_app(settings)
        self._socket = socket.socket()
        self._socket.bind(("127.0.0.1", 0))
        self.port = self._socket.getsockname()[1]
        self._server = uvicorn.Server(uvicorn.Config(self.app, log_config=None, lifespan="on"))
        self._thread = threading.Thread(target=self._server.run, kwargs={"sockets": [self._socket]}, daemon=True)
        self._thread.start()
        deadline = time.monotonic() + 30
        while not self._server.started:
            assert self._thread.is_alive() and time.monotonic() < deadline, "server did not start"
            time.sleep(0.02)
        self.rest = httpx.Client(base_url=f"http://127.0.0.1:{self.port}", timeout=60)
        self.channel = grpc.insecure_channel(f"127.0.0.1:{self.app.state.grpc_port}")

    @property
    def dataplane(self):
        return self.app.state.dataplane

    def stub(self):
        from service.grpc_server import pb_grpc
        return pb_grpc.GestureServiceStub(self.channel)

    def wait_loaded(self, timeout: float = 60) -> None:
        """Until no version is LOADING (the store's initial load is in the background)."""
        deadline = time.monotonic() + timeout
        while True:
            models = self.rest.get("/v1/models").json()["models"]
            states = [v["state"] for m in models for v in m["versions"]]
            if models and "LOADING" not in states and "UNLOADED" not in states or time.monotonic() > deadline:
                return
            time.sleep(0.05)

    def wait_ready(self, timeout: float = 60) -> None:
        deadline = time.monotonic() + timeout
        while self.rest.get("/v2/health/ready").status_code != 200:
            assert time.monotonic() < deadline, self.rest.get("/v2/health/ready").text
            time.sleep(0.05)

    def stop(self) -> None:
        self.channel.close()
        self.rest.close()
        self._server.should_exit = True
        self._thread.join(30)


def settings_for(store: Path, **overrides) -> Settings:
    values = dict(model_store=store, host="127.0.0.1", port=0, grpc_host="127.0.0.1", grpc_port=0, inference_threads=2)
    return Settings(**{**values, **overrides})


def multipart(speech: Speech, words: bool = True, **fields) -> dict:
    """httpx keyword arguments for a multipart generate request."""
    files = {"audio": ("speech.wav", speech.wav, "audio/wav")}
    if words:
        files["words"] = ("words.json", speech.words_json.encode(), "application/json")
    return {"files": files, "data": {k: str(v) for k, v in fields.items()}}


def grpc_request(speech: Speech, words: bool = True, **fields):
    from service.grpc_server import pb
    word_messages = [pb.Word(**w) for w in speech.words] if words else []
    return pb.GenerateRequest(model=fields.pop("model", "default"), audio=speech.wav, words=word_messages, **fields)


class Gate:
    """Holds every generation at its features step until released: a request stays in flight
    for as long as a test needs (the model, server and transports are all real)."""

    def __init__(self) -> None:
        self.entered = threading.Event()
        self._open = threading.Event()

    def wait_entered(self, timeout: float = 30) -> None:
        assert self.entered.wait(timeout), "no request reached the model"

    def release(self) -> None:
        self._open.set()
