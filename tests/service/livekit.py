"""Helpers for the live-stream tests: examples/live_client.py's requests (examples/ on sys.path) and
reading a GenerateLive answer."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parents[2] / "examples"))
import live_client  # noqa: E402
from live_client import LiveTimes, live_requests, read_responses  # noqa: E402

__all__ = ["live_client", "LiveTimes", "live_requests", "read_responses", "collect", "rotations"]


def collect(stub, requests, timeout=60):
    """Every response of a GenerateLive call: (header, {sample: frames}, status)."""
    header, samples, status = None, {}, None
    for message in stub.GenerateLive(requests, timeout=timeout):
        kind = message.WhichOneof("event")
        if kind == "header":
            header = message.header
        elif kind == "chunk":
            samples.setdefault(message.chunk.sample, []).extend(message.chunk.frames)
        else:
            status = message.status
    return header, samples, status


def rotations(frames) -> np.ndarray:
    """Frame messages -> quaternions [t, J, 4]."""
    return np.array([[(q.w, q.x, q.y, q.z) for q in f.rotations] for f in frames], np.float32)
