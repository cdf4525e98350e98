"""Read speech-gesture corpora laid out GENEA-style: a BVH, a WAV and a transcript per recording.

Handles the demo corpus (`<root>/<split>/<id>.{wav,bvh,tsv}`), GENEA 2020 Trinity
(`Audio/`, `Motion/`, `Transcripts/*.json`) and GENEA 2022/2023 Talking With Hands
(`trn/main-agent/{wav,bvh,tsv}/`). Files of one recording share a stem; the folders that only
name a modality (wav/, Motion/ ...) are dropped from the recording's id, and a folder named
like a split (trn, val, tst, train, test ...) gives the split.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import AUDIO_RATE
from bodyformer.motion.bvh import BVH, read_bvh
from bodyformer.speech.audio import decode_audio
from bodyformer.speech.words import Word, parse_words

SPLIT_ALIASES = {"train": "train", "trn": "train", "training": "train", "val": "val", "valid": "val",
                 "validation": "val", "dev": "val", "test": "test", "tst": "test"}
SPLITS = ("train", "val", "test")
_MODALITY_FOLDERS = {"wav", "audio", "bvh", "motion", "tsv", "json", "transcript", "transcripts",
                     "textgrid", "textgrids", "words"}
_AUDIO_SUFFIXES = (".wav", ".flac")
_TRANSCRIPT_SUFFIXES = (".tsv", ".json", ".textgrid")  # in order of preference


@dataclass(frozen=True)
class Recording:
    id: str
    split: str
    audio_path: Path
    motion_path: Path
    words_path: Path | None  # None: no transcript

    def read_audio(self, rate: int = AUDIO_RATE) -> np.ndarray:
        """Mono float32 audio at `rate`."""
        return decode_audio(self.audio_path.read_bytes(), rate)

    def read_words(self) -> list[Word] | None:
        """The transcript's word timings, in any format speech.words reads; None without one."""
        if self.words_path is None:
            return None
        return parse_words(self.words_path.read_bytes(), self.words_path.name)

    def read_motion(self) -> BVH:
        return read_bvh(self.motion_path)


def read_corpus(root: str | Path, split: str) -> list[Recording]:
    """The recordings of one split of a corpus root (the demo corpus or any GENEA-style one)."""
    if split not in SPLITS:
        raise ValueError(f"split must be one of {SPLITS}, not {split!r}")
    return [r for r in find_recordings(root) if r.split == split]


def find_recordings(root: str | Path, default_split: str = "train") -> list[Recording]:
    """Every recording below `root` with both a BVH and an audio file, sorted by split and id.

    A recording outside any split-named folder belongs to `default_split`.
    """
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"corpus folder {root} does not exist")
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
                      words_path=files.get("words"))
            for (split, key), files in sorted(groups.items()) if "audio" in files and "motion" in files]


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
