"""Decode request audio (WAV, FLAC, OGG, MP3, or raw PCM) into mono float32 at the model's rate."""
from __future__ import annotations

import io
from math import gcd

import numpy as np
import soundfile as sf
from scipy.signal import resample_poly

# MP3 and OGG headers give only an estimate of their length (encoder delay, padding, VBR), so a
# decode may fall a little short of it without the file being damaged.
_LENGTH_SLACK = 0.02
# Raw little-endian mono PCM, as live and streaming clients send it: encoding name -> sample type.
_PCM_DTYPES = {"pcm_s16le": np.dtype("<i2"), "pcm_f32le": np.dtype("<f4")}
PCM_ENCODINGS = tuple(_PCM_DTYPES)


def pcm_sample_bytes(encoding: str) -> int:
    """Bytes per sample of a raw PCM encoding (one of PCM_ENCODINGS)."""
    return _PCM_DTYPES[encoding].itemsize


class AudioError(ValueError):
    """The audio cannot be used: empty, not a supported format, damaged or too long."""


def decode_audio(data: bytes, rate: int, max_seconds: float | None = None) -> np.ndarray:
    """Decode audio bytes to mono float32 [S] at `rate` Hz.

    Raises AudioError for empty, truncated or non-audio input, and for audio longer than
    `max_seconds` (checked from the header, before decoding).
    """
    if not data:
        raise AudioError("audio is empty (0 bytes)")
    try:
        with sf.SoundFile(io.BytesIO(data)) as file:
            source_rate, declared = file.samplerate, file.frames
            _check_length(declared / source_rate, max_seconds)  # before decoding a huge file
            samples = file.read(dtype="float32", always_2d=True)  # [S, C]
            container = file.format
    except sf.LibsndfileError as error:
        raise AudioError(f"audio could not be decoded ({error.error_string}); "
                         "send WAV, FLAC, OGG or MP3") from None
    # libsndfile quietly decodes what is left of a cut WAV or OGG, so their framing is checked here
    exact = container == "WAV"
    if exact:
        declared = _wav_declared_frames(data) or declared
    if container == "OGG" and not _ogg_complete(data):
        raise AudioError("audio is truncated: the OGG stream stops before its last page")
    _check_length(len(samples) / source_rate, max_seconds)  # a header may understate the length
    if len(samples) < declared * (1 - (0 if exact else _LENGTH_SLACK)):
        raise AudioError(f"audio is truncated: its header promises {declared / source_rate:.2f} s "
                         f"but the file holds {len(samples) / source_rate:.2f} s")
    if len(samples) == 0:
        raise AudioError("audio holds no samples")
    if not np.isfinite(samples).all():
        raise AudioError("audio holds NaN or infinite samples")
    mono = samples.mean(axis=1) if samples.shape[1] > 1 else samples[:, 0]
    return resample(mono, source_rate, rate)


def decode_pcm(data: bytes, encoding: str, source_rate: int, rate: int,
               max_seconds: float | None = None) -> np.ndarray:
    """Raw mono PCM (`encoding` one of PCM_ENCODINGS) at `source_rate` Hz -> float32 [S] at `rate`.

    Raises AudioError for a partial sample, audio longer than `max_seconds`, and NaN or infinite
    samples.
    """
    dtype = _PCM_DTYPES[encoding]
    if len(data) % dtype.itemsize:
        raise AudioError(f"{encoding} audio must be a whole number of {dtype.itemsize}-byte samples; "
                         f"got {len(data)} bytes")
    samples = np.frombuffer(data, dtype)
    _check_length(len(samples) / source_rate, max_seconds)
    audio = samples.astype(np.float32) / (32768.0 if dtype.kind == "i" else 1.0)
    if not np.isfinite(audio).all():
        raise AudioError("audio holds NaN or infinite samples")
    return resample(audio, source_rate, rate)


def _check_length(seconds: float, max_seconds: float | None) -> None:
    if max_seconds is not None and seconds > max_seconds:
        raise AudioError(f"audio is {seconds:.1f} s long; the limit is {max_seconds:g} s")


def resample(audio: np.ndarray, source_rate: int, rate: int) -> np.ndarray:
    """Resample mono float32 audio from `source_rate` to `rate` (polyphase, scipy)."""
    if source_rate == rate:
        return np.ascontiguousarray(audio, dtype=np.float32)
    divisor = gcd(source_rate, rate)
    return resample_poly(audio, rate // divisor, source_rate // divisor).astype(np.float32)


def _wav_declared_frames(data: bytes) -> int | None:
    """The frame count a WAV header declares, or None where it does not say."""
    position, block_align = 12, 0
    while position + 8 <= len(data):
        chunk, size = data[position:position + 4], int.from_bytes(data[position + 4:position + 8], "little")
        if chunk == b"fmt ":
            block_align = int.from_bytes(data[position + 20:position + 22], "little")
        elif chunk == b"data":
            if size in (0, 0xFFFFFFFF) or not block_align:
                return None  # a streamed WAV whose writer did not know the length
            return size // block_align
        position += 8 + size + (size & 1)  # chunks are padded to an even size
    return None


def _ogg_complete(data: bytes) -> bool:
    """Whether the OGG pages run to the end of the data and the last one closes its stream."""
    position, last_flags = 0, 0
    while position < len(data):
        if data[position:position + 4] != b"OggS" or position + 27 > len(data):
            return False
        segments = data[position + 27:position + 27 + data[position + 26]]
        last_flags = data[position + 5]
        position += 27 + len(segments) + sum(segments)
    return position == len(data) and bool(last_flags & 0x04)  # 0x04: end of stream
