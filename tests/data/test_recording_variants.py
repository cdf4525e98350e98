"""Recording variants: the same speech as other microphones, rooms, levels and channels capture it,
with its words where they were."""
from pathlib import Path

import numpy as np
import soundfile as sf

from bodyformer.data.recording_variants import recording_variant
from bodyformer.speech.mel import log_mel

SPEECH = Path(__file__).parents[1] / "fixtures" / "speech" / "speech_16k.wav"


def speech() -> np.ndarray:
    audio, _ = sf.read(SPEECH, dtype="float32")
    return audio


def test_a_variant_keeps_the_length_and_stays_in_range_and_its_seed_decides_it():
    audio = speech()
    first = recording_variant(audio, 16_000, np.random.default_rng([7, 0]))
    assert first.shape == audio.shape and first.dtype == np.float32 and np.abs(first).max() <= 1.0
    assert np.array_equal(first, recording_variant(audio, 16_000, np.random.default_rng([7, 0])))
    assert not np.array_equal(first, recording_variant(audio, 16_000, np.random.default_rng([7, 1])))


def test_variants_differ_in_level_and_pauses_are_no_longer_digital_silence():
    audio = speech()
    pause = slice(int(1.6 * 16_000), int(2.2 * 16_000))  # between the fixture's two utterances
    assert np.all(audio[pause] == 0)
    peaks, floors = [], []
    for k in range(12):
        varied = recording_variant(audio, 16_000, np.random.default_rng([1, k]))
        peaks.append(20 * np.log10(np.abs(varied).max()))
        floors.append(10 * np.log10(np.mean(varied[pause].astype(np.float64) ** 2) + 1e-20))
    assert max(peaks) - min(peaks) > 10  # levels from -35 to 0 dBFS
    assert min(floors) > -80 and max(floors) < -20  # a noise floor from -60 to -30 dBFS, filtered


def test_the_speech_stays_where_its_words_are():
    audio = speech()
    clean = log_mel(audio, 16_000).sum(axis=1)
    for k in range(6):
        varied = log_mel(recording_variant(audio, 16_000, np.random.default_rng([3, k])), 16_000).sum(axis=1)
        lags = [np.corrcoef(clean[5:-5], np.roll(varied, lag)[5:-5])[0, 1] for lag in range(-3, 4)]
        assert max(lags) > 0.6 and abs(int(np.argmax(lags)) - 3) <= 1  # no shift beyond a frame (a room's tail lags the energy a little)

