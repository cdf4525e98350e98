"""A live generation: speech that arrives over time in, frames out as soon as their lookahead is in.

The same windowed decoding as a whole clip (runtime.decoding), fed by StreamingSpeech: frame f is
decoded once the audio holds `lookahead` frames past it (or the stream has ended), with the window
re-encoded over what has arrived so that it hears at least that much. Fed all its audio before its
first `advance`, a live generation makes the same frames as GestureModel.generate_stream on the
same features. Each chunk carries the speaking mode each of its frames was decoded with: a live
stream's modes change as words arrive, so only the frames know theirs.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import TYPE_CHECKING

import numpy as np

from bodyformer.speech.streaming import StreamingSpeech
from bodyformer.speech.words import Word

if TYPE_CHECKING:
    from bodyformer.runtime.decoding import Prefix
    from bodyformer.runtime.direction import Latents
    from bodyformer.runtime.model import GestureModel, MotionChunk


class LiveGeneration:
    def __init__(self, model: GestureModel, source_rate: int, latents: Latents, lookahead_seconds: float,
                 chunk_frames: int, prefix: Prefix | None = None) -> None:
        """`latents`: each sample's eta and style (GestureModel.latents); `prefix`: the frames a
        continuation starts from."""
        self._model = model
        self.latents = latents
        self.speech = StreamingSpeech(model.featurizer, source_rate)
        self.lookahead = round(lookahead_seconds * model.manifest.fps)  # frames
        self._decoder = model.live_decoder(self._inputs, latents.eta, chunk_frames, self.lookahead, prefix)
        self._modes = np.zeros(0, np.int8)  # per frame, the mode of the latest encoding before it was decoded
        self.frames_skipped = 0  # by skip_to_present

    def _inputs(self, start: int, stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        features = self.speech.features(start, stop)
        self._keep_modes(start, features.mode)
        return (self._model.normalised_speech(features)[None], features.mode.astype(np.int64)[None],
                features.mode_time.astype(np.float32)[None])

    def _keep_modes(self, start: int, mode: np.ndarray) -> None:
        """An encoding's modes hold for the frames not decoded yet; those decoded keep the ones they had."""
        stop = start + len(mode)
        if stop > len(self._modes):
            self._modes = np.concatenate([self._modes, np.zeros(stop - len(self._modes), np.int8)])
        first = max(start, self._decoder.frame, self._decoder.emitted)
        self._modes[first:stop] = mode[first - start:]

    @property
    def words(self) -> list[Word]:
        """Every word the stream has taken in."""
        return self.speech.words

    def add_audio(self, audio: np.ndarray) -> None:
        """Mono float32 audio at the stream's source rate."""
        self.speech.add_audio(audio)

    def add_word(self, word: Word) -> None:
        self.speech.add_word(word)

    def end(self) -> None:
        self.speech.end()

    @property
    def frames_sent(self) -> int:
        """Frames handed out or skipped: the frame the stream has reached."""
        return self._decoder.emitted

    def skip_to_present(self) -> int:
        """A stream that fell behind catches up: the frames the audio so far allows, less the lookahead, are
        skipped rather than decoded (runtime.decoding.LiveDecoder.skip_to); returns how many."""
        available = self.speech.available_frames
        skipped = self._decoder.skip_to(max(0, available - self.lookahead), available)
        self.frames_skipped += skipped
        return skipped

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
            chunk = self._model.motion_chunk(start, poses)
            yield dataclasses.replace(chunk, mode=self._modes[start:start + poses.shape[1]].copy())
        if self.done:
            self.close()
