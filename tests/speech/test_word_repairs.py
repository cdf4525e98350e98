"""fit_words: what engines routinely get slightly wrong is repaired and reported; what cannot be
right is refused naming the word. The first four tests are the cases issue 17 found refused."""
from __future__ import annotations

import json

import pytest

from bodyformer.speech.word_formats import read_word_timings
from bodyformer.speech.words import EngineWord, WordTimingError, WordTimings, fit_words, validate_words


def fit(entries: list[dict], seconds: float, words_format: str | None = None):
    fitted = fit_words(read_word_timings(json.dumps(entries), None, words_format), seconds)
    validate_words(fitted.words, seconds, tolerance=0.0)  # what the features accept, with no slack
    return fitted


def test_zero_length_whisper_words_share_their_neighbours_time():
    fitted = fit([{"word": " Well,", "start": 0.0, "end": 0.4}, {"word": " I", "start": 0.4, "end": 0.4},
                  {"word": " think", "start": 0.4, "end": 0.9}], 3.0)
    assert [w.word for w in fitted.words] == ["Well,", "I", "think"]
    assert all(w.end - w.start >= 0.05 for w in fitted.words)
    assert fitted.warnings == ["gave 1 word of zero length time shared with their neighbours: word 1 ('I')"]


def test_a_word_ending_just_past_the_audio_is_clipped():
    fitted = fit([{"word": "hi", "start": 0.5, "end": 1.0}, {"word": "there", "start": 2.6, "end": 3.2}], 3.0)
    assert fitted.words[-1].end == 3.0
    assert fitted.warnings == ["clipped 1 word to the audio's end at 3.00 s (the furthest reached 0.20 s past it): "
                               "word 1 ('there')"]


def test_whisperx_words_without_times_are_placed_between_their_neighbours():
    document = {"segments": [{"start": 0.2, "end": 2.0, "text": " In 2014 we left.", "words": [
        {"word": "In", "start": 0.2, "end": 0.4, "score": 0.9}, {"word": "2014"},
        {"word": "we", "start": 1.2, "end": 1.4, "score": 0.8}, {"word": "left.", "start": 1.5, "end": 2.0,
                                                                 "score": 0.9}]}]}
    timings = read_word_timings(json.dumps(document))
    assert timings.format == "whisperx"
    fitted = fit_words(timings, 3.0)
    placed = fitted.words[1]
    assert (placed.word, placed.start, placed.end) == ("2014", 0.4, 1.2)
    assert fitted.warnings == ["placed 1 word without times between their timed neighbours: word 1 ('2014')"]


def test_polly_speech_marks_as_json_lines_are_read():
    lines = ('{"time":6,"type":"word","start":0,"end":4,"value":"Mary"}\n'
             '{"time":373,"type":"word","start":5,"end":8,"value":"had"}\n')
    fitted = fit_words(read_word_timings(lines), 1.0)
    assert [(w.word, w.start) for w in fitted.words] == [("Mary", 0.006), ("had", 0.373)]
    assert fitted.words[0].end == 0.373
    assert fitted.warnings == ["gave 1 word with only one time a span from the time it has: word 1 ('had')"]


def test_unsorted_words_of_one_segment_are_sorted():
    fitted = fit([{"word": "b", "start": 1.0, "end": 1.5}, {"word": "a", "start": 0.2, "end": 0.6}], 2.0)
    assert [w.word for w in fitted.words] == ["a", "b"]
    assert fitted.warnings[0].startswith("sorted 2 words that were out of time order within their segment")


def test_slight_overlaps_are_split_at_their_middle():
    fitted = fit([{"word": "a", "start": 0.0, "end": 0.52}, {"word": "b", "start": 0.5, "end": 1.0}], 2.0)
    assert fitted.words[0].end == fitted.words[1].start == pytest.approx(0.51)
    assert fitted.warnings == ["split the overlap of 1 word with the word before at its middle: word 1 ('b')"]


def test_words_that_need_no_repair_get_no_warning(speech_words, speech_seconds):
    timings = WordTimings("tsv", tuple(EngineWord(w.word, w.start, w.end) for w in speech_words))
    fitted = fit_words(timings, speech_seconds)
    assert (fitted.words, fitted.warnings, fitted.format) == (speech_words, [], "tsv")


def test_warnings_name_five_words_and_count_the_rest():
    entries = [{"word": f"w{i}", "start": i * 0.5, "end": i * 0.5} for i in range(8)]
    warning, = fit(entries, 5.0).warnings
    assert warning.endswith("word 4 ('w4') and 3 more") and warning.startswith("gave 8 words of zero length")


@pytest.mark.parametrize("entries, index, message", [
    ([{"word": "a", "start": 0.1, "end": 0.2}, {"word": "hello", "start": 0.3, "end": 9.8}], 1,
     "word 1 ('hello') ends at 9.80 s, after the audio ends at 7.50 s"),
    ([{"word": "a", "start": -0.2, "end": 0.4}], 0, "word 0 ('a') starts at -0.20 s, before the audio begins"),
    ([{"word": "a", "start": 0.5, "end": 0.4}], 0, "starts at 0.50 s but ends at 0.40 s"),
    ([{"word": "a", "start": 1.0, "end": 1.5}, {"word": "b", "start": 1.1, "end": 1.4}], 1,
     "word 1 ('b') starts at 1.10 s, while word 0 ('a') lasts until 1.50 s"),
    ([{"word": "a"}, {"word": "b"}], 0, "no word has a time; to have the words aligned to the audio, send them "
                                        "as a transcript"),
])
def test_what_cannot_be_right_names_the_word(entries, index, message):
    with pytest.raises(WordTimingError, match=message.replace("(", r"\(").replace(")", r"\)")) as caught:
        fit(entries, 7.5)
    assert caught.value.index == index


def test_a_time_that_is_not_a_number_is_refused():
    with pytest.raises(WordTimingError, match=r"word 0 \('a'\) starts at a time that is not a number: nan"):
        fit_words(read_word_timings('[{"word": "a", "start": NaN, "end": 0.4}]'), 2.0)


def test_segments_out_of_order_are_refused():
    document = {"segments": [{"words": [{"word": "late", "start": 2.0, "end": 2.5}]},
                             {"words": [{"word": "early", "start": 0.5, "end": 0.9}]}]}
    with pytest.raises(WordTimingError, match="word 1 \\('early'\\) starts at 0.50 s, before word 0 \\('late'\\)"):
        fit_words(read_word_timings(json.dumps(document)), 3.0)


def test_more_words_than_the_audio_can_hold_are_refused_before_any_repair():
    words = tuple(EngineWord("a", None, None) for _ in range(141))  # 7 s hold 140 at 20 a second
    with pytest.raises(WordTimingError, match="141 words for 7.00 s of audio: more than 20 a second"):
        fit_words(WordTimings("json-seconds", words), 7.0)
    fast = tuple(EngineWord("a", i * 0.025, (i + 1) * 0.025) for i in range(20))  # a clip under 1 s counts as 1 s
    assert len(fit_words(WordTimings("json-seconds", fast), 0.5).words) == 20
