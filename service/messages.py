"""The protocol-neutral request and answer types: the REST routes and the gRPC servicer convert
their wire formats to and from these, and the data plane sees nothing else."""
from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal, get_args

import numpy as np
import orjson

from bodyformer.speech.bounded_json import WORD_LIMITS, JsonLimits
from bodyformer.speech.word_formats import UnknownWordFormat, read_word_timings
from bodyformer.speech.words import Word, WordTimingError, WordTimings
from service.errors import InvalidInput
from service.header import FILE_HEADERS, GLTF_EXTRAS, MotionHeader, header_fields, header_json
from service.registry import ServedModel

if TYPE_CHECKING:
    from bodyformer.runtime.avatar import AvatarAnimation

Encoding = Literal["container", "pcm_s16le", "pcm_f32le"]  # container: WAV, FLAC, OGG or MP3
MAX_SEED = 2**31 - 1  # sample i uses seed + i; kept small enough for every client's integers
# json: quaternion frames; the others are files (bvh, and vrma with several samples, a zip of them)
AnswerFormat = Literal["json", "bvh", "glb", "vrma"]
FORMATS: tuple[str, ...] = get_args(AnswerFormat)
_MEDIA_TYPES = {"bvh": "text/plain; charset=utf-8", "glb": "model/gltf-binary", "vrma": "model/gltf-binary"}
CONTINUATION_HEADER = "X-Continuation"
JSON_DECIMALS = 6  # quaternion components: float32 holds ~7 significant digits (REST's and the WebSocket's JSON)


@dataclass(frozen=True)
class GenerateRequest:
    """The protocol-neutral request both transports build."""

    model: str  # "name", "name@version" or "default"
    audio: bytes
    words: WordTimings | None = None  # as read; the data plane fits them to the audio
    num_samples: int = 1
    seed: int | None = None  # None: the server picks one and reports it
    temperature: float = 1.0
    encoding: Encoding = "container"
    sample_rate: int | None = None  # raw PCM only
    chunk_frames: int | None = None  # streams only; None: settings.stream_chunk_frames
    timeout: float | None = None  # the client's own deadline in seconds (gRPC); None: settings'
    transcript: str | None = None  # instead of words: a plain transcript the data plane aligns to the audio
    # your own character (service.avatars): a GLB, VRM or BVH file, or a name baked into the store, and
    # VRM humanoid bone names -> the avatar's node names, over the bones found
    avatar: bytes | None = None
    avatar_name: str | None = None
    bone_map: dict[str, str] | None = None
    # directing (issue 41, runtime.direction): a previous sample's continuation token to start from,
    # a style by name and how strongly, and "start" to end at the model's start pose
    continue_from: str | None = None
    style: str | None = None
    style_strength: float = 1.0
    end_pose: str | None = None
    style_reference: bytes | None = None  # a motion clip (BVH on the model's skeleton) whose style the samples take


@dataclass(frozen=True)
class LiveStart:
    """A live stream's first event: what a GenerateRequest says, less the audio, which follows."""

    model: str
    encoding: Encoding  # raw PCM only
    sample_rate: int | None
    num_samples: int = 1
    seed: int | None = None
    temperature: float = 1.0
    lookahead_seconds: float | None = None  # None: settings.live_lookahead_seconds
    chunk_frames: int | None = None  # None: settings.live_chunk_frames
    avatar: bytes | None = None  # as GenerateRequest's
    avatar_name: str | None = None
    bone_map: dict[str, str] | None = None
    continue_from: str | None = None  # as GenerateRequest's
    style: str | None = None
    style_strength: float = 1.0


@dataclass(frozen=True)
class LiveAudio:
    data: bytes  # PCM in the start's encoding; a sample may be split across chunks


@dataclass(frozen=True)
class LiveWord:
    word: Word  # seconds from the stream's first sample


@dataclass(frozen=True)
class LiveEnd:
    pass


LiveEvent = LiveAudio | LiveWord | LiveEnd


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
    humanoid_bones: list[str] = field(default_factory=list)  # per joint its VRM 1.0 bone name, "" for none
    gestures: list[str] = field(default_factory=list)  # the classes a word's gesture tag may name, besides "none"
    styles: list[dict] = field(default_factory=list)  # {name, description}: what `style` may name


@dataclass(frozen=True)
class Motion:
    """Every sample of one generation, and the model version that made it, which turns the
    rotations into what an answer carries; a transport only picks which of them to send."""

    header: MotionHeader
    rotations: np.ndarray  # [N, T, J, 3, 3] local joint rotations
    model: ServedModel
    continuations: tuple[str, ...] = ()  # continuations[i]: sample i's token (runtime.direction)
    avatar: AvatarAnimation | None = None  # the motion on the request's avatar (service.avatars), else None

    @cached_property
    def frames(self) -> np.ndarray:
        """[N, T, B, 3, 3] the rotations every answer carries: the model's joints', or on an avatar the
        value of each of its nodes."""
        return self.rotations if self.avatar is None else self.avatar.rotations(self.rotations)

    @cached_property
    def quaternions(self) -> np.ndarray:
        """[N, T, J, 4] (w, x, y, z), w >= 0: the rotations both transports send."""
        return self.model.quaternions(self.frames)

    def json(self) -> bytes:
        """Every sample as REST's JSON answer (and the CLI's --format json): the header's answer fields,
        then `samples`, each with its seed and quaternion frames."""
        quaternions = rounded_quaternions(self.quaternions)
        body = {**header_json(self.header, header_fields()),
                "samples": [{"seed": seed, "style": self.header.styles[i], "continuation": self.continuations[i],
                             "frames": quaternions[i]} for i, seed in enumerate(self.header.seeds)]}
        return orjson.dumps(body, option=orjson.OPT_SERIALIZE_NUMPY)

    def bvh(self, sample: int) -> str:
        """One sample as BVH text on the model's reference skeleton, or on the avatar's hierarchy."""
        if self.avatar is not None:
            return self.avatar.bvh(self.frames[sample])
        return self.model.bvh(self.rotations[sample])

    def extras(self) -> dict:
        """What a glTF answer carries besides the motion (its scene's extras): the speech's words and modes."""
        return header_json(self.header, GLTF_EXTRAS)

    def name(self, suffix: str, seed: int | None = None) -> str:
        """A file's name, the service's for its answers: one sample's (`seed`), else the whole answer's."""
        h = self.header
        if seed is None and len(h.seeds) == 1:
            seed = h.seeds[0]
        samples = f"{len(h.seeds)}-samples" if seed is None else f"seed{seed}"
        return f"{h.model}-v{h.version}-{samples}.{suffix}"

    def files(self, answer_format: str) -> list[tuple[str, bytes]]:
        """The answer's files with their names: one GLB holding an animation per sample, or a BVH or
        VRMA per sample (the names a zip of several holds)."""
        if answer_format == "glb" and self.avatar is not None:  # the user's own file, animated
            seeds = self.header.seeds
            return [(self.name("glb"), self.avatar.glb(self.frames, [self.model.animation_files.name(s) for s in seeds],
                                                       [{"seed": s, **self.extras()} for s in seeds]))]
        if answer_format == "glb":
            return [(self.name("glb"), self.model.glb(self.rotations, self.header.seeds, self.extras()))]
        return [(self.name(answer_format, seed), self._sample_file(answer_format, i))
                for i, seed in enumerate(self.header.seeds)]

    def file(self, answer_format: str) -> AnswerFile:
        """The answer as one file: the GLB, one sample's BVH or VRMA, or a zip of several samples' files."""
        files = self.files(answer_format)
        if len(files) == 1:
            return AnswerFile(files[0][1], _MEDIA_TYPES[answer_format], files[0][0])
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for name, content in files:
                archive.writestr(name, content)
        return AnswerFile(buffer.getvalue(), "application/zip", self.name("zip"))

    def _sample_file(self, answer_format: str, sample: int) -> bytes:
        if answer_format == "bvh":
            return self.bvh(sample).encode()
        if self.avatar is not None and self.avatar.avatar.kind != "vrm":
            raise InvalidInput(f"format=vrma plays on VRM avatars, and this avatar is a {self.avatar.avatar.kind.upper()} "
                               "without a VRM humanoid: ask for format=glb (your own file, animated) or bvh", "format")
        try:
            return self.model.vrma(self.rotations[sample], self.header.seeds[sample], self.extras())
        except ValueError as error:  # a skeleton without the humanoid bones VRM needs
            raise InvalidInput(str(error), "format") from None


@dataclass(frozen=True)
class AnswerFile:
    content: bytes
    media_type: str
    name: str


def file_headers(header: MotionHeader, continuations: tuple[str, ...] = ()) -> dict[str, str]:
    """What a file answer (BVH, GLB, VRMA, zip) cannot say itself, as HTTP headers: the word timings'
    format and repairs, whenever the request had word timings or a transcript, and a one-sample answer's
    continuation token (X-Continuation; several samples' come in JSON or gRPC). The warnings are a
    JSON list with non-ASCII escaped, as a header value must be."""
    headers = {CONTINUATION_HEADER: continuations[0]} if len(continuations) == 1 else {}
    if not header.words_format:
        return headers
    values = {"words_format": header.words_format, "warnings": json.dumps(header.warnings)}
    return headers | {FILE_HEADERS[name]: values[name] for name in FILE_HEADERS}


def rounded_quaternions(quaternions: np.ndarray) -> np.ndarray:
    """Quaternions as the JSON answers write them: float64 rounded to JSON_DECIMALS (rounded in float32,
    each number would print as its float32's 17-digit double, 0.7229200005531311 for 0.72292)."""
    return quaternions.astype(np.float64).round(JSON_DECIMALS)


def answer_format(name: str) -> str:
    """A requested answer format ("" is json), or InvalidInput naming the formats."""
    if name in FORMATS or name == "":
        return name or "json"
    raise InvalidInput(f"format {name!r} is not one of {', '.join(FORMATS)}", "format")


@dataclass(frozen=True)
class FrameChunk:
    """Frames [start_frame, start_frame + t) of every sample, as quaternions [N, t, J, 4]; a live stream's
    also with the speaking mode each of its frames was decoded with (a whole clip's are in its header)."""

    start_frame: int
    quaternions: np.ndarray
    modes: list[str] | None = None


@dataclass(frozen=True)
class StreamEnd:
    frames: int
    compute_seconds: float
    header: MotionHeader | None = None  # a live stream's, complete: what its header could not know yet
    continuations: tuple[str, ...] = ()  # continuations[i]: sample i's token


StreamEvent = MotionHeader | FrameChunk | StreamEnd


def parse_words_field(data: bytes | str, filename: str | None = None, words_format: str | None = None,
                      limits: JsonLimits = WORD_LIMITS) -> WordTimings:
    """Word timings in any supported format (the one named, else detected) within `limits`
    (Settings.json_limits), as InvalidInput(field="words", or "words_format" for an unknown name)
    when unreadable."""
    try:
        return read_word_timings(data, filename, words_format, limits)
    except WordTimingError as error:
        if isinstance(error, UnknownWordFormat):
            raise InvalidInput(str(error), "words_format") from None
        raise words_invalid(error) from None


def words_invalid(error: WordTimingError) -> InvalidInput:
    """The InvalidInput for word timings that cannot be read or do not fit the audio."""
    where = "" if error.index is None else f" (words[{error.index}])"
    return InvalidInput(f"word timings{where}: {error}", "words")
