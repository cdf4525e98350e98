"""Structured logs: one JSON line per request, and JSON for everything else the service logs.

A request's line carries its id, transport, model, version, audio seconds, samples, latency and
outcome. Audio and words never reach a log: `RequestContext` has no field that could hold them.
"""
from __future__ import annotations

import json
import logging
import re
import time
import uuid
from dataclasses import asdict, dataclass, field

REQUEST_LOGGER = "bodyformer.requests"
_CLIENT_ID = re.compile(r"[A-Za-z0-9._:-]{1,128}")  # an id a client may choose; else we make one


def request_id(client_value: str | None) -> str:
    """The client's X-Request-ID / x-request-id when it is a sane token; a fresh one otherwise."""
    if client_value and _CLIENT_ID.fullmatch(client_value):
        return client_value
    return uuid.uuid4().hex


@dataclass
class RequestContext:
    """What one request's log line says; the edges create it, the data plane fills it in."""

    request_id: str
    transport: str  # "rest" or "grpc"
    method: str  # "POST /v1/models/{model}/generate" or "/bodyformer.v1.GestureService/Generate"
    started: float = field(default_factory=time.perf_counter)
    model: str | None = None
    version: int | None = None
    audio_seconds: float | None = None
    samples: int | None = None
    frames: int | None = None
    queue_seconds: float | None = None
    compute_seconds: float | None = None

    def emit(self, outcome: str, status: int | str, error: str | None = None) -> None:
        record = {k: v for k, v in asdict(self).items() if v is not None and k != "started"}
        record.update(outcome=outcome, status=status, latency_seconds=round(time.perf_counter() - self.started, 4))
        if error is not None:
            record["error"] = error
        logging.getLogger(REQUEST_LOGGER).info("request", extra={"fields": record})


class JsonFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        line = {"time": self.formatTime(record, "%Y-%m-%dT%H:%M:%S"), "level": record.levelname,
                "logger": record.name, "message": record.getMessage()}
        line.update(getattr(record, "fields", {}))
        if record.exc_info:
            line["exception"] = self.formatException(record.exc_info)
        return json.dumps(line, default=str)


def configure(level: str) -> None:
    """JSON lines on stderr for the service's loggers and uvicorn's (its access log is replaced
    by the request lines, which say more)."""
    handler = logging.StreamHandler()
    handler.setFormatter(JsonFormatter())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level.upper())
    for name in ("uvicorn", "uvicorn.error"):
        logging.getLogger(name).handlers[:] = []
        logging.getLogger(name).propagate = True
    logging.getLogger("uvicorn.access").disabled = True
