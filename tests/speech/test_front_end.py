"""The level-normalised front-end: a voice at another gain or over a noise floor sounds as it does
clean, computed causally, so a live stream hears what a whole clip does."""
import numpy as np
import pytest

from bodyformer.speech.features import SpeechFeaturizer
from bodyformer.speech.front_end import FLOOR_BELOW_LEVEL, LevelNormalised, open_front_end
from bodyformer.speech.mel import log_mel
from bodyformer.speech.modes import MODE_NS
from bodyformer.speech.streaming import StreamingSpeech

RATE = 16_000


def level_normalised(audio: np.ndarray) -> np.ndarray:
    return LevelNormalised(27, 20).push(log_mel(audio.astype(np.float32), RATE))


def white_noise(length: int, dbfs: float, seed: int = 0) -> np.ndarray:
    return (np.random.default_rng(seed).standard_normal(length) * 10 ** (dbfs / 20)).astype(np.float32)


@pytest.mark.parametrize("gain_db", [-20.0, 10.0])
def test_another_gain_changes_the_front_end_far_less_than_the_log_mel(speech_16k, gain_db):
    louder = np.clip(speech_16k * 10 ** (gain_db / 20), -1.0, 1.0)  # +10 dB clips the fixture's peaks
    front_end_change = np.abs(level_normalised(louder) - level_normalised(speech_16k)).mean()
    log_mel_change = np.abs(log_mel(louder, RATE) - log_mel(speech_16k, RATE)).mean()
    assert front_end_change < 0.2 * log_mel_change


def test_a_noise_floor_leaves_the_pauses_at_the_floor(speech_16k, speech_words, encoder, pca):
    clean = SpeechFeaturizer(encoder, pca, front_end="level-normalised").compute(speech_16k, speech_words)
    pauses = clean.mode == MODE_NS
    noisy = level_normalised(speech_16k + white_noise(len(speech_16k), -40.0))
    raw_clean, raw_noisy = log_mel(speech_16k, RATE), log_mel(speech_16k + white_noise(len(speech_16k), -40.0), RATE)
    assert np.mean(np.isclose(noisy[pauses], FLOOR_BELOW_LEVEL)) > 0.9  # the noise is heard as silence
    assert np.mean(np.isclose(clean.features[pauses, :27], FLOOR_BELOW_LEVEL)) > 0.9
    assert np.abs(raw_noisy[pauses] - raw_clean[pauses]).mean() > 3.0  # as the log-mel does not


def test_silence_before_any_speech_is_the_floor():
    assert np.all(level_normalised(np.zeros(RATE, np.float32)) == np.float32(FLOOR_BELOW_LEVEL))
    assert np.all(level_normalised(white_noise(RATE, -45.0)) == np.float32(FLOOR_BELOW_LEVEL))


def test_frames_pushed_a_few_at_a_time_equal_the_whole_clip_and_peeking_moves_nothing(speech_16k):
    mel = log_mel(speech_16k, RATE)
    whole = LevelNormalised(27, 20).push(mel)
    state = LevelNormalised(27, 20)
    pieces = []
    for start in range(0, len(mel), 3):
        state.peek(mel[start:start + 5])
        pieces.append(state.push(mel[start:start + 3]))
    assert np.concatenate(pieces).tobytes() == whole.tobytes()


def test_a_live_stream_hears_what_the_whole_clip_does(speech_16k, speech_words, encoder, pca):
    featurizer = SpeechFeaturizer(encoder, pca, front_end="level-normalised")
    whole = featurizer.compute(speech_16k, speech_words).features
    live = StreamingSpeech(featurizer, RATE)
    step, start = RATE // 10, 0
    for i in range(0, len(speech_16k), step):
        live.add_audio(speech_16k[i:i + step])
        for word in speech_words:
            if i < word.end * RATE <= i + step:
                live.add_word(word)
        stop = live.available_frames
        if stop > start:
            assert live.features(start, stop).features[:, :27].tobytes() == whole[start:stop, :27].tobytes()
            start = max(0, stop - 10)  # ranges overlap and move on, as a live window's do
    live.end()
    assert live.features(start, live.available_frames).features[:, :27].tobytes() == whole[start:, :27].tobytes()


def test_an_unknown_front_end_is_refused_by_name():
    with pytest.raises(ValueError, match="unknown speech front-end 'loud'"):
        open_front_end("loud", 27, 20)
    with pytest.raises(ValueError, match="level-normalised"):
        SpeechFeaturizer(None, None, front_end="loud")


def test_the_log_mel_front_end_is_the_log_mel(speech_16k):
    assert SpeechFeaturizer(None, None).compute(speech_16k).features[:, :27].tobytes() == \
        log_mel(speech_16k, RATE).tobytes()
