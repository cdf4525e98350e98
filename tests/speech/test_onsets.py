"""Speech onsets for beat alignment."""
from __future__ import annotations

import numpy as np

from bodyformer.speech.onsets import ONSET_RATE, audio_onsets


def test_onsets_are_found_where_tones_start():
    starts = (0.5, 1.3, 2.2)
    t = np.arange(3 * ONSET_RATE) / ONSET_RATE
    audio = np.zeros_like(t)
    for start in starts:
        burst = (t >= start) & (t < start + 0.4)
        fade = np.clip((start + 0.4 - t[burst]) / 0.2, 0, 1)  # dies away, as a syllable does: no click at its end
        audio[burst] = 0.3 * fade * np.sin(2 * np.pi * 440 * t[burst])
    # the same audio at 44.1 kHz: resampled to 16 kHz first
    for rate, signal in ((ONSET_RATE, audio), (44_100, np.interp(np.arange(3 * 44_100) / 44_100, t, audio))):
        found = audio_onsets(signal.astype(np.float32), rate)
        assert len(found) == len(starts)
        assert np.abs(found - np.array(starts)).max() < 0.03
