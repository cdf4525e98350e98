"""The gesture tags' word directions (speech.gesture_tags) of a corpus, in a model's word space.

A class's direction is the mean word vector (text encoder -> word PCA, as the featurizer makes the
word columns) of the words inside that class's trigger phrases in the corpus's train split; the
neutral direction (`none`) is the mean over the words outside every trigger phrase. `bodyformer
export` writes them into the version directory; a trainer that drops tags in and out of its windows
takes the same directions from `gesture_directions` (or, from word vectors it already has,
`directions_from_vectors`).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from bodyformer.data.lexicon import GESTURE_CLASSES
from bodyformer.data.windows import NO_GESTURE, labelled_utterances
from bodyformer.speech.features import UtteranceEncoder, WordProjection
from bodyformer.speech.gesture_tags import GestureTags
from bodyformer.speech.modes import DEFAULT_PAUSE


def gesture_directions(corpus: str | Path, encoder: UtteranceEncoder, pca: WordProjection,
                       pause: float = DEFAULT_PAUSE) -> GestureTags:
    """The directions of every gesture class labelled in `corpus`'s train split, in the word space
    of `encoder` and `pca` (a model's word PCA), each utterance encoded alone as the featurizer does.
    ValueError where the split labels no trigger phrase."""
    utterances, labels = labelled_utterances(corpus, pause)
    vectors = pca.transform(np.concatenate(encoder.encode_utterances(utterances)))  # [W, WORD_DIM]
    return directions_from_vectors(vectors, labels)


def directions_from_vectors(vectors: np.ndarray, labels: list[str] | np.ndarray) -> GestureTags:
    """Directions from word vectors [W, WORD_DIM] and each word's class (NO_GESTURE outside every
    trigger phrase): the classes in the lexicon's order, then any other in name order."""
    labels = np.asarray(labels)
    found = set(labels.tolist()) - {NO_GESTURE}
    if not found:
        raise ValueError("no word lies in a labelled trigger phrase, so there is no gesture direction to take")
    if not (labels == NO_GESTURE).any():
        raise ValueError("every word lies in a trigger phrase, so there is no neutral direction to take")
    classes = tuple(c for c in GESTURE_CLASSES if c in found) + tuple(sorted(found - set(GESTURE_CLASSES)))
    x = np.asarray(vectors, np.float64)
    return GestureTags(classes, np.stack([x[labels == c].mean(axis=0) for c in classes]).astype(np.float32),
                       x[labels == NO_GESTURE].mean(axis=0).astype(np.float32))
