"""Voices beyond espeak-ng's for the demo corpus: Flite's CMU voices (libflite through ctypes) and
Festival's HTS voice (the `festival` program), each with word times from the engine's own segment
relation, not from the audio.

A voice is named `engine:voice` ("flite:slt", "festival:cmu_us_slt_arctic_hts"); a name without
an engine is espeak-ng's. An engine that is not installed fails at its first use with the Debian
package that brings it, never by falling back to another voice silently.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import soundfile as sf

from bodyformer.constants import AUDIO_RATE
from bodyformer.data.espeak import Espeak, TimedWord, Utterance, Voice
from bodyformer.speech.audio import resample

FLITE_VOICES = ("kal16", "awb", "rms", "slt")
# which of a Voice's settings each engine applies (the labels record only those)
APPLIES = {"espeak": ("rate", "pitch"), "flite": ("rate",), "festival": ()}  # the CMU voices of Debian's flite (kal16: kal at 16 kHz)
FESTIVAL_VOICES = ("cmu_us_slt_arctic_hts",)
# engine -> the Debian packages that bring it (Makefile `system-deps` installs them)
PACKAGES = {"espeak": "espeak-ng libespeak-ng-dev", "flite": "flite", "festival": "festival festvox-us-slt-hts"}
_WORD = re.compile(r"[A-Za-z]+(?:'[A-Za-z]+)?")  # a written word, as espeak.py splits them
_DEFAULT_WPM = 175  # taken as Flite's rate at a duration stretch of 1 (espeak-ng's default rate)


class VoiceEngineMissing(OSError):
    """A voice's engine is not installed; the message names the package to install (an OSError, so
    the CLI prints it as a message, not a traceback)."""


def engine_of(voice_name: str) -> str:
    """"flite:slt" -> "flite"; a name without an engine prefix is espeak-ng's."""
    engine, _, rest = voice_name.partition(":")
    if not rest:
        return "espeak"
    if engine not in PACKAGES:
        raise ValueError(f"unknown voice engine {engine!r} in {voice_name!r}: use espeak-ng names, "
                         f"{', '.join(f'flite:{v}' for v in FLITE_VOICES)} or "
                         f"{', '.join(f'festival:{v}' for v in FESTIVAL_VOICES)}")
    return engine


def _missing(engine: str, detail: str) -> VoiceEngineMissing:
    return VoiceEngineMissing(f"{detail}: install the Debian package(s) {PACKAGES[engine]} "
                              f"(`apt-get install {PACKAGES[engine]}`, or `make system-deps`), "
                              f"or build the corpus without {engine} voices (--voices, --held-out-voices)")


class Speaker:
    """Speaks with any voice; each engine is started at its first use."""

    def __init__(self) -> None:
        self._engines: dict[str, object] = {}

    def synthesize(self, text: str, voice: Voice, rate: int = AUDIO_RATE, seed: int = 0) -> Utterance:
        engine = engine_of(voice.name)
        if engine not in self._engines:
            self._engines[engine] = {"espeak": Espeak, "flite": Flite, "festival": Festival}[engine]()
        return self._engines[engine].synthesize(text, voice, rate, seed)

    @staticmethod
    def check(voice_names: tuple[str, ...]) -> None:
        """Fail now, before any recording is built, where a voice's engine is missing."""
        for engine in sorted({engine_of(name) for name in voice_names} - {"espeak"}):
            {"flite": Flite, "festival": Festival}[engine]()


class _Wave(ctypes.Structure):  # cst_wave
    _fields_ = [("type", ctypes.c_char_p), ("sample_rate", ctypes.c_int), ("num_samples", ctypes.c_int),
                ("num_channels", ctypes.c_int), ("samples", ctypes.POINTER(ctypes.c_short))]


class _Voice(ctypes.Structure):  # the head of cst_voice: its name and features
    _fields_ = [("name", ctypes.c_char_p), ("features", ctypes.c_void_p)]


# From a Token item: its first word's start (the end of the segment before it) and last word's end.
_TOKEN_START = "daughter1.R:SylStructure.daughter1.daughter1.R:Segment.p.end"
_TOKEN_END = "daughtern.R:SylStructure.daughtern.daughtern.R:Segment.end"


class Flite:
    """libflite with its CMU voices, in this process (Flite is deterministic: no seed to set)."""

    def __init__(self) -> None:
        path = ctypes.util.find_library("flite") or "libflite.so.1"
        try:
            self._lib = ctypes.CDLL(path)
        except OSError as error:
            raise _missing("flite", f"cannot load libflite ({path}): {error}") from None
        lib = self._lib
        lib.flite_init()
        lib.flite_synth_text.restype = ctypes.c_void_p
        lib.flite_synth_text.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
        lib.utt_wave.restype = ctypes.POINTER(_Wave)
        lib.utt_wave.argtypes = [ctypes.c_void_p]
        lib.utt_relation.restype = ctypes.c_void_p
        lib.utt_relation.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        lib.relation_head.restype = ctypes.c_void_p
        lib.relation_head.argtypes = [ctypes.c_void_p]
        lib.item_next.restype = ctypes.c_void_p
        lib.item_next.argtypes = [ctypes.c_void_p]
        lib.ffeature_string.restype = ctypes.c_char_p
        lib.ffeature_string.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        lib.ffeature_float.restype = ctypes.c_float
        lib.ffeature_float.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        lib.feat_set_float.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_float]
        lib.delete_utterance.argtypes = [ctypes.c_void_p]
        self._libc = ctypes.CDLL(ctypes.util.find_library("c"))
        self._libc.srand.argtypes = [ctypes.c_uint]
        self._voices: dict[str, ctypes.POINTER(_Voice)] = {}

    def _voice(self, name: str):
        if name not in self._voices:
            if name not in FLITE_VOICES:
                raise ValueError(f"unknown Flite voice {name!r}: one of {', '.join(FLITE_VOICES)}")
            library = f"libflite_cmu_us_{name}.so.1"
            try:
                register = getattr(ctypes.CDLL(library), f"register_cmu_us_{name}")
            except OSError as error:
                raise _missing("flite", f"cannot load Flite's voice {name} ({library}): {error}") from None
            register.restype = ctypes.POINTER(_Voice)
            register.argtypes = [ctypes.c_char_p]
            self._voices[name] = register(None)
        return self._voices[name]

    def synthesize(self, text: str, voice: Voice, rate: int = AUDIO_RATE, seed: int = 0) -> Utterance:
        """Speak `text`; words timed by Flite's segments. The rate sets the duration stretch; pitch is
        the voice's own. The same text, voice and seed give the same audio."""
        handle = self._voice(voice.name.partition(":")[2])
        self._libc.srand(seed)  # the CMU clustergen voices draw their excitation noise from rand()
        self._lib.feat_set_float(handle.contents.features, b"duration_stretch", _DEFAULT_WPM / voice.rate)
        utterance = self._lib.flite_synth_text(text.encode("utf-8"), handle)
        try:
            wave = self._lib.utt_wave(utterance).contents
            samples = np.ctypeslib.as_array(wave.samples, shape=(wave.num_samples * wave.num_channels,))
            audio = samples.reshape(-1, wave.num_channels).mean(axis=1).astype(np.float32) / 32768.0
            native = wave.sample_rate
            tokens = []
            item = self._lib.relation_head(self._lib.utt_relation(utterance, b"Token"))
            while item:
                tokens.append((self._lib.ffeature_string(item, b"name").decode("utf-8", "replace"),
                               float(self._lib.ffeature_float(item, _TOKEN_START.encode())),
                               float(self._lib.ffeature_float(item, _TOKEN_END.encode()))))
                item = self._lib.item_next(item)
        finally:
            self._lib.delete_utterance(utterance)
        return Utterance(audio=resample(audio, native, rate), rate=rate, words=engine_words(text, tokens))


# Festival prints each word of the Word relation with its first segment's start and last one's end.
_FESTIVAL_SCRIPT = """(voice_{voice})
(set! utt (utt.synth (Utterance Text "{text}")))
(utt.save.wave utt "{wav}" 'riff)
(mapcar (lambda (w) (format t "W\\t%s\\t%f\\t%f\\n" (item.name w)
   (item.feat w "R:SylStructure.daughter1.daughter1.segment_start")
   (item.feat w "R:SylStructure.daughtern.daughtern.end")))
 (utt.relation.items utt 'Word))
"""


class Festival:
    """The `festival` program with an HTS voice, one run an utterance (about a second). The HTS voice
    speaks at its own rate and pitch (it ignores Festival's Duration_Stretch), and the same text
    always gives the same audio."""

    def __init__(self) -> None:
        self._program = shutil.which("festival")
        if self._program is None:
            raise _missing("festival", "the `festival` program is not on PATH")
        self._checked: set[str] = set()

    def synthesize(self, text: str, voice: Voice, rate: int = AUDIO_RATE, seed: int = 0) -> Utterance:
        name = voice.name.partition(":")[2]
        if name not in FESTIVAL_VOICES:
            raise ValueError(f"unknown Festival voice {name!r}: one of {', '.join(FESTIVAL_VOICES)}")
        with tempfile.TemporaryDirectory(prefix="festival-") as folder:
            wav = Path(folder) / "utterance.wav"
            script = Path(folder) / "speak.scm"
            quoted = text.replace("\\", " ").replace('"', " ")
            script.write_text(_FESTIVAL_SCRIPT.format(voice=name, text=quoted, wav=wav))
            done = subprocess.run([self._program, "--batch", str(script)], capture_output=True, text=True)
            if not wav.exists():
                if "voice_" in done.stderr or "unbound variable" in done.stderr:
                    raise _missing("festival", f"Festival has no voice {name} ({done.stderr.strip()[-200:]})")
                raise RuntimeError(f"festival could not speak {text!r}: {done.stderr.strip()[-300:]}")
            audio, native = sf.read(wav, dtype="float32", always_2d=True)
        tokens = []
        for line in done.stdout.splitlines():
            fields = line.split("\t")
            if len(fields) == 4 and fields[0] == "W" and _WORD.search(fields[1]):
                tokens.append((fields[1], float(fields[2]), float(fields[3])))
        return Utterance(audio=resample(audio.mean(axis=1), native, rate), rate=rate,
                         words=engine_words(text, tokens))


def engine_words(text: str, spoken: list[tuple[str, float, float]]) -> list[TimedWord]:
    """The written words of `text` timed by an engine's (word, start, end) list, matched in order
    by their letters; a written word the engine spoke as several ("it's" as "it" "'s") spans
    them all. Raises where the two disagree, so a corpus never holds a misplaced word."""
    written = list(_WORD.finditer(text))
    words, k = [], 0
    for token in written:
        target, heard, start, end = _letters(token.group()), "", None, None
        while k < len(spoken) and len(heard) < len(target):
            piece = _letters(spoken[k][0])
            if piece:
                heard += piece
                start = spoken[k][1] if start is None else start
                end = spoken[k][2]
            k += 1
        if heard != target:
            raise RuntimeError(f"the engine's words {[s[0] for s in spoken]} do not match the text {text!r} "
                               f"at {token.group()!r}")
        words.append(TimedWord(word=token.group(), char_start=token.start(), start=round(start, 4),
                               end=round(max(end, start), 4)))
    return words


def _letters(word: str) -> str:
    return re.sub(r"[^a-z]", "", word.lower())
