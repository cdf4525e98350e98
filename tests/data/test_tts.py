"""Flite's and Festival's voices: real synthesis, word times from the engines' own segments."""
import numpy as np
import pytest

from bodyformer.constants import AUDIO_RATE
from bodyformer.data.espeak import Voice
from bodyformer.data.tts import Festival, Speaker, VoiceEngineMissing, engine_of
from bodyformer.speech.align import TranscriptAligner

TEXT = "Hi folks, great to see all of you here. That's right, I'm off."
WRITTEN = ["Hi", "folks", "great", "to", "see", "all", "of", "you", "here", "That's", "right", "I'm", "off"]
VOICES = [Voice("flite:kal16", rate=150), Voice("flite:slt", rate=200), Voice("flite:rms"), Voice("flite:awb"),
          Voice("festival:cmu_us_slt_arctic_hts")]


@pytest.fixture(scope="module")
def speaker() -> Speaker:
    return Speaker()


@pytest.mark.parametrize("voice", VOICES, ids=lambda v: v.name)
def test_words_timed_in_order_hold_speech_and_agree_with_the_aligner(speaker, voice):
    utterance = speaker.synthesize(TEXT, voice, seed=3)
    assert utterance.rate == AUDIO_RATE and [w.word for w in utterance.words] == WRITTEN
    for before, after in zip(utterance.words, utterance.words[1:]):
        assert before.start < before.end <= after.start + 1e-6
    assert 0 <= utterance.words[0].start and utterance.words[-1].end <= utterance.seconds + 1e-3
    audio, rate = utterance.audio, utterance.rate
    for word in utterance.words:
        assert np.sqrt(np.mean(audio[int(word.start * rate):int(word.end * rate)] ** 2)) > 0.01, word
    aligned = TranscriptAligner().align(audio, rate, TEXT).words
    starts = [abs(a.start - w.start) for a, w in zip(aligned, utterance.words) if a.start is not None]
    assert len(starts) == len(WRITTEN) and np.median(starts) < 0.06, starts


@pytest.mark.parametrize("voice", VOICES[:2] + VOICES[-1:], ids=lambda v: v.name)
def test_same_text_voice_and_seed_give_the_same_audio(speaker, voice):
    first, again = (speaker.synthesize("Goodbye everyone, see you soon.", voice, seed=5) for _ in range(2))
    assert np.array_equal(first.audio, again.audio) and first.words == again.words


def test_a_missing_engine_names_its_package(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))  # no festival program on it
    with pytest.raises(VoiceEngineMissing, match="festvox-us-slt-hts"):
        Festival()
    with pytest.raises(VoiceEngineMissing, match="apt-get install festival"):
        Speaker.check(("en-us", "festival:cmu_us_slt_arctic_hts"))


def test_voice_names_choose_their_engine(speaker):
    assert [engine_of(n) for n in ("en-us+f2", "flite:slt", "festival:cmu_us_slt_arctic_hts")] == \
        ["espeak", "flite", "festival"]
    with pytest.raises(ValueError, match="flite:kal16"):
        engine_of("coqui:vits")
    with pytest.raises(ValueError, match="unknown Flite voice"):
        speaker.synthesize("hello", Voice("flite:nobody"))
