"""The answer's header: the one definition of its fields, the one place it is built, and when each
field is known. Every transport renders it from here (as service/errors.py's table is read for
errors): REST JSON, the WebSocket and glTF extras through `header_json`, gRPC through
grpc_server.header_values, file answers over REST also through the HTTP headers of `FILE_HEADERS`.

Every field has a scope and a moment (a field's metadata):
- scope `answer`: in every whole answer, REST JSON's top level and gRPC's GenerateResponse, and in
  every stream header; scope `stream`: only in stream headers (a whole answer holds its samples,
  each with its seed, and all of its frames).
- moment: a whole clip (REST, gRPC Generate and GenerateStream) knows every field before its first
  frame, so its header carries them all. A live stream (GenerateLive, the WebSocket) starts before
  its audio and words have arrived: its header carries only the fields whose moment is `header`;
  `frames`: each frames event carries the value for its own frames (the speaking mode each frame was
  decoded with); `end`: the end event carries them, once every word is in. `total_frames` is never
  sent live (0 in the header): the end event's `frames` counts the frames.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, fields, replace
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from bodyformer.runtime.manifest import ModelManifest
    from bodyformer.speech.features import SpeechFeatures
    from bodyformer.speech.words import FittedWords

ANSWER, STREAM = "answer", "stream"  # scopes
WHOLE, HEADER, FRAMES, END = "whole", "header", "frames", "end"  # moments: a whole clip's, and a live stream's events
# file answers (BVH, GLB, VRMA, zip) over REST: HTTP headers for what the file itself cannot hold,
# sent whenever the request had word timings or a transcript
FILE_HEADERS = {"words_format": "X-Words-Format", "warnings": "X-Word-Timing-Warnings"}
# and in a glTF answer (GLB, VRMA) itself, its scene's extras (in this order, which its bytes keep)
GLTF_EXTRAS = ("model", "version", "fps", "has_words", "words", "modes")


def _field(doc: str, scope: str = ANSWER, live: str | None = HEADER) -> Any:
    return field(metadata={"doc": doc, "scope": scope, "live": live})


@dataclass(frozen=True)
class MotionHeader:
    """What a client needs besides the frames. The field order is REST JSON's."""

    model: str = _field("the model's name in the store")
    version: int = _field("the model version that made the motion")
    fps: float = _field("frames per second")
    joints: list[str] = _field("joint names, in the order of each frame's rotations")
    parents: list[int] = _field("parent index of each joint; -1 for the root")
    humanoid_bones: list[str] = _field('each joint\'s VRM 1.0 humanoid bone name ("hips", "leftUpperArm", ...); '
                                       '"" for a joint with none')
    has_words: bool = _field("false when the request carried no word timings (modes then come from voice activity)",
                             live=END)
    modes: list[str] = _field("speaking mode of each frame: NS, SS or LS (from the words, else voice activity)",
                              live=FRAMES)
    words: list[dict] = _field("the word timings the features used, in seconds: {word, start, end}, and `gesture` "
                               "where the word was tagged", live=END)
    words_format: str = _field('the format the word timings were read from ("transcript": aligned by the server); '
                               'empty without words', live=END)
    warnings: list[str] = _field("what was repaired in the word timings, one line each", live=END)
    seeds: list[int] = _field("seeds[i] is sample i's seed (a whole answer: each sample's `seed`)", STREAM)
    styles: list[str] = _field("styles[i] is the style sample i drew, \"\" where the model names none "
                               "(a whole answer: each sample's `style`)", STREAM)
    total_frames: int = _field("frames each sample has", STREAM, live=None)
    audio_seconds: float = _field("the audio's length in seconds", STREAM, live=END)
    # the one field with a default: headers built before it was one (a test's, an avatar's) need not name it
    frames_skipped: int = field(default=0, metadata={
        "doc": "frames a live stream skipped, neither decoded nor sent, to catch up after it fell behind its audio "
               "(0: none; always 0 but live)", "scope": STREAM, "live": END})


def header_fields(moment: str = WHOLE, stream: bool = False) -> tuple[str, ...]:
    """The names of the fields an event carries: a whole clip's (a whole answer's, or with `stream` a
    stream header's), or a live stream's `header`, `frames` or `end` event's."""
    scopes = (ANSWER, STREAM) if stream or moment != WHOLE else (ANSWER,)
    return tuple(f.name for f in fields(MotionHeader)
                 if f.metadata["scope"] in scopes and (moment == WHOLE or f.metadata["live"] == moment))


def field_doc(name: str) -> str:
    return next(f.metadata["doc"] for f in fields(MotionHeader) if f.name == name)


def on_avatar(header: MotionHeader, joints: Sequence[str], parents: Sequence[int],
              humanoid_bones: Sequence[str]) -> MotionHeader:
    """The header of motion retargeted onto a user's avatar (service.avatars): the avatar's joints, in
    the order of every frame's rotations, their parents and humanoid bones instead of the model's."""
    return replace(header, joints=list(joints), parents=list(parents), humanoid_bones=list(humanoid_bones))


def header_json(header: MotionHeader, names: Sequence[str]) -> dict[str, Any]:
    """The named fields as JSON values (REST's answer, the WebSocket's events, glTF extras), in `names`' order."""
    return {name: getattr(header, name) for name in names}


def motion_header(model: str, manifest: ModelManifest, seeds: list[int], audio_seconds: float = 0.0,
                  features: SpeechFeatures | None = None, fitted: FittedWords | None = None,
                  styles: Sequence[str] = ()) -> MotionHeader:
    """The header of a generation on `manifest`'s model version (`model`: the store's name for it):
    a whole clip's from its features and fitted words, or without `features` a live stream's at its
    start, which knows no frame, mode or word yet."""
    frames = 0 if features is None else len(features.features)
    return MotionHeader(
        model=model, version=manifest.version, fps=float(manifest.fps), joints=list(manifest.joint_names),
        parents=list(manifest.parents), humanoid_bones=list(manifest.humanoid_bones),
        has_words=bool(features is not None and features.has_words),
        modes=[] if features is None else features.mode_names(),
        words=[] if features is None else features.word_dicts(),
        words_format=fitted.format if fitted else "", warnings=list(fitted.warnings) if fitted else [],
        seeds=list(seeds), styles=list(styles) or [""] * len(seeds), total_frames=frames,
        audio_seconds=audio_seconds)
