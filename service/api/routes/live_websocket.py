"""WebSocket /v1/models/{model}/live: GenerateLive for browsers (service/live_streams.py does the work).

In: a JSON text message `{"type": "start", "encoding": "pcm_s16le" | "pcm_f32le", "sample_rate",
"num_samples", "seed", "temperature", "lookahead_seconds", "chunk_frames"}` first, then binary
messages of PCM in that encoding and `{"type": "word", "word", "start", "end"}` (and optionally `"gesture"`,
a gesture tag) text messages in any
order, then `{"type": "end"}`. Your own character: `"avatar_name"` (and `"bone_map"`) in the start, or
`"avatar": true` there and the avatar file (GLB, VRM or BVH) as the next, binary, message; frames then
come in the avatar's joint order, which the header names.
Out, as JSON text, the header's fields as service/header.py gives them to a live stream's events:
`{"type": "header", model, version, fps, joints, parents, humanoid_bones, seeds}`, then
`{"type": "frames", "start_frame", "samples", "modes"}` (per sample, per frame, per joint a quaternion
w, x, y, z; each frame's speaking mode), then `{"type": "end", "frames", "compute_seconds", has_words,
words, words_format, warnings, audio_seconds}`. A mistake answers `{"type": "error", "error",
"detail", "field", "status"}` (the same error table as REST and gRPC; `status` is the HTTP status)
and closes with code 4000 + that status (4400, 4429, ...).
"""
from __future__ import annotations

import dataclasses
import json
from collections.abc import AsyncIterator

import orjson
from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from bodyformer.speech.bounded_json import JsonRefused, load_json
from bodyformer.speech.words import Word, tag_name
from service.avatars import avatar_fields
from service.errors import InvalidInput, as_service_error, http_status
from service.logs import RequestContext, request_id
from service.header import END, FRAMES, HEADER, MotionHeader, header_fields, header_json
from service.messages import FrameChunk, LiveAudio, LiveEnd, LiveEvent, LiveStart, LiveWord, StreamEnd, rounded_quaternions

router = APIRouter(prefix="/v1/models", tags=["live"])
(FRAMES_FIELD,) = header_fields(FRAMES)  # modes: each frames message's own
MESSAGE_BYTES = 64 * 1024  # a text message: a start, a word or the end is under 1 KB
_START_FIELDS = {"encoding": str, "sample_rate": int, "num_samples": int, "seed": int, "temperature": float,
                 "lookahead_seconds": float, "chunk_frames": int, "continue_from": str, "style": str,
                 "style_strength": float}


@router.websocket("/{model}/live")
async def live(websocket: WebSocket, model: str) -> None:
    """A live stream: speech in as it is spoken, frames out as soon as their lookahead has arrived."""
    await websocket.accept()
    ctx = RequestContext(request_id=request_id(websocket.headers.get("x-request-id")), transport="websocket",
                         method="WEBSOCKET /v1/models/{model}/live")
    dataplane = websocket.app.state.dataplane
    try:
        message = await _json_message(websocket, "start")
        start = to_live_start(model, message)
        if message.get("avatar") is True:
            start = dataclasses.replace(start, avatar=await _avatar_message(websocket))
        async for event in dataplane.generate_live(start, live_events(websocket), ctx):
            await websocket.send_text(orjson.dumps(event_message(event), option=orjson.OPT_SERIALIZE_NUMPY).decode())
    except WebSocketDisconnect:  # the client went away: nothing to answer
        ctx.emit("cancelled", "disconnected")
        return
    except Exception as error:
        service_error = as_service_error(error)
        status = http_status(service_error)
        ctx.emit("error", int(status), service_error.code)
        await websocket.send_text(json.dumps({"type": "error", **service_error.body(), "status": int(status)}))
        await websocket.close(code=4000 + int(status), reason=service_error.code)
        return
    ctx.emit("ok", "end")
    await websocket.close()


async def _avatar_message(websocket: WebSocket) -> bytes:
    """The avatar file a start with "avatar": true is followed by, as one binary message."""
    message = await websocket.receive()
    if message["type"] == "websocket.disconnect":
        raise WebSocketDisconnect(message.get("code", 1000))
    if message.get("bytes") is None:
        raise InvalidInput('a start with "avatar": true is followed by the avatar file as one binary message', "avatar")
    return message["bytes"]


def to_live_start(model: str, message: dict) -> LiveStart:
    """A start message as a LiveStart; InvalidInput naming a field of the wrong type."""
    if message.get("type") != "start":
        raise InvalidInput("a live stream's first message is {\"type\": \"start\", ...}", "type")
    values = {}
    for name, kind in _START_FIELDS.items():
        if message.get(name) is None:
            continue
        value = message[name]
        if isinstance(value, bool) or not isinstance(value, (str,) if kind is str else (int, float)) or \
                kind is int and not float(value).is_integer():
            raise InvalidInput(f"{name} must be a {kind.__name__}; got {value!r}", name)
        values[name] = kind(value)
    return LiveStart(model=model, encoding=values.pop("encoding", "pcm_f32le"),
                     sample_rate=values.pop("sample_rate", None),
                     **avatar_fields(None, message.get("avatar_name"), message.get("bone_map")), **values)


async def live_events(websocket: WebSocket) -> AsyncIterator[LiveEvent]:
    """Binary messages as audio, text messages as words and the end; InvalidInput naming the field."""
    while True:
        message = await websocket.receive()
        if message["type"] == "websocket.disconnect":
            raise WebSocketDisconnect(message.get("code", 1000))
        if message.get("bytes") is not None:
            yield LiveAudio(message["bytes"])
            continue
        event = _parse(websocket, message.get("text") or "")
        if event.get("type") == "word":
            yield LiveWord(_word(event))
        elif event.get("type") == "end":
            yield LiveEnd()
            return
        else:
            raise InvalidInput(f"a live message's type is word or end (audio is binary); got {event.get('type')!r}",
                               "type")


async def _json_message(websocket: WebSocket, expected: str) -> dict:
    message = await websocket.receive()
    if message["type"] == "websocket.disconnect":
        raise WebSocketDisconnect(message.get("code", 1000))
    if message.get("text") is None:
        raise InvalidInput(f"the first message is JSON text ({{\"type\": \"{expected}\", ...}}), not binary", "type")
    return _parse(websocket, message["text"])


def _parse(websocket: WebSocket, text: str) -> dict:
    """A text message as a JSON object within the limits; InvalidInput naming the member at fault."""
    try:
        value = load_json(text, websocket.app.state.settings.json_limits(MESSAGE_BYTES))
    except JsonRefused as error:
        raise InvalidInput(f"a text message must be JSON within the limits: {error}",
                           error.member or "message") from None
    if not isinstance(value, dict):
        raise InvalidInput("a text message must be a JSON object", "message")
    return value


def _word(event: dict) -> Word:
    word, start, end = event.get("word"), event.get("start"), event.get("end")
    if not isinstance(word, str) or not word.strip():
        raise InvalidInput("a word message needs the word's text", "word")
    if not all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in (start, end)):
        raise InvalidInput(f"a word's start and end are seconds; got {start!r} and {end!r}", "word")
    gesture = event.get("gesture")
    if gesture is not None and not isinstance(gesture, str):
        raise InvalidInput(f'a word\'s gesture is a gesture class\'s name or "none"; got {gesture!r}', "word")
    return Word(word, float(start), float(end), tag_name(gesture or ""))


def event_message(event: MotionHeader | FrameChunk | StreamEnd) -> dict:
    """An event as its JSON message: each carries the header's fields service/header.py gives it."""
    if isinstance(event, MotionHeader):
        return {"type": "header", **header_json(event, header_fields(HEADER))}
    if isinstance(event, FrameChunk):
        return {"type": "frames", "start_frame": event.start_frame,
                "samples": rounded_quaternions(event.quaternions),  # [N][t][J][4]
                **({FRAMES_FIELD: event.modes} if event.modes is not None else {})}
    later = header_json(event.header, header_fields(END)) if event.header is not None else {}
    return {"type": "end", "frames": event.frames, "compute_seconds": round(event.compute_seconds, 4), **later,
            "continuations": list(event.continuations)}
