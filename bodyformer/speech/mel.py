"""Log-mel spectrogram at the motion frame rate, and the rules that map time to frames.

Frame i covers the samples of [i/fps, (i+1)/fps): the analysis window is exactly one hop long
and starts at the frame's start (no centring), so each mel frame describes the same stretch of
audio as the motion frame it conditions, and nothing from the next frame leaks in. The price is
the Hann taper at the frame's edges and a 20 Hz frequency resolution at 16 kHz (n_fft = hop =
800), ample for 27 mel bands.
"""
from __future__ import annotations

from functools import lru_cache
from math import ceil

import librosa
import numpy as np
import scipy.fft

from bodyformer.constants import FPS, N_MELS

# Floor of the mel power before the log, so digital silence gives a finite value (log = -13.8).
MEL_POWER_FLOOR = 1e-6


def num_frames(num_samples: int, rate: int, fps: int = FPS) -> int:
    """Frames for `num_samples` of audio: ceil(num_samples * fps / rate), a partial last frame counts."""
    return -(-num_samples * fps // rate)


def hop_length(rate: int, fps: int = FPS) -> int:
    """Samples per frame; the rate must be a whole multiple of fps so frames never drift."""
    if rate % fps:
        raise ValueError(f"audio rate {rate} Hz is not a multiple of {fps} fps; resample it first")
    return rate // fps


def frame_span(start: float, end: float, fps: int, total: int) -> tuple[int, int]:
    """Frames [a, b) whose centres (i + 0.5) / fps lie in [start, end), clipped to [0, total).

    A stretch too short to hold a frame centre still gets the one frame holding its middle, so
    no word or utterance vanishes.
    """
    first, stop = ceil(start * fps - 0.5), ceil(end * fps - 0.5)
    if stop <= first:
        first = int((start + end) / 2 * fps)
        stop = first + 1
    return min(max(first, 0), total), min(max(stop, 0), total)


def split_frames(audio: np.ndarray, rate: int, fps: int = FPS) -> np.ndarray:
    """Audio cut into frames [T, hop], the last one zero-padded."""
    hop = hop_length(rate, fps)
    count = num_frames(len(audio), rate, fps)
    padded = np.zeros(count * hop, dtype=np.float32)
    padded[:len(audio)] = audio
    return padded.reshape(count, hop)  # [T, hop]


def log_mel(audio: np.ndarray, rate: int, fps: int = FPS, n_mels: int = N_MELS) -> np.ndarray:
    """Natural-log mel power spectrogram [T, n_mels] float32, T = num_frames(len(audio), rate, fps).

    The same numbers as librosa.feature.melspectrogram(n_fft=hop, hop_length=hop, center=False)
    on the padded audio, computed with one matrix product: librosa's einsum is ten times slower.
    """
    framed = split_frames(audio, rate, fps)  # [T, hop]
    hop = framed.shape[1]
    power = np.abs(scipy.fft.rfft(framed * _window(hop), axis=1)) ** 2  # [T, hop // 2 + 1]
    # in float64, rounded once to float32: a float32 product rounds a row differently with the number
    # of rows beside it (OpenBLAS picks its kernels by tile), and a live stream computes its frames a
    # few at a time, where a whole clip computes them at once (runtime.live_generation: the same frames either way)
    mel = (power.astype(np.float64) @ _mel_basis(rate, hop, n_mels).T).astype(np.float32)  # [T, n_mels]
    return np.log(np.maximum(mel, MEL_POWER_FLOOR))


@lru_cache(maxsize=8)
def _window(length: int) -> np.ndarray:
    """A periodic Hann window over exactly one frame (librosa's "hann")."""
    return np.hanning(length + 1)[:-1].astype(np.float32)


@lru_cache(maxsize=8)
def _mel_basis(rate: int, n_fft: int, n_mels: int) -> np.ndarray:
    """librosa's Slaney-normalised mel filter bank [n_mels, n_fft // 2 + 1], float64."""
    return librosa.filters.mel(sr=rate, n_fft=n_fft, n_mels=n_mels).astype(np.float64)
