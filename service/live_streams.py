"""Live streams (GenerateLive and the /live WebSocket): speech in as it is spoken, frames out as soon as
their lookahead has arrived (bodyformer.runtime.live_generation).

A stream is a LiveStart, then audio chunks and words in any order, then a LiveEnd; it answers
with a MotionHeader of what its start knows, FrameChunks with their frames' speaking modes, and a
StreamEnd with the header complete (the fields service/header.py gives the end: the words used). Each stream
holds one of `max_live_streams` slots (TooManyStreams beyond it) and a lease on its model version
from its start to its end. A stream that sends nothing for `live_idle_timeout_seconds` ends with
DeadlineExceeded; a client that goes away frees its slot at once (the lease follows once the
decoding step in flight, if any, is done). On SIGTERM every stream sends the frames its audio
allows and ends with ShuttingDown.

Decoding runs on the live threads, never on the event loop; each stream's events are handled in
order, one decoding call per event, so audio sent faster than real time queues in the transport.
"""
from __future__ import annotations

import asyncio
import math
import dataclasses
import secrets
import threading
import time
from collections.abc import AsyncIterator, Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import TypeVar

import numpy as np

from bodyformer.speech.audio import AudioError, decode_pcm, pcm_sample_bytes
from bodyformer.speech.features import word_dicts
from bodyformer.speech.words import WordTimingError
from service.admission import check_live_start, waiting_threads
from service.avatars import Avatars, avatar_header
from service.errors import DeadlineExceeded, InvalidInput, PayloadTooLarge, ShuttingDown, TooManyStreams
from service.header import MotionHeader, motion_header
from service.logs import RequestContext
from service.messages import MAX_SEED, FrameChunk, LiveAudio, LiveEnd, LiveEvent, LiveStart, LiveWord, StreamEnd, StreamEvent
from service.metrics import Metrics
from service.registry import Registry, ServedModel
from service.request_core import direction_of, directed
from service.settings import Settings

T = TypeVar("T")
_CLOSING = object()  # what waiting for the next event returns once the server is shutting down
LIVE_WORDS = "live-words"  # the words_format of a live stream's word events


class LiveStreams:
    """The server's live streams: their slots, their decoding threads, and their ends on shutdown."""

    def __init__(self, settings: Settings, registry: Registry, metrics: Metrics, avatars: Avatars | None = None) -> None:
        self.settings, self.registry, self.metrics = settings, registry, metrics
        self.avatars = avatars  # None: a start's avatar is refused
        self._executor = ThreadPoolExecutor(waiting_threads(settings, settings.max_live_streams),
                                            thread_name_prefix="live")
        self._lock = threading.Lock()
        self._open = 0
        self._closing: dict[asyncio.Event, asyncio.AbstractEventLoop] = {}  # one per open stream
        self._shutting_down = False
        metrics.watch_live_streams(lambda: self._open, settings.max_live_streams)

    @property
    def open_streams(self) -> int:
        return self._open

    def begin_shutdown(self) -> None:
        """SIGTERM: refuse new streams; each open one sends what it can and ends."""
        with self._lock:
            self._shutting_down = True
            closing = list(self._closing.items())
        for event, loop in closing:
            loop.call_soon_threadsafe(event.set)

    def close(self) -> None:
        self._executor.shutdown(wait=True)

    async def run(self, start: LiveStart, events: AsyncIterator[LiveEvent],
                  ctx: RequestContext) -> AsyncIterator[StreamEvent]:
        """The answer to one live stream; `events` are what follows its start."""
        with self.metrics.count_request(ctx):
            check_live_start(start, self.settings)
            ctx.samples = start.num_samples
            closing = self._take_slot()
            try:
                lease = self.registry.acquire(start.model)
            except BaseException:
                self._free_slot(closing)
                raise
            stream = _LiveStream(self, start, lease.model, ctx)
            try:
                ctx.model, ctx.version = lease.version.name, lease.version.version
                yield stream.header()
                async for event in stream.answer(events, closing):
                    yield event
            finally:
                self._free_slot(closing)
                stream.after_work(lease.release)

    def _take_slot(self) -> asyncio.Event:
        closing = asyncio.Event()
        with self._lock:
            if self._shutting_down:
                raise ShuttingDown()
            if self._open >= self.settings.max_live_streams:
                raise TooManyStreams(self.settings.max_live_streams)
            self._open += 1
            self._closing[closing] = asyncio.get_running_loop()
        return closing

    def _free_slot(self, closing: asyncio.Event) -> None:
        with self._lock:
            self._open -= 1
            del self._closing[closing]

    def submit(self, fn: Callable[[], T]) -> Future[T]:
        """Run `fn` on a live thread."""
        return self._executor.submit(fn)


class _LiveStream:
    """One stream's state: its generation, the bytes of a sample split across chunks, its clock."""

    def __init__(self, streams: LiveStreams, start: LiveStart, model: ServedModel, ctx: RequestContext) -> None:
        s = streams.settings
        self._streams, self._start, self._model, self._ctx = streams, start, model, ctx
        self._seed = start.seed if start.seed is not None else secrets.randbelow(MAX_SEED - start.num_samples)
        direction = direction_of(model, start)
        self._generation = directed(lambda: model.live(
            start.sample_rate, start.num_samples, self._seed, start.temperature,
            start.lookahead_seconds or s.live_lookahead_seconds, start.chunk_frames or s.live_chunk_frames, direction))
        self._tail: np.ndarray | None = None  # the last frames sent, as many as a continuation token holds
        self._avatar = streams.avatars.animation(model, start.avatar, start.avatar_name, start.bone_map) \
            if streams.avatars else None  # frames in the avatar's joint order
        if streams.avatars is None and (start.avatar or start.avatar_name):
            raise InvalidInput("this server takes no avatars", "avatar")
        self._sample_bytes = pcm_sample_bytes(start.encoding)
        self._partial = b""  # the start of a sample whose other bytes come in the next chunk
        self._received = 0  # samples at the source rate
        self._compute = 0.0
        self._work: Future | None = None
        self._clock = LagClock()
        self._behind = False  # more than live_max_lag_seconds behind: events are taken in, not decoded

    def header(self) -> MotionHeader:
        """What the start knows (on an avatar, its joints); the rest comes with the frames and the end."""
        return avatar_header(self._model_header(), self._avatar)

    def _model_header(self) -> MotionHeader:
        return motion_header(self._ctx.model, self._model.manifest,
                             [self._seed + i for i in range(self._start.num_samples)],
                             styles=self._generation.latents.styles)

    def _complete_header(self) -> MotionHeader:
        """The header at the end: the words the stream used (as sent: a live stream's words are checked,
        never repaired) and its audio's length."""
        words = self._generation.words
        return dataclasses.replace(self.header(), has_words=bool(words), words_format=LIVE_WORDS if words else "",
                                   words=word_dicts(words),
                                   audio_seconds=self._received / self._start.sample_rate,
                                   frames_skipped=self._generation.frames_skipped)

    async def answer(self, events: AsyncIterator[LiveEvent], closing: asyncio.Event) -> AsyncIterator[StreamEvent]:
        idle = self._streams.settings.live_idle_timeout_seconds
        while True:
            asked = time.monotonic()
            event = await _next_event(events, closing, idle)
            self._clock.waited(time.monotonic() - asked)
            if event is _CLOSING:
                for chunk in await self._step(LiveEnd()):
                    yield chunk
                raise ShuttingDown()
            end = event is None or isinstance(event, LiveEnd)  # a client that half-closes has ended too
            for chunk in await self._step(LiveEnd() if end else event):
                yield chunk
            if end:
                frames = self._generation.frames_sent
                self._ctx.frames = frames
                self._ctx.audio_seconds = round(self._received / self._start.sample_rate, 3)
                self._ctx.compute_seconds = round(self._compute, 4)
                tokens = () if self._tail is None else \
                    tuple(self._model.continuation_tokens(self._tail, self._generation.latents))
                yield StreamEnd(frames, self._compute, self._complete_header(), tokens)
                return

    async def _step(self, event: LiveEvent) -> list[FrameChunk]:
        self._work = self._streams.submit(lambda: self._apply(event))
        return await asyncio.wrap_future(self._work)

    def _apply(self, event: LiveEvent) -> list[FrameChunk]:
        """On a live thread: take the event in, decode what it allows."""
        started = time.perf_counter()
        generation = self._generation
        if isinstance(event, LiveAudio):
            generation.add_audio(self._decode(event.data))
        elif isinstance(event, LiveWord):
            try:
                generation.add_word(event.word)
            except WordTimingError as error:
                raise InvalidInput(f"word event: {error}", "word") from None
        else:
            if self._partial:
                raise InvalidInput(f"the audio ends inside a sample: {len(self._partial)} bytes of a "
                                   f"{self._sample_bytes}-byte sample", "audio")
            generation.end()
        if self._falls_behind():  # taking events in costs little; decoding them would fall further behind
            self._compute += time.perf_counter() - started
            return []
        chunks = []
        for c in generation.advance():
            chunks.append(FrameChunk(c.start_frame, self._model.quaternions(
                c.rotations if self._avatar is None else self._avatar.rotations(c.rotations)), c.mode_names()))
            tail = c.rotations if self._tail is None else np.concatenate([self._tail, c.rotations], axis=1)
            self._tail = tail[:, -self._model.continuation_frames:]
        self._compute += time.perf_counter() - started
        return chunks

    def _falls_behind(self) -> bool:
        """Whether the stream is more than live_max_lag_seconds behind its audio's real time; back within
        it, it first skips to the present (LiveGeneration.skip_to_present)."""
        lag = self._clock.lag(self._received / self._start.sample_rate)
        if lag > self._streams.settings.live_max_lag_seconds and not self._generation.speech.ended:
            self._behind = True
        elif self._behind:
            self._behind = False
            self._generation.skip_to_present()
        return self._behind

    def _decode(self, data: bytes) -> np.ndarray:
        data = self._partial + data
        whole = len(data) - len(data) % self._sample_bytes
        self._partial = data[whole:]
        rate = self._start.sample_rate
        try:
            audio = decode_pcm(data[:whole], self._start.encoding, rate, rate)
        except AudioError as error:
            raise InvalidInput(str(error), "audio") from None
        self._received += len(audio)
        limit = self._streams.settings.max_live_seconds
        if self._received > limit * rate:
            raise PayloadTooLarge(f"the live stream's audio is over the limit of {limit:g} s", "audio")
        return audio

    def after_work(self, release: Callable[[], None]) -> None:
        """Once no decoding of this stream is in flight: free what its generation holds, then `release`."""
        def finish() -> None:
            self._generation.close()
            release()

        if self._work is None or self._work.done():
            finish()
        else:
            self._work.add_done_callback(lambda _: finish())


# Taking a queued event takes the event loop up to this long (more on a loaded machine): only waiting past
# it is a client that had not sent the event yet
_LOOP_SECONDS = 0.05


class LagClock:
    """How far a stream's decoding is behind its audio's real time. A client sends audio as it is spoken,
    so an event taken in late shows as audio received lagging the clock: the lag is (now - audio
    seconds received) less the least of it so far, and a client faster than real time is never behind.
    Time spent waiting for the client is not lag (it paused, or sends in larger chunks): each wait,
    less the event loop's own delay, comes off it."""

    def __init__(self, now: Callable[[], float] = time.monotonic) -> None:
        self._now = now
        self._least = math.inf

    def waited(self, seconds: float) -> None:
        """The stream waited `seconds` for its next event (`lag` keeps the lag from going below 0)."""
        self._least += max(0.0, seconds - _LOOP_SECONDS)

    def lag(self, audio_seconds: float) -> float:
        late = self._now() - audio_seconds
        self._least = min(self._least, late)
        return late - self._least


async def _next_event(events: AsyncIterator[LiveEvent], closing: asyncio.Event, idle: float):
    """The next event; None when the client has half-closed, _CLOSING on shutdown; DeadlineExceeded
    after `idle` seconds of nothing."""
    reader = asyncio.ensure_future(anext(events, None))
    closer = asyncio.ensure_future(closing.wait())
    try:
        done, _ = await asyncio.wait({reader, closer}, timeout=idle, return_when=asyncio.FIRST_COMPLETED)
    finally:
        closer.cancel()
    if reader in done:
        return reader.result()
    reader.cancel()
    if closer in done:
        return _CLOSING
    raise DeadlineExceeded(f"the live stream sent nothing for {idle:g} s; send audio (silence too) more often, "
                           "or end the stream")
