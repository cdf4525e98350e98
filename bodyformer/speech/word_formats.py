"""Reading word timings in the formats speech engines write, detected from the content.

Each format is named (`WORD_FORMATS`); a client names one (`words_format`) where detection could
be wrong, for example a bare JSON list in milliseconds. Readers give `WordTimings`: the words in
the order written, a time missing where the engine gave none (WhisperX does for numbers), which
bodyformer.speech.words.fit_words repairs and reports against the audio. Times may be numbers,
"1.5" or "1.5s" strings, or protobuf Durations as JSON (`{"seconds", "nanos"}`).

| name | what it is |
| --- | --- |
| json-seconds | `[{"word", "start", "end"}]` or `{"words": [...]}` in seconds ("text" for "word" too); a word may carry `"gesture"` |
| json-milliseconds | the same in milliseconds (never detected: name it) |
| whisper | openai-whisper's `{"segments": [{"words": [...]}]}` |
| whisperx | WhisperX: segments' words with `score`, numbers without times; or `word_segments` |
| google-stt | Google Speech-to-Text `results[].alternatives[0].words`, v1 `startTime` or v2 `startOffset` |
| polly | Amazon Polly speech marks, JSON lines, `time` in ms, `type: "word"`, `value` |
| aws-transcribe | Amazon Transcribe `results.items[]`, times as strings; punctuation joins the word before |
| azure | Azure Speech detailed output `NBest[0].Words[]` (or batch `recognizedPhrases`), 100 ns ticks |
| deepgram | Deepgram `results.channels[0].alternatives[0].words[]`, `punctuated_word` where present |
| assemblyai | AssemblyAI transcript `words[]` with `text`, times in ms; or that list alone (integer times, `confidence`) |
| elevenlabs | ElevenLabs text-to-speech with timestamps: per-character `alignment`, joined into words |
| textgrid | Praat TextGrid, long or short text: the "words"/"word" interval tier, else the first |
| tsv | GENEA TSV, `start<TAB>end<TAB>word` a line, seconds; a header line is skipped |
"""
from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from typing import Any

from bodyformer.speech.bounded_json import WORD_LIMITS, JsonLimits, JsonRefused, check_size, load_json
from bodyformer.speech.words import EngineWord, Word, WordTimingError, WordTimings, tag_name

WORD_FORMATS = ("json-seconds", "json-milliseconds", "whisper", "whisperx", "google-stt", "polly",
                "aws-transcribe", "azure", "deepgram", "assemblyai", "elevenlabs", "textgrid", "tsv")
_GOOGLE_STARTS = ("start_time", "startTime", "start_offset", "startOffset")  # v1, then v2's names
_GOOGLE_ENDS = ("end_time", "endTime", "end_offset", "endOffset")
_TICKS_PER_SECOND = 10_000_000  # Azure: one tick is 100 ns
# Keys of an AssemblyAI transcript object that a bare {"words": [...]} in seconds does not have.
_TRANSCRIPT_HINT = "; text without times is a transcript: send it as 'transcript' to have it aligned to the audio"
_ASSEMBLYAI_KEYS = {"audio_url", "audio_duration", "acoustic_model", "language_model", "speech_model"}


class UnknownWordFormat(WordTimingError):
    """A words_format that is not one of WORD_FORMATS."""

    def __init__(self, name: str) -> None:
        super().__init__(None, f"words_format {name!r} is not one of: {', '.join(WORD_FORMATS)}")


def read_word_timings(data: bytes | str, filename: str | None = None, words_format: str | None = None,
                      limits: JsonLimits = WORD_LIMITS) -> WordTimings:
    """Word timings in any format of WORD_FORMATS: the one named, else the one the content shows.
    Every format's text is held to `limits.max_bytes`, and JSON to the rest of `limits` too."""
    if words_format and words_format not in WORD_FORMATS:
        raise UnknownWordFormat(words_format)
    label = _label(filename)
    try:
        check_size(data, limits)
    except JsonRefused as error:
        raise WordTimingError(None, f"{label}: {error}") from None
    text = _decode_text(data, filename)
    if words_format in ("textgrid", "tsv"):
        return WordTimings(words_format, tuple(_TEXT_READERS[words_format](text, label)))
    stripped = text.lstrip()
    if not words_format:
        if "ooTextFile" in stripped[:200]:
            return WordTimings("textgrid", tuple(_parse_textgrid(text, label)))
        if not stripped.startswith(("[", "{")):
            return WordTimings("tsv", tuple(_parse_tsv(text, label)))
    try:
        document = load_json(text, limits, lines=True, allow_nan=True)  # lines: Polly's; fit_words checks times
    except JsonRefused as error:
        raise WordTimingError(None, f"{label}: {error}") from None
    name = words_format or _detect(document, label)
    try:
        return WordTimings(name, tuple(_JSON_READERS[name](document)))
    except (AttributeError, TypeError, IndexError, KeyError) as error:  # a list or object where the other belongs
        raise WordTimingError(None, f"{label}: not the JSON layout of {name} word timings ({error!r})") from None


def parse_words(data: bytes | str, filename: str | None = None) -> list[Word]:
    """Word timings that need no repair (a corpus's transcripts), in any detected format."""
    timings = read_word_timings(data, filename)
    for index, word in enumerate(timings.words):
        if word.start is None or word.end is None:
            raise WordTimingError(index, f"{_label(filename)}: word {index} ({word.word!r}) has no "
                                         f"{'start' if word.start is None else 'end'} time")
    return [Word(word.word.strip(), word.start, word.end) for word in timings.words]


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


def _detect(document: Any, label: str) -> str:
    if isinstance(document, list):
        first = document[0] if document and isinstance(document[0], dict) else {}
        if {"time", "type", "value"} <= first.keys():
            return "polly"
        if "alternatives" in first:
            return "google-stt"
        if "NBest" in first:
            return "azure"
        return "assemblyai" if _assemblyai_words(document) else "json-seconds"
    if not isinstance(document, dict):
        raise WordTimingError(None, f"{label}: expected a JSON list of word objects or an engine's JSON object")
    results = document.get("results")
    if {"time", "type", "value"} <= document.keys():  # one speech mark
        return "polly"
    if "alignment" in document or "normalized_alignment" in document:
        return "elevenlabs"
    if isinstance(results, dict) and "items" in results:
        return "aws-transcribe"
    if isinstance(results, dict) and "channels" in results:
        return "deepgram"
    if isinstance(results, list):
        return "google-stt"
    if "NBest" in document or "recognizedPhrases" in document:
        return "azure"
    if "word_segments" in document or any("score" in word for word in _segment_words(document)):
        return "whisperx"
    if "segments" in document:
        return "whisper"
    if "words" in document:
        return "assemblyai" if _ASSEMBLYAI_KEYS & document.keys() or _assemblyai_words(document["words"]) \
            else "json-seconds"
    raise WordTimingError(None, f"{label}: a JSON object needs a 'words' list or the layout of one of "
                                f"{', '.join(WORD_FORMATS)}; found keys {sorted(document)}")


def _assemblyai_words(entries: list) -> bool:
    """AssemblyAI's `words` saved without its transcript (as its SDKs give them): every entry has
    `text` and `confidence`, and integer `start` and `end` (milliseconds; seconds are fractions)."""
    return isinstance(entries, list) and bool(entries) and all(
        isinstance(entry, dict) and {"text", "confidence"} <= entry.keys() and "word" not in entry
        and all(isinstance(entry.get(key), int) and not isinstance(entry.get(key), bool) for key in ("start", "end"))
        for entry in entries)


def _segment_words(document: dict) -> Iterator[dict]:
    for segment in document.get("segments") or []:
        if isinstance(segment, dict):
            yield from (word for word in segment.get("words") or [] if isinstance(word, dict))


def _time(index: int, entry: dict[str, Any], key: str, per_second: float = 1.0) -> float | None:
    """entry[key] in seconds, None where absent or null. Numbers, "1.5" or "1.5s" strings, and
    protobuf Durations as JSON ({"seconds", "nanos"}, zero fields left out) are read."""
    value = entry.get(key)
    if value is None:
        return None
    try:
        if isinstance(value, dict):
            return (int(value.get("seconds", 0)) * 1_000_000_000 + int(value.get("nanos", 0))) / 1e9
        if isinstance(value, str):
            return float(value.removesuffix("s")) / per_second
        if isinstance(value, bool):
            raise TypeError(value)
        return float(value) / per_second
    except (TypeError, ValueError):
        raise WordTimingError(index, f"word {index}: '{key}' is not a time: {value!r}") from None


def _text(index: int, entry: dict[str, Any], keys: tuple[str, ...]) -> str:
    text = next((entry[key] for key in keys if isinstance(entry.get(key), str)), None)
    if text is None:
        raise WordTimingError(index, f"word {index} has no {' or '.join(repr(k) for k in keys)} string: {entry}")
    return text.strip()


def _gesture(index: int, entry: dict[str, Any]) -> str | None:
    """A word's gesture tag (`"gesture": "wave"`), lower-cased; None where absent or null. Whether the
    model knows the class is checked against its version (speech.gesture_tags)."""
    value = entry.get("gesture")
    if value is None:
        return None
    if not isinstance(value, str) or not value.strip():
        raise WordTimingError(index, f"word {index}: 'gesture' is a gesture class's name or \"none\"; got {value!r}")
    return tag_name(value)


def _entries(entries: list[dict], text_keys: tuple[str, ...], start_key: str, end_key: str,
             per_second: float = 1.0, segment: int = 0, first_index: int = 0, tags: bool = False) -> list[EngineWord]:
    """`tags`: the entries may carry a gesture tag (the JSON word lists)."""
    if not all(isinstance(entry, dict) for entry in entries):
        raise WordTimingError(None, "word timings: expected a JSON list of word objects")
    return [EngineWord(_text(first_index + i, entry, text_keys), _time(first_index + i, entry, start_key, per_second),
                       _time(first_index + i, entry, end_key, per_second), segment,
                       _gesture(first_index + i, entry) if tags else None)
            for i, entry in enumerate(entries)]


def _read_seconds_list(document: Any, per_second: float = 1.0) -> list[EngineWord]:
    entries = document["words"] if isinstance(document, dict) else document
    # ElevenLabs speech-to-text puts the spaces and sound events between words in the same list
    entries = [entry for entry in entries if not isinstance(entry, dict) or entry.get("type") in (None, "word")]
    return _entries(entries, ("word", "text"), "start", "end", per_second, tags=True)


def _read_segments(document: dict) -> list[EngineWord]:
    words: list[EngineWord] = []
    for number, segment in enumerate(document.get("segments") or []):
        words += _entries(segment.get("words", []), ("word", "text"), "start", "end",
                          segment=number, first_index=len(words))
    return words


def _read_whisperx(document: dict) -> list[EngineWord]:
    if document.get("segments"):
        return _read_segments(document)
    return _entries(document["word_segments"], ("word",), "start", "end")


def _read_google(document: Any) -> list[EngineWord]:
    results = document["results"] if isinstance(document, dict) else document
    words: list[EngineWord] = []
    for number, result in enumerate(results):
        # each result's first (most likely) alternative holds that stretch's words
        entries = (result.get("alternatives") or [{}])[0].get("words", [])
        for i, entry in enumerate(entries):
            index = len(words) + i
            start = next((entry[key] for key in _GOOGLE_STARTS if key in entry), None)
            end = next((entry[key] for key in _GOOGLE_ENDS if key in entry), None)
            words.append(EngineWord(_text(index, entry, ("word",)), _time(index, {"start": start}, "start"),
                                    _time(index, {"end": end}, "end"), number))
    return words


def _read_polly(document: list | dict) -> list[EngineWord]:
    """A word ends where the next word starts or at the "sil" viseme before it (with visemes)."""
    marks = [mark for mark in (document if isinstance(document, list) else [document])
             if mark.get("type") in ("word", "viseme")]
    words: list[EngineWord] = []
    for position, mark in enumerate(marks):
        if mark["type"] != "word":
            continue
        index = len(words)
        start = _time(index, mark, "time", 1000)
        end = next((_time(index, later, "time", 1000) for later in marks[position + 1:]
                    if later["type"] == "word" or later.get("value") == "sil"), None)
        words.append(EngineWord(_text(index, mark, ("value",)), start, end))
    return words


def _read_transcribe(document: dict) -> list[EngineWord]:
    words: list[EngineWord] = []
    for item in document["results"]["items"]:
        content = item["alternatives"][0]["content"]
        if item.get("type") == "punctuation":
            if words:  # "hold" + "." reads "hold.", as Whisper and Deepgram write it
                last = words[-1]
                words[-1] = EngineWord(last.word + content, last.start, last.end, last.segment)
            continue
        index = len(words)
        words.append(EngineWord(content, _time(index, item, "start_time"), _time(index, item, "end_time")))
    return words


def _read_azure(document: Any) -> list[EngineWord]:
    if isinstance(document, dict) and "recognizedPhrases" in document:  # batch transcription
        phrases, keys = document["recognizedPhrases"], ("nBest", "words", "word", "offsetInTicks", "durationInTicks")
    else:  # one detailed result, or a list of them (continuous recognition)
        phrases = document if isinstance(document, list) else [document]
        keys = ("NBest", "Words", "Word", "Offset", "Duration")
    best_key, words_key, text_key, offset_key, duration_key = keys
    words: list[EngineWord] = []
    for number, phrase in enumerate(phrases):
        for entry in (phrase.get(best_key) or [{}])[0].get(words_key, []):
            index = len(words)
            start = _time(index, entry, offset_key, _TICKS_PER_SECOND)
            duration = _time(index, entry, duration_key, _TICKS_PER_SECOND)
            end = None if start is None or duration is None else start + duration
            words.append(EngineWord(_text(index, entry, (text_key,)), start, end, number))
    return words


def _read_deepgram(document: dict) -> list[EngineWord]:
    alternative = document["results"]["channels"][0]["alternatives"][0]
    return _entries(alternative["words"], ("punctuated_word", "word"), "start", "end")


def _read_assemblyai(document: Any) -> list[EngineWord]:
    return _entries(document["words"] if isinstance(document, dict) else document, ("text",), "start", "end", 1000)


def _read_elevenlabs(document: dict) -> list[EngineWord]:
    alignment = document.get("alignment") or document["normalized_alignment"]
    characters = alignment["characters"]
    starts, ends = alignment["character_start_times_seconds"], alignment["character_end_times_seconds"]
    if not len(characters) == len(starts) == len(ends):
        raise WordTimingError(None, f"word timings: the ElevenLabs alignment has {len(characters)} characters but "
                                    f"{len(starts)} start and {len(ends)} end times")
    words: list[EngineWord] = []
    current: list[int] = []  # positions of the word being joined
    for position, character in enumerate([*characters, " "]):
        if not character.isspace():
            current.append(position)
            continue
        if current:
            text = "".join(characters[i] for i in current)
            index = len(words)
            words.append(EngineWord(text, _time(index, {"t": starts[current[0]]}, "t"),
                                    _time(index, {"t": ends[current[-1]]}, "t")))
            current = []
    return words


_JSON_READERS: dict[str, Callable[[Any], list[EngineWord]]] = {
    "json-seconds": _read_seconds_list,
    "json-milliseconds": lambda document: _read_seconds_list(document, 1000),
    "whisper": _read_segments,
    "whisperx": _read_whisperx,
    "google-stt": _read_google,
    "polly": _read_polly,
    "aws-transcribe": _read_transcribe,
    "azure": _read_azure,
    "deepgram": _read_deepgram,
    "assemblyai": _read_assemblyai,
    "elevenlabs": _read_elevenlabs,
}


def _parse_tsv(text: str, label: str) -> list[EngineWord]:
    words: list[EngineWord] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        fields = line.split("\t", 2) if "\t" in line else line.split(None, 2)
        try:
            start, end = float(fields[0]), float(fields[1])
        except (ValueError, IndexError):
            if not words and number == 1:
                continue  # a header such as "start<TAB>end<TAB>word"
            raise WordTimingError(len(words), f"{label}, line {number}: expected "
                                              f"'start<TAB>end<TAB>word' in seconds, got {line!r}"
                                              f"{_TRANSCRIPT_HINT if not words else ''}") from None
        if len(fields) < 3 or not fields[2].strip():
            raise WordTimingError(len(words), f"{label}, line {number}: no word after the times")
        words.append(EngineWord(fields[2].strip(), start, end))
    if not words:
        raise WordTimingError(None, f"{label}: not JSON, TextGrid or TSV with any words "
                                    f"(TSV lines are 'start<TAB>end<TAB>word'){_TRANSCRIPT_HINT}")
    return words


# Praat's long and short text formats carry the same sequence of strings, numbers and <flags>;
# the long one adds "name =" labels and "[n]" indices, which the tokenizer skips.
_TEXTGRID_TOKEN = re.compile(r'"((?:[^"]|"")*)"|\[[^\]\n]*\]|<(exists|absent)>|'
                             r'(?<![\w.])([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(?![\w.])')


def _parse_textgrid(text: str, label: str) -> list[EngineWord]:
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
        raise WordTimingError(None, f"{label}: a TextGrid that could not be read; "
                                    "save it from Praat as a text file (long or short)") from None
    if not tiers:
        raise WordTimingError(None, f"{label}: the TextGrid has no interval tier to take words from")
    named = [words for name, words in tiers if name.strip().lower() in ("words", "word")]
    return named[0] if named else tiers[0][1]


def _textgrid_tiers(tokens: Iterator[str | float]) -> list[tuple[str, list[EngineWord]]]:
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
    tiers: list[tuple[str, list[EngineWord]]] = []
    for _ in range(int(number())):
        kind, name = string(), string()
        number(), number()  # the tier's xmin, xmax
        if kind == "IntervalTier":
            intervals = [(number(), number(), string()) for _ in range(int(number()))]
            tiers.append((name, [EngineWord(mark.strip(), start, end)
                                 for start, end, mark in intervals if mark.strip()]))
        else:  # a TextTier of (time, mark) points
            for _ in range(int(number())):
                number(), string()
    return tiers


_TEXT_READERS: dict[str, Callable[[str, str], list[EngineWord]]] = {"textgrid": _parse_textgrid, "tsv": _parse_tsv}
