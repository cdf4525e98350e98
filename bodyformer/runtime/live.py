"""A live generation: speech that arrives over time in, frames out as soon as their lookahead is in.

The same windowed decoding as a whole clip (runtime.decoding), fed by StreamingSpeech: frame f is
decoded once the audio holds `lookahead` frames past it (or the stream has ended), with the window
re-encoded over what has arrived so that it hears at least that much. Fed all its audio before its
first `advance`, a live generation makes the same frames as GestureModel.generate_stream on the
same features.
"""
from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

import numpy as np

from bodyformer.speech.streaming import StreamingSpeech
from bodyformer.speech.words import Word

if TYPE_CHECKING:
    from bodyformer.runtime.model import GestureModel, MotionChunk


class LiveGeneration:
    def __init__(self, model: GestureModel, source_rate: int, num_samples: int, seed: int, temperature: float,
                 lookahead_seconds: float, chunk_frames: int) -> None:
        self._model = model
        self.speech = StreamingSpeech(model.featurizer, source_rate)
        self.lookahead = round(lookahead_seconds * model.manifest.fps)  # frames
        self._decoder = model.windowed_decoder(self._inputs, num_samples, seed, temperature, chunk_frames,
                                               self.lookahead)

    def _inputs(self, start: int, stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        features = self.speech.features(start, stop)
        return (self._model.normalised_speech(features)[None], features.mode.astype(np.int64)[None],
                features.mode_time.astype(np.float32)[None])

    def add_audio(self, audio: np.ndarray) -> None:
        """Mono float32 audio at the stream's source rate."""
        self.speech.add_audio(audio)

    def add_word(self, word: Word) -> None:
        self.speech.add_word(word)

    def end(self) -> None:
        self.speech.end()

    @property
    def frames_sent(self) -> int:
        return self._decoder.emitted

    @property
    def done(self) -> bool:
        return self.speech.ended and self._decoder.emitted == self.speech.available_frames

    def close(self) -> None:
        """The stream is over (ended or abandoned): free what its decoding holds (at the end, `advance`
        does)."""
        self._decoder.close()

    def advance(self) -> Iterator[MotionChunk]:
        """Decode what the audio so far allows; the chunks of frames that became final."""
        available = self.speech.available_frames
        total = available if self.speech.ended else None
        ready = available if self.speech.ended else max(0, available - self.lookahead)
        for start, poses in self._decoder.decode(ready, available, total):
            yield self._model.motion_chunk(start, poses)
        if self.done:
            self.close()
