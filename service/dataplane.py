"""The data plane: the one request core under both transports (KServe's DataPlane).

REST routers and the gRPC servicer only convert their wire format to `GenerateRequest` and the
answer back (service/messages.py); everything else happens here, in this order, so both
transports give the same motion for the same input and seed, and fail the same way:

  check parameters -> lease the model version -> admit (concurrency limit) -> on an inference
  thread: the request core (service/request_core.py: decode audio -> features, with the word
  timings fitted to the audio -> header -> sample) -> encode the answer.

Admission, the inference threads and deadlines are service/admission.py's; the model does the
preprocessing, sampling and postprocessing (the registry's ServedModel).
"""
from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import AsyncIterator, Callable, Iterator
from typing import TypeVar

import numpy as np

from service.admission import Deadline, InferencePool, check_parameters
from service.avatars import Avatars, avatar_header
from service.errors import ShuttingDown
from service.live_streams import LiveStreams
from service.logs import RequestContext
from service.messages import (FrameChunk, GenerateRequest, Limits, LiveEvent, LiveStart, ModelInfo, Motion, StreamEnd,
                              StreamEvent, VersionInfo)
from service.metrics import Metrics
from service.request_core import RequestCore
from service.registry import Lease, ModelEntry, ModelVersion, Registry, ServedModel, State
from service.settings import Settings

T = TypeVar("T")


class DataPlane:
    def __init__(self, settings: Settings, registry: Registry, metrics: Metrics) -> None:
        self.settings = settings
        self.registry = registry
        self.metrics = metrics
        self._pool = InferencePool(settings, metrics)
        self.avatars = Avatars(settings.model_store, settings.avatar_limits(), settings.avatar_cache_size,
                               settings.avatar_cache_bytes)
        self._core = RequestCore(settings.max_audio_seconds, self.avatars)
        self.live_streams = LiveStreams(settings, registry, metrics, self.avatars)
        self._draining = False
        self._closed = False
        self._listeners: list[Callable[[], None]] = []
        metrics.watch_engines(self._engine_counts)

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

    def _engine_counts(self) -> Iterator[tuple[str, str, int, int, float]]:
        for entry in self.registry.entries():
            for version in list(entry.versions.values()):
                ready = version.state is State.READY and version.model is not None
                counts = version.model.engine_counts if ready else None
                if counts is not None:
                    yield entry.name, str(version.version), *counts

    def is_alive(self) -> bool:
        """Liveness (the Open Inference Protocol's): false only once the server has closed."""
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
        self.live_streams.begin_shutdown()
        self._changed()

    def close(self) -> None:
        """After the transports have drained: finish the pool, close every model."""
        self._draining = self._closed = True
        self._pool.close()
        self.live_streams.close()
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
            licence=manifest.licence if manifest else "", training_data=manifest.training_data if manifest else "",
            gestures=list(manifest.gestures) if manifest else [],
            humanoid_bones=list(manifest.humanoid_bones) if manifest else [],
            styles=[{"name": s["name"], "description": s["description"]} for s in manifest.styles] if manifest else [])

    # --- generation ------------------------------------------------------------------------
    async def generate(self, request: GenerateRequest, ctx: RequestContext,
                       encode: Callable[[Motion], T]) -> T:
        """All samples at once; `encode` (the transport's answer format) runs on the inference
        thread too, since building a large JSON or BVH answer is real work."""
        with self.metrics.count_request(ctx):
            lease, deadline = self._start(request, ctx)
            future = self._pool.run(lease, deadline, ctx, self._generate, lease.model, request, ctx, encode)
            return await deadline.wait(asyncio.wrap_future(future))

    def _generate(self, model: ServedModel, request: GenerateRequest, ctx: RequestContext,
                  encode: Callable[[Motion], T]) -> T:
        motion = self._core.generate(model, ctx.model, request)
        ctx.audio_seconds, ctx.frames = round(motion.header.audio_seconds, 3), motion.header.total_frames
        return encode(motion)

    async def generate_stream(self, request: GenerateRequest, ctx: RequestContext) -> AsyncIterator[StreamEvent]:
        """A MotionHeader, then FrameChunks as the decoder produces them, then a StreamEnd.

        The decoder runs on an inference thread and hands each chunk to the event loop; if the
        client goes away or the deadline passes, the thread stops at the next chunk.
        """
        with self.metrics.count_request(ctx):
            lease, deadline = self._start(request, ctx)
            loop = asyncio.get_running_loop()
            queue: asyncio.Queue[StreamEvent | BaseException] = asyncio.Queue()
            stop = threading.Event()

            def put(item: StreamEvent | BaseException) -> None:
                loop.call_soon_threadsafe(queue.put_nowait, item)

            def work(model: ServedModel) -> None:
                try:
                    for event in self._stream(model, request, ctx, stop):
                        put(event)
                except BaseException as error:  # handed to the consumer, which raises it
                    put(error)

            self._pool.run(lease, deadline, ctx, work, lease.model)
            try:
                while True:
                    item = await deadline.wait(queue.get())
                    if isinstance(item, BaseException):
                        raise item
                    yield item
                    if isinstance(item, StreamEnd):
                        return
            finally:
                stop.set()

    def generate_live(self, start: LiveStart, events: AsyncIterator[LiveEvent],
                      ctx: RequestContext) -> AsyncIterator[StreamEvent]:
        """A live stream (service/live_streams.py): a MotionHeader, FrameChunks as the audio allows, a StreamEnd."""
        if self._closed:
            raise ShuttingDown()
        return self.live_streams.run(start, events, ctx)

    def _stream(self, model: ServedModel, request: GenerateRequest, ctx: RequestContext,
                stop: threading.Event) -> Iterator[StreamEvent]:
        started = time.perf_counter()
        features, header, direction = self._core.prepare(model, ctx.model, request)
        avatar = self._core.avatar(model, request)
        header = avatar_header(header, avatar)
        ctx.audio_seconds = round(header.audio_seconds, 3)
        yield header
        chunk_frames = request.chunk_frames or self.settings.stream_chunk_frames
        frames, tail = 0, None
        for chunk in model.generate_stream(features, request.num_samples, header.seeds[0],
                                           request.temperature, chunk_frames, direction):
            if stop.is_set():
                return
            frames += chunk.rotations.shape[1]
            # the last frames so far, as many as a continuation token holds
            tail = chunk.rotations if tail is None else np.concatenate([tail, chunk.rotations], axis=1)
            tail = tail[:, -model.continuation_frames:]
            on_avatar = chunk.rotations if avatar is None else avatar.rotations(chunk.rotations)
            yield FrameChunk(chunk.start_frame, model.quaternions(on_avatar))
        ctx.frames = frames
        latents = model.latents(request.num_samples, header.seeds[0], request.temperature, direction)
        yield StreamEnd(frames, time.perf_counter() - started,
                        continuations=tuple(model.continuation_tokens(tail, latents)))

    def _start(self, request: GenerateRequest, ctx: RequestContext) -> tuple[Lease, Deadline]:
        """Check, then lease: (lease, deadline). Nothing is held if this raises."""
        if self._closed:
            raise ShuttingDown()
        ctx.samples = request.num_samples
        check_parameters(request, self.settings)
        lease = self.registry.acquire(request.model)
        ctx.model, ctx.version = lease.version.name, lease.version.version
        return lease, Deadline.for_request(request, self.settings)
