"""Limits, checked before work starts: body size, audio length, concurrency, deadlines."""
from __future__ import annotations

import io
import time
from concurrent.futures import ThreadPoolExecutor

import grpc
import numpy as np
import pytest
import soundfile as sf

from service.errors import STATUS, TooManyRequests
from servicekit import grpc_request, multipart


def test_body_too_large(model_store, make_server, speech):
    live = make_server(model_store, max_request_bytes=len(speech.wav) // 2)
    response = live.rest.post("/v1/models/default/generate", **multipart(speech))
    assert response.status_code == 413 and response.json()["error"] == "payload_too_large"

    def chunks():  # no Content-Length: the limit is enforced as the body streams in
        yield b'{"audio_base64": "'
        for _ in range(200):
            yield b"A" * 4096
        yield b'"}'
    streamed = live.rest.post("/v1/models/default/generate", content=chunks(), headers={"content-type": "application/json"})
    assert streamed.status_code == 413
    from service.grpc_server import pb
    with pytest.raises(grpc.RpcError) as caught:  # over the message limit: grpc refuses it itself
        live.stub().Generate(pb.GenerateRequest(audio=b"\0" * (len(speech.wav) * 4)))
    assert caught.value.code() == grpc.StatusCode.RESOURCE_EXHAUSTED


def test_audio_too_long(model_store, make_server, speech):
    live = make_server(model_store, max_audio_seconds=2.0)
    response = live.rest.post("/v1/models/default/generate", **multipart(speech, words=False))
    assert response.status_code == 400 and response.json()["field"] == "audio"
    assert "limit is 2 s" in response.json()["detail"]
    with pytest.raises(grpc.RpcError) as caught:
        live.stub().Generate(grpc_request(speech, words=False))
    assert caught.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    samples, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    from service.grpc_server import pb
    raw = pb.GenerateRequest(audio=samples.tobytes(), encoding=pb.AUDIO_ENCODING_PCM_S16LE, sample_rate=rate)
    with pytest.raises(grpc.RpcError) as caught:
        live.stub().Generate(raw)
    assert "limit is 2 s" in caught.value.details()


def test_too_many_concurrent_generations(model_store, make_server, speech, gate):
    live = make_server(model_store, max_concurrent_generations=1, retry_after_seconds=3)
    with gate(live) as hold, ThreadPoolExecutor(1) as pool:
        pending = pool.submit(live.rest.post, "/v1/models/default/generate", **multipart(speech))
        hold.wait_entered()
        refused = live.rest.post("/v1/models/default/generate", **multipart(speech))
        assert refused.status_code == 429 and refused.headers["retry-after"] == "3"
        with pytest.raises(grpc.RpcError) as caught:
            live.stub().Generate(grpc_request(speech))
        assert caught.value.code() == STATUS[TooManyRequests][1]
        hold.release()
        assert pending.result().status_code == 200
    assert live.rest.post("/v1/models/default/generate", **multipart(speech)).status_code == 200
    assert 'bodyformer_request_failures_total{error="too_many_requests"' in live.rest.get("/metrics").text


def test_deadlines(model_store, make_server, speech, gate):
    live = make_server(model_store, request_timeout_seconds=0.5)
    with gate(live):
        started = time.monotonic()
        response = live.rest.post("/v1/models/default/generate", **multipart(speech))
        assert response.status_code == 504 and response.json()["error"] == "deadline_exceeded"
        assert time.monotonic() - started < 5
    with gate(live):
        with pytest.raises(grpc.RpcError) as caught:
            list(live.stub().GenerateStream(grpc_request(speech), timeout=0.3))
        assert caught.value.code() == grpc.StatusCode.DEADLINE_EXCEEDED
    # the slots held by the abandoned work are given back once it ends
    deadline = time.monotonic() + 30
    while live.rest.post("/v1/models/default/generate", **multipart(speech)).status_code != 200:
        assert time.monotonic() < deadline
        time.sleep(0.1)


def test_grpc_cancel_stops_the_stream(model_store, make_server, speech):
    live = make_server(model_store)
    long_audio = np.tile(sf.read(io.BytesIO(speech.wav), dtype="int16")[0], 10)
    from service.grpc_server import pb
    request = pb.GenerateRequest(audio=long_audio.tobytes(), encoding=pb.AUDIO_ENCODING_PCM_S16LE,
                                 sample_rate=speech.rate, num_samples=2, chunk_frames=1)
    call = live.stub().GenerateStream(request)
    assert next(call).WhichOneof("event") == "header"
    call.cancel()
    deadline = time.monotonic() + 30
    while 'bodyformer_generations_in_flight 0.0' not in live.rest.get("/metrics").text:
        assert time.monotonic() < deadline, "the cancelled stream still holds its slot"
        time.sleep(0.05)
