"""The live WebSocket with a real client (the websockets package): espeak-ng speech sent as PCM at
real-time pace, frames back as JSON; the same stream as GenerateLive; mistakes as the error table says."""
from __future__ import annotations

import asyncio
import io
import json
import time

import numpy as np
import pytest
import soundfile as sf
from websockets.asyncio.client import connect

from service.errors import STATUS, InvalidInput, TooManyStreams
from livekit import LiveTimes, collect, last_answer, live_requests, rotations

FPS = 20


def _url(server, model: str = "default") -> str:
    return f"ws://127.0.0.1:{server.port}/v1/models/{model}/live"


async def _stream(server, speech, real_time: bool, **start) -> tuple[list[dict], dict[int, float]]:
    """Send the speech fixture as 16-bit PCM in 100 ms chunks, words as they end; the messages back,
    and when each frame came (monotonic clock)."""
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    messages, arrived = [], {}
    async with connect(_url(server)) as socket:
        await socket.send(json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": rate, **start}))

        async def send() -> None:
            began, pending, step = time.monotonic(), list(speech.words), rate // 10
            for first in range(0, len(audio), step):
                if real_time:
                    await asyncio.sleep(max(0.0, began + (first + step) / rate - time.monotonic()))
                await socket.send(audio[first:first + step].astype("<i2").tobytes())
                while pending and pending[0]["end"] <= (first + step) / rate:
                    await socket.send(json.dumps({"type": "word", **pending.pop(0)}))
            await socket.send(json.dumps({"type": "end"}))
            return began

        sender = asyncio.create_task(send())
        async for text in socket:
            message = json.loads(text)
            messages.append(message)
            if message["type"] == "frames":
                for i in range(len(message["samples"][0])):
                    arrived[message["start_frame"] + i] = time.monotonic()
        began = await sender
    return messages, {f: t - (began + (f + 1) / FPS) for f, t in arrived.items()}


def test_real_time_speech_streams_frames_back(server, speech):
    messages, latencies = asyncio.run(_stream(server, speech, True, seed=5, lookahead_seconds=0.5))
    header, end = messages[0], messages[-1]
    frames = int(np.ceil(speech.seconds * FPS))
    assert header["type"] == "header" and header["seeds"] == [5] and len(header["joints"]) == len(header["parents"])
    assert end == {"type": "end", "frames": frames, "compute_seconds": end["compute_seconds"], "has_words": True,
                   "words": speech.words, "words_format": "live-words", "warnings": [],
                   "audio_seconds": pytest.approx(speech.seconds), "frames_skipped": 0,
                   "continuations": end["continuations"]}
    assert len(end["continuations"]) == 1 and end["continuations"][0]  # the sample's token (issue 41)
    assert sorted(latencies) == list(range(frames))
    # Frames come while the speech is still arriving: the typical frame within lookahead + one 100 ms
    # chunk (with room for a shared machine). The median, not the p95: one stall of the machine (seen
    # once in CI, 1.33 s) is not the stream's fault; the p95 on time is the load test's and the bench's.
    assert np.median(list(latencies.values())) <= 0.5 + 0.1 + 0.3


def test_the_websocket_and_grpc_give_the_same_frames(server, speech):
    messages, _ = asyncio.run(_stream(server, speech, False, seed=8, num_samples=2, lookahead_seconds=0.25))
    chunks = [m for m in messages if m["type"] == "frames"]
    websocket = np.concatenate([np.array(m["samples"], np.float32) for m in chunks], axis=1)  # [N,T,J,4]
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    _, samples, _ = collect(server.stub(), live_requests(audio, rate, speech.words, LiveTimes(rate), real_time=False,
                                                          seed=8, num_samples=2, lookahead_seconds=0.25))
    for sample in (0, 1):
        np.testing.assert_allclose(websocket[sample], rotations(samples[sample]), atol=1e-6)  # JSON's 6 decimals


@pytest.mark.parametrize("messages, field", [
    ((b"\0\0",), "type"),
    (('{"type": "word"}',), "type"),
    (('{"type": "start", "encoding": "container", "sample_rate": 16000}',), "encoding"),
    (('{"type": "start", "sample_rate": "fast"}',), "sample_rate"),
    (('{"type": "start", "sample_rate": 16000, "lookahead_seconds": 60}',), "lookahead_seconds"),
    (('{"type": "start", "sample_rate": 16000}', '{"type": "word", "word": "hi", "start": 0.5}'), "word"),
    (('{"type": "start", "sample_rate": 16000}', 'not json'), "message"),
])
def test_mistakes_get_the_error_table_s_answer(server, messages, field):
    answer, code = asyncio.run(last_answer(server, *messages))
    status = int(STATUS[InvalidInput][0])
    assert answer == {"type": "error", "error": "invalid_input", "detail": answer["detail"], "field": field,
                      "status": status}
    assert code == 4000 + status


def test_too_many_live_streams(model_store, make_server):
    server = make_server(model_store, max_live_streams=1)

    async def two() -> tuple[dict, int]:
        async with connect(_url(server)) as held:
            await held.send(json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": 16000}))
            assert json.loads(await held.recv())["type"] == "header"
            return await last_answer(server, json.dumps({"type": "start", "sample_rate": 16000}))

    answer, code = asyncio.run(two())
    assert answer["error"] == "too_many_streams" and code == 4000 + int(STATUS[TooManyStreams][0])
