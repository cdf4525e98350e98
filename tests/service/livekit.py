"""Helpers for the live-stream tests: examples/live_client.py's requests (examples/ on sys.path),
reading a GenerateLive answer, and the WebSocket's last answer to a few messages."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

sys.path.insert(0, str(Path(__file__).parents[2] / "examples"))
import live_client  # noqa: E402
from live_client import LiveTimes, live_requests, read_responses  # noqa: E402

__all__ = ["live_client", "LiveTimes", "live_requests", "read_responses", "collect", "rotations", "last_answer"]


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


async def last_answer(server, *messages: str | bytes, model: str = "default") -> tuple[dict | None, int]:
    """Send `messages` on the live WebSocket, read until it closes: (the last message back, the close code)."""
    async with connect(f"ws://127.0.0.1:{server.port}/v1/models/{model}/live") as socket:
        for message in messages:
            await socket.send(message)
        answer = None
        try:
            async for text in socket:
                answer = json.loads(text)
        except ConnectionClosed:
            pass
        return answer, socket.close_code
