"""Every engine's output for the speech fixture, in the shape the engine documents
(tests/fixtures/speech/words/, made by make_engine_fixtures.py), read to the fixture's words."""
from __future__ import annotations

import json
import re

import pytest

from bodyformer.speech.word_formats import UnknownWordFormat, read_word_timings
from bodyformer.speech.words import WordTimingError, fit_words

ENGINES = [("polly_speech_marks.jsonl", "polly"), ("aws_transcribe.json", "aws-transcribe"),
           ("azure_detailed.json", "azure"), ("deepgram.json", "deepgram"), ("assemblyai.json", "assemblyai"),
           ("assemblyai_words.json", "assemblyai"),
           ("elevenlabs_with_timestamps.json", "elevenlabs"), ("whisperx.json", "whisperx")]


def plain(text: str) -> str:
    return re.sub(r"[^\w']", "", text.lower())


@pytest.mark.parametrize("name, words_format", ENGINES)
def test_each_engine_is_detected_and_gives_the_fixture_words(name, words_format, speech_dir, speech_words,
                                                             speech_seconds):
    timings = read_word_timings((speech_dir / "words" / name).read_bytes(), name)
    assert timings.format == words_format
    fitted = fit_words(timings, speech_seconds)
    assert fitted.warnings == []
    assert [plain(w.word) for w in fitted.words] == [w.word for w in speech_words]
    assert [w.start for w in fitted.words] == pytest.approx([w.start for w in speech_words], abs=1e-3)
    if words_format != "polly":  # speech marks carry no end times (next test)
        assert [w.end for w in fitted.words] == pytest.approx([w.end for w in speech_words], abs=1e-3)


@pytest.mark.parametrize("name, words_format", ENGINES)
def test_naming_the_format_reads_the_same(name, words_format, speech_dir):
    data = (speech_dir / "words" / name).read_bytes()
    assert read_word_timings(data, name, words_format) == read_word_timings(data, name)


def test_polly_words_end_at_the_next_word_or_the_silence_viseme(speech_dir, speech_words, speech_seconds):
    fitted = fit_words(read_word_timings((speech_dir / "words" / "polly_speech_marks.jsonl").read_bytes()),
                       speech_seconds)
    ends = [w.end for w in fitted.words]
    assert ends[0] == pytest.approx(speech_words[1].start)  # "Hello" runs into "there"
    assert ends[1] == pytest.approx(speech_words[1].end, abs=1e-3)  # "there", then "sil"
    assert ends[-1] == pytest.approx(speech_words[-1].end, abs=1e-3)


def test_punctuation_stays_with_its_word(speech_dir):
    transcribe = read_word_timings((speech_dir / "words" / "aws_transcribe.json").read_bytes())
    assert [w.word for w in transcribe.words][:3] == ["Hello", "there.", "Goodbye,"]
    deepgram = read_word_timings((speech_dir / "words" / "deepgram.json").read_bytes())
    assert [w.word for w in deepgram.words][-1] == "tomorrow."


def test_milliseconds_need_their_name_and_the_error_says_so():
    data = json.dumps([{"word": "hi", "start": 400, "end": 900}, {"word": "there", "start": 969, "end": 1421}])
    named = fit_words(read_word_timings(data, None, "json-milliseconds"), 5.9)
    assert [(w.start, w.end) for w in named.words] == [(0.4, 0.9), (0.969, 1.421)]
    with pytest.raises(WordTimingError, match="words_format=json-milliseconds"):
        fit_words(read_word_timings(data), 5.9)


def test_azure_continuous_and_batch_results():
    phrase = {"RecognitionStatus": "Success", "NBest": [{"Lexical": "hi", "Words": [
        {"Word": "hi", "Offset": 4_000_000, "Duration": 3_000_000}]}]}
    later = {"RecognitionStatus": "Success", "NBest": [{"Lexical": "there", "Words": [
        {"Word": "there", "Offset": 12_000_000, "Duration": 5_000_000}]}]}
    continuous = read_word_timings(json.dumps([phrase, later]))
    assert continuous.format == "azure"
    assert [(w.word, w.start, w.end, w.segment) for w in continuous.words] == [
        ("hi", 0.4, 0.7, 0), ("there", 1.2, 1.7, 1)]
    batch = {"recognizedPhrases": [{"nBest": [{"words": [
        {"word": "hi", "offsetInTicks": 4_000_000, "durationInTicks": 3_000_000}]}]}]}
    assert [(w.word, w.start, w.end) for w in read_word_timings(json.dumps(batch)).words] == [("hi", 0.4, 0.7)]


def test_elevenlabs_speech_to_text_spacing_is_not_a_word():
    data = json.dumps({"language_code": "en", "text": "hi there", "words": [
        {"text": "hi", "start": 0.1, "end": 0.3, "type": "word"}, {"text": " ", "start": 0.3, "end": 0.4,
                                                                   "type": "spacing"},
        {"text": "there", "start": 0.4, "end": 0.8, "type": "word"}]})
    assert [w.word for w in read_word_timings(data).words] == ["hi", "there"]


def test_unknown_format_name_lists_the_known_ones():
    with pytest.raises(UnknownWordFormat, match="'vtt' is not one of: json-seconds, json-milliseconds"):
        read_word_timings("[]", None, "vtt")


def test_a_named_format_that_does_not_match_says_which():
    with pytest.raises(WordTimingError, match="not the JSON layout of deepgram"):
        read_word_timings('{"words": []}', None, "deepgram")


def test_plain_text_is_sent_to_the_transcript_field():
    with pytest.raises(WordTimingError, match="send it as 'transcript'"):
        read_word_timings(b"hello there goodbye my friend\nsee you tomorrow\n", "words.txt")


def test_one_speech_mark_and_a_broken_line_of_speech_marks():
    one = read_word_timings('{"time":373,"type":"word","start":5,"end":8,"value":"had"}')
    assert (one.format, [(w.word, w.start) for w in one.words]) == ("polly", [("had", 0.373)])
    with pytest.raises(WordTimingError, match="invalid JSON lines at line 2"):
        read_word_timings('{"time":6,"type":"word","value":"Mary"}\n{"time":373,"type":"word"\n')


def test_google_v2_offsets():
    data = {"results": [{"alternatives": [{"transcript": "hi", "words": [
        {"word": "hi", "startOffset": "0.400s", "endOffset": "0.900s", "confidence": 0.9}]}]}]}
    timings = read_word_timings(json.dumps(data))
    assert (timings.format, [(w.start, w.end) for w in timings.words]) == ("google-stt", [(0.4, 0.9)])


def test_assemblyai_words_alone_are_told_from_seconds_by_their_integer_times():
    words = [{"text": "Hello", "start": 400, "end": 909, "confidence": 0.98},
             {"text": "there.", "start": 969, "end": 1421, "confidence": 0.97}]
    for document in (words, {"words": words}):
        timings = read_word_timings(json.dumps(document))
        assert (timings.format, [(w.start, w.end) for w in timings.words]) == (
            "assemblyai", [(0.4, 0.909), (0.969, 1.421)])
    in_seconds = [{**word, "start": word["start"] / 1000, "end": word["end"] / 1000} for word in words]
    assert read_word_timings(json.dumps(in_seconds)).format == "json-seconds"
    one_in_seconds = [words[0], {**words[1], "end": 1.5}]  # every entry must look like AssemblyAI's
    assert read_word_timings(json.dumps(one_in_seconds)).format == "json-seconds"
