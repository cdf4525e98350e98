"""POST /v1/models/{model}/generate: speech in, gesture sequences out (JSON, BVH, GLB or VRMA files).

The body is multipart (`audio` file, optional `words` file or JSON text, and the parameters as
form fields) or JSON with the audio in base64; the route reads it itself, since FastAPI cannot
declare one route with both, and documents both in the OpenAPI schema.
"""
from __future__ import annotations

import base64
import binascii
import json
from functools import partial

from fastapi import APIRouter, Request, Response
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile

from bodyformer.speech.bounded_json import JsonRefused, load_json
from bodyformer.speech.words import WordTimings
from service.api.deps import ContextDep, DataPlaneDep, get_settings, parse_params
from service.api.schemas import ErrorBody, GenerateJSON, GenerateMultipart, GenerateOut, GenerateParams
from service.avatars import parse_bone_map
from service.errors import InvalidInput
from service.header import FILE_HEADERS, field_doc
from service.messages import GenerateRequest, Motion, file_headers, parse_words_field

router = APIRouter(prefix="/v1/models", tags=["generate"])

_ERRORS = {status: {"model": ErrorBody} for status in (400, 404, 413, 429, 503, 504)}
_WORD_TIMING_HEADERS = {  # on every answer with word timings or a transcript, whatever its format
    header: {"description": field_doc(name) + ("; a JSON list, non-ASCII escaped" if name == "warnings" else ""),
             "schema": {"type": "string"}}
    for name, header in FILE_HEADERS.items()}
_BODY_DOC = {"requestBody": {"required": True, "content": {
    "multipart/form-data": {"schema": GenerateMultipart.model_json_schema()},
    "application/json": {"schema": GenerateJSON.model_json_schema()},
}}}


@router.post("/{model}/generate", response_model=GenerateOut, openapi_extra=_BODY_DOC,
             responses={**_ERRORS, 200: {"content": {"application/json": {}, "text/plain": {}, "model/gltf-binary": {},
                                                     "application/zip": {}},
                                         "description": "JSON motion; with format=bvh a BVH file or a zip of them, "
                                                        "glb one glTF binary, vrma a VRM Animation or a zip of them",
                                         "headers": _WORD_TIMING_HEADERS}},
             summary="Generate gesture sequences for speech audio")
async def generate(model: str, request: Request, dataplane: DataPlaneDep, ctx: ContextDep) -> Response:
    """`model` is a name, `name@version` (e.g. `demo@11`) or `default`."""
    params, audio, words, avatar, reference = await _read_body(request)
    generate_request = GenerateRequest(
        model=model, audio=audio, words=words, num_samples=params.num_samples, seed=params.seed,
        temperature=params.temperature, encoding=params.encoding, sample_rate=params.sample_rate,
        avatar=avatar, avatar_name=params.avatar_name, bone_map=parse_bone_map(params.bone_map),
        transcript=params.transcript, continue_from=params.continue_from, style=params.style,
        style_strength=params.style_strength, end_pose=params.end_pose, style_reference=reference)
    encode = _encode_json if params.format == "json" else partial(_encode_file, answer_format=params.format)
    (content, media_type, filename), motion = await dataplane.generate(
        generate_request, ctx, lambda motion: (encode(motion), motion))
    headers = file_headers(motion.header, motion.continuations if filename else ())
    if filename:
        headers["Content-Disposition"] = f'attachment; filename="{filename}"'
    return Response(content, media_type=media_type, headers=headers)


async def _read_body(request: Request) -> tuple[GenerateParams, bytes, WordTimings | None, bytes | None, bytes | None]:
    """The parameters, the audio, the word timings, the avatar file and the style reference clip."""
    content_type = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if content_type == "multipart/form-data":
        return await _read_multipart(request)
    if content_type == "application/json":
        return await _read_json(request)
    raise InvalidInput(f"send multipart/form-data or application/json, not {content_type or 'no content type'!r}",
                       "content-type")


async def _read_multipart(request: Request
                          ) -> tuple[GenerateParams, bytes, WordTimings | None, bytes | None, bytes | None]:
    # a text field (`words`, `transcript`) may be as large as the body: the field's own check names it
    form = await request.form(max_part_size=get_settings(request).max_request_bytes)
    audio = form.get("audio")
    if not isinstance(audio, UploadFile):
        raise InvalidInput("multipart field 'audio' must be a file", "audio")
    fields = {k: v for k, v in form.items() if k not in ("audio", "words", "avatar", "style_reference") and v != ""}
    avatar, reference = form.get("avatar"), form.get("style_reference")
    if avatar is not None and not isinstance(avatar, UploadFile):
        raise InvalidInput("multipart field 'avatar' must be a file (a GLB, VRM or BVH)", "avatar")
    if reference is not None and not isinstance(reference, UploadFile):
        raise InvalidInput("multipart field 'style_reference' must be a file (a BVH)", "style_reference")
    params = parse_params(GenerateParams, fields)
    words, limits = form.get("words"), get_settings(request).json_limits()
    # parsing a large words document takes seconds at the limits: off the event loop, so other
    # requests and the health probes go on meanwhile
    if isinstance(words, UploadFile):
        words = await run_in_threadpool(parse_words_field, await words.read(), words.filename, params.words_format,
                                        limits)
    elif words:
        words = await run_in_threadpool(parse_words_field, words, None, params.words_format, limits)
    return (params, await audio.read(), words or None, await avatar.read() if avatar else None,
            await reference.read() if reference else None)


async def _read_json(request: Request) -> tuple[GenerateParams, bytes, WordTimings | None, bytes | None, bytes | None]:
    settings = get_settings(request)
    try:
        body = await run_in_threadpool(load_json, await request.body(), settings.json_limits(settings.max_body_bytes))
    except JsonRefused as error:  # named by the member it is in, where that is a field
        field = error.member if error.member in GenerateJSON.model_fields else "body"
        where = "the JSON body" if field == "body" else f"the JSON body's {field!r}"
        raise InvalidInput(f"{where}: {error}", field) from None
    if not isinstance(body, dict):
        raise InvalidInput("the JSON body must be an object with 'audio_base64'", "body")
    params = parse_params(GenerateJSON, body)
    try:
        audio = base64.b64decode(params.audio_base64, validate=True)
    except (binascii.Error, ValueError):
        raise InvalidInput("audio_base64 is not valid base64", "audio_base64") from None
    avatar, reference = (_base64_field(params, name) for name in ("avatar_base64", "style_reference_base64"))
    words = params.words
    if words is not None:  # a structure goes through the same parser as a file's text
        words = await run_in_threadpool(parse_words_field, words if isinstance(words, str) else json.dumps(words),
                                        None, params.words_format, settings.json_limits())
    return (GenerateParams(**params.model_dump(include=set(GenerateParams.model_fields))), audio, words or None, avatar,
            reference)


def _base64_field(params: GenerateJSON, name: str) -> bytes | None:
    """An optional base64 field of the JSON body, decoded; InvalidInput naming it."""
    value = getattr(params, name)
    try:
        return base64.b64decode(value, validate=True) if value else None
    except (binascii.Error, ValueError):
        raise InvalidInput(f"{name} is not valid base64", name) from None


# Encoders run on the inference thread (they get the finished Motion): (content, media type, file name).
def _encode_json(motion: Motion) -> tuple[bytes, str, None]:
    return motion.json(), "application/json", None


def _encode_file(motion: Motion, answer_format: str) -> tuple[bytes, str, str]:
    answer = motion.file(answer_format)
    return answer.content, answer.media_type, answer.name
