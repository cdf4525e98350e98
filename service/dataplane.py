"""The data plane: the one request core under both transports (KServe's DataPlane).

REST routers and the gRPC servicer only convert their wire format to `GenerateRequest` and the
answer back; everything else happens here, in this order, so both transports give the same
motion for the same input and seed, and fail the same way:

  check parameters -> lease the model version -> admit (concurrency limit) -> on an inference
  thread: decode audio -> check word timings -> features -> sample -> encode the answer.

Inference runs on a thread pool sized by settings, never on the event loop. Every limit is
checked before any work starts; the deadline (settings, or a shorter gRPC deadline) covers the
wait for a thread and the work itself.
"""
from __future__ import annotations

import asyncio
import math
import secrets
import threading
import time
from collections.abc import AsyncIterator, Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cached_property
from typing import Any, Literal, TypeVar

import numpy as np

from bodyformer.constants import MODE_NAMES
from bodyformer.motion.rotations import matrix_to_quaternion
from bodyformer.speech.audio import AudioError, decode_audio, resample
from bodyformer.speech.words import Word, WordTimingError, parse_words, validate_words
from service.errors import (DeadlineExceeded, InvalidInput, PayloadTooLarge, ShuttingDown, TooManyRequests,
                            as_service_error)
from service.logs import RequestContext
from service.metrics import Metrics
from service.registry import ModelEntry, ModelVersion, Registry, State
from service.settings import Settings

T = TypeVar("T")
Encoding = Literal["container", "pcm_s16le", "pcm_f32le"]
_PCM_DTYPES = {"pcm_s16le": np.dtype("<i2"), "pcm_f32le": np.dtype("<f4")}
MAX_SEED = 2**31 - 1  # sample i uses seed + i; kept small enough for every client's integers


@dataclass(frozen=True)
class GenerateRequest:
    """The protocol-neutral request both transports build."""

    model: str  # "name", "name@version" or "default"
    audio: bytes
    words: list[Word] | None = None
    num_samples: int = 1
    seed: int | None = None  # None: the server picks one and reports it
    temperature: float = 1.0
    encoding: Encoding = "container"
    sample_rate: int | None = None  # raw PCM only
    chunk_frames: int | None = None  # streams only; None: settings.stream_chunk_frames
    timeout: float | None = None  # the client's own deadline in seconds (gRPC); None: settings'


@dataclass(frozen=True)
class Limits:
    max_audio_seconds: float
    max_num_samples: int
    max_request_bytes: int
    request_timeout_seconds: float


@dataclass(frozen=True)
class VersionInfo:
    version: int
    state: str
    reason: str


@dataclass(frozen=True)
class ModelInfo:
    name: str
    version: int  # the version a request gets; 0 when none is ready
    ready: bool
    reason: str
    is_default: bool
    fps: float
    audio_rate: int
    joints: list[str]
    parents: list[int]
    limits: Limits
    versions: list[VersionInfo]
    licence: str
    training_data: str


@dataclass(frozen=True)
class MotionHeader:
    """What a client needs before the first frame (a stream's header)."""

    model: str
    version: int
    fps: float
    joints: list[str]
    parents: list[int]
    has_words: bool
    seeds: list[int]
    total_frames: int
    audio_seconds: float
    modes: list[str]  # per frame: NS, SS or LS
    words: list[dict]  # the word timings the features used: {word, start, end}


@dataclass(frozen=True)
class Motion:
    header: MotionHeader
    rotations: np.ndarray  # [N, T, J, 3, 3] local joint rotations
    skeleton: Any  # the model's reference skeleton (a BVH), for BVH answers

    @cached_property
    def quaternions(self) -> np.ndarray:
        """[N, T, J, 4] (w, x, y, z), w >= 0: the rotations both transports send."""
        return matrix_to_quaternion(self.rotations).astype(np.float32)


@dataclass(frozen=True)
class FrameChunk:
    """Frames [start_frame, start_frame + t) of every sample, as quaternions [N, t, J, 4]."""

    start_frame: int
    quaternions: np.ndarray


@dataclass(frozen=True)
class StreamEnd:
    frames: int
    compute_seconds: float


StreamEvent = MotionHeader | FrameChunk | StreamEnd


def parse_words_field(data: bytes | str, filename: str | None = None) -> list[Word]:
    """Word timings in any supported format, as InvalidInput(field="words") when unreadable."""
    try:
        return parse_words(data, filename)
    except WordTimingError as error:
        raise InvalidInput(_word_detail(error), "words") from None


def _word_detail(error: WordTimingError) -> str:
    return f"word timings: {error}" if error.index is None else f"word timings (words[{error.index}]): {error}"


class DataPlane:
    def __init__(self, settings: Settings, registry: Registry, metrics: Metrics) -> None:
        self.settings = settings
        self.registry = registry
        self.metrics = metrics
        self._executor = ThreadPoolExecutor(settings.inference_threads, thread_name_prefix="inference")
        self._admitted = 0
        self._admit_lock = threading.Lock()
        self._draining = False
        self._closed = False
        self._listeners: list[Callable[[], None]] = []

    # --- readiness and the repository ----------------------------------------------------
    def on_change(self, listener: Callable[[], None]) -> None:
        """Call `listener` on the event loop whenever readiness may have changed (gRPC health)."""
        self._listeners.append(listener)

    def _changed(self) -> None:
        for entry in self.registry.entries():
            self.metrics.models_loaded.labels(entry.name).set(
                sum(v.state is State.READY for v in entry.versions.values()))
        for listener in self._listeners:
            listener()

    def live(self) -> bool:
        return not self._closed

    def ready(self) -> tuple[bool, str]:
        if self._draining:
            return False, "the server is shutting down"
        return self.registry.ready()

    def model_ready(self, ref: str) -> tuple[bool, str]:
        entry, version = self.registry.find(ref)
        if version is None:
            return False, entry.reason()
        return not self._draining, "the server is shutting down" if self._draining else ""

    async def load_all(self) -> None:
        await asyncio.to_thread(self.registry.load_all)
        self._changed()

    async def index(self) -> list[ModelInfo]:
        await asyncio.to_thread(self.registry.index)
        self._changed()
        return self.list_models()

    async def load(self, name: str) -> ModelInfo:
        # On a worker thread outside the inference pool: loading never queues behind requests,
        # and the versions already serving keep serving meanwhile.
        entry = await asyncio.to_thread(self.registry.load, name)
        self._changed()
        return self._info(entry, entry.serving())

    async def unload(self, name: str) -> ModelInfo:
        entry = self.registry.unload(name)
        self._changed()
        return self._info(entry, None)

    def begin_shutdown(self) -> None:
        """SIGTERM: readiness goes false at once; requests in flight carry on."""
        self._draining = True
        self._changed()

    def close(self) -> None:
        """After the transports have drained: finish the pool, close every model."""
        self._draining = self._closed = True
        self._executor.shutdown(wait=True)
        self.registry.unload_all()
        self._changed()

    # --- metadata --------------------------------------------------------------------------
    def limits(self) -> Limits:
        s = self.settings
        return Limits(s.max_audio_seconds, s.max_num_samples, s.max_request_bytes, s.request_timeout_seconds)

    def list_models(self) -> list[ModelInfo]:
        return [self._info(entry, entry.serving()) for entry in self.registry.entries()]

    def model_info(self, ref: str) -> ModelInfo:
        entry, version = self.registry.find(ref)
        if version is None and "@" in ref:  # a named version that is not ready: describe it anyway
            version = entry.versions[int(ref.rsplit("@", 1)[1])]
        return self._info(entry, version)

    def _info(self, entry: ModelEntry, version: ModelVersion | None) -> ModelInfo:
        # A model that is not ready is still described from the newest manifest that was read.
        known = [v for v in entry.versions.values() if v.manifest is not None]
        described = version if version is not None and version.manifest is not None else \
            max(known, key=lambda v: v.version, default=None)
        manifest = described.manifest if described is not None else None
        ready = version is not None and version.state is State.READY
        return ModelInfo(
            name=entry.name, version=version.version if ready else 0, ready=ready,
            reason="" if ready else (version.reason if version is not None else entry.reason()),
            is_default=entry.name == self.registry.default_name(),
            fps=float(manifest.fps) if manifest else 0.0, audio_rate=manifest.audio_rate if manifest else 0,
            joints=list(manifest.joint_names) if manifest else [],
            parents=list(manifest.parents) if manifest else [], limits=self.limits(),
            versions=[VersionInfo(v.version, v.state.value, v.reason)
                      for v in sorted(entry.versions.values(), key=lambda v: v.version)],
            licence=manifest.licence if manifest else "", training_data=manifest.training_data if manifest else "")

    # --- generation ------------------------------------------------------------------------
    async def generate(self, request: GenerateRequest, ctx: RequestContext,
                       encode: Callable[[Motion], T]) -> T:
        """All samples at once; `encode` (the transport's answer format) runs on the inference
        thread too, since building a large JSON or BVH answer is real work."""
        with self._observe(ctx):
            lease, deadline = self._start(request, ctx)
            future = self._submit(ctx, deadline, lease, self._generate, lease.model, request, ctx, encode)
            try:
                return await asyncio.wait_for(asyncio.wrap_future(future), self._remaining(deadline))
            except TimeoutError:
                raise self._deadline_error() from None

    def _generate(self, model, request: GenerateRequest, ctx: RequestContext, encode: Callable[[Motion], T]) -> T:
        features, header = self._prepare(model, request, ctx)
        generation = model.generate(features, request.num_samples, header.seeds[0], request.temperature)
        motion = Motion(header, generation.rotations, model.skeleton)
        ctx.frames = int(generation.rotations.shape[1])
        return encode(motion)

    async def generate_stream(self, request: GenerateRequest, ctx: RequestContext) -> AsyncIterator[StreamEvent]:
        """A MotionHeader, then FrameChunks as the decoder produces them, then a StreamEnd.

        The decoder runs on an inference thread and hands each chunk to the event loop; if the
        client goes away or the deadline passes, the thread stops at the next chunk.
        """
        with self._observe(ctx):
            lease, deadline = self._start(request, ctx)
            loop = asyncio.get_running_loop()
            queue: asyncio.Queue[StreamEvent | BaseException] = asyncio.Queue()
            stop = threading.Event()

            def put(item: StreamEvent | BaseException) -> None:
                loop.call_soon_threadsafe(queue.put_nowait, item)

            def work(model) -> None:
                try:
                    for event in self._stream(model, request, ctx, stop):
                        put(event)
                except BaseException as error:  # handed to the consumer, which raises it
                    put(error)

            self._submit(ctx, deadline, lease, work, lease.model)
            try:
                while True:
                    try:
                        item = await asyncio.wait_for(queue.get(), self._remaining(deadline))
                    except TimeoutError:
                        raise self._deadline_error() from None
                    if isinstance(item, BaseException):
                        raise item
                    yield item
                    if isinstance(item, StreamEnd):
                        return
            finally:
                stop.set()

    def _stream(self, model, request: GenerateRequest, ctx: RequestContext,
                stop: threading.Event) -> Iterator[StreamEvent]:
        started = time.perf_counter()
        features, header = self._prepare(model, request, ctx)
        yield header
        chunk_frames = request.chunk_frames or self.settings.stream_chunk_frames
        frames = 0
        for chunk in model.generate_stream(features, request.num_samples, header.seeds[0],
                                           request.temperature, chunk_frames):
            if stop.is_set():
                return
            frames += chunk.rotations.shape[1]
            yield FrameChunk(chunk.start_frame, matrix_to_quaternion(chunk.rotations).astype(np.float32))
        ctx.frames = frames
        yield StreamEnd(frames, time.perf_counter() - started)

    def _prepare(self, model, request: GenerateRequest, ctx: RequestContext):
        """Decode, check the words against the audio, compute features: (features, header)."""
        manifest = model.manifest
        audio_rate = manifest.audio_rate
        audio = self._decode(request, audio_rate)
        seconds = len(audio) / audio_rate
        ctx.audio_seconds = round(seconds, 3)
        if request.words:
            try:
                validate_words(request.words, seconds)
            except WordTimingError as error:
                raise InvalidInput(_word_detail(error), "words") from None
        features = model.features(audio, request.words or None)
        if len(features.features) == 0:
            raise InvalidInput(f"audio is {seconds:.3f} s long: shorter than one motion frame", "audio")
        seed = request.seed if request.seed is not None else secrets.randbelow(MAX_SEED - request.num_samples)
        header = MotionHeader(
            model=ctx.model, version=manifest.version, fps=float(manifest.fps),  # the store's name for it
            joints=list(manifest.joint_names), parents=list(manifest.parents),
            has_words=bool(features.has_words), seeds=[seed + i for i in range(request.num_samples)],
            total_frames=int(len(features.features)), audio_seconds=seconds,
            modes=[MODE_NAMES[m] for m in features.mode],
            words=[{"word": w.word, "start": w.start, "end": w.end} for w in features.words])
        return features, header

    def _decode(self, request: GenerateRequest, rate: int) -> np.ndarray:
        limit = self.settings.max_audio_seconds
        try:
            if request.encoding == "container":
                return decode_audio(request.audio, rate, limit)
            dtype = _PCM_DTYPES[request.encoding]
            if len(request.audio) % dtype.itemsize:
                raise AudioError(f"{request.encoding} audio must be a whole number of "
                                 f"{dtype.itemsize}-byte samples; got {len(request.audio)} bytes")
            samples = np.frombuffer(request.audio, dtype)
            if len(samples) / request.sample_rate > limit:
                raise AudioError(f"audio is {len(samples) / request.sample_rate:.1f} s long; the limit is {limit:g} s")
            audio = samples.astype(np.float32) / (32768.0 if dtype.kind == "i" else 1.0)
            if not np.isfinite(audio).all():
                raise AudioError("audio holds NaN or infinite samples")
            return resample(audio, request.sample_rate, rate)
        except AudioError as error:
            raise InvalidInput(str(error), "audio") from None

    # --- admission, threads, deadlines, metrics ---------------------------------------------
    def _check(self, request: GenerateRequest) -> None:
        """Every parameter, before the model is even looked up."""
        s = self.settings
        if not request.audio:
            raise InvalidInput("no audio: send a WAV, FLAC, OGG or MP3 file (or raw PCM with its encoding)", "audio")
        if len(request.audio) > s.max_request_bytes:
            raise PayloadTooLarge(f"audio is {len(request.audio)} bytes; the limit is {s.max_request_bytes}", "audio")
        if request.encoding not in ("container", *_PCM_DTYPES):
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
        if request.timeout is not None and request.timeout <= 0:
            raise DeadlineExceeded("the request's deadline had already passed when it arrived")

    def _start(self, request: GenerateRequest, ctx: RequestContext):
        """Check, lease, admit: (lease, deadline). Nothing is held if this raises."""
        if self._closed:
            raise ShuttingDown("the server is shutting down; retry on another replica")
        ctx.samples = request.num_samples
        self._check(request)
        lease = self.registry.acquire(request.model)
        ctx.model, ctx.version = lease.version.name, lease.version.version
        with self._admit_lock:
            if self._admitted >= self.settings.max_concurrent_generations:
                lease.release()
                raise TooManyRequests(self.settings.max_concurrent_generations, self.settings.retry_after_seconds)
            self._admitted += 1
        self.metrics.in_flight.inc()
        timeout = self.settings.request_timeout_seconds
        if request.timeout is not None:
            timeout = min(timeout, request.timeout)
        return lease, time.monotonic() + timeout

    def _submit(self, ctx: RequestContext, deadline: float, lease, fn: Callable[..., T], *args) -> Future:
        """Run `fn` on an inference thread; its lease and admission slot are held until it
        returns, even when the client has stopped waiting (the thread still uses the model)."""
        submitted = time.perf_counter()
        labels = self._labels(ctx)

        def run() -> T:
            started = time.perf_counter()
            ctx.queue_seconds = round(started - submitted, 4)
            self.metrics.queue_seconds.labels(*labels).observe(started - submitted)
            if time.monotonic() > deadline:
                raise self._deadline_error()
            try:
                return fn(*args)
            finally:
                ctx.compute_seconds = round(time.perf_counter() - started, 4)
                self.metrics.compute_seconds.labels(*labels).observe(time.perf_counter() - started)

        def done(_: Future) -> None:
            lease.release()
            with self._admit_lock:
                self._admitted -= 1
            self.metrics.in_flight.dec()

        try:
            future = self._executor.submit(run)
        except RuntimeError:  # the pool was shut down between admission and here
            done(None)
            raise ShuttingDown("the server is shutting down; retry on another replica") from None
        future.add_done_callback(done)
        return future

    @staticmethod
    def _remaining(deadline: float) -> float:
        return max(0.0, deadline - time.monotonic())

    @staticmethod
    def _deadline_error() -> DeadlineExceeded:
        return DeadlineExceeded("the request ran past its deadline; send shorter audio, fewer samples, "
                                "or allow more time")

    @staticmethod
    def _labels(ctx: RequestContext) -> tuple[str, str, str]:
        return ctx.model or "", str(ctx.version or ""), ctx.transport

    @contextmanager
    def _observe(self, ctx: RequestContext):
        try:
            yield
        except Exception as error:
            self.metrics.failures.labels(*self._labels(ctx), as_service_error(error).code).inc()
            raise
        else:
            if ctx.frames is not None:
                self.metrics.samples.labels(*self._labels(ctx)).inc(ctx.samples or 0)
                self.metrics.frames.labels(*self._labels(ctx)).inc((ctx.samples or 0) * ctx.frames)
        finally:
            self.metrics.requests.labels(*self._labels(ctx)).inc()
