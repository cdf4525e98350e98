"""Admission, inference threads and deadlines: what a generation must pass before any work
starts, where the work runs, and how long it may take.

Every parameter and limit is checked before the model is even looked up; a request is admitted
only while fewer than `max_concurrent_generations` run (TooManyRequests at once otherwise, so
nothing queues without bound); the work runs on a thread pool sized by settings, never on the
event loop; the deadline (settings, or a shorter client deadline) covers the wait for a thread
and the work itself.
"""
from __future__ import annotations

import asyncio
import math
import threading
import time
from collections.abc import Awaitable, Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import TypeVar

from bodyformer.speech.audio import PCM_ENCODINGS
from service.errors import DeadlineExceeded, InvalidInput, PayloadTooLarge, ShuttingDown, TooManyRequests
from service.logs import RequestContext
from service.messages import MAX_SEED, GenerateRequest, LiveStart
from service.metrics import Metrics
from service.registry import Lease
from service.settings import Settings

T = TypeVar("T")


def check_parameters(request: GenerateRequest, settings: Settings) -> None:
    """Every parameter against the settings' limits; InvalidInput naming the field at fault."""
    s = settings
    if not request.audio:
        raise InvalidInput("no audio: send a WAV, FLAC, OGG or MP3 file (or raw PCM with its encoding)", "audio")
    if len(request.audio) > s.max_request_bytes:
        raise PayloadTooLarge(f"audio is {len(request.audio)} bytes; the limit is {s.max_request_bytes}", "audio")
    check_sampling(request, settings)
    if request.words is not None and request.transcript is not None:
        raise InvalidInput("send word timings or a transcript, not both", "transcript")
    if request.timeout is not None and request.timeout <= 0:
        raise DeadlineExceeded("the request's deadline had already passed when it arrived")


def check_live_start(start: LiveStart, settings: Settings) -> None:
    """A live stream's parameters; InvalidInput naming the field at fault."""
    if start.encoding not in PCM_ENCODINGS:
        raise InvalidInput(f"a live stream carries raw PCM: use pcm_s16le or pcm_f32le, not {start.encoding!r}",
                           "encoding")
    check_sampling(start, settings)
    limit = settings.max_lookahead_seconds
    if start.lookahead_seconds is not None and not (math.isfinite(start.lookahead_seconds)
                                                    and 0 < start.lookahead_seconds <= limit):
        raise InvalidInput(f"lookahead_seconds must be above 0 and at most {limit:g}; got {start.lookahead_seconds}",
                           "lookahead_seconds")


def check_sampling(request: GenerateRequest | LiveStart, settings: Settings) -> None:
    """The parameters a generation and a live stream share."""
    s = settings
    if request.encoding not in ("container", *PCM_ENCODINGS):
        raise InvalidInput(f"unknown encoding {request.encoding!r}; use container, pcm_s16le or pcm_f32le",
                           "encoding")
    if request.encoding != "container" and not (request.sample_rate and 1000 <= request.sample_rate <= 384_000):
        raise InvalidInput(f"raw PCM needs a sample_rate between 1000 and 384000 Hz; got {request.sample_rate}",
                           "sample_rate")
    if not 1 <= request.num_samples <= s.max_num_samples:
        raise InvalidInput(f"num_samples must be 1 to {s.max_num_samples}; got {request.num_samples}", "num_samples")
    if request.seed is not None and not 0 <= request.seed <= MAX_SEED - request.num_samples:
        raise InvalidInput(f"seed must be 0 to {MAX_SEED - request.num_samples}; got {request.seed}", "seed")
    if not (math.isfinite(request.temperature) and 0 <= request.temperature <= s.max_temperature):
        raise InvalidInput(f"temperature must be 0 to {s.max_temperature:g}; got {request.temperature}",
                           "temperature")
    if request.chunk_frames is not None and not 1 <= request.chunk_frames <= 10_000:
        raise InvalidInput(f"chunk_frames must be 1 to 10000; got {request.chunk_frames}", "chunk_frames")


@dataclass(frozen=True)
class Deadline:
    at: float  # on time.monotonic()'s clock

    @classmethod
    def for_request(cls, request: GenerateRequest, settings: Settings) -> Deadline:
        """The settings' timeout, or the client's own deadline where that is sooner."""
        timeout = settings.request_timeout_seconds
        if request.timeout is not None:
            timeout = min(timeout, request.timeout)
        return cls(time.monotonic() + timeout)

    def remaining(self) -> float:
        return max(0.0, self.at - time.monotonic())

    def check(self) -> None:
        if time.monotonic() > self.at:
            raise _past_deadline()

    async def wait(self, awaitable: Awaitable[T]) -> T:
        """`awaitable`'s result, or DeadlineExceeded once the deadline passes."""
        try:
            return await asyncio.wait_for(awaitable, self.remaining())
        except TimeoutError:
            raise _past_deadline() from None


def _past_deadline() -> DeadlineExceeded:
    return DeadlineExceeded("the request ran past its deadline; send shorter audio, fewer samples, or allow more time")


def waiting_threads(settings: Settings, admitted: int) -> int:
    """Threads for `admitted` generations at once: with the step engine each waits for its steps most of
    the time, so each gets one; without it, settings.inference_threads."""
    return max(settings.inference_threads, admitted) if settings.step_engine else settings.inference_threads


class InferencePool:
    """The inference threads, and the admission limit on the generations they run."""

    def __init__(self, settings: Settings, metrics: Metrics) -> None:
        self._limit, self._retry_after = settings.max_concurrent_generations, settings.retry_after_seconds
        self._metrics = metrics
        self._executor = ThreadPoolExecutor(waiting_threads(settings, settings.max_concurrent_generations),
                                            thread_name_prefix="inference")
        self._admitted = 0
        self._lock = threading.Lock()

    def run(self, lease: Lease, deadline: Deadline, ctx: RequestContext, fn: Callable[..., T], *args) -> Future[T]:
        """Admit, then run `fn(*args)` on an inference thread; TooManyRequests (the lease released)
        when the limit is reached. The lease and the admission slot are held until `fn` returns,
        even when the client has stopped waiting: the thread still uses the model."""
        with self._lock:
            if self._admitted >= self._limit:
                lease.release()
                raise TooManyRequests(self._limit, self._retry_after)
            self._admitted += 1
        self._metrics.in_flight.inc()
        submitted = time.perf_counter()
        labels = self._metrics.labels(ctx)

        def run() -> T:
            started = time.perf_counter()
            ctx.queue_seconds = round(started - submitted, 4)
            self._metrics.queue_seconds.labels(*labels).observe(started - submitted)
            deadline.check()
            try:
                return fn(*args)
            finally:
                ctx.compute_seconds = round(time.perf_counter() - started, 4)
                self._metrics.compute_seconds.labels(*labels).observe(time.perf_counter() - started)

        def done(_: Future | None) -> None:
            lease.release()
            with self._lock:
                self._admitted -= 1
            self._metrics.in_flight.dec()

        try:
            future = self._executor.submit(run)
        except RuntimeError:  # the pool was shut down between admission and here
            done(None)
            raise ShuttingDown() from None
        future.add_done_callback(done)
        return future

    def close(self) -> None:
        """Finish the work already submitted; accept no more."""
        self._executor.shutdown(wait=True)
