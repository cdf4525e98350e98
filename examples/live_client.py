"""Gestures while the speaker is still talking, over gRPC's GenerateLive:
`.venv/bin/python examples/live_client.py AUDIO.wav [WORDS.json] [--target HOST:PORT] [--lookahead 0.5] [--words-ahead]`.

Sends the WAV in real time in 100 ms chunks of 16-bit PCM, each word once its end has been spoken
(as a recogniser knows it) or, with --words-ahead, every word before the audio (as a TTS engine
knows its text and timings: the motion is then closer to a whole clip's, see docs/guides/live.md), and
prints each frame's latency: when it came back, less when its own audio was sent (the chunk holding
its last sample), and the p95 after the frame's end in real time, stricter by up to a chunk less a frame.
"""
from __future__ import annotations

import argparse
import json
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field

import grpc
import numpy as np
import soundfile as sf

from service.protos import gesture_pb2, gesture_pb2_grpc  # generated from proto/bodyformer/v1/gesture.proto


@dataclass
class LiveTimes:
    """When the stream's audio went out (monotonic clock): `started` at its first sample, and each
    chunk as (its end, in samples; when it was sent)."""

    rate: int
    started: float | None = None
    chunks: list[tuple[int, float]] = field(default_factory=list)
    frames: dict[int, float] = field(default_factory=dict)  # frame index -> when it came back

    def latencies(self, fps: float) -> np.ndarray:
        """Per frame: when it came back less when its audio was received, that is when the chunk
        holding its last sample was sent (the issue's measure)."""
        indices, arrived = self._arrivals()
        ends = np.array([end for end, _ in self.chunks])
        sent = np.array([when for _, when in self.chunks])
        last_sample = np.ceil((indices + 1) * self.rate / fps)
        holding = np.minimum(np.searchsorted(ends, last_sample), len(ends) - 1)
        return arrived - sent[holding]

    def latencies_after_frame_end(self, fps: float) -> np.ndarray:
        """Per frame: when it came back less the moment its audio ends in real time ((index + 1) /
        fps after the first sample), stricter by up to a chunk less one frame."""
        indices, arrived = self._arrivals()
        return arrived - (self.started + (indices + 1) / fps)

    def _arrivals(self) -> tuple[np.ndarray, np.ndarray]:
        indices = np.array(sorted(self.frames))
        return indices, np.array([self.frames[i] for i in indices])


def live_requests(pcm: np.ndarray, rate: int, words: list[dict] | None, times: LiveTimes,
                  chunk_seconds: float = 0.1, real_time: bool = True, cancel: threading.Event | None = None,
                  words_ahead: bool = False, **start) -> Iterator[gesture_pb2.LiveRequest]:
    """A LiveStart (`start`: its fields), then `pcm` (int16) in chunks paced like speech (or as fast
    as the server takes them), each word once its end has been sent (or all of them first:
    `words_ahead`), then the end."""
    yield gesture_pb2.LiveRequest(start=gesture_pb2.LiveStart(
        encoding=gesture_pb2.AUDIO_ENCODING_PCM_S16LE, sample_rate=rate, **start))
    pending = list(words or [])
    while words_ahead and pending:
        yield gesture_pb2.LiveRequest(word=gesture_pb2.Word(**pending.pop(0)))
    step = int(chunk_seconds * rate)
    times.started = time.monotonic()
    for first in range(0, len(pcm), step):
        if real_time:  # the chunk's last sample has just been spoken
            time.sleep(max(0.0, times.started + (first + step) / rate - time.monotonic()))
        if cancel is not None and cancel.is_set():
            return
        times.chunks.append((min(first + step, len(pcm)), time.monotonic()))
        yield gesture_pb2.LiveRequest(audio=pcm[first:first + step].astype("<i2").tobytes())
        while pending and pending[0]["end"] <= (first + step) / rate:
            yield gesture_pb2.LiveRequest(word=gesture_pb2.Word(**pending.pop(0)))
    yield gesture_pb2.LiveRequest(end=gesture_pb2.LiveEnd())


def read_responses(responses, times: LiveTimes) -> tuple[gesture_pb2.StreamHeader, gesture_pb2.StreamStatus]:
    """Read a GenerateLive answer, noting when each frame of sample 0 came back."""
    header = status = None
    for message in responses:
        kind = message.WhichOneof("event")
        if kind == "header":
            header = message.header
        elif kind == "chunk" and message.chunk.sample == 0:
            now = time.monotonic()
            for frame in message.chunk.frames:
                times.frames[frame.index] = now
        elif kind == "status":
            status = message.status
    return header, status


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("audio")
    parser.add_argument("words", nargs="?")
    parser.add_argument("--target", default="localhost:50051")
    parser.add_argument("--lookahead", type=float, default=0.5, help="seconds of audio heard past each frame")
    parser.add_argument("--model", default="default")
    parser.add_argument("--words-ahead", action="store_true", help="send every word before the audio, as a TTS engine can")
    args = parser.parse_args()
    pcm, rate = sf.read(args.audio, dtype="int16")
    if pcm.ndim > 1:
        pcm = pcm[:, 0]
    words = json.load(open(args.words)) if args.words else None
    words = [{k: w[k] for k in ("word", "start", "end")} for w in words] if words else None
    times = LiveTimes(rate)
    with grpc.insecure_channel(args.target) as channel:
        stub = gesture_pb2_grpc.GestureServiceStub(channel)
        header, status = read_responses(stub.GenerateLive(live_requests(
            pcm, rate, words, times, words_ahead=args.words_ahead, model=args.model, seed=7,
            lookahead_seconds=args.lookahead)), times)
    latencies, strict = times.latencies(header.fps), times.latencies_after_frame_end(header.fps)
    for index, latency in zip(sorted(times.frames), latencies):
        print(f"frame {index:5d} at {index / header.fps:6.2f} s: {1000 * latency:6.0f} ms after its audio was sent")
    print(f"{header.model} v{header.version}: {status.frames} frames; latency after the frame's audio was sent "
          f"p50 {1000 * np.median(latencies):.0f} ms, p95 {1000 * np.percentile(latencies, 95):.0f} ms, "
          f"first frame {1000 * latencies[0]:.0f} ms (lookahead {1000 * args.lookahead:.0f} ms); after the "
          f"frame's end in real time p95 {1000 * np.percentile(strict, 95):.0f} ms")


if __name__ == "__main__":
    main()
