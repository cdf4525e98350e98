"""Shared speech fixtures: the espeak-ng recordings, their word timings, and encoder stand-ins."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bodyformer.speech.words import Word

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures" / "speech"
ENCODER_DIR = ROOT / "model_store" / "text-encoders" / "all-minilm-l6-v2"
# words.tsv as the fixture builder laid the words down: two utterances, 1.02 s (SS) and 3.13 s (LS)
WORDS = [Word("hello", 0.400, 0.909), Word("there", 0.969, 1.421), Word("goodbye", 2.321, 2.922),
         Word("my", 2.982, 3.437), Word("friend", 3.497, 4.002), Word("see", 4.062, 4.426),
         Word("you", 4.486, 4.858), Word("tomorrow", 4.918, 5.446)]


class StandInEncoder:
    """Deterministic 384-d vectors per (word, utterance); records each utterance it is given.

    Lets the featurizer be tested without the 90 MB ONNX text encoder.
    """

    def __init__(self) -> None:
        self.calls: list[list[str]] = []

    def encode_utterance(self, words: list[str]) -> np.ndarray:
        self.calls.append(list(words))
        seeds = [sum(map(ord, word)) + 1000 * len(words) for word in words]  # depends on the context
        return np.stack([np.random.default_rng(seed).standard_normal(384) for seed in seeds]).astype(np.float32)

    def encode_utterances(self, utterances: list[list[str]]) -> list[np.ndarray]:
        return [self.encode_utterance(words) for words in utterances]


class StandInPCA:
    """Keeps the first 32 numbers: enough to trace which word landed on which frame."""

    def transform(self, vectors: np.ndarray) -> np.ndarray:
        return vectors[:, :32]


@pytest.fixture
def encoder() -> StandInEncoder:
    return StandInEncoder()


@pytest.fixture
def pca() -> StandInPCA:
    return StandInPCA()


@pytest.fixture
def speech_dir() -> Path:
    return FIXTURES


@pytest.fixture
def speech_seconds() -> float:
    return 5.906


@pytest.fixture
def speech_words() -> list[Word]:
    return list(WORDS)


@pytest.fixture
def speech_16k() -> np.ndarray:
    from bodyformer.speech.audio import decode_audio

    return decode_audio((FIXTURES / "speech_16k.wav").read_bytes(), 16_000)


@pytest.fixture
def encoder_dir() -> Path:
    """The exported MiniLM encoder, committed under model_store/text-encoders/."""
    assert (ENCODER_DIR / "encoder.json").is_file(), f"no text encoder at {ENCODER_DIR}"
    return ENCODER_DIR
