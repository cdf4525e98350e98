"""The gesture tags' directions: each class's mean word vector over its trigger phrases, and the
neutral one over every other word, from a real (small) demo corpus and the real text encoder."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bodyformer.constants import WORD_DIM
from bodyformer.data.gesture_directions import directions_from_vectors, gesture_directions
from bodyformer.data.lexicon import GESTURE_CLASSES
from bodyformer.speech.pca import WordPCA
from bodyformer.speech.text_encoder import TextEncoder

ENCODER = Path(__file__).resolve().parents[2] / "model_store" / "text-encoders" / "all-minilm-l6-v2"


def test_directions_are_class_means_in_the_lexicon_order():
    vectors = np.arange(5 * WORD_DIM, dtype=np.float32).reshape(5, WORD_DIM)
    tags = directions_from_vectors(vectors, ["none", "wave", "bow", "wave", "none"])
    assert tags.classes == ("bow", "wave")  # the lexicon's order, not the order met
    np.testing.assert_allclose(tags.vector("wave"), vectors[[1, 3]].mean(axis=0))
    np.testing.assert_allclose(tags.vector("bow"), vectors[2])
    np.testing.assert_allclose(tags.vector("none"), vectors[[0, 4]].mean(axis=0))
    with pytest.raises(ValueError, match="no word lies in a labelled trigger phrase"):
        directions_from_vectors(vectors[:2], ["none", "none"])


def test_a_corpus_gives_the_directions_of_the_classes_it_labels(corpus):
    labels = json.loads((corpus / "labels.json").read_text())["gestures"]
    trained = {g["class"] for g in labels if g["split"] == "train"}
    pca = WordPCA.fit(np.random.default_rng(0).standard_normal((4 * WORD_DIM, 384)), WORD_DIM)
    tags = gesture_directions(corpus, TextEncoder.load(ENCODER), pca)
    assert set(tags.classes) == trained and set(tags.classes) <= set(GESTURE_CLASSES)
    assert tags.vectors.shape == (len(trained), WORD_DIM) and np.isfinite(tags.vectors).all()
    assert all(not np.allclose(tags.vector(c), tags.none) for c in tags.classes)
