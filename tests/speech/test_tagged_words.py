"""Gesture tags in the speech layer: read from the JSON word lists and inline transcript tags, kept
through the repairs, and heard as their class's direction by the featurizer (whole clips and live)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from bodyformer.constants import N_MELS, WORD_DIM
from bodyformer.speech.align import AlignmentError, TranscriptAligner
from bodyformer.speech.features import SpeechFeaturizer
from bodyformer.speech.gesture_tags import GestureTagError, GestureTags
from bodyformer.speech.mel import frame_span
from bodyformer.speech.streaming import StreamingSpeech
from bodyformer.speech.word_formats import read_word_timings
from bodyformer.speech.words import Word, WordTimingError, fit_words

TAGS = GestureTags(("wave", "guide"), np.arange(2 * WORD_DIM, dtype=np.float32).reshape(2, WORD_DIM),
                   np.full(WORD_DIM, -1.0, np.float32))


def tagged(words: list[Word], **tags: str) -> list[Word]:
    return [Word(w.word, w.start, w.end, tags.get(f"w{i}")) for i, w in enumerate(words)]


@pytest.mark.parametrize("words_format, scale", [(None, 1), ("json-milliseconds", 1000)])
def test_json_word_lists_carry_a_gesture_through_the_repairs(words_format, scale):
    document = json.dumps({"words": [{"word": "hello", "start": 0.5 * scale, "end": 0.5 * scale, "gesture": " Wave "},
                                     {"word": "there", "start": 0.6 * scale, "end": 0.9 * scale}]})
    fitted = fit_words(read_word_timings(document, words_format=words_format), 2.0)
    assert [w.gesture for w in fitted.words] == ["wave", None]
    assert fitted.warnings  # the zero-length word was given time, and kept its tag


def test_a_gesture_that_is_not_a_name_is_refused():
    with pytest.raises(WordTimingError, match="word 0: 'gesture' is a gesture class's name"):
        read_word_timings('[{"word": "hi", "start": 0, "end": 0.3, "gesture": 3}]')


def test_the_tags_file_round_trips(tmp_path):
    TAGS.save(tmp_path / "gesture_tags.npz")
    loaded = GestureTags.load(tmp_path / "gesture_tags.npz")
    assert loaded.classes == TAGS.classes and loaded.names == ("wave", "guide", "none")
    np.testing.assert_array_equal(loaded.vectors, TAGS.vectors)
    np.testing.assert_array_equal(loaded.none, TAGS.none)
    np.savez(tmp_path / "other.npz", mean=np.zeros(3))
    with pytest.raises(ValueError, match="not a gesture tags file: missing classes, vectors, none"):
        GestureTags.load(tmp_path / "other.npz")


def test_a_tagged_word_gets_its_class_direction(encoder, pca, speech_16k, speech_words):
    featurizer = SpeechFeaturizer(encoder, pca, gesture_tags=TAGS)
    words = tagged(speech_words, w1="guide", w4="none")
    features = featurizer.compute(speech_16k, words).features
    plain = featurizer.compute(speech_16k, speech_words).features
    changed = np.zeros(len(features), bool)
    for index in (1, 4):
        first, stop = frame_span(words[index].start, words[index].end, 20, len(features))
        assert (features[first:stop, N_MELS:] == TAGS.vector(words[index].gesture)).all()
        changed[first:stop] = True
    np.testing.assert_array_equal(features[~changed], plain[~changed])  # every other frame as untagged


def test_a_tag_the_model_cannot_honour_is_refused(encoder, pca, speech_16k, speech_words):
    with pytest.raises(GestureTagError, match=r"word 2 \('goodbye'\) has gesture 'dance', which is not one of "
                                              r"this model's: wave, guide, none"):
        SpeechFeaturizer(encoder, pca, gesture_tags=TAGS).compute(speech_16k, tagged(speech_words, w2="dance"))
    with pytest.raises(GestureTagError, match="this model version has no gesture tags"):
        SpeechFeaturizer(encoder, pca).compute(speech_16k, tagged(speech_words, w0="wave"))


def test_a_live_stream_hears_tags_as_a_whole_clip_does(encoder, pca, speech_16k, speech_words):
    featurizer = SpeechFeaturizer(encoder, pca, gesture_tags=TAGS)
    words = tagged(speech_words, w0="wave")
    stream = StreamingSpeech(featurizer, 16_000)
    for word in words:
        stream.add_word(word)
    stream.add_audio(speech_16k)
    stream.end()
    live = stream.features(0, stream.available_frames).features
    whole = featurizer.compute(speech_16k, words).features
    np.testing.assert_allclose(live[:, N_MELS:], whole[:, N_MELS:])
    refusing = StreamingSpeech(featurizer, 16_000)
    with pytest.raises(GestureTagError, match="'jump', which is not one of"):
        refusing.add_word(Word("hello", 0.4, 0.9, "jump"))


@pytest.fixture(scope="module")
def aligner() -> TranscriptAligner:
    return TranscriptAligner()


def test_inline_tags_go_to_the_next_word_and_are_not_spoken(aligner, speech_16k):
    plain = aligner.align(speech_16k, 16_000, "Hello there. Goodbye my friend, see you tomorrow")
    tags = aligner.align(speech_16k, 16_000, "[wave] Hello there. [Guide]Goodbye my friend, see you [none] tomorrow")
    assert [w.word for w in tags.words] == [w.word for w in plain.words]
    assert [w.start for w in tags.words] == [w.start for w in plain.words]
    assert [w.gesture for w in tags.words] == ["wave", None, "guide", None, None, None, None, "none"]


@pytest.mark.parametrize("transcript, message", [
    ("Hello there [wave]", "ends with the tag \\[wave\\]"),
    ("[wave] [bow] Hello there", "tags \\[wave\\] and \\[bow\\] stand before the same word"),
    ("[] Hello there", "an empty tag"),
])
def test_a_misplaced_tag_says_where_it_goes(aligner, speech_16k, transcript, message):
    with pytest.raises(AlignmentError, match=message):
        aligner.align(speech_16k, 16_000, transcript)
