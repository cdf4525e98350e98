"""A plain transcript aligned to its audio: pocketsphinx's forced alignment, with the US English
acoustic model and pronouncing dictionary its wheel ships (nothing is downloaded, no GPU).

The words come back as `WordTimings` in the transcript's own spelling ("Hello," keeps its comma);
a word the dictionary cannot pronounce (a name, "2024") is left without times, so that
bodyformer.speech.words.fit_words places it between its aligned neighbours and reports it.

Inline gesture tags, `[wave] Hello there, [guide] this way please.`, are not spoken: each gives the
word after it that gesture (Word.gesture; which classes a model knows is its version's to check).
"""
from __future__ import annotations

import re
import threading

import numpy as np
from scipy.signal import resample_poly

from bodyformer.speech.words import (EngineWord, FittedWords, WordTimingError, WordTimings, check_word_count, fit_words,
                                     tag_name)

ALIGN_RATE = 16_000  # the acoustic model's rate
_FRAMES_PER_SECOND = 100  # pocketsphinx's frame rate (10 ms)
_NOT_WORDS = ("<s>", "</s>", "<sil>")
_SPACE = re.compile(r"[\s\x00-\x1f]+")  # control characters too: the dictionary's C strings end at a NUL
_EDGE_PUNCTUATION = re.compile(r"^[^\w']+|[^\w']+$")
_ALTERNATIVE = re.compile(r"\(\d+\)$")  # the dictionary's second pronunciation of "read" is "read(2)"
_TAG = re.compile(r"\[\s*([^\[\]]*?)\s*\]")  # an inline gesture tag: "[wave]", "[ raise-up ]"


class AlignmentError(ValueError):
    """A transcript that cannot be aligned to its audio; the message says what to check."""


class TranscriptAligner:
    """Aligns transcripts; safe to share between threads (one decoder per call in flight, kept
    for the next call, since making one reads the acoustic model: about 0.2 s)."""

    def __init__(self) -> None:
        self._idle: list = []
        self._lock = threading.Lock()

    def align(self, audio: np.ndarray, rate: int, transcript: str) -> WordTimings:
        """`transcript`'s words with their times in mono float32 `audio` at `rate` Hz."""
        tokens, gestures = _tagged_tokens(transcript)
        if not tokens:
            raise AlignmentError("the transcript has no words")
        try:  # before the aligner: it takes seconds for a few thousand words
            check_word_count(len(tokens), len(audio) / rate)
        except WordTimingError as error:
            raise AlignmentError(f"the transcript has {error}") from None
        decoder = self._take()
        try:
            known = [index for index, (_, key) in enumerate(tokens) if decoder.lookup_word(key)]
            if not known:
                raise AlignmentError("the aligner's English dictionary knows none of the transcript's words, "
                                     "so they cannot be placed in the audio")
            times = dict(zip(known, _align(decoder, _pcm16(audio, rate), [tokens[index][1] for index in known])))
        finally:
            self._give_back(decoder)
        words = tuple(EngineWord(text, *times.get(index, (None, None)), gesture=gestures[index])
                      for index, (text, _) in enumerate(tokens))
        unknown = [f"word {index} ({text!r})" for index, (text, _) in enumerate(tokens) if index not in times]
        count = f"{len(unknown)} word{'s' if len(unknown) > 1 else ''}"
        notes = (f"the aligner's dictionary cannot pronounce {count} (spelling numbers and names as they sound "
                 f"gets them aligned): {', '.join(unknown)}",) if unknown else ()
        return WordTimings("transcript", words, notes)

    def _take(self):
        with self._lock:
            if self._idle:
                return self._idle.pop()
        from pocketsphinx import Decoder  # its model loads here, not when the service imports this module

        # The default beams prune every path on accents far from the US English model (8 of the demo
        # test split's 18 recordings, e.g. espeak-ng's en-029 voice) and the alignment fails; beams
        # this wide keep a path to the transcript's end on all of them, at about 0.3 s per 15 s.
        # Whole recordings are aligned at once, so the cepstral mean is the recording's (batch).
        return Decoder(lm=None, samprate=ALIGN_RATE, bestpath=False, loglevel="FATAL", cmn="batch",
                       beam=1e-200, pbeam=1e-200, wbeam=1e-200, maxhmmpf=-1, silprob=0.1)

    def _give_back(self, decoder) -> None:
        with self._lock:
            self._idle.append(decoder)


def _tagged_tokens(transcript: str) -> tuple[list[tuple[str, str]], list[str | None]]:
    """The transcript's words as `_tokens` gives them, and each word's inline gesture tag (lower-cased) or
    None; AlignmentError for a tag with no word after it, or two before one word."""
    pieces = _TAG.split(transcript)  # text, tag, text, tag, ..., text
    tokens: list[tuple[str, str]] = []
    gestures: list[str | None] = []
    pending: str | None = None
    for number, piece in enumerate(pieces):
        if number % 2:
            if not piece:
                raise AlignmentError("the transcript has an empty tag []; a tag names a gesture class: [wave]")
            if pending is not None:
                raise AlignmentError(f"the transcript's tags [{pending}] and [{piece}] stand before the same word; "
                                     "a word takes one gesture")
            pending = tag_name(piece)
            continue
        words = _tokens(piece)
        for word in words:
            tokens.append(word)
            gestures.append(pending)
            pending = None
    if pending is not None:
        raise AlignmentError(f"the transcript ends with the tag [{pending}]; a tag goes before the word it is for")
    return tokens, gestures


def _tokens(transcript: str) -> list[tuple[str, str]]:
    """(text as written, dictionary key) per word; punctuation standing alone joins the word before."""
    tokens: list[tuple[str, str]] = []
    for text in _SPACE.split(transcript):
        key = _EDGE_PUNCTUATION.sub("", text.lower())
        if key:
            tokens.append((text, key))
        elif text and tokens:
            tokens[-1] = (f"{tokens[-1][0]} {text}", tokens[-1][1])
    return tokens


def _pcm16(audio: np.ndarray, rate: int) -> bytes:
    if rate != ALIGN_RATE:
        divisor = np.gcd(rate, ALIGN_RATE)
        audio = resample_poly(audio, ALIGN_RATE // divisor, rate // divisor)
    return (np.clip(audio, -1.0, 1.0) * 32767).astype("<i2").tobytes()


def _align(decoder, pcm: bytes, keys: list[str]) -> list[tuple[float, float]]:
    """(start, end) in seconds of each of `keys`, spoken in this order in `pcm`."""
    decoder.set_align_text(" ".join(keys))
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()
    found = decoder.seg()
    if found is None:  # no path through the words fits the audio (far too many words, or other speech)
        raise AlignmentError(f"the transcript's {len(keys)} words could not be aligned to "
                             f"{len(pcm) / 2 / ALIGN_RATE:.2f} s of audio; check that it is what the audio says")
    segments = [(_ALTERNATIVE.sub("", segment.word), segment.start_frame, segment.end_frame)
                for segment in found if segment.word not in _NOT_WORDS]
    if [word for word, _, _ in segments] != keys:
        raise AlignmentError(f"the transcript could not be aligned to the audio (the aligner placed "
                             f"{len(segments)} of its {len(keys)} words); check that it is what the audio says")
    return [(first / _FRAMES_PER_SECOND, (last + 1) / _FRAMES_PER_SECOND) for _, first, last in segments]


def words_for_audio(audio: np.ndarray, rate: int, words: WordTimings | None, transcript: str | None,
                    aligner: TranscriptAligner) -> FittedWords | None:
    """The words a request's features use, fitted to its audio: its word timings as read, or its
    transcript aligned to the audio; None when it has neither (an empty word list is none)."""
    if transcript is not None:
        words = aligner.align(audio, rate, transcript)
    return fit_words(words, len(audio) / rate) if words is not None and words.words else None
