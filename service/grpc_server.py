"""The gRPC transport: a thin servicer over the data plane, an interceptor for errors and logs,
standard health and reflection. Started and stopped by the FastAPI app's lifespan.
"""
from __future__ import annotations

import asyncio
import contextvars
import logging
from collections.abc import AsyncIterator, Awaitable, Callable
from dataclasses import asdict
from functools import partial

import grpc
import numpy as np
from grpc_health.v1 import health_pb2, health_pb2_grpc
from grpc_health.v1.health import aio as health_aio
from grpc_reflection.v1alpha import reflection

from bodyformer.speech.bounded_json import JsonLimits
from bodyformer.speech.words import EngineWord, Word, WordTimings, tag_name
from service.avatars import avatar_fields
from service.dataplane import DataPlane
from service.errors import InvalidInput, ServiceError, as_service_error, grpc_code
from service.header import END, MotionHeader, header_fields
from service.logs import RequestContext, request_id
from service.messages import (FrameChunk, GenerateRequest, LiveAudio, LiveEnd, LiveEvent, LiveStart, LiveWord, ModelInfo,
                              Motion, StreamEnd, StreamEvent, answer_format, parse_words_field)
from service.protos import gesture_pb2 as pb
from service.protos import gesture_pb2_grpc as pb_grpc
from service.settings import Settings

log = logging.getLogger(__name__)
SERVICE_NAME = pb.DESCRIPTOR.services_by_name["GestureService"].full_name
_ENCODINGS = {pb.AUDIO_ENCODING_UNSPECIFIED: "container", pb.AUDIO_ENCODING_PCM_S16LE: "pcm_s16le",
              pb.AUDIO_ENCODING_PCM_F32LE: "pcm_f32le"}
# The interceptor makes each call's RequestContext; the servicer reads it from here.
_current: contextvars.ContextVar[RequestContext] = contextvars.ContextVar("request_context")


# --- edges: proto <-> data plane types ---------------------------------------------------
def to_request(message, context: grpc.aio.ServicerContext, limits: JsonLimits) -> GenerateRequest:
    """`limits`: on the words_data document (Settings.json_limits). Parsing words_data takes seconds
    at the limits: callers run it off the event loop."""
    encoding = _ENCODINGS.get(message.encoding, f"enum value {message.encoding}")
    return GenerateRequest(
        model=message.model or "default", audio=message.audio,
        words=request_words(message, limits), transcript=message.transcript or None,
        **avatar_fields(message.avatar, message.avatar_name, message.bone_map),
        num_samples=message.num_samples or 1,
        seed=message.seed if message.HasField("seed") else None,
        temperature=message.temperature if message.HasField("temperature") else 1.0,
        encoding=encoding, sample_rate=message.sample_rate or None,
        chunk_frames=message.chunk_frames or None, timeout=context.time_remaining(), **direction_fields(message),
        end_pose=message.end_pose or None, style_reference=message.style_reference or None)


def direction_fields(message) -> dict:
    """A GenerateRequest's or LiveStart's continue_from, style and style_strength (issue 41)."""
    return {"continue_from": message.continue_from or None, "style": message.style or None,
            "style_strength": message.style_strength if message.HasField("style_strength") else 1.0}


def request_words(message, limits: JsonLimits) -> WordTimings | None:
    """A GenerateRequest's word timings: its Word messages, or a speech engine's output in words_data."""
    if message.words and message.words_data:
        raise InvalidInput("send words or words_data, not both", "words_data")
    if message.words_data:
        return parse_words_field(message.words_data, None, message.words_format or None, limits)
    if message.words:
        return WordTimings("grpc-words", tuple(EngineWord(w.word, w.start, w.end, gesture=tag_name(w.gesture))
                                               for w in message.words))
    return None


def model_message(info: ModelInfo):
    values = asdict(info)
    values["limits"] = pb.Limits(**values["limits"])
    values["versions"] = [pb.VersionStatus(**v) for v in values["versions"]]
    values["styles"] = [pb.Style(**v) for v in values["styles"]]
    return pb.ModelInfo(**values)


def frames(quaternions: np.ndarray, start_frame: int, fps: float) -> list:
    """[t, J, 4] quaternions of one sample -> Frame messages with their time codes."""
    return [pb.Frame(index=start_frame + i, time=(start_frame + i) / fps,
                     rotations=[pb.Quaternion(w=q[0], x=q[1], y=q[2], z=q[3]) for q in frame])
            for i, frame in enumerate(quaternions.tolist())]


def header_values(header: MotionHeader, names: tuple[str, ...]) -> dict:
    """The named header fields (service/header.py) as the keyword arguments of a gRPC message: every
    message that carries a header field has it under the same name."""
    values = {name: getattr(header, name) for name in names}
    if "words" in values:
        values["words"] = [pb.Word(**word) for word in values["words"]]
    return values


def generate_response(motion: Motion):
    header = motion.header
    return pb.GenerateResponse(**header_values(header, header_fields()), samples=[
        pb.Sample(seed=seed, frames=frames(motion.quaternions[i], 0, header.fps), style=header.styles[i],
                  continuation=motion.continuations[i])
        for i, seed in enumerate(header.seeds)])


def file_response(motion: Motion, answer_format: str):
    """format bvh, glb or vrma: the answer as a file, as REST sends it; samples without frames."""
    answer = motion.file(answer_format)
    header = motion.header
    return pb.GenerateResponse(**header_values(header, header_fields()), file=answer.content,
                               file_name=answer.name, samples=[
                                   pb.Sample(seed=seed, style=header.styles[i], continuation=motion.continuations[i])
                                   for i, seed in enumerate(header.seeds)])


class GestureServicer(pb_grpc.GestureServiceServicer):
    def __init__(self, dataplane: DataPlane) -> None:
        self.dataplane = dataplane
        self._words_limits = dataplane.settings.json_limits()

    async def ListModels(self, request, context):
        return pb.ListModelsResponse(models=[model_message(m) for m in self.dataplane.list_models()])

    async def GetModel(self, request, context):
        return model_message(self.dataplane.model_info(request.model or "default"))

    async def Generate(self, request, context):
        chosen = answer_format(request.format)
        encode = generate_response if chosen == "json" else partial(file_response, answer_format=chosen)
        generate_request = await asyncio.to_thread(to_request, request, context, self._words_limits)
        return await self.dataplane.generate(generate_request, _current.get(), encode)

    async def GenerateStream(self, request, context):
        generate_request = await asyncio.to_thread(to_request, request, context, self._words_limits)
        async for response in stream_responses(self.dataplane.generate_stream(generate_request, _current.get())):
            yield response

    async def GenerateLive(self, request_iterator, context):
        first = await anext(request_iterator, None)
        if first is None or first.WhichOneof("event") != "start":
            raise InvalidInput("a live stream's first event must be `start` (a LiveStart)", "start")
        events = live_events(request_iterator)
        async for response in stream_responses(self.dataplane.generate_live(to_live_start(first.start), events,
                                                                            _current.get())):
            yield response


def to_live_start(message) -> LiveStart:
    return LiveStart(
        model=message.model or "default", encoding=_ENCODINGS.get(message.encoding, f"enum value {message.encoding}"),
        **avatar_fields(message.avatar, message.avatar_name, message.bone_map),
        sample_rate=message.sample_rate or None, num_samples=message.num_samples or 1,
        seed=message.seed if message.HasField("seed") else None,
        temperature=message.temperature if message.HasField("temperature") else 1.0,
        lookahead_seconds=message.lookahead_seconds or None, chunk_frames=message.chunk_frames or None,
        **direction_fields(message))


async def live_events(requests) -> AsyncIterator[LiveEvent]:
    """The LiveRequests after the start as data plane events; InvalidInput naming the field at fault."""
    async for request in requests:
        kind = request.WhichOneof("event")
        if kind == "audio":
            yield LiveAudio(request.audio)
        elif kind == "word":
            if not request.word.word.strip():
                raise InvalidInput("a word event needs the word's text", "word")
            word = request.word
            yield LiveWord(Word(word.word, word.start, word.end, tag_name(word.gesture)))
        elif kind == "end":
            yield LiveEnd()
            return
        elif kind == "start":
            raise InvalidInput("a live stream has one `start`, its first event", "start")
        else:
            raise InvalidInput("a LiveRequest sets one of start, audio, word or end", "event")


async def stream_responses(events: AsyncIterator[StreamEvent]):
    """A stream's header, chunks and end as GenerateStreamResponses (GenerateStream and GenerateLive). A live
    header's fields that are not known yet are empty, which on the wire is the same as absent; its chunks
    and end carry them (service/header.py)."""
    fps = 0.0
    async for event in events:
        if isinstance(event, MotionHeader):
            fps = event.fps
            yield pb.GenerateStreamResponse(header=pb.StreamHeader(**header_values(event, header_fields(stream=True))))
        elif isinstance(event, FrameChunk):
            for sample, quaternions in enumerate(event.quaternions):
                yield pb.GenerateStreamResponse(chunk=pb.MotionChunk(
                    sample=sample, frames=frames(quaternions, event.start_frame, fps), modes=event.modes or ()))
        elif isinstance(event, StreamEnd):
            later = header_values(event.header, header_fields(END)) if event.header is not None else {}
            yield pb.GenerateStreamResponse(status=pb.StreamStatus(
                code=grpc.StatusCode.OK.value[0], message="OK", frames=event.frames,
                compute_seconds=event.compute_seconds, continuations=event.continuations, **later))


class ServiceInterceptor(grpc.aio.ServerInterceptor):
    """Per call of GestureService: the request id (x-request-id metadata, echoed back), one log
    line, and every error turned into its gRPC code by the table in service/errors.py."""

    async def intercept_service(self, continuation, details):
        handler = await continuation(details)
        if handler is None or not details.method.startswith(f"/{SERVICE_NAME}/"):
            return handler
        method = details.method
        if handler.unary_unary is not None:
            inner = handler.unary_unary

            async def unary(request, context):
                ctx = await _begin(method, context)
                try:
                    response = await inner(request, context)
                except BaseException as error:
                    await _fail(ctx, context, error)
                ctx.emit("ok", grpc.StatusCode.OK.name)
                return response

            return grpc.unary_unary_rpc_method_handler(unary, handler.request_deserializer,
                                                       handler.response_serializer)
        # a server stream answers one request (GenerateStream) or a stream of them (GenerateLive)
        inner_stream = handler.stream_stream or handler.unary_stream

        async def stream(request_or_iterator, context):
            ctx = await _begin(method, context)
            try:
                async for response in inner_stream(request_or_iterator, context):
                    yield response
            except BaseException as error:
                await _fail(ctx, context, error)
            ctx.emit("ok", grpc.StatusCode.OK.name)

        make_handler = grpc.stream_stream_rpc_method_handler if handler.stream_stream else \
            grpc.unary_stream_rpc_method_handler
        return make_handler(stream, handler.request_deserializer, handler.response_serializer)


async def _begin(method: str, context: grpc.aio.ServicerContext) -> RequestContext:
    client_id = dict(context.invocation_metadata() or ()).get("x-request-id")
    ctx = RequestContext(request_id=request_id(client_id), transport="grpc", method=method)
    _current.set(ctx)
    await context.send_initial_metadata((("x-request-id", ctx.request_id),))
    return ctx


async def _fail(ctx: RequestContext, context: grpc.aio.ServicerContext, error: BaseException) -> None:
    if isinstance(error, asyncio.CancelledError):  # the client went away or its deadline passed
        ctx.emit("cancelled", grpc.StatusCode.CANCELLED.name)
        raise error
    if not isinstance(error, Exception):
        raise error
    if not isinstance(error, ServiceError):
        log.error("internal error in %s (request %s)", ctx.method, ctx.request_id, exc_info=error)
    service_error = as_service_error(error)
    code = grpc_code(service_error)
    ctx.emit("error", code.name, service_error.code)
    trailing = tuple((f"bodyformer-{k}", v) for k, v in service_error.body().items())
    await context.abort(code, service_error.detail, trailing_metadata=trailing)


class ReadinessHealthServicer(health_aio.HealthServicer):
    """grpc.health.v1.Health whose Check reads the readiness at call time, so it agrees with the REST
    ready path at every moment; Watch streams the pushed updates, which follow a loop hop behind."""

    def __init__(self, refresh: Callable[[], Awaitable[None]]) -> None:
        super().__init__()
        self._refresh = refresh

    async def Check(self, request: health_pb2.HealthCheckRequest, context) -> health_pb2.HealthCheckResponse:
        await self._refresh()
        return await super().Check(request, context)


class GrpcServer:
    """grpc.aio server with GestureService, Health and reflection; health follows readiness."""

    def __init__(self, dataplane: DataPlane, settings: Settings) -> None:
        self.dataplane = dataplane
        self.settings = settings
        limit = settings.max_body_bytes + 256 * 1024  # the audio and an avatar, with room for words and parameters
        self.server = grpc.aio.server(interceptors=[ServiceInterceptor()], options=[
            ("grpc.max_receive_message_length", limit),
            ("grpc.max_send_message_length", settings.grpc_max_send_bytes),
        ])
        pb_grpc.add_GestureServiceServicer_to_server(GestureServicer(dataplane), self.server)
        self.health = ReadinessHealthServicer(self._update_health)
        health_pb2_grpc.add_HealthServicer_to_server(self.health, self.server)
        reflection.enable_server_reflection(
            (SERVICE_NAME, health_pb2.DESCRIPTOR.services_by_name["Health"].full_name, reflection.SERVICE_NAME),
            self.server)
        self.port = 0
        self._loop: asyncio.AbstractEventLoop | None = None

    async def start(self) -> int:
        self.port = self.server.add_insecure_port(f"{self.settings.grpc_host}:{self.settings.grpc_port}")
        if self.port == 0:
            raise RuntimeError(f"cannot listen for gRPC on {self.settings.grpc_host}:{self.settings.grpc_port}")
        self._loop = asyncio.get_running_loop()
        self.dataplane.on_change(self._readiness_changed)
        await self._update_health()
        await self.server.start()
        return self.port

    def _readiness_changed(self) -> None:
        # Called from the loop, a worker thread or uvicorn's signal handler: hop onto the loop.
        if self._loop is not None and not self._loop.is_closed():
            self._loop.call_soon_threadsafe(lambda: asyncio.ensure_future(self._update_health()))

    async def _update_health(self) -> None:
        serving, not_serving = health_pb2.HealthCheckResponse.SERVING, health_pb2.HealthCheckResponse.NOT_SERVING
        ready, _ = self.dataplane.ready()
        for service in ("", SERVICE_NAME):
            await self.health.set(service, serving if ready else not_serving)
        for info in self.dataplane.list_models():  # per model too, as "bodyformer.v1.GestureService/<model>"
            await self.health.set(f"{SERVICE_NAME}/{info.name}", serving if ready and info.ready else not_serving)

    async def stop(self, grace: float) -> None:
        """Refuse new calls, let calls in flight (streams included) finish within `grace`."""
        await self.health.enter_graceful_shutdown()
        await self.server.stop(grace)

