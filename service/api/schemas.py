"""Pydantic models of the REST API: every route's response model, and the generate parameters."""
from __future__ import annotations

from dataclasses import asdict
from typing import Any, Literal, get_type_hints

from pydantic import BaseModel, ConfigDict, Field, create_model

from service.header import MotionHeader, field_doc, header_fields
from service.messages import AnswerFormat, ModelInfo


class ErrorBody(BaseModel):
    error: str = Field(description="machine-readable kind, e.g. invalid_input, model_not_found")
    detail: str
    field: str | None = Field(None, description="the request field at fault, where there is one")


class Limits(BaseModel):
    max_audio_seconds: float
    max_num_samples: int
    max_request_bytes: int
    request_timeout_seconds: float


class VersionStatus(BaseModel):
    version: int
    state: Literal["LOADING", "READY", "UNAVAILABLE", "UNLOADED"]
    reason: str


class Style(BaseModel):
    name: str
    description: str = Field(description="one line on what the style looks like")


class ModelOut(BaseModel):
    model_config = ConfigDict(protected_namespaces=())

    name: str
    version: int = Field(description="the version a request without one gets; 0 when none is ready")
    ready: bool
    reason: str = Field(description="why the model is not ready; empty when it is")
    is_default: bool
    fps: float
    audio_rate: int
    joints: list[str]
    parents: list[int] = Field(description="parent index of each joint; -1 for the root")
    humanoid_bones: list[str] = Field(description='each joint\'s VRM 1.0 humanoid bone name ("hips", "leftUpperArm", '
                                                  '...); "" for a joint with none')
    limits: Limits
    versions: list[VersionStatus]
    licence: str
    training_data: str
    gestures: list[str] = Field(description='the gesture classes a word\'s `gesture` tag may name (besides "none"); '
                                            'empty for a version without gesture tags')
    styles: list[Style] = Field(description="the styles `style` may name; empty for a version exported before "
                                            "styles had names")


def model_out(info: ModelInfo) -> ModelOut:
    return ModelOut.model_validate(asdict(info))


class ModelList(BaseModel):
    models: list[ModelOut]


class Live(BaseModel):
    live: bool


class Ready(BaseModel):
    ready: bool
    reason: str = ""


class ModelReady(BaseModel):
    name: str
    ready: bool
    reason: str = ""


class GenerateParams(BaseModel):
    """The generate parameters, from multipart form fields or the JSON body."""

    model_config = ConfigDict(extra="forbid")

    num_samples: int = Field(1, description="how many different gesture sequences to sample")
    seed: int | None = Field(None, description="sample i uses seed + i; absent: the server picks one")
    temperature: float = Field(1.0, description="scale of the prior's noise")
    format: AnswerFormat = Field("json", description="bvh: one sample's BVH file, or a zip of them; glb: glTF 2.0 "
                                                    "binary, one animation per sample; vrma: VRM Animation 1.0 "
                                                    "(humanoid bone names), a zip of them for several samples")
    encoding: Literal["container", "pcm_s16le", "pcm_f32le"] = Field(
        "container", description="container: WAV/FLAC/OGG/MP3; or raw little-endian mono PCM")
    sample_rate: int | None = Field(None, description="raw PCM only")
    words_format: str | None = Field(None, description="the format of `words` where detection could be wrong "
                                                       "(e.g. json-milliseconds); absent: detected")
    transcript: str | None = Field(None, description="instead of `words`: the plain text spoken, which the server "
                                                     "aligns to the audio")
    avatar_name: str | None = Field(None, description="instead of an `avatar` file: an avatar baked into the server's "
                                                      "store (GET /v1/avatars lists them)")
    bone_map: dict[str, str] | str | None = Field(None, description="with an avatar, JSON: VRM humanoid bone names to "
                                                                    "the avatar's node names, over the bones found, "
                                                                    'e.g. {"leftHand": "hand_l"}')
    continue_from: str | None = Field(None, description="a previous answer's `samples[i].continuation` (or its "
                                                        "X-Continuation header): start from that sample's last frames, "
                                                        "keeping its style")
    style: str | None = Field(None, description="draw from this style's part of the prior: a name of the model's "
                                                "`styles`")
    style_strength: float = Field(1.0, description="0 to 1: how far each draw moves from the whole prior towards "
                                                   "`style`")
    end_pose: Literal["start"] | None = Field(None, description="start: end at the model's start pose, so the clip "
                                                                "can be cut and looped there")


class GenerateJSON(GenerateParams):
    """`application/json` body, for clients that cannot send multipart."""

    audio_base64: str = Field(description="the audio file (or raw PCM), base64-encoded")
    avatar_base64: str | None = Field(None, description="your avatar (GLB, VRM or BVH), base64-encoded: the answer "
                                                        "is on its skeleton")
    style_reference_base64: str | None = Field(None, description="a motion clip whose style the samples take "
                                                                 "(a BVH on the model's skeleton), base64-encoded")
    words: Any = Field(None, description='word timings: [{"word", "start", "end"}] in seconds, '
                                         '{"words": [...]}, or the text of any supported format')


class GenerateMultipart(GenerateParams):
    """multipart/form-data body (documentation only: the route reads the form itself)."""

    audio: bytes = Field(json_schema_extra={"format": "binary"})
    words: bytes | str | None = Field(None, json_schema_extra={"format": "binary"},
                                      description="word timings: a file (JSON, TSV, TextGrid) or JSON text")
    avatar: bytes | None = Field(None, json_schema_extra={"format": "binary"},
                                 description="your avatar (GLB, VRM or BVH): the answer is on its skeleton, and "
                                             "format=glb is your own file with one animation a sample added")
    style_reference: bytes | None = Field(None, json_schema_extra={"format": "binary"},
                                          description="a motion clip whose style the samples take, instead of "
                                                      "`style`: a BVH holding the model's joints, at any frame rate")


class Sample(BaseModel):
    seed: int
    style: str = Field(description='the style the sample drew; "" where the model names none')
    continuation: str = Field(description="send it as the next request's `continue_from` to go on from this "
                                          "sample's last frame")
    frames: list[list[list[float]]] = Field(description="[frame][joint] -> quaternion [w, x, y, z]")


class WordOut(BaseModel):
    word: str
    start: float
    end: float
    gesture: str | None = Field(None, description="the word's gesture tag, where it had one")


def _answer_model() -> type[BaseModel]:
    """The JSON answer's model, made from the header's one definition (service/header.py), field by
    field with its type and description, then `samples`: what Motion.json writes, and what the
    header test validates real answers against."""
    hints = get_type_hints(MotionHeader)
    types = {**hints, "words": list[WordOut], "modes": list[Literal["NS", "SS", "LS"]]}
    header = {name: (types[name], Field(description=field_doc(name))) for name in header_fields()}
    return create_model("GenerateOut", __config__=ConfigDict(protected_namespaces=(), extra="forbid"), **header,
                        samples=(list[Sample], ...))


GenerateOut = _answer_model()
