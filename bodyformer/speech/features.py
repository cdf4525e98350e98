"""The 59-d speech feature of each 20 fps frame, with its speaking mode (paper sec. 3.1, app. A)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from bodyformer.constants import AUDIO_RATE, DEFAULT_FRONT_END, FPS, MODE_NAMES, N_MELS, SPEECH_DIM, WORD_DIM
from bodyformer.speech.front_end import FrontEnd, open_front_end
from bodyformer.speech.gesture_tags import GestureTags, check_gesture_tags
from bodyformer.speech.mel import frame_span, log_mel, num_frames
from bodyformer.speech.modes import DEFAULT_PAUSE, speaking_modes, split_utterances, voice_activity_modes
from bodyformer.speech.words import Word, validate_words


class UtteranceEncoder(Protocol):
    def encode_utterances(self, utterances: list[list[str]]) -> list[np.ndarray]: ...  # each [W_i, 384]


class WordProjection(Protocol):
    def transform(self, vectors: np.ndarray) -> np.ndarray: ...  # [N, 384] -> [N, WORD_DIM]


@dataclass(frozen=True)
class SpeechFeatures:
    """Per-frame model inputs for one clip; T = num_frames(len(audio), rate, fps)."""

    features: np.ndarray  # [T, 59] float32: 0:27 log-mel after the front-end, 27:59 word vector (0 where silent)
    mode: np.ndarray  # [T] int8: MODE_NS / MODE_SS / MODE_LS
    mode_time: np.ndarray  # [T] float32: frames since the frame's mode segment began
    fps: int
    has_words: bool  # False: modes came from voice activity and the word columns are zero
    words: tuple[Word, ...]

    def mode_names(self) -> list[str]:
        """Each frame's speaking mode by name: NS, SS or LS (what answers and glTF extras carry)."""
        return [MODE_NAMES[m] for m in self.mode]

    def word_dicts(self) -> list[dict]:
        """The words the features used, as answers carry them: {word, start, end} in seconds."""
        return word_dicts(self.words)


def word_dicts(words: tuple[Word, ...] | list[Word]) -> list[dict]:
    """Words as answers carry them: {word, start, end} in seconds, and `gesture` where a word was tagged."""
    return [{"word": w.word, "start": w.start, "end": w.end, **({"gesture": w.gesture} if w.gesture else {})}
            for w in words]


class SpeechFeaturizer:
    """Audio (+ word timings) -> SpeechFeatures. Holds the loaded text encoder and PCA.

    Either may be None for a featurizer that only serves requests without words. `front_end`
    names what the model hears of the log-mel (speech.front_end). `gesture_tags`: the directions a
    tagged word gets (speech.gesture_tags); None for a version without them, which refuses tags.
    """

    def __init__(self, text_encoder: UtteranceEncoder | None, pca: WordProjection | None,
                 rate: int = AUDIO_RATE, fps: int = FPS, pause: float = DEFAULT_PAUSE,
                 front_end: str = DEFAULT_FRONT_END, gesture_tags: GestureTags | None = None):
        self.text_encoder = text_encoder
        self.pca = pca
        self.gesture_tags = gesture_tags
        self.rate = rate
        self.fps = fps
        self.pause = pause
        self.front_end = front_end
        self.open_front_end()  # an unknown name fails here, not at the first request

    def open_front_end(self) -> FrontEnd:
        """A fresh front-end state, for one recording or stream."""
        return open_front_end(self.front_end, N_MELS, self.fps)

    def audio_columns(self, audio: np.ndarray) -> np.ndarray:
        """[T, 27]: the log-mel of a whole recording after the front-end."""
        return self.open_front_end().push(log_mel(audio, self.rate, self.fps))

    def compute(self, audio: np.ndarray, words: list[Word] | None = None,
                mel: np.ndarray | None = None) -> SpeechFeatures:
        """Features of mono float32 audio at `self.rate`; `mel`: its audio columns (log_mel after the
        front-end), where the caller has them (a live stream computes each frame's once).

        `words=None` means no transcript: modes come from voice activity. An empty list means a
        transcript with no words: every frame is not-speaking. Raises WordTimingError for
        timings that do not fit the audio, GestureTagError (one) for a tag this featurizer cannot honour.
        """
        total = num_frames(len(audio), self.rate, self.fps)
        features = np.zeros((total, SPEECH_DIM), dtype=np.float32)
        features[:, :N_MELS] = self.audio_columns(audio) if mel is None else mel
        if words is None:
            mode, mode_time = voice_activity_modes(audio, self.rate, total, self.fps, self.pause)
            return SpeechFeatures(features, mode, mode_time, self.fps, False, ())
        validate_words(words, len(audio) / self.rate)
        check_gesture_tags(words, self.gesture_tags)
        if words:
            features[:, N_MELS:] = self._word_columns(words, total)
        mode, mode_time = speaking_modes(words, total, self.fps, self.pause)
        return SpeechFeatures(features, mode, mode_time, self.fps, True, tuple(words))

    def _word_columns(self, words: list[Word], total: int) -> np.ndarray:
        """[T, WORD_DIM]: each frame whose centre lies in a word gets that word's PCA'd vector, or a tagged
        word its tag's direction (the word is still encoded: it is its neighbours' context)."""
        if self.text_encoder is None or self.pca is None:
            raise ValueError("word timings need a text encoder and a word PCA; this featurizer has none")
        # each utterance is encoded alone, so its words are the context of each other; one batched
        # call for all of them is twice as fast as one call each
        utterances = [[words[i].word for i in utterance] for utterance in split_utterances(words, self.pause)]
        vectors = np.concatenate(self.text_encoder.encode_utterances(utterances))  # [W, 384]
        reduced = self.pca.transform(vectors)  # [W, WORD_DIM]
        if reduced.shape != (len(words), WORD_DIM):
            raise ValueError(f"the word PCA gives {reduced.shape[1]} numbers a word; the features need {WORD_DIM}")
        columns = np.zeros((total, WORD_DIM), dtype=np.float32)
        for word, vector in zip(words, reduced):
            first, stop = frame_span(word.start, word.end, self.fps, total)
            columns[first:stop] = vector if word.gesture is None else self.gesture_tags.vector(word.gesture)
        return columns
