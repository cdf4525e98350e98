"""parse_words (a corpus's timings, which need no repair) in every format, validate_words' messages,
and the TSV round trip."""
from __future__ import annotations

import pytest

from bodyformer.speech.word_formats import parse_words
from bodyformer.speech.words import Word, WordTimingError, validate_words, write_words_tsv


@pytest.mark.parametrize("name", ["words.tsv", "words_whisper.json", "words_object.json", "words_google.json",
                                  "words_google_duration.json", "words_long.TextGrid", "words_short.TextGrid"])
def test_every_format_gives_the_same_words(name, speech_dir, speech_words):
    assert parse_words((speech_dir / name).read_bytes(), name) == speech_words


def test_parses_text_and_utf16_textgrid(speech_dir, speech_words):
    text = (speech_dir / "words_short.TextGrid").read_text()
    assert parse_words(text) == speech_words
    assert parse_words(text.replace("hello", "héllo").encode("utf-16"))[0].word == "héllo"


def test_textgrid_without_a_words_tier_uses_the_first_interval_tier(speech_dir):
    text = (speech_dir / "words_long.TextGrid").read_text().replace('name = "words"', 'name = "tokens"')
    assert [w.word for w in parse_words(text)] == ["hello there", "goodbye my friend see you tomorrow"]


def test_tsv_with_header_and_spaces():
    assert parse_words("start\tend\tword\n0.1\t0.4\thi\n\n0.5 0.9 there\n") == [
        Word("hi", 0.1, 0.4), Word("there", 0.5, 0.9)]


def test_google_time_forms():
    data = '[{"alternatives": [{"words": [{"startTime": {"nanos": 100000000}, "endTime": 0.5, "word": "a"},' \
           '{"start_time": {"seconds": "1"}, "end_time": "1.250s", "word": "b"}]}]}]'
    assert parse_words(data) == [Word("a", 0.1, 0.5), Word("b", 1.0, 1.25)]


def test_whisper_segments():
    data = '{"text": "hi there", "segments": [{"words": [{"word": " hi", "start": 0.1, "end": 0.3}]},' \
           '{"words": [{"word": " there", "start": 0.4, "end": 0.7}]}]}'
    assert parse_words(data) == [Word("hi", 0.1, 0.3), Word("there", 0.4, 0.7)]


def test_empty_json_list_is_no_words():
    assert parse_words(b"[]") == []


@pytest.mark.parametrize("data, message", [
    (b'[{"word": "hi", "start": 0.1}]', "word 0 ('hi') has no end time"),  # fit_words places it (for requests)
    (b'[{"start": 0.1, "end": 0.2}]', "word 0 has no 'word'"),
    (b'{"transcript": "hi"}', "needs a 'words' list"),
    (b'[{"word": "hi", "start": 0.1, "end": "soon"}]', "'end' is not a time"),
    (b"[{", "invalid JSON at line 1"),
    (b'{"segments": [["hi", 0.1, 0.3]]}', "not the JSON layout"),
    (b'[{"alternatives": [{"words": ["hi"]}]}]', "not the JSON layout"),
    (b"0.1\t0.2\thi\n0.3\tlater\tthere\n", "line 2: expected 'start<TAB>end<TAB>word'"),
    (b"0.1\t0.2\n", "line 1: no word"),
    (b"", "not JSON, TextGrid or TSV"),
    (b"\xff\x00\xc3(", "not UTF-8"),
    (b'File type = "ooTextFile"\nObject class = "TextGrid"\n0\n1\n<exists>\n1\n"IntervalTier"\n', "could not be read"),
])
def test_unreadable_timings_say_why(data, message):
    with pytest.raises(WordTimingError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_words(data, "words.json")


def test_valid_words_pass(speech_words, speech_seconds):
    validate_words(speech_words, speech_seconds)
    validate_words([Word("a", 0.0, 0.52), Word("b", 0.5, 1.03)], 1.0)  # within the 0.05 s tolerance


@pytest.mark.parametrize("words, index, message", [
    ([Word("a", 0.1, 0.2), Word("hello", 0.3, 9.8)], 1, "word 1 ('hello') ends at 9.80 s, after the audio ends "
                                                          "at 7.50 s"),
    ([Word("a", 0.5, 0.4)], 0, "starts at 0.50 s but ends at 0.40 s"),
    ([Word("a", -0.2, 0.4)], 0, "before the audio begins"),
    ([Word("a", 1.0, 1.2), Word("b", 0.5, 0.7)], 1, "words must be in time order"),
    ([Word("a", 1.0, 1.5), Word("b", 1.2, 1.7)], 1, "word 1 ('b') starts at 1.20 s, while word 0 ('a') lasts until "
                                                    "1.50 s"),
    ([Word("a", float("nan"), 1.0)], 0, "not a number"),
])
def test_each_violation_names_the_word(words, index, message):
    with pytest.raises(WordTimingError, match=message.replace("(", r"\(").replace(")", r"\)")) as caught:
        validate_words(words, 7.5)
    assert caught.value.index == index


def test_tsv_round_trip(tmp_path, speech_words):
    path = tmp_path / "words.tsv"
    write_words_tsv(speech_words + [Word("two\twords", 5.5, 5.6)], path)
    assert parse_words(path.read_bytes()) == speech_words + [Word("two words", 5.5, 5.6)]
