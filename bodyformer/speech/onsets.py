"""Speech onsets: where syllables and words start, for beat alignment (evaluate.beat_alignment).

`librosa.onset.onset_detect` on the mono audio resampled to 16 kHz, over
`librosa.onset.onset_strength`: the spectral flux of a 40-band mel spectrogram with a 512-sample
(32 ms) FFT and a 160-sample (10 ms) hop, peak-picked with the parameters below, in seconds, not
backtracked. Not the model's log-mel: its 50 ms frames blur syllable onsets.
"""
from __future__ import annotations

import librosa
import numpy as np

from bodyformer.speech.audio import resample

ONSET_RATE = 16_000
_HOP = 160  # 10 ms
_ONSET_STRENGTH = {"hop_length": _HOP, "n_fft": 512, "n_mels": 40}
# librosa's own defaults at a 10 ms hop (pre_max 30 ms, post_max 1 hop, pre_avg 100 ms, post_avg
# 100 ms + 1 hop, delta 0.07 of the normalised envelope), written out so a librosa release cannot
# change them; wait 100 ms (one sigma of beat alignment) instead of 30 ms between onsets
_PEAK_PICKING = {"pre_max": 3, "post_max": 1, "pre_avg": 10, "post_avg": 11, "delta": 0.07, "wait": 10}


def audio_onsets(audio: np.ndarray, rate: int) -> np.ndarray:
    """Onset times [K] in seconds of mono float32 `audio` at `rate` Hz."""
    audio = resample(audio, rate, ONSET_RATE)
    envelope = librosa.onset.onset_strength(y=audio, sr=ONSET_RATE, **_ONSET_STRENGTH)
    return librosa.onset.onset_detect(onset_envelope=envelope, sr=ONSET_RATE, hop_length=_HOP, units="time",
                                      backtrack=False, **_PEAK_PICKING)
