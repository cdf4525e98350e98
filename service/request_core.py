"""The request core: one GenerateRequest on one model version, from its audio to its Motion.

The data plane runs it on an inference thread for REST and gRPC (after its checks, admission and
lease), and `bodyformer generate` runs it in its own process, so every way in decodes, repairs the
word timings, computes the features, builds the header and samples the same way, and gives the
same bytes for the same request and seed:

  decode audio -> fit the word timings to it (or align the transcript) -> features -> direction
  (continuation, style, end pose: runtime.direction) -> header -> sample (all at once, or in chunks
  for a stream) -> each sample's continuation token.

Client mistakes are InvalidInput naming the field.
"""
from __future__ import annotations

import secrets

import numpy as np

from bodyformer.runtime.avatar import AvatarAnimation
from bodyformer.runtime.direction import END_POSES, Direction, DirectionError
from bodyformer.speech.align import AlignmentError, TranscriptAligner, words_for_audio
from bodyformer.speech.audio import AudioError, decode_audio, decode_pcm
from bodyformer.speech.features import SpeechFeatures
from bodyformer.speech.gesture_tags import GestureTagError
from bodyformer.speech.words import WordTimingError
from service.avatars import Avatars, avatar_header
from service.errors import InvalidInput
from service.header import MotionHeader, motion_header
from service.messages import MAX_SEED, GenerateRequest, LiveStart, Motion, words_invalid
from service.registry import ServedModel


class RequestCore:
    """`max_audio_seconds`: longer audio is refused (None: no limit). Thread-safe: one serves every
    inference thread."""

    def __init__(self, max_audio_seconds: float | None, avatars: Avatars | None = None) -> None:
        self.max_audio_seconds = max_audio_seconds
        self.avatars = avatars  # None: requests with an avatar are refused
        self._aligner = TranscriptAligner()  # for requests with a transcript instead of word timings

    def prepare(self, model: ServedModel, name: str, request: GenerateRequest
                ) -> tuple[SpeechFeatures, MotionHeader, Direction]:
        """Decode, fit the word timings to the audio (or align the transcript to it), compute the
        features, read the direction: (features, header, direction). `name` is the store's name for
        the model."""
        manifest = model.manifest
        audio = self._decode(request, manifest.audio_rate)
        seconds = len(audio) / manifest.audio_rate
        try:
            fitted = words_for_audio(audio, manifest.audio_rate, request.words, request.transcript, self._aligner)
            features = model.features(audio, fitted.words if fitted else None)
        except AlignmentError as error:
            raise InvalidInput(str(error), "transcript") from None
        except GestureTagError as error:  # a tag on a word of the timings, or of the transcript
            raise InvalidInput(f"gesture: {error}", "transcript" if request.transcript is not None else "words") from None
        except WordTimingError as error:
            raise words_invalid(error) from None
        if len(features.features) == 0:
            raise InvalidInput(f"audio is {seconds:.3f} s long: shorter than one motion frame", "audio")
        seed = request.seed if request.seed is not None else secrets.randbelow(MAX_SEED - request.num_samples)
        seeds = [seed + i for i in range(request.num_samples)]
        direction = direction_of(model, request)
        styles = directed(lambda: model.latents(request.num_samples, seed, request.temperature, direction)).styles
        return features, motion_header(name, manifest, seeds, seconds, features, fitted, styles), direction

    def generate(self, model: ServedModel, name: str, request: GenerateRequest) -> Motion:
        """Every sample at once, each with its continuation token."""
        avatar = self.avatar(model, request)  # before any work: a bad avatar costs nothing
        features, header, direction = self.prepare(model, name, request)
        generation = model.generate(features, request.num_samples, header.seeds[0], request.temperature, direction)
        tokens = model.continuation_tokens(generation.rotations, generation.latents)
        return Motion(avatar_header(header, avatar), generation.rotations, model, tuple(tokens), avatar=avatar)

    def avatar(self, model: ServedModel, request: GenerateRequest | LiveStart) -> AvatarAnimation | None:
        """The model's motion on the request's avatar, None for a request without one."""
        if self.avatars is None:
            if request.avatar or request.avatar_name:
                raise InvalidInput("this server takes no avatars", "avatar")
            return None
        return self.avatars.animation(model, request.avatar, request.avatar_name, request.bone_map)

    def _decode(self, request: GenerateRequest, rate: int) -> np.ndarray:
        limit = self.max_audio_seconds
        try:
            if request.encoding == "container":
                return decode_audio(request.audio, rate, limit)
            return decode_pcm(request.audio, request.encoding, request.sample_rate, rate, limit)
        except AudioError as error:
            raise InvalidInput(str(error), "audio") from None


def direction_of(model: ServedModel, request: GenerateRequest | LiveStart) -> Direction:
    """A request's direction on `model`: its continuation token read and checked against the model
    version; InvalidInput naming the field at fault."""
    end_pose = getattr(request, "end_pose", None)
    if end_pose is not None and end_pose not in END_POSES:
        raise InvalidInput(f"end_pose {end_pose!r} is not one of {', '.join(END_POSES)}", "end_pose")
    continuation = directed(lambda: model.continuation(request.continue_from)) if request.continue_from else None
    reference = getattr(request, "style_reference", None)
    if reference and request.style is not None:
        raise InvalidInput("send style or style_reference, not both", "style_reference")
    latent = directed(lambda: model.style_latent(reference)) if reference else None
    return Direction(continuation, request.style, request.style_strength, end_pose, latent)


def directed(call):
    """`call()`, its DirectionError as InvalidInput naming the field."""
    try:
        return call()
    except DirectionError as error:
        raise InvalidInput(str(error), error.field) from None
