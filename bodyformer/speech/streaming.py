"""Speech that arrives over time (a live stream): audio appended chunk by chunk, words as they
become known, and the features of any range of frames computed over what has arrived.

- Mel is exact: a frame's mel reads only its own samples (speech.mel), so each complete frame's
  is computed once, as it completes, and goes through the stream's front-end state
  (speech.front_end, causal) in time order, as a whole clip's frames do. A frame is complete once
  all its samples are in; at the end of the stream the last, partial frame counts too.
- Word vectors: the words that overlap the range, each utterance encoded with the words of it that
  lie in the range (the same rule as a window of a whole clip); encodings are cached, so each new
  word costs one encoding of the utterance it extends.
- Modes, with words: speaking_modes over every word known so far, so an utterance in progress is
  long-speaking (LS) as soon as its known words span more than LONG_SPEAKING_SECONDS (2 s), and
  short-speaking (SS) until then; frames already sent keep the mode they were decoded with. Words
  sent ahead of their audio count with their own times, so their utterance's frames get the modes
  a whole clip gives them.
  Without words (no word event yet): voice activity over the range's audio.
- Audio at another rate is resampled as it arrives (`StreamingResampler`).
"""
from __future__ import annotations

from collections import OrderedDict
from math import ceil, gcd

import numpy as np
from scipy.signal import resample_poly

from bodyformer.speech.features import SpeechFeatures, SpeechFeaturizer, UtteranceEncoder
from bodyformer.speech.gesture_tags import check_gesture_tag
from bodyformer.constants import N_MELS
from bodyformer.speech.mel import frame_span, hop_length, log_mel, num_frames
from bodyformer.speech.modes import speaking_modes, split_utterances
from bodyformer.speech.words import Word, WordTimingError, check_word_count

_CACHED_UTTERANCES = 64  # a window holds a few dozen utterances at most
WORD_OVERLAP_TOLERANCE = 0.05  # seconds, as validate_words allows: aligners round their times


class CachedUtteranceEncoder:
    """An UtteranceEncoder that encodes each distinct utterance once (the most recent ones kept)."""

    def __init__(self, encoder: UtteranceEncoder) -> None:
        self._encoder = encoder
        self._cache: OrderedDict[tuple[str, ...], np.ndarray] = OrderedDict()

    def encode_utterances(self, utterances: list[list[str]]) -> list[np.ndarray]:
        keys = [tuple(u) for u in utterances]
        missing = list(dict.fromkeys(k for k in keys if k not in self._cache))
        for key, vectors in zip(missing, self._encoder.encode_utterances([list(k) for k in missing]) if missing else []):
            self._cache[key] = vectors
        for key in keys:
            self._cache.move_to_end(key)
        while len(self._cache) > max(_CACHED_UTTERANCES, len(keys)):
            self._cache.popitem(last=False)
        return [self._cache[key] for key in keys]


class StreamingResampler:
    """Polyphase resampling of audio that arrives in pieces: each output sample is computed once
    enough input has arrived on both sides for the filter (scipy's resample_poly, whose filter spans
    10 x max(up, down) taps either side at the upsampled rate), over a slice with that margin, so
    it equals resampling the whole stream at once, away from its two ends."""

    def __init__(self, source_rate: int, rate: int) -> None:
        divisor = gcd(source_rate, rate)
        self.up, self.down = rate // divisor, source_rate // divisor
        # input blocks of `down` samples (each `up` output samples) of margin the filter needs, plus one
        self._margin_blocks = ceil(10 * max(self.up, self.down) / self.up / self.down) + 1
        self._raw = np.zeros(0, np.float32)
        self._raw_start = 0  # the input sample _raw[0] is
        self._received = 0  # input samples so far
        self._produced = 0  # output samples handed out so far

    def push(self, audio: np.ndarray) -> np.ndarray:
        """The output samples that `audio` (float32 at the source rate) completes."""
        if self.up == self.down:
            return audio
        self._raw = np.concatenate([self._raw, audio])
        self._received += len(audio)
        settled_input = self._received - self._margin_blocks * self.down
        return self._produce(max(self._produced, settled_input * self.up // self.down))

    def finish(self) -> np.ndarray:
        """The rest, at the end of the stream."""
        if self.up == self.down:
            return np.zeros(0, np.float32)
        return self._produce(-(-self._received * self.up // self.down))

    def _produce(self, stop: int) -> np.ndarray:
        if stop <= self._produced:
            return np.zeros(0, np.float32)
        first_block = max(0, self._produced // self.up - self._margin_blocks)
        last_block = min(-(-self._received // self.down), ceil(stop / self.up) + self._margin_blocks)
        a, b = first_block * self.down - self._raw_start, last_block * self.down - self._raw_start
        out = resample_poly(self._raw[a:b], self.up, self.down).astype(np.float32)
        offset = first_block * self.up
        chunk = out[self._produced - offset:stop - offset]
        self._produced = stop
        keep_from = max(0, self._produced // self.up - self._margin_blocks) * self.down  # an input sample
        self._raw = self._raw[keep_from - self._raw_start:]
        self._raw_start = keep_from
        return chunk


class StreamingSpeech:
    """One live stream's speech so far (see the module docstring). Audio is mono float32 at
    `source_rate`; word times are seconds from the stream's first sample."""

    def __init__(self, featurizer: SpeechFeaturizer, source_rate: int) -> None:
        encoder = featurizer.text_encoder
        self._featurizer = SpeechFeaturizer(None if encoder is None else CachedUtteranceEncoder(encoder),
                                            featurizer.pca, featurizer.rate, featurizer.fps, featurizer.pause,
                                            featurizer.front_end, featurizer.gesture_tags)
        self._front_end = self._featurizer.open_front_end()
        self.rate, self.fps = featurizer.rate, featurizer.fps
        self._hop = hop_length(self.rate, self.fps)
        self._resampler = StreamingResampler(source_rate, self.rate)
        self._pieces: list[np.ndarray] = []
        self._audio = np.zeros(0, np.float32)
        self._audio_start = 0  # the sample _audio[0] is: audio before the oldest range asked for is dropped
        self.samples = 0  # samples at the model's rate so far
        self._mel = np.zeros((0, N_MELS), np.float32)  # after the front-end, of frames [_audio_start // hop, ...), each computed once
        self.words: list[Word] = []
        self._settled = 0  # the words before this one touch no frame a range may still ask for (_settle_words)
        self.ended = False

    def add_audio(self, audio: np.ndarray) -> None:
        piece = self._resampler.push(audio)
        self._pieces.append(piece)
        self.samples += len(piece)

    def add_word(self, word: Word) -> None:
        """Append a word; WordTimingError (index = its place in the stream) when it cannot follow the
        words before it, or ends before it starts, or is one more than the stream so far can hold;
        GestureTagError for a tag the model cannot honour."""
        index = len(self.words)
        check_gesture_tag(index, word, self._featurizer.gesture_tags)
        if not (np.isfinite(word.start) and np.isfinite(word.end)) or word.start < 0 or word.start >= word.end:
            raise WordTimingError(index, f"word {index} ({word.word!r}) runs from {word.start} to {word.end} s; "
                                         "a word starts at 0 s or later and ends after it starts")
        check_word_count(index + 1, word.end)  # words may overlap a little, so their count is bounded too
        if self.words and word.start < self.words[-1].start:
            raise WordTimingError(index, f"word {index} ({word.word!r}) starts at {word.start:.2f} s, before the "
                                         f"word before it at {self.words[-1].start:.2f} s; send words in time order")
        if self.words and word.start < self.words[-1].end - WORD_OVERLAP_TOLERANCE:
            raise WordTimingError(index, f"word {index} ({word.word!r}) starts at {word.start:.2f} s, while the word "
                                         f"before it lasts until {self.words[-1].end:.2f} s")
        self.words.append(word)

    def end(self) -> None:
        piece = self._resampler.finish()
        self._pieces.append(piece)
        self.samples += len(piece)
        self.ended = True

    @property
    def available_frames(self) -> int:
        """Frames whose every sample has arrived (and the last, partial one once the stream ended)."""
        return num_frames(self.samples, self.rate, self.fps) if self.ended else self.samples // self._hop

    def _settle_words(self, start: int) -> list[Word]:
        """The words that may still touch frames from `start` on: from the first word of the latest
        utterance whose first frame is at or before `start` and whose words before have all ended by
        then. Ranges never move back, and frames from `start` on get the same modes and words without
        the utterances before it (an utterance owns only the frames of its span, and the mode segment
        a frame is in begins at that utterance's first frame at the earliest), so a long stream's
        features cost the same at minute 9 as at minute 1."""
        known, pause, settle = self.words[self._settled:], self._featurizer.pause, 0
        for utterance in split_utterances(known, pause)[1:]:
            first = known[utterance[0]]
            end = max(known[i].end for i in utterance)
            # the words before it end `pause` or more before it starts (split_utterances)
            if frame_span(first.start, end, self.fps, start + 1)[0] > start or first.start - pause > start / self.fps:
                break
            settle = utterance[0]
        self._settled += settle
        return known[settle:]

    def features(self, start: int, stop: int) -> SpeechFeatures:
        """Features of frames [start, stop) (stop <= available_frames); audio before `start` is
        forgotten, so ranges must not move back."""
        if self._pieces:
            self._audio = np.concatenate([self._audio, *self._pieces])
            self._pieces = []
        first = start * self._hop
        self._mel = self._mel[start - self._audio_start // self._hop:]
        self._audio, self._audio_start = self._audio[first - self._audio_start:], first
        audio = self._audio[:(stop - start) * self._hop]
        complete = len(audio) // self._hop  # the last frame may be partial once the stream has ended
        if complete > len(self._mel):
            new = self._audio[len(self._mel) * self._hop:complete * self._hop]
            self._mel = np.concatenate([self._mel, self._front_end.push(log_mel(new, self.rate, self.fps))])
        mel = self._mel[:stop - start]
        if len(mel) < stop - start:  # the partial last frame: heard without moving the front-end on
            mel = np.concatenate([mel, self._front_end.peek(log_mel(audio[len(mel) * self._hop:], self.rate, self.fps))])
        offset, seconds = start / self.fps, len(audio) / self.rate
        known = self._settle_words(start)
        # the range's words, in its own time, cut to it (a word that runs past the range's end
        # has not been heard to its end yet)
        words = [Word(w.word, max(0.0, w.start - offset), min(seconds, w.end - offset), w.gesture)
                 for w in known if w.end > offset and w.start < offset + seconds]
        words = [w for w in words if w.end > w.start]
        ranged = self._featurizer.compute(audio, words if self.words else None, mel)
        if not self.words:
            return ranged
        # every word known so far, at its own times: words sent ahead of their audio (a TTS engine knows its
        # text) make an utterance LS from its start, as a whole clip's modes do
        mode, mode_time = speaking_modes(known, stop, self.fps, self._featurizer.pause)
        return SpeechFeatures(ranged.features, mode[start:], mode_time[start:], self.fps, True, tuple(words))
