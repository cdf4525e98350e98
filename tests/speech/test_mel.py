"""log_mel and the frame rules: T = ceil(S * fps / rate), frame i covers [i/fps, (i+1)/fps)."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.constants import N_MELS
from bodyformer.speech.mel import frame_span, log_mel, num_frames

RATE = 16_000


@pytest.mark.parametrize("samples, frames", [(0, 0), (1, 1), (799, 1), (800, 1), (801, 2), (16_000, 20),
                                             (16_001, 21)])
def test_num_frames_counts_a_partial_last_frame(samples, frames):
    assert num_frames(samples, RATE, 20) == frames


def test_log_mel_shape_matches_num_frames(speech_16k):
    mel = log_mel(speech_16k, RATE)
    assert mel.shape == (num_frames(len(speech_16k), RATE, 20), N_MELS) and mel.dtype == np.float32
    assert np.isfinite(mel).all()


def test_frames_are_the_same_bytes_however_many_are_computed_together(speech_16k):
    # a live stream computes its frames a few at a time, a whole clip all at once (runtime.live_generation)
    hop = RATE // 20
    whole = log_mel(speech_16k, RATE)
    for size in (1, 2, 7):
        pieces = [log_mel(speech_16k[i * hop:(i + size) * hop], RATE) for i in range(0, len(whole), size)]
        assert np.concatenate(pieces).tobytes() == whole.tobytes()


def test_a_tone_burst_lights_exactly_its_frames():
    time = np.arange(3 * RATE) / RATE
    burst = np.where((time >= 1.0) & (time < 1.5), np.sin(2 * np.pi * 440 * time), 0.0).astype(np.float32)
    mel = log_mel(burst, RATE)
    lit = np.flatnonzero(mel.max(axis=1) > mel.min() + 1.0)
    assert lit.tolist() == list(range(20, 30))


def test_rejects_a_rate_that_is_not_a_multiple_of_fps():
    with pytest.raises(ValueError, match="not a multiple"):
        log_mel(np.zeros(22_050, np.float32), 22_050)


@pytest.mark.parametrize("start, end, span", [
    (1.0, 1.5, (20, 30)),  # frame centres 1.025 .. 1.475
    (1.03, 1.08, (21, 22)),  # holds the centre of frame 21 (1.075) only
    (1.01, 1.02, (20, 21)),  # holds no centre: the frame holding its middle
    (4.9, 6.0, (98, 100)),  # clipped to the 100 frames there are
])
def test_frame_span_takes_the_frames_whose_centres_it_holds(start, end, span):
    assert frame_span(start, end, 20, 100) == span


def test_matches_librosa_melspectrogram_on_the_frames(speech_16k):
    import librosa

    padded = np.pad(speech_16k, (0, -len(speech_16k) % 800))
    reference = librosa.feature.melspectrogram(y=padded, sr=RATE, n_fft=800, hop_length=800, center=False,
                                               n_mels=N_MELS)  # [27, T]
    np.testing.assert_allclose(log_mel(speech_16k, RATE), np.log(np.maximum(reference.T, 1e-6)), atol=1e-4)


def test_empty_audio_has_no_frames():
    assert log_mel(np.zeros(0, np.float32), RATE).shape == (0, N_MELS)
