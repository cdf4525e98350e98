"""The corpus reader: speech-gesture corpora laid out GENEA-style, a BVH, a WAV and a transcript
per recording, with the gesture labels of the corpora that have them.

Handles the demo corpus (`<root>/<split>/<id>.{wav,bvh,tsv}`, gestures in `<root>/labels.json`),
GENEA 2020 Trinity (`Audio/`, `Motion/`, `Transcripts/*.json`) and GENEA 2022/2023 Talking With
Hands (`trn/main-agent/{wav,bvh,tsv}/`). Files of one recording share a stem; the folders that only
name a modality (wav/, Motion/ ...) are dropped from the recording's id, and a folder named like a
split (trn, val, tst, train, test ...) gives the split. Training and evaluation both read through it.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import AUDIO_RATE, FPS
from bodyformer.motion.bvh import BVH, read_bvh
from bodyformer.motion.resample import resample_bvh
from bodyformer.speech.audio import decode_audio
from bodyformer.speech.word_formats import parse_words
from bodyformer.speech.words import Word

# test-phrasings: demo corpus v4's held-out phrasings, contexts and voices, beside a test split
# kept from an earlier corpus as a fixed benchmark; training reads train and val only
PHRASINGS_SPLIT = "test-phrasings"
SPLITS = ("train", "val", "test", PHRASINGS_SPLIT)
SPLIT_ALIASES = {"train": "train", "trn": "train", "training": "train", "val": "val", "valid": "val",
                 "validation": "val", "dev": "val", "test": "test", "tst": "test", PHRASINGS_SPLIT: PHRASINGS_SPLIT}
LABELS_FILE = "labels.json"  # the demo corpus builder's gesture labels; other corpora have none
_MODALITY_FOLDERS = {"wav", "audio", "bvh", "motion", "tsv", "json", "transcript", "transcripts",
                     "textgrid", "textgrids", "words"}
_AUDIO_SUFFIXES = (".wav", ".flac")
_TRANSCRIPT_SUFFIXES = (".tsv", ".json", ".textgrid")  # in order of preference

Span = tuple[float, float]  # (start, end) in seconds from the recording's start
FrameSpan = tuple[int, int]  # (first frame, one past the last frame)


@dataclass(frozen=True)
class GestureLabel:
    """One gesture the corpus placed on a trigger phrase."""

    gesture: str  # the gesture class ("wave", "guide" ...)
    phrase: str  # the words that call for it
    held_out: bool  # the phrasing never occurs in the train split
    phrase_span: Span
    stroke_span: Span  # the gesture's meaningful part, inside the clip
    clip_span: Span | None  # the whole placed clip, preparation and retraction included; None: not labelled


@dataclass(frozen=True)
class GestureFrames:
    """A GestureLabel's spans as frame ranges of its recording at one frame rate."""

    gesture: str
    held_out: bool
    phrase: FrameSpan
    stroke: FrameSpan
    clip: FrameSpan | None


def span_frames(span: Span, fps: int, num_frames: int) -> FrameSpan:
    """A span in seconds as the frames it covers, rounded to the nearest frame and kept inside the
    recording; an empty range where it lies past the end."""
    start = min(max(int(round(span[0] * fps)), 0), num_frames)
    return start, min(max(int(round(span[1] * fps)), start), num_frames)


@dataclass(frozen=True)
class Recording:
    id: str
    split: str
    audio_path: Path
    motion_path: Path
    words_path: Path | None  # None: no transcript
    gestures: tuple[GestureLabel, ...] | None = None  # None: the corpus has no gesture labels

    def read_audio(self, rate: int = AUDIO_RATE) -> np.ndarray:
        """Mono float32 audio at `rate`, resampled from the file's rate."""
        return decode_audio(self.audio_path.read_bytes(), rate)

    def read_words(self) -> list[Word] | None:
        """The transcript's word timings, in any format speech.word_formats reads; None without one."""
        if self.words_path is None:
            return None
        return parse_words(self.words_path.read_bytes(), self.words_path.name)

    def read_motion(self, fps: int | None = None) -> BVH:
        """The motion capture, resampled to `fps` where given (Trinity has 60 fps, Talking With
        Hands 30, the model 20); at the file's rate where not."""
        bvh = read_bvh(self.motion_path)
        return bvh if fps is None or bvh.fps == fps else resample_bvh(bvh, fps)

    def gesture_frames(self, num_frames: int, fps: int = FPS) -> tuple[GestureFrames, ...] | None:
        """The gestures' spans in frames of a `num_frames`-long recording at `fps` (for per-frame
        masks); None where the corpus has no gesture labels."""
        if self.gestures is None:
            return None
        return tuple(GestureFrames(
            gesture=g.gesture, held_out=g.held_out, phrase=span_frames(g.phrase_span, fps, num_frames),
            stroke=span_frames(g.stroke_span, fps, num_frames),
            clip=None if g.clip_span is None else span_frames(g.clip_span, fps, num_frames))
            for g in self.gestures)


def read_corpus(root: str | Path, split: str) -> list[Recording]:
    """The recordings of one split of a corpus root (the demo corpus or any GENEA-style one)."""
    if split not in SPLITS:
        raise ValueError(f"split must be one of {SPLITS}, not {split!r}")
    return [r for r in find_recordings(root) if r.split == split]


def find_recordings(root: str | Path, default_split: str = "train") -> list[Recording]:
    """Every recording below `root` with both a BVH and an audio file, sorted by split and id,
    with its gestures where the corpus has labels.

    A recording outside any split-named folder belongs to `default_split`.
    """
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"corpus folder {root} does not exist")
    labels = read_gesture_labels(root)
    groups: dict[tuple[str, str], dict[str, Path]] = {}
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        kind = _kind(path)
        if kind is None:
            continue
        split, key = _split_and_key(path.relative_to(root), default_split)
        files = groups.setdefault((split, key), {})
        if kind not in files or _preference(path) < _preference(files[kind]):
            files[kind] = path
    return [Recording(id=key, split=split, audio_path=files["audio"], motion_path=files["motion"],
                      words_path=files.get("words"),
                      gestures=None if labels is None else labels.get(key, ()))
            for (split, key), files in sorted(groups.items()) if "audio" in files and "motion" in files]


def read_gesture_labels(root: str | Path) -> dict[str, tuple[GestureLabel, ...]] | None:
    """Recording id -> its gestures, from `<root>/labels.json` (the demo corpus builder's format);
    None where the corpus has no such file."""
    path = Path(root) / LABELS_FILE
    if not path.is_file():
        return None
    found: dict[str, list[GestureLabel]] = {}
    try:
        for entry in json.loads(path.read_text())["gestures"]:
            clip = (entry["clip_start"], entry["clip_end"]) if "clip_start" in entry else None
            found.setdefault(entry["recording"], []).append(GestureLabel(
                gesture=entry["class"], phrase=entry["phrase"], held_out=bool(entry["held_out"]),
                phrase_span=(entry["phrase_start"], entry["phrase_end"]),
                stroke_span=(entry["stroke_start"], entry["stroke_end"]), clip_span=clip))
    except (KeyError, TypeError, json.JSONDecodeError) as error:
        raise ValueError(f"{path}: not the demo corpus's gesture labels ({type(error).__name__}: {error}); "
                         f"rebuild the corpus with `bodyformer corpus build`, or remove the file to read "
                         f"the corpus without gesture labels") from None
    return {key: tuple(value) for key, value in found.items()}


def _kind(path: Path) -> str | None:
    suffix = path.suffix.lower()
    if suffix == ".bvh":
        return "motion"
    if suffix in _AUDIO_SUFFIXES:
        return "audio"
    if suffix in _TRANSCRIPT_SUFFIXES:
        return "words"
    return None


def _preference(path: Path) -> int:
    suffix = path.suffix.lower()
    return _TRANSCRIPT_SUFFIXES.index(suffix) if suffix in _TRANSCRIPT_SUFFIXES else 0


def _split_and_key(relative: Path, default_split: str) -> tuple[str, str]:
    """("trn/main-agent/wav/x.wav") -> ("train", "main-agent/x")."""
    split, parts = default_split, []
    for folder in relative.parent.parts:
        if folder.lower() in SPLIT_ALIASES:
            split = SPLIT_ALIASES[folder.lower()]
        elif folder.lower() not in _MODALITY_FOLDERS:
            parts.append(folder)
    return split, "/".join(parts + [relative.stem])
