"""Speaking modes (appendix A) on known timelines, from words and from voice activity."""
from __future__ import annotations

import numpy as np

from bodyformer.constants import MODE_LS, MODE_NS, MODE_SS
from bodyformer.speech.mel import num_frames
from bodyformer.speech.modes import speaking_modes, split_utterances, voice_activity_modes
from bodyformer.speech.words import Word

# 0.5-1.2 s: one 0.7 s utterance (SS); 2.2-4.6 s: three words 0.2 s apart, one 2.4 s utterance (LS)
TIMELINE = [Word("a", 0.5, 0.8), Word("b", 0.9, 1.2), Word("c", 2.2, 2.6), Word("d", 2.8, 3.5), Word("e", 3.7, 4.6)]
# (mode, frames) runs of TIMELINE over 100 frames: utterances own the frames whose centres they hold
RUNS = [(MODE_NS, 10), (MODE_SS, 14), (MODE_NS, 20), (MODE_LS, 48), (MODE_NS, 8)]


def expected(runs: list[tuple[int, int]]) -> tuple[np.ndarray, np.ndarray]:
    mode = np.concatenate([np.full(length, value) for value, length in runs])
    mode_time = np.concatenate([np.arange(length) for _, length in runs])
    return mode, mode_time


def test_split_utterances_at_pauses():
    assert split_utterances(TIMELINE) == [[0, 1], [2, 3, 4]]
    assert split_utterances(TIMELINE, pause=0.15) == [[0, 1], [2], [3], [4]]
    assert split_utterances([]) == []


def test_speaking_modes_on_a_known_timeline():
    mode, mode_time = speaking_modes(TIMELINE, 100, fps=20)
    assert mode.dtype == np.int8 and mode_time.dtype == np.float32
    want_mode, want_time = expected(RUNS)
    np.testing.assert_array_equal(mode, want_mode)
    np.testing.assert_array_equal(mode_time, want_time)


def test_two_seconds_exactly_is_short_speaking():
    mode, _ = speaking_modes([Word("a", 0.5, 2.5)], 60, fps=20)
    assert set(mode.tolist()) == {MODE_NS, MODE_SS}


def test_mode_time_restarts_at_each_utterance_even_when_they_touch():
    mode, mode_time = speaking_modes([Word("x", 1.0, 1.5), Word("y", 1.5, 2.0)], 50, fps=20, pause=0.0)
    assert (mode[20:40] == MODE_SS).all()
    np.testing.assert_array_equal(mode_time[20:40], np.r_[np.arange(10), np.arange(10)])


def test_no_words_is_not_speaking():
    mode, mode_time = speaking_modes([], 30, fps=20)
    assert (mode == MODE_NS).all()
    np.testing.assert_array_equal(mode_time, np.arange(30))


def test_voice_activity_on_tone_bursts():
    rate = 16_000
    time = np.arange(6 * rate) / rate
    on = ((time >= 0.5) & (time < 1.0)) | ((time >= 1.2) & (time < 1.6)) | ((time >= 2.5) & (time < 5.0))
    rng = np.random.default_rng(0)
    audio = (np.where(on, 0.3 * np.sin(2 * np.pi * 220 * time), 0.0) + 3e-4 * rng.standard_normal(len(time)))
    mode, mode_time = voice_activity_modes(audio.astype(np.float32), rate, 120, fps=20)
    # the 0.2 s gap is shorter than the pause, so the first two bursts are one 1.1 s utterance
    want_mode, want_time = expected([(MODE_NS, 10), (MODE_SS, 22), (MODE_NS, 18), (MODE_LS, 50), (MODE_NS, 20)])
    np.testing.assert_array_equal(mode, want_mode)
    np.testing.assert_array_equal(mode_time, want_time)


def test_voice_activity_of_silence_is_not_speaking():
    mode, _ = voice_activity_modes(np.zeros(32_000, np.float32), 16_000, 40, fps=20)
    assert (mode == MODE_NS).all()


def test_voice_activity_agrees_with_the_words_on_real_speech(speech_16k, speech_words):
    total = num_frames(len(speech_16k), 16_000, 20)
    from_words, _ = speaking_modes(speech_words, total, fps=20)
    from_audio, _ = voice_activity_modes(speech_16k, 16_000, total, fps=20)
    assert np.mean(from_words == from_audio) > 0.9
    assert set(from_audio.tolist()) == {MODE_NS, MODE_SS, MODE_LS}
