"""SpeechFeaturizer: layout, word vectors on word frames only, modes, and the real text encoder.

Most tests use the stand-in encoder and PCA from conftest.py (fixtures `encoder`, `pca`); the
last one loads the exported MiniLM encoder (committed under model_store/text-encoders/).
"""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.constants import MODE_LS, MODE_NS, MODE_SS, N_MELS, SPEECH_DIM, WORD_DIM
from bodyformer.speech.features import SpeechFeaturizer
from bodyformer.speech.mel import frame_span, log_mel, num_frames
from bodyformer.speech.words import Word, WordTimingError



def test_features_with_words(speech_16k, speech_words, encoder, pca):
    result = SpeechFeaturizer(encoder, pca).compute(speech_16k, speech_words)
    total = num_frames(len(speech_16k), 16_000, 20)
    assert result.features.shape == (total, SPEECH_DIM) and result.features.dtype == np.float32
    assert result.mode.shape == result.mode_time.shape == (total,)
    assert result.has_words and result.fps == 20 and result.words == tuple(speech_words)
    np.testing.assert_array_equal(result.features[:, :N_MELS], log_mel(speech_16k, 16_000))
    # each utterance is encoded alone, as its own context
    assert encoder.calls == [["hello", "there"], ["goodbye", "my", "friend", "see", "you", "tomorrow"]]
    assert set(result.mode.tolist()) == {MODE_NS, MODE_SS, MODE_LS}


def test_word_columns_hold_the_word_on_its_frames_and_zero_in_silence(speech_16k, speech_words, encoder, pca):
    result = SpeechFeaturizer(encoder, pca).compute(speech_16k, speech_words)
    columns = result.features[:, N_MELS:]
    vectors = np.concatenate([pca.transform(encoder.encode_utterance(call)) for call in list(encoder.calls)])
    in_a_word = np.zeros(len(columns), dtype=bool)
    for word, vector in zip(speech_words, vectors):
        first, stop = frame_span(word.start, word.end, 20, len(columns))
        np.testing.assert_array_equal(columns[first:stop], np.broadcast_to(vector, (stop - first, WORD_DIM)))
        in_a_word[first:stop] = True
    assert (columns[~in_a_word] == 0).all() and (~in_a_word).sum() > 30
    assert (columns[result.mode == MODE_NS] == 0).all()


def test_without_words_modes_come_from_voice_activity(speech_16k):
    result = SpeechFeaturizer(None, None).compute(speech_16k)
    assert not result.has_words and result.words == ()
    assert (result.features[:, N_MELS:] == 0).all()
    assert set(result.mode.tolist()) == {MODE_NS, MODE_SS, MODE_LS}


def test_an_empty_transcript_is_silence(speech_16k, encoder, pca):
    result = SpeechFeaturizer(encoder, pca).compute(speech_16k, [])
    assert result.has_words and (result.mode == MODE_NS).all() and encoder.calls == []


def test_rejects_words_past_the_audio(speech_16k, encoder, pca):
    with pytest.raises(WordTimingError, match="after the audio ends at 5.91 s"):
        SpeechFeaturizer(encoder, pca).compute(speech_16k, [Word("late", 5.5, 7.0)])


def test_words_need_an_encoder(speech_16k, speech_words):
    with pytest.raises(ValueError, match="need a text encoder and a word PCA"):
        SpeechFeaturizer(None, None).compute(speech_16k, speech_words)


def test_with_the_real_text_encoder(speech_16k, speech_words, encoder_dir):
    from bodyformer.speech.pca import WordPCA
    from bodyformer.speech.text_encoder import TextEncoder

    text_encoder = TextEncoder.load(encoder_dir)
    sentences = [line.split() for line in ("hello there", "goodbye my friend", "see you tomorrow my friend",
                                            "turn left this way please and then wave goodbye to all of them",
                                            "over there by the big old tree is where we met for the first time",
                                            "I really do not know what you mean by that but I will try")]
    pca = WordPCA.fit(np.concatenate([text_encoder.encode_utterance(s) for s in sentences]), dim=WORD_DIM)
    result = SpeechFeaturizer(text_encoder, pca).compute(speech_16k, speech_words)
    columns = result.features[:, N_MELS:]
    assert np.isfinite(columns).all()
    hello = frame_span(0.400, 0.909, 20, len(columns))
    np.testing.assert_allclose(columns[hello[0]], pca.transform(text_encoder.encode_utterance(["hello", "there"]))[0],
                               rtol=1e-4, atol=1e-4)
    assert (columns[result.mode == MODE_NS] == 0).all()
    for word in speech_words:
        first, stop = frame_span(word.start, word.end, 20, len(columns))
        assert np.abs(columns[first:stop]).sum(axis=1).min() > 0
