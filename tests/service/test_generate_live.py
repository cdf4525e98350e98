"""GenerateLive with a real gRPC client streaming espeak-ng speech (examples/live_client.py's requests):
frames after their lookahead, the same bytes at any pace, limits, faults and shutdown."""
from __future__ import annotations

import io
import sys
import threading
import time

import grpc
import numpy as np
import pytest
import soundfile as sf

from livekit import LiveTimes, collect, live_client, live_requests, read_responses, rotations
from service.errors import STATUS, DeadlineExceeded, InvalidInput, ShuttingDown, TooManyStreams

FPS = 20


@pytest.fixture(scope="module")
def pcm(speech):
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    return audio, rate


def test_real_time_speech_streams_back_frames_after_their_lookahead(server, speech, pcm):
    audio, rate = pcm
    times = LiveTimes(rate)
    header, status = read_responses(server.stub().GenerateLive(live_requests(
        audio, rate, speech.words, times, seed=3, lookahead_seconds=0.5), timeout=60), times)
    frames = -(-len(audio) * FPS // rate)
    assert header.total_frames == 0 and header.seeds == [3]
    assert status.code == 0 and status.frames == frames
    assert sorted(times.frames) == list(range(frames))
    latencies = times.latencies(header.fps)
    # measured from the chunk that carried the frame's last sample: never later than from the frame's end
    assert (times.latencies_after_frame_end(header.fps) >= latencies - 1e-9).all()
    # lookahead + one 100 ms chunk, with room for a machine shared with other jobs (bench/live_bench.py
    # measures the figure itself)
    assert np.percentile(latencies, 95) <= 0.5 + 0.1 + 0.4, np.percentile(latencies, 95)
    assert latencies[0] <= 0.5 + 0.1 + 0.4


def test_latency_counts_from_the_chunk_that_carried_the_frames_audio():
    # 100 ms chunks of 16 kHz audio, 50 ms frames: frame 0's audio arrives with the chunk sent at 0.1 s
    times = LiveTimes(16000, started=0.0, chunks=[(1600, 0.1), (3200, 0.2)], frames={0: 0.7, 1: 0.7, 2: 0.8, 3: 0.8})
    np.testing.assert_allclose(times.latencies(FPS), [0.6, 0.6, 0.6, 0.6])
    np.testing.assert_allclose(times.latencies_after_frame_end(FPS), [0.65, 0.6, 0.65, 0.6])


def test_the_same_stream_gives_the_same_frames_at_any_pace(server, speech, pcm):
    audio, rate = pcm
    stub = server.stub()
    answers = [collect(stub, live_requests(audio, rate, speech.words, LiveTimes(rate), real_time=pace, seed=11,
                                           num_samples=2, lookahead_seconds=0.25, chunk_seconds=chunk))
               for pace, chunk in ((True, 0.1), (False, 0.1))]
    (header, a, _), (_, b, _) = answers
    assert header.seeds == [11, 12]
    for sample in (0, 1):
        assert rotations(a[sample]).tobytes() == rotations(b[sample]).tobytes()
    assert np.abs(rotations(a[0]) - rotations(a[1])).max() > 1e-3
    assert [f.time for f in a[0]] == pytest.approx([i / FPS for i in range(len(a[0]))])


def _error(call) -> grpc.RpcError:
    with pytest.raises(grpc.RpcError) as caught:
        for _ in call:
            pass
    return caught.value


def _start(**fields):
    from service.grpc_server import pb
    values = dict(encoding=pb.AUDIO_ENCODING_PCM_S16LE, sample_rate=16000)
    return pb.LiveRequest(start=pb.LiveStart(**{**values, **fields}))


def _events(*events):
    from service.grpc_server import pb
    for event in events:
        yield event if isinstance(event, pb.LiveRequest) else pb.LiveRequest(**event)


@pytest.mark.parametrize("events, field", [
    (lambda pb: [pb.LiveRequest(audio=b"\0\0")], "start"),
    (lambda pb: [_start(encoding=pb.AUDIO_ENCODING_UNSPECIFIED)], "encoding"),
    (lambda pb: [_start(sample_rate=0)], "sample_rate"),
    (lambda pb: [_start(lookahead_seconds=99)], "lookahead_seconds"),
    (lambda pb: [_start(num_samples=99)], "num_samples"),
    (lambda pb: [_start(), _start()], "start"),
    (lambda pb: [_start(), pb.LiveRequest()], "event"),
    (lambda pb: [_start(), pb.LiveRequest(word=pb.Word(word="late", start=1.0, end=1.2)),
                 pb.LiveRequest(word=pb.Word(word="early", start=0.2, end=0.4))], "word"),
    (lambda pb: [_start(), pb.LiveRequest(word=pb.Word(word="", start=0.2, end=0.4))], "word"),
    (lambda pb: [_start(), pb.LiveRequest(audio=b"\0\0\0"), pb.LiveRequest(end=pb.LiveEnd())], "audio"),
])
def test_malformed_events_name_their_field(server, events, field):
    from service.grpc_server import pb
    error = _error(server.stub().GenerateLive(iter(events(pb)), timeout=30))
    assert error.code() == STATUS[InvalidInput][1], error.details()
    trailing = dict(error.trailing_metadata())
    assert trailing["bodyformer-error"] == "invalid_input" and trailing.get("bodyformer-field") == field


class _Held:
    """A live stream that has started and waits, sending nothing more, until released."""

    def __init__(self, stub) -> None:
        from service.grpc_server import pb
        self.release = threading.Event()
        self.header = threading.Event()

        def requests():
            yield _start()
            yield pb.LiveRequest(audio=np.zeros(1600, "<i2").tobytes())
            self.release.wait(30)

        self.call = stub.GenerateLive(requests(), timeout=60)
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()
        assert self.header.wait(30)

    def _read(self) -> None:
        try:
            for message in self.call:
                if message.WhichOneof("event") == "header":
                    self.header.set()
        except grpc.RpcError:
            pass


def test_live_stream_limit_and_cancel_frees_the_slot(model_store, make_server):
    server = make_server(model_store, max_live_streams=2)
    stub = server.stub()
    held = [_Held(stub), _Held(stub)]
    error = _error(stub.GenerateLive(iter([_start()]), timeout=30))
    assert error.code() == STATUS[TooManyStreams][1] == grpc.StatusCode.RESOURCE_EXHAUSTED
    assert dict(error.trailing_metadata())["bodyformer-error"] == "too_many_streams"
    assert _gauges(server) == {"bodyformer_live_streams_open": 2.0, "bodyformer_live_streams_limit": 2.0}
    held[0].call.cancel()
    deadline = time.monotonic() + 5
    while server.dataplane.live_streams.open_streams > 1:
        assert time.monotonic() < deadline, "the cancelled stream kept its slot"
        time.sleep(0.01)
    assert _gauges(server)["bodyformer_live_streams_open"] == 1.0
    third = _Held(stub)  # the freed slot is there at once
    for stream in (held[1], third):
        stream.release.set()
        stream.call.cancel()


def _gauges(server) -> dict[str, float]:
    """The live-stream gauges as Prometheus scrapes them."""
    lines = server.rest.get("/metrics").text.splitlines()
    return {name: float(value) for name, value in (line.split() for line in lines
                                                  if line.startswith("bodyformer_live_streams_"))}


def test_a_stream_that_stops_sending_times_out(model_store, make_server):
    server = make_server(model_store, live_idle_timeout_seconds=0.5)
    held = _Held(server.stub())
    held.thread.join(10)
    error = held.call.exception()
    assert error.code() == STATUS[DeadlineExceeded][1]
    assert server.dataplane.live_streams.open_streams == 0
    held.release.set()


def test_shutdown_ends_live_streams_with_a_final_status(model_store, make_server, speech, pcm):
    audio, rate = pcm
    server = make_server(model_store)
    stub = server.stub()
    times, stop = LiveTimes(rate), threading.Event()
    call = stub.GenerateLive(live_requests(audio, rate, speech.words, times, cancel=stop, seed=1), timeout=60)
    responses = iter(call)
    assert next(responses).WhichOneof("event") == "header"
    received = [next(responses)]  # frames are flowing
    server._server.should_exit = True  # what uvicorn does on SIGTERM; the channel stays open
    with pytest.raises(grpc.RpcError) as caught:
        received += list(responses)
    assert caught.value.code() == STATUS[ShuttingDown][1]
    assert dict(caught.value.trailing_metadata())["bodyformer-error"] == "shutting_down"
    assert all(m.WhichOneof("event") == "chunk" for m in received)
    stop.set()


@pytest.mark.parametrize("words", ["none", "as spoken", "ahead"])
def test_example_client_prints_latencies(server, speech, monkeypatch, capsys, tmp_path, words):
    """The example client, without words, with each word once spoken, and with every word sent before
    the audio (as a TTS engine can): every frame comes back, with its latency."""
    wav, words_json = tmp_path / "speech.wav", tmp_path / "words.json"
    wav.write_bytes(speech.wav)
    words_json.write_text(speech.words_json)
    extra = {"none": [], "as spoken": [str(words_json)], "ahead": [str(words_json), "--words-ahead"]}[words]
    monkeypatch.setattr(sys, "argv", ["live_client.py", str(wav), *extra, "--target",
                                      f"127.0.0.1:{server.app.state.grpc_port}", "--lookahead", "0.25"])
    live_client.main()
    out = capsys.readouterr().out
    assert "p95" in out and out.count("after its audio was sent") == -(-int(speech.seconds * speech.rate) * FPS // speech.rate)
