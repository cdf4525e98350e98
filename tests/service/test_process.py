"""`bodyformer serve` as a process: it serves with torch unimportable, logs one JSON line per
request without audio or words, and on SIGTERM goes unready, finishes its streams and exits 0."""
from __future__ import annotations

import io
import json
import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time

import grpc
import httpx
import numpy as np
import pytest
import soundfile as sf
from grpc_health.v1 import health_pb2, health_pb2_grpc

from servicekit import free_port, multipart

# torch made unimportable before anything else runs, as if it were not installed
NO_TORCH = Path(__file__).resolve().parents[1] / "fixtures" / "notorch"  # its sitecustomize.py blocks torch
SERVE = """
import sys
from bodyformer.cli import main
code = main(sys.argv[1:])
assert not [m for m in sys.modules if m == "torch" or m.startswith("torch.")]
sys.exit(code)
"""


@pytest.fixture()
def process(model_store):
    port, grpc_port = free_port(), free_port()
    env = {**os.environ, "BODYFORMER_SHUTDOWN_GRACE_SECONDS": "20", "BODYFORMER_MAX_NUM_SAMPLES": "4",
           "PYTHONPATH": str(NO_TORCH)}
    proc = subprocess.Popen(
        [sys.executable, "-c", SERVE, "serve", "--host", "127.0.0.1", "--port", str(port), "--grpc-host", "127.0.0.1",
         "--grpc-port", str(grpc_port), "--model-store", str(model_store)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    rest = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=60)
    deadline = time.monotonic() + 180  # a cold start imports onnxruntime, scipy, librosa: slow on a busy box
    while True:
        assert proc.poll() is None, proc.communicate()[1]
        try:
            if rest.get("/v2/health/ready").status_code == 200:
                break
        except httpx.TransportError:
            pass
        assert time.monotonic() < deadline, "the server never became ready"
        time.sleep(0.1)
    channel = grpc.insecure_channel(f"127.0.0.1:{grpc_port}")
    yield proc, rest, channel
    channel.close()
    rest.close()
    if proc.poll() is None:
        proc.kill()
        proc.wait()


def test_serves_without_torch_and_drains_on_sigterm(process, speech):
    from service.grpc_server import pb, pb_grpc
    proc, rest, channel = process
    answer = rest.post("/v1/models/default/generate", headers={"X-Request-ID": "torchless-1"},
                       **multipart(speech, seed=4))
    assert answer.status_code == 200, answer.text

    # A long stream in flight and a health watch open when SIGTERM arrives.
    samples = np.tile(sf.read(io.BytesIO(speech.wav), dtype="int16")[0], 8)
    request = pb.GenerateRequest(audio=samples.tobytes(), encoding=pb.AUDIO_ENCODING_PCM_S16LE,
                                 sample_rate=speech.rate, num_samples=4, chunk_frames=1, seed=1)
    stream = pb_grpc.GestureServiceStub(channel).GenerateStream(request)
    header = next(stream).header
    statuses: list[int] = []
    watch = health_pb2_grpc.HealthStub(channel).Watch(health_pb2.HealthCheckRequest(service=""))

    def follow() -> None:
        try:
            for update in watch:
                statuses.append(update.status)
                if update.status == health_pb2.HealthCheckResponse.NOT_SERVING:
                    watch.cancel()  # an open watch would hold the shutdown for its grace period
        except grpc.RpcError as error:
            assert error.code() == grpc.StatusCode.CANCELLED

    follower = threading.Thread(target=follow)
    follower.start()
    while not statuses:
        time.sleep(0.01)
    proc.send_signal(signal.SIGTERM)
    rest_of_stream = list(stream)
    follower.join(20)
    assert statuses[0] == health_pb2.HealthCheckResponse.SERVING
    assert statuses[-1] == health_pb2.HealthCheckResponse.NOT_SERVING
    status = rest_of_stream[-1].status
    assert (status.code, status.frames) == (0, header.total_frames)
    chunks = [e.chunk for e in rest_of_stream[:-1]]
    assert sum(len(c.frames) for c in chunks) == 4 * header.total_frames

    _, stderr = proc.communicate(timeout=30)
    # uvicorn re-raises the signal once it has shut down cleanly, so the exit is "by SIGTERM"
    assert proc.returncode in (0, -signal.SIGTERM), stderr
    assert "Application shutdown complete" in stderr
    lines = [json.loads(line) for line in stderr.splitlines() if line.startswith("{")]
    mine = [line for line in lines if line.get("request_id") == "torchless-1"]
    assert len(mine) == 1, stderr[-3000:]
    record = mine[0]
    assert record["outcome"] == "ok" and record["status"] == 200 and record["model"] == "demo"
    assert record["version"] == 1 and record["samples"] == 1 and record["audio_seconds"] > 5
    assert record["latency_seconds"] > 0 and record["transport"] == "rest"
    streams = [line for line in lines if line.get("method", "").endswith("/GenerateStream")]
    assert streams and streams[0]["outcome"] == "ok" and streams[0]["frames"] == header.total_frames
    for word in ("hello", "tomorrow", "goodbye"):
        assert word not in stderr.lower(), f"{word!r} leaked into the logs"
