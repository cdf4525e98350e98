"""Gesture tags: a word tagged with a gesture class gets that class's direction in the word-vector space
instead of its own vector, so the model hears the cue whatever the phrasing; `none` gets the neutral
direction, so a trigger phrase loses its cue.

A version directory carries the directions as `gesture_tags.npz` (pickle-free): `classes` [C] unicode,
`vectors` [C, WORD_DIM] float32 (each class's mean word vector over its trigger phrases' words in the
training corpus) and `none` [WORD_DIM] float32 (the mean vector of the words outside every trigger
phrase). bodyformer.data.gesture_directions computes them.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import WORD_DIM
from bodyformer.speech.pca import read_arrays
from bodyformer.speech.words import Word, WordTimingError

NONE = "none"  # the tag that takes a word's gesture cue away
GESTURE_TAGS_FILE = "gesture_tags.npz"
_KEYS = ("classes", "vectors", "none")


class GestureTagError(WordTimingError):
    """A word's gesture tag that the model cannot honour: an unknown class, or a version without tags."""


@dataclass(frozen=True)
class GestureTags:
    """Each class's word-space direction, and the neutral one."""

    classes: tuple[str, ...]
    vectors: np.ndarray  # [C, WORD_DIM] float32, row c is classes[c]'s
    none: np.ndarray  # [WORD_DIM] float32

    def __post_init__(self) -> None:
        if NONE in self.classes or len(set(self.classes)) != len(self.classes) or not self.classes:
            raise ValueError(f"gesture classes must be distinct, at least one, and not {NONE!r}: {self.classes}")
        if self.vectors.shape != (len(self.classes), WORD_DIM) or self.none.shape != (WORD_DIM,):
            raise ValueError(f"gesture tag vectors must be [{len(self.classes)}, {WORD_DIM}] and none [{WORD_DIM}]; "
                             f"got {self.vectors.shape} and {self.none.shape}")

    @property
    def names(self) -> tuple[str, ...]:
        """Every tag a word may carry: the classes, then `none`."""
        return (*self.classes, NONE)

    def vector(self, gesture: str) -> np.ndarray:
        """[WORD_DIM]: the direction a word tagged `gesture` gets (a name of `names`)."""
        return self.none if gesture == NONE else self.vectors[self.classes.index(gesture)]

    def save(self, path: str | Path) -> None:
        with open(path, "wb") as f:  # a file object: np.savez would append ".npz" to a bare name
            np.savez(f, classes=np.array(self.classes, dtype=str), vectors=self.vectors.astype(np.float32),
                     none=self.none.astype(np.float32))

    @classmethod
    def load(cls, path: str | Path) -> GestureTags:
        """Read a file written by `save`; ValueError naming what is wrong."""
        data = read_arrays(path, _KEYS, "gesture tags")
        return cls(tuple(str(c) for c in data["classes"].tolist()), data["vectors"].astype(np.float32),
                   data["none"].astype(np.float32))


def check_gesture_tags(words: list[Word], tags: GestureTags | None) -> None:
    """GestureTagError naming the first word whose tag `tags` (None: a version without tags) cannot honour."""
    for index, word in enumerate(words):
        check_gesture_tag(index, word, tags)


def check_gesture_tag(index: int, word: Word, tags: GestureTags | None) -> None:
    """GestureTagError where word `index`'s tag is not one `tags` has (None: the version has no gesture tags)."""
    if word.gesture is None:
        return
    if tags is None:
        raise GestureTagError(index, f"word {index} ({word.word!r}) has gesture {word.gesture!r}, but this model "
                                     "version has no gesture tags (gesture_tags.npz); send the words without "
                                     "`gesture`, or choose a version whose GET /v1/models/{model} lists gestures")
    if word.gesture not in tags.names:
        raise GestureTagError(index, f"word {index} ({word.word!r}) has gesture {word.gesture!r}, which is not one "
                                     f"of this model's: {', '.join(tags.names)}")
