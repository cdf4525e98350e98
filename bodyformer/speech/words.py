"""Word timings: one `Word` type read from every format clients send, checked against the audio.

Formats, detected from the content (the file name only labels errors):
- JSON list `[{"word": "hi", "start": 0.1, "end": 0.4}]` in seconds (Whisper; "text" is
  accepted for "word"), or an object `{"words": [...]}` or Whisper's `{"segments": [{"words"}]}`;
- Google Speech-to-Text JSON, as in the GENEA 2020 Trinity transcripts: a list of results, or
  `{"results": [...]}`, each `{"alternatives": [{"words": [{"start_time": "0.100s", ...}]}]}`,
  times as "1.5s" strings, numbers or `{"seconds": 1, "nanos": 500000000}`;
- Praat TextGrid, long or short text format: the interval tier named "words" or "word", else the
  first interval tier; empty intervals are silence and skipped;
- GENEA TSV: `start<TAB>end<TAB>word` a line, seconds; a header line is skipped.
"""
from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Word:
    """A spoken word and its time span in seconds, [start, end)."""

    word: str
    start: float
    end: float


class WordTimingError(ValueError):
    """Word timings that cannot be read or do not fit the audio; `index` is the word's, or None."""

    def __init__(self, index: int | None, message: str):
        super().__init__(message)
        self.index = index


def parse_words(data: bytes | str, filename: str | None = None) -> list[Word]:
    """Read word timings in any supported format (see the module docstring)."""
    text = _decode_text(data, filename)
    stripped = text.lstrip()
    if stripped.startswith(("[", "{")):
        return _parse_json(text, filename)
    if "ooTextFile" in stripped[:200]:
        return _parse_textgrid(text, filename)
    return _parse_tsv(text, filename)


def validate_words(words: list[Word], audio_seconds: float, tolerance: float = 0.05) -> None:
    """Check each word starts before it ends, lies inside the audio and follows the one before.

    Overlaps and overruns up to `tolerance` seconds are allowed: aligners round their times.
    """
    for index, word in enumerate(words):
        name = f"word {index} ({word.word!r})"
        if not (math.isfinite(word.start) and math.isfinite(word.end)):
            raise WordTimingError(index, f"{name} has a time that is not a number: {word.start} to {word.end}")
        if word.start >= word.end:
            raise WordTimingError(index, f"{name} starts at {word.start:.2f} s but ends at {word.end:.2f} s; "
                                         "a word must end after it starts")
        if word.start < -tolerance:
            raise WordTimingError(index, f"{name} starts at {word.start:.2f} s, before the audio begins")
        if word.end > audio_seconds + tolerance:
            raise WordTimingError(index, f"{name} ends at {word.end:.2f} s, after the audio ends at "
                                         f"{audio_seconds:.2f} s")
        if index == 0:
            continue
        previous = words[index - 1]
        if word.start < previous.start:
            raise WordTimingError(index, f"{name} starts at {word.start:.2f} s, before word {index - 1} "
                                         f"({previous.word!r}) at {previous.start:.2f} s; words must be in time order")
        if word.start < previous.end - tolerance:
            raise WordTimingError(index, f"{name} starts at {word.start:.2f} s, while word {index - 1} "
                                         f"({previous.word!r}) lasts until {previous.end:.2f} s")


def write_words_tsv(words: list[Word], path: str | Path) -> None:
    """Write GENEA TSV (start, end, word; seconds to the millisecond) that parse_words reads back."""
    lines = [f"{word.start:.3f}\t{word.end:.3f}\t{' '.join(word.word.split())}\n" for word in words]
    Path(path).write_text("".join(lines), encoding="utf-8")


def _decode_text(data: bytes | str, filename: str | None) -> str:
    if isinstance(data, str):
        return data
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        return data.decode("utf-16")  # Praat writes UTF-16 when a label is not ASCII
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise WordTimingError(None, f"{_label(filename)} is not UTF-8 or UTF-16 text") from None


def _label(filename: str | None) -> str:
    return f"word timings {filename!r}" if filename else "word timings"


def _parse_json(text: str, filename: str | None) -> list[Word]:
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise WordTimingError(None, f"{_label(filename)}: invalid JSON at line {error.lineno}, "
                                    f"column {error.colno}: {error.msg}") from None
    try:
        return _json_words(document, filename)
    except (AttributeError, TypeError, IndexError) as error:  # a list or object where the other belongs
        raise WordTimingError(None, f"{_label(filename)}: not the JSON layout of Whisper or Google word "
                                    f"timings ({error})") from None


def _json_words(document: Any, filename: str | None) -> list[Word]:
    if isinstance(document, dict):
        if "words" in document:
            document = document["words"]
        elif "segments" in document:  # Whisper's full output
            document = [word for segment in document["segments"] for word in segment.get("words", [])]
        elif "results" in document:  # Google's full response
            document = document["results"]
        else:
            raise WordTimingError(None, f"{_label(filename)}: a JSON object needs a 'words' list; "
                                        f"found keys {sorted(document)}")
    if not isinstance(document, list) or not all(isinstance(item, dict) for item in document):
        raise WordTimingError(None, f"{_label(filename)}: expected a JSON list of word objects")
    if document and "alternatives" in document[0]:
        # Google: each result's first (most likely) alternative holds that stretch's words.
        entries = [word for result in document for word in (result.get("alternatives") or [{}])[0].get("words", [])]
        return [_json_word(index, entry, ("start_time", "startTime"), ("end_time", "endTime"))
                for index, entry in enumerate(entries)]
    return [_json_word(index, entry, ("start",), ("end",)) for index, entry in enumerate(document)]


def _json_word(index: int, entry: dict[str, Any], start_keys: tuple[str, ...],
               end_keys: tuple[str, ...]) -> Word:
    text = entry.get("word", entry.get("text"))
    if not isinstance(text, str):
        raise WordTimingError(index, f"word {index} has no 'word' (or 'text') string: {entry}")
    return Word(text.strip(), _json_time(index, entry, start_keys), _json_time(index, entry, end_keys))


def _json_time(index: int, entry: dict[str, Any], keys: tuple[str, ...]) -> float:
    key = next((key for key in keys if key in entry), None)
    if key is None:
        raise WordTimingError(index, f"word {index} ({entry.get('word', entry.get('text'))!r}) has no "
                                     f"'{keys[0]}' time")
    value = entry[key]
    try:
        if isinstance(value, dict):  # protobuf Duration as JSON; zero fields are left out
            return (int(value.get("seconds", 0)) * 1_000_000_000 + int(value.get("nanos", 0))) / 1e9
        if isinstance(value, str):
            return float(value.removesuffix("s"))
        return float(value)
    except (TypeError, ValueError):
        raise WordTimingError(index, f"word {index}: '{key}' is not a time in seconds: {value!r}") from None


def _parse_tsv(text: str, filename: str | None) -> list[Word]:
    words: list[Word] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        fields = line.split("\t", 2) if "\t" in line else line.split(None, 2)
        try:
            start, end = float(fields[0]), float(fields[1])
        except (ValueError, IndexError):
            if not words and number == 1:
                continue  # a header such as "start<TAB>end<TAB>word"
            raise WordTimingError(len(words), f"{_label(filename)}, line {number}: expected "
                                              f"'start<TAB>end<TAB>word' in seconds, got {line!r}") from None
        if len(fields) < 3 or not fields[2].strip():
            raise WordTimingError(len(words), f"{_label(filename)}, line {number}: no word after the times")
        words.append(Word(fields[2].strip(), start, end))
    if not words:
        raise WordTimingError(None, f"{_label(filename)}: not JSON, TextGrid or TSV with any words "
                                    "(TSV lines are 'start<TAB>end<TAB>word')")
    return words


# Praat's long and short text formats carry the same sequence of strings, numbers and <flags>;
# the long one adds "name =" labels and "[n]" indices, which the tokenizer skips.
_TEXTGRID_TOKEN = re.compile(r'"((?:[^"]|"")*)"|\[[^\]\n]*\]|<(exists|absent)>|'
                             r'(?<![\w.])([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(?![\w.])')


def _parse_textgrid(text: str, filename: str | None) -> list[Word]:
    tokens: list[str | float] = []
    for match in _TEXTGRID_TOKEN.finditer(text):
        string, flag, number = match.groups()
        if string is not None:
            tokens.append(string.replace('""', '"'))
        elif flag is not None:
            tokens.append(f"<{flag}>")
        elif number is not None:
            tokens.append(float(number))
    try:
        tiers = _textgrid_tiers(iter(tokens[2:]))  # after "ooTextFile", "TextGrid"
    except (StopIteration, ValueError):
        raise WordTimingError(None, f"{_label(filename)}: a TextGrid that could not be read; "
                                    "save it from Praat as a text file (long or short)") from None
    if not tiers:
        raise WordTimingError(None, f"{_label(filename)}: the TextGrid has no interval tier to take words from")
    named = [words for name, words in tiers if name.strip().lower() in ("words", "word")]
    return named[0] if named else tiers[0][1]


def _textgrid_tiers(tokens: Iterator[str | float]) -> list[tuple[str, list[Word]]]:
    """The interval tiers (name, non-empty intervals) of a tokenized TextGrid."""
    def number() -> float:
        value = next(tokens)
        if not isinstance(value, float):
            raise ValueError(value)
        return value

    def string() -> str:
        value = next(tokens)
        if not isinstance(value, str):
            raise ValueError(value)
        return value

    number(), number()  # the grid's xmin, xmax
    if string() != "<exists>":
        return []
    tiers: list[tuple[str, list[Word]]] = []
    for _ in range(int(number())):
        kind, name = string(), string()
        number(), number()  # the tier's xmin, xmax
        if kind == "IntervalTier":
            intervals = [(number(), number(), string()) for _ in range(int(number()))]
            tiers.append((name, [Word(label.strip(), start, end) for start, end, label in intervals if label.strip()]))
        else:  # a TextTier of (time, mark) points
            for _ in range(int(number())):
                number(), string()
    return tiers
