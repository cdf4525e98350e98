"""A corpus recording's speech as other recordings would capture it: the waveform varied before
its features are computed.

The demo corpus's espeak-ng speech is loud, clean, full band and paused in digital silence. What
users send is none of these: a laptop microphone in a room, a phone call, a podcast's MP3, a
voice at -30 dBFS over a hiss. Each variant draws, from the recording's own seeded generator:

- a microphone: a high-pass at 50 to 300 Hz and a low-pass at 3.4 to 8 kHz, a tilt of -6 to +6 dB
  across the band;
- half the time a room: reverberation with a decay time (RT60) of 0.2 to 0.8 s, wet 20 to 60%;
- a noise floor from -60 to -30 dBFS, white, pink or brown;
- a level: the speech's peak at -35 to 0 dBFS, a fifth of the time driven up to 6 dB past full
  scale and clipped;
- half the time a channel: the telephone band (8 kHz and back), or MP3 or Opus at a low bitrate.

Word times do not change: every step keeps the samples where they were (the filters are applied
forwards and backwards, the reverb adds only a tail).
"""
from __future__ import annotations

import io
from math import gcd

import numpy as np
import soundfile as sf
from scipy.signal import butter, fftconvolve, resample_poly, sosfiltfilt


def recording_variant(audio: np.ndarray, rate: int, rng: np.random.Generator) -> np.ndarray:
    """`audio` (mono float32 in [-1, 1] at `rate`) as another recording would capture it."""
    x = audio.astype(np.float64)
    x = _microphone(x, rate, rng)
    if rng.random() < 0.5:
        x = _room(x, rate, rng)
    peak = np.max(np.abs(x)) or 1.0
    level_db = rng.uniform(-35.0, 0.0)
    if rng.random() < 0.2:
        level_db += rng.uniform(0.0, 6.0)
    x = x / peak * 10 ** (level_db / 20)
    x = x + _noise(len(x), rng) * 10 ** (rng.uniform(-60.0, -30.0) / 20)
    x = np.clip(x, -1.0, 1.0)
    channel = rng.choice(["none", "telephone", "mp3", "opus"], p=[0.5, 0.2, 0.15, 0.15])
    if channel == "telephone":
        x = _resampled(_resampled(x, rate, 8000), 8000, rate)
    elif channel != "none":
        x = _through_codec(x.astype(np.float32), rate, channel, rng)
    return np.clip(x, -1.0, 1.0).astype(np.float32)[:len(audio)]


def _microphone(x: np.ndarray, rate: int, rng: np.random.Generator) -> np.ndarray:
    nyquist = rate / 2
    high_pass = butter(2, rng.uniform(50.0, 300.0), "highpass", fs=rate, output="sos")
    x = sosfiltfilt(high_pass, x)
    cutoff = rng.uniform(3400.0, 8000.0)
    if cutoff < 0.95 * nyquist:
        x = sosfiltfilt(butter(4, cutoff, "lowpass", fs=rate, output="sos"), x)
    # a tilt: the signal plus or minus its 1 kHz-and-up part, up to 6 dB either way at the top
    tilt = 10 ** (rng.uniform(-6.0, 6.0) / 20) - 1.0
    upper = sosfiltfilt(butter(1, 1000.0, "highpass", fs=rate, output="sos"), x)
    return x + tilt * upper


def _room(x: np.ndarray, rate: int, rng: np.random.Generator) -> np.ndarray:
    rt60 = rng.uniform(0.2, 0.8)
    t = np.arange(int(rt60 * rate)) / rate
    tail = rng.standard_normal(len(t)) * np.exp(-6.9 * t / rt60)  # -60 dB at rt60
    tail[0] = 0.0
    tail /= np.sqrt(np.sum(tail ** 2)) or 1.0
    wet = rng.uniform(0.2, 0.6)
    reverberant = fftconvolve(x, tail)[:len(x)]
    return (1 - wet) * x + wet * reverberant * (np.sqrt(np.mean(x ** 2)) / (np.sqrt(np.mean(reverberant ** 2)) or 1.0))


def _noise(length: int, rng: np.random.Generator) -> np.ndarray:
    """Unit-RMS noise, white, pink (1/f power) or brown (1/f^2)."""
    colour = rng.choice([0.0, 1.0, 2.0])
    spectrum = np.fft.rfft(rng.standard_normal(length))
    frequencies = np.maximum(np.fft.rfftfreq(length), 1.0 / length)
    noise = np.fft.irfft(spectrum / frequencies ** (colour / 2), n=length)
    return noise / (np.sqrt(np.mean(noise ** 2)) or 1.0)


def _resampled(x: np.ndarray, source: int, target: int) -> np.ndarray:
    divisor = gcd(source, target)
    return resample_poly(x, target // divisor, source // divisor)


def _through_codec(x: np.ndarray, rate: int, codec: str, rng: np.random.Generator) -> np.ndarray:
    """Encoded and decoded again, at a compression level that gives about 32 to 64 kbit/s."""
    buffer = io.BytesIO()
    fmt, subtype = ("MP3", "MPEG_LAYER_III") if codec == "mp3" else ("OGG", "OPUS")
    with sf.SoundFile(buffer, "w", rate, 1, subtype=subtype, format=fmt,
                      compression_level=float(rng.uniform(0.4, 0.9))) as out:
        out.write(x)
    buffer.seek(0)
    decoded, _ = sf.read(buffer, dtype="float64")
    if len(decoded) < len(x):
        decoded = np.concatenate([decoded, np.zeros(len(x) - len(decoded))])
    return decoded[:len(x)]
