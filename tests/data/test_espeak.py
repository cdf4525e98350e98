import numpy as np
import pytest

from bodyformer.constants import AUDIO_RATE
from bodyformer.data.espeak import Espeak, Voice


@pytest.fixture(scope="module")
def espeak() -> Espeak:
    return Espeak()


@pytest.mark.parametrize("voice", [Voice("en-us"), Voice("en+f3", rate=150, pitch=70), Voice("en-us+m3", rate=210)])
def test_one_timing_per_word_in_order(espeak, voice):
    text = "Well, thank you, it's nice to meet you. I have a question in the end."
    utterance = espeak.synthesize(text, voice)
    assert [w.word for w in utterance.words] == ["Well", "thank", "you", "it's", "nice", "to", "meet", "you",
                                                  "I", "have", "a", "question", "in", "the", "end"]
    assert utterance.rate == AUDIO_RATE
    for before, after in zip(utterance.words, utterance.words[1:]):
        assert before.start < before.end <= after.start + 1e-6
    assert 0 <= utterance.words[0].start and utterance.words[-1].end <= utterance.seconds


def test_word_spans_hold_the_speech(espeak):
    utterance = espeak.synthesize("Goodbye. See you later, over there.", Voice("en-us"))
    audio, rate = utterance.audio, utterance.rate
    for word in utterance.words:
        inside = audio[int(word.start * rate):int(word.end * rate)]
        assert np.sqrt(np.mean(inside ** 2)) > 0.01, word
    # the sentence pause after "Goodbye" is trimmed off the word and is silent
    first, second = utterance.words[0], utterance.words[1]
    assert second.start - first.end > 0.1
    gap = audio[int((first.end + 0.02) * rate):int((second.start - 0.02) * rate)]
    assert np.abs(gap).max() < 1e-3


def test_unknown_voice_is_an_error(espeak):
    with pytest.raises(Exception, match="voice"):
        espeak.synthesize("hello", Voice("xx-not-a-voice"))
