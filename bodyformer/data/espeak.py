"""Speech synthesis with libespeak-ng through ctypes, with word timings from its own events.

espeak-ng reports the start of every word (espeakEVENT_WORD: the audio position in ms and the
word's place in the text). A word ends where the next one starts, less the pause between
them, which is found from the audio's energy.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import re
import struct
from dataclasses import dataclass

import numpy as np
from bodyformer.constants import AUDIO_RATE
from bodyformer.speech.audio import resample

_AUDIO_OUTPUT_SYNCHRONOUS = 2
_INITIALIZE_DONT_EXIT = 0x8000
_POS_CHARACTER = 1
_CHARS_UTF8 = 1
_EVENT_LIST_TERMINATED, _EVENT_WORD = 0, 1
_PARAM_RATE, _PARAM_PITCH, _PARAM_RANGE = 1, 3, 4

_ENERGY_HOP_S = 0.005  # the grain of the energy trim
_SILENCE_DB = -50.0  # below the utterance's peak frame energy: not speech
_WORD = re.compile(r"[A-Za-z]+(?:'[A-Za-z]+)?")  # a written word; punctuation is not spoken


class EspeakError(RuntimeError):
    """libespeak-ng is missing or refused a call."""


class _EventId(ctypes.Union):
    _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p), ("string", ctypes.c_char * 8)]


class _Event(ctypes.Structure):
    _fields_ = [
        ("type", ctypes.c_int),
        ("unique_identifier", ctypes.c_uint),
        ("text_position", ctypes.c_int),
        ("length", ctypes.c_int),
        ("audio_position", ctypes.c_int),
        ("sample", ctypes.c_int),
        ("user_data", ctypes.c_void_p),
        ("id", _EventId),
    ]


_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int, ctypes.POINTER(_Event))


@dataclass(frozen=True)
class Voice:
    """An espeak-ng voice ("en-us", "en-gb+f2"), speaking rate in words a minute, pitch 0-100."""

    name: str
    rate: int = 175
    pitch: int = 50
    pitch_range: int = 50


@dataclass(frozen=True)
class TimedWord:
    """One spoken word: its text (as written in the input), character offset, seconds."""

    word: str
    char_start: int
    start: float
    end: float


@dataclass(frozen=True)
class Utterance:
    audio: np.ndarray  # float32 [S] at `rate`
    rate: int
    words: list[TimedWord]

    @property
    def seconds(self) -> float:
        return len(self.audio) / self.rate


class Espeak:
    """libespeak-ng, initialised once; each synthesis runs in a forked child of this process.

    espeak-ng keeps state from one synthesis to the next (pause lengths change after the first)
    and draws noise from libc rand(), so the same text would not give the same audio twice in
    one process. A child forked from the untouched engine, with rand() seeded, always starts
    from the same state: the corpus stays the same for a seed.
    """

    def __init__(self, library: str | None = None) -> None:
        path = library or ctypes.util.find_library("espeak-ng") or "libespeak-ng.so.1"
        try:
            self._lib = ctypes.CDLL(path)
        except OSError as error:
            raise EspeakError(f"cannot load libespeak-ng ({path}): {error}") from error
        self._lib.espeak_Initialize.restype = ctypes.c_int
        self._lib.espeak_Initialize.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int]
        self._lib.espeak_SetVoiceByName.argtypes = [ctypes.c_char_p]
        self._lib.espeak_SetParameter.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int]
        self._lib.espeak_Synth.argtypes = [
            ctypes.c_void_p, ctypes.c_size_t, ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
            ctypes.POINTER(ctypes.c_uint), ctypes.c_void_p,
        ]
        self._libc = ctypes.CDLL(ctypes.util.find_library("c"))
        self._libc.srand.argtypes = [ctypes.c_uint]
        self.native_rate = self._lib.espeak_Initialize(_AUDIO_OUTPUT_SYNCHRONOUS, 0, None, _INITIALIZE_DONT_EXIT)
        if self.native_rate <= 0:
            raise EspeakError("espeak_Initialize failed")
        self._chunks: list[bytes] = []
        self._events: list[tuple[int, int, int, int]] = []  # (type, text position, length, ms)
        self._callback = _CALLBACK(self._on_synth)  # kept on self so it is not garbage-collected
        self._lib.espeak_SetSynthCallback(self._callback)

    def _on_synth(self, wav, num_samples, events) -> int:
        if num_samples > 0:
            self._chunks.append(ctypes.string_at(wav, num_samples * 2))  # int16 samples
        i = 0
        while events[i].type != _EVENT_LIST_TERMINATED:
            event = events[i]
            self._events.append((event.type, event.text_position, event.length, event.audio_position))
            i += 1
        return 0  # 0 = continue synthesis

    def synthesize(self, text: str, voice: Voice, rate: int = AUDIO_RATE, seed: int = 0) -> Utterance:
        """Speak `text` in `voice`; the audio at `rate` (mono float32) and a timing per word.

        The same text, voice and seed give the same audio."""
        reader, writer = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: synthesise, send the samples and events, and leave at once
            os.close(reader)
            status = 1
            try:
                payload = self._synthesize_here(text, voice, seed)
                with os.fdopen(writer, "wb") as pipe:
                    pipe.write(payload)
                status = 0
            finally:
                os._exit(status)
        os.close(writer)
        with os.fdopen(reader, "rb") as pipe:
            payload = pipe.read()
        _, status = os.waitpid(pid, 0)
        if status != 0 or len(payload) < 8:
            raise EspeakError(f"espeak-ng could not speak {text!r} in voice {voice.name!r} "
                              "(an unknown voice, or the synthesis failed)")
        num_samples, num_events = struct.unpack("<ii", payload[:8])
        samples = np.frombuffer(payload, dtype="<i2", count=num_samples, offset=8)
        events = np.frombuffer(payload, dtype="<i4", offset=8 + 2 * num_samples).reshape(num_events, 4)
        audio = resample(samples.astype(np.float32) / 32768.0, self.native_rate, rate)
        return Utterance(audio=audio, rate=rate,
                         words=_word_timings(text, [tuple(e) for e in events.tolist()], audio, rate))

    def _synthesize_here(self, text: str, voice: Voice, seed: int) -> bytes:
        """Run espeak-ng in this process; the samples and events packed for the parent."""
        self._libc.srand(seed)
        if self._lib.espeak_SetVoiceByName(voice.name.encode()) != 0:
            raise EspeakError(f"unknown espeak-ng voice {voice.name!r}")
        for parameter, value in ((_PARAM_RATE, voice.rate), (_PARAM_PITCH, voice.pitch),
                                 (_PARAM_RANGE, voice.pitch_range)):
            self._lib.espeak_SetParameter(parameter, value, 0)
        data = text.encode("utf-8") + b"\0"
        if self._lib.espeak_Synth(data, len(data), 0, _POS_CHARACTER, 0, _CHARS_UTF8, None, None) != 0:
            raise EspeakError(f"espeak_Synth failed for {text!r}")
        self._lib.espeak_Synchronize()
        samples = b"".join(self._chunks)
        events = b"".join(struct.pack("<iiii", *event) for event in self._events)
        return struct.pack("<ii", len(samples) // 2, len(self._events)) + samples + events


def _word_timings(text: str, events: list[tuple[int, int, int, int]], audio: np.ndarray,
                  rate: int) -> list[TimedWord]:
    """One timing per written word of `text`, from espeak's WORD and END events.

    espeak may split a written word ("it's" gives "it" and "s"): the word takes its first event.
    It may also speak two words as one ("in the"): the event's span is shared between them by
    their lengths. A word ends at the next word's start, less the pause before it, trimmed by
    the audio's energy; the last word at the end of the audio, trimmed the same way. (espeak's
    clause END events come up to tens of ms before the voice dies away, so they are not used.)
    """
    tokens = list(_WORD.finditer(text))
    starts: list[float | None] = [None] * len(tokens)
    for kind, position, length, ms in events:
        if kind != _EVENT_WORD or length == 0:
            continue
        char = position - 1  # espeak counts characters from 1
        for i, token in enumerate(tokens):
            if token.start() <= char < token.end() and starts[i] is None:
                starts[i] = ms / 1000.0
    if not tokens:
        return []
    if starts[0] is None:
        raise EspeakError(f"espeak-ng reported no word event for {tokens[0].group()!r} in {text!r}")
    seconds = len(audio) / rate
    voiced = _voiced_mask(audio, rate)
    spans = _spans(tokens, starts, seconds)
    words: list[TimedWord] = []
    for token, (start, limit) in zip(tokens, spans):
        start, end = _trim_silence(voiced, start, limit)
        words.append(TimedWord(word=token.group(), char_start=token.start(),
                               start=round(float(start), 4), end=round(float(end), 4)))
    return words


def _spans(tokens: list[re.Match], starts: list[float | None], seconds: float) -> list[tuple[float, float]]:
    """[start, limit) per token: an event's span runs to the next event (the last to the audio's
    end), shared by character count among the tokens that had no event of their own."""
    spans: list[tuple[float, float]] = []
    i = 0
    while i < len(tokens):
        k = i + 1
        while k < len(tokens) and starts[k] is None:
            k += 1
        start = float(starts[i])
        limit = float(starts[k]) if k < len(tokens) else seconds
        lengths = np.array([len(t.group()) for t in tokens[i:k]], dtype=np.float64)
        edges = start + (limit - start) * np.concatenate([[0.0], np.cumsum(lengths) / lengths.sum()])
        spans += [(float(a), float(min(b, seconds))) for a, b in zip(edges[:-1], edges[1:])]
        i = k
    return spans


def _voiced_mask(audio: np.ndarray, rate: int) -> np.ndarray:
    """One flag per `_ENERGY_HOP_S` of audio: is its energy within `_SILENCE_DB` of the peak?"""
    hop = max(1, int(rate * _ENERGY_HOP_S))
    frames = len(audio) // hop
    if frames == 0:
        return np.zeros(0, bool)
    energy = (audio[: frames * hop].reshape(frames, hop) ** 2).mean(axis=1)
    db = 10 * np.log10(energy + 1e-12)
    return db > db.max() + _SILENCE_DB


def _trim_silence(voiced: np.ndarray, start: float, limit: float) -> tuple[float, float]:
    """[start, limit) shrunk to its voiced frames; kept as one frame when none is voiced."""
    # Only frames wholly inside [start, limit): a frame across `limit` holds the next word's onset.
    first, last = int(np.ceil(start / _ENERGY_HOP_S)), int(limit / _ENERGY_HOP_S)
    hits = np.flatnonzero(voiced[first:last])
    if len(hits) == 0:
        return start, max(start, min(limit, start + _ENERGY_HOP_S))
    return (max(start, (first + hits[0]) * _ENERGY_HOP_S),
            min(limit, (first + hits[-1] + 1) * _ENERGY_HOP_S))
