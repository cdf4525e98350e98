"""Word timings: the `Word` the features use, the words as an engine wrote them, and the repairs
that turn the second into the first against the audio, each one reported.

Reading every format is bodyformer.speech.word_formats' job; aligning a plain transcript is
bodyformer.speech.align's. Both give `WordTimings`, which `fit_words` checks against the audio:
what engines routinely get slightly wrong is repaired and reported in `FittedWords.warnings`, what
cannot be right raises WordTimingError naming the word.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

MIN_WORD_SECONDS = 0.05  # one motion frame at 20 fps: a shorter word may cover no frame at all
TYPICAL_WORD_SECONDS = 0.3  # the time given to a word placed with room on one side only
PAST_AUDIO_SECONDS = 0.5  # words ending up to this far past the audio are clipped, further is an error
EDGE_SECONDS = 0.05  # starts this far before the audio are rounding, and clipped
# Fast speech is 4 to 7 words a second; more than this many cannot be the words of the audio, and
# refusing them first keeps a list of 100,000s of words from reaching the text encoder.
MAX_WORDS_PER_SECOND = 20
_NAMED = 5  # words named in one warning; the rest are counted


@dataclass(frozen=True)
class Word:
    """A spoken word and its time span in seconds, [start, end)."""

    word: str
    start: float
    end: float
    gesture: str | None = None  # a gesture tag: a class of the model's, or "none" (speech.gesture_tags)


@dataclass(frozen=True)
class EngineWord:
    """A word as a speech engine wrote it: either time may be missing (None)."""

    word: str
    start: float | None
    end: float | None
    segment: int = 0  # the engine's segment (result, utterance): words are sorted within one
    gesture: str | None = None  # as Word's


@dataclass(frozen=True)
class WordTimings:
    """The words of one request as read, and the format they were read from."""

    format: str  # "json-seconds", "polly", "textgrid", ... (word_formats.WORD_FORMATS), or "transcript"
    words: tuple[EngineWord, ...]
    notes: tuple[str, ...] = ()  # what the reader or aligner had to guess, reported before the repairs


@dataclass(frozen=True)
class FittedWords:
    """Words that fit the audio, the format they came from, and one line per kind of repair."""

    format: str
    words: list[Word]
    warnings: list[str]


class WordTimingError(ValueError):
    """Word timings that cannot be read or do not fit the audio; `index` is the word's, or None."""

    def __init__(self, index: int | None, message: str):
        super().__init__(message)
        self.index = index


def validate_words(words: list[Word], audio_seconds: float, tolerance: float = 0.05) -> None:
    """Check each word starts before it ends, lies inside the audio and follows the one before.

    Overlaps and overruns up to `tolerance` seconds are allowed: aligners round their times.
    """
    for index, word in enumerate(words):
        name = _name(index, word.word)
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


def check_word_count(count: int, audio_seconds: float) -> None:
    """WordTimingError where `count` words are more than `audio_seconds` of speech can hold
    (MAX_WORDS_PER_SECOND, a clip under a second counted as one)."""
    if count > MAX_WORDS_PER_SECOND * max(audio_seconds, 1.0):
        raise WordTimingError(None, f"{count:,} words for {audio_seconds:.2f} s of audio: more than "
                                    f"{MAX_WORDS_PER_SECOND} a second, so they cannot be this audio's words")


def write_words_tsv(words: list[Word], path: str | Path) -> None:
    """Write GENEA TSV (start, end, word; seconds to the millisecond) that parse_words reads back."""
    lines = [f"{word.start:.3f}\t{word.end:.3f}\t{' '.join(word.word.split())}\n" for word in words]
    Path(path).write_text("".join(lines), encoding="utf-8")


def _name(index: int, text: str) -> str:
    return f"word {index} ({text!r})"


def fit_words(timings: WordTimings, audio_seconds: float) -> FittedWords:
    """The words of `timings` made to fit `audio_seconds` of audio, with one warning per kind of repair.

    Repaired, as engines routinely write them: empty words (dropped), words out of time order
    within one segment (sorted), words starting up to EDGE_SECONDS before the audio or ending up
    to PAST_AUDIO_SECONDS after it (clipped), words without times or without an end (placed
    between their timed neighbours, as WhisperX advises), zero-length words (given time shared
    with their neighbours) and slight overlaps (split at the middle). Raises WordTimingError
    naming the word for times that are not numbers, negative, far past the audio, ending before
    they start, out of order across segments, or one word lying over most of the next, and for more
    words than the audio can hold (check_word_count).
    """
    check_word_count(len(timings.words), audio_seconds)
    repairs = _Repairs(list(timings.notes))
    spans = [_Span(index, word.word.strip(), word.start, word.end, word.segment, word.gesture)
             for index, word in enumerate(timings.words)]
    repairs.add("dropped {count} that had no text", [span for span in spans if not span.word])
    spans = [span for span in spans if span.word]
    for span in spans:
        _check(span, audio_seconds, timings.format)
    spans = _sort_segments(spans, repairs)
    _clip(spans, audio_seconds, repairs)
    _fill(spans, audio_seconds, repairs)
    _split_overlaps(spans, repairs)
    return FittedWords(timings.format, [Word(span.word, span.start, span.end, span.gesture) for span in spans],
                       repairs.lines)


@dataclass
class _Span:
    """A word being repaired; `index` is its position as read, which the warnings name."""

    index: int
    word: str
    start: float | None
    end: float | None
    segment: int
    gesture: str | None

    @property
    def name(self) -> str:
        return _name(self.index, self.word)

    @property
    def needs_time(self) -> bool:
        return self.start is None or self.end is None or self.end <= self.start


class _Repairs:
    """One line per kind of repair: what was done, to how many words, naming the first few."""

    def __init__(self, lines: list[str]) -> None:
        self.lines = lines

    def add(self, template: str, spans: list[_Span], **values: str) -> None:
        if not spans:
            return
        count = f"{len(spans)} word{'s' if len(spans) > 1 else ''}"
        named = ", ".join(span.name for span in spans[:_NAMED])
        more = f" and {len(spans) - _NAMED} more" if len(spans) > _NAMED else ""
        self.lines.append(f"{template.format(count=count, **values)}: {named}{more}")


def _check(span: _Span, audio_seconds: float, format_name: str) -> None:
    """Raise for what no repair can make right."""
    for verb, value in (("starts", span.start), ("ends", span.end)):
        if value is None:
            continue
        if not math.isfinite(value):
            raise WordTimingError(span.index, f"{span.name} {verb} at a time that is not a number: {value}")
        if value < -EDGE_SECONDS:
            raise WordTimingError(span.index, f"{span.name} {verb} at {value:.2f} s, before the audio begins")
        if value > audio_seconds + PAST_AUDIO_SECONDS:
            hint = ("; if these times are milliseconds, name the format: words_format=json-milliseconds"
                    if format_name == "json-seconds" and value > 20 * max(audio_seconds, 1.0) else "")
            raise WordTimingError(span.index, f"{span.name} {verb} at {value:.2f} s, after the audio ends at "
                                              f"{audio_seconds:.2f} s{hint}")
    if span.start is not None and span.end is not None and span.end < span.start:
        raise WordTimingError(span.index, f"{span.name} starts at {span.start:.2f} s but ends at {span.end:.2f} s; "
                                          "a word must end after it starts")


def _sort_segments(spans: list[_Span], repairs: _Repairs) -> list[_Span]:
    """Each segment's words in time order (a word without times stays after the word before it);
    segments must already follow each other in time."""
    segments: dict[int, list[_Span]] = {}
    for span in spans:
        segments.setdefault(span.segment, []).append(span)
    ordered: list[_Span] = []
    for segment in segments.values():
        keys, last = [], -math.inf
        for span in segment:
            time = span.start if span.start is not None else span.end
            last = time if time is not None else last
            keys.append(last)
        by_time = [span for _, span in sorted(zip(keys, segment), key=lambda pair: pair[0])]
        repairs.add("sorted {count} that were out of time order within their segment",
                    [span for span, original in zip(by_time, segment) if span is not original])
        ordered += by_time
    timed = [span for span in ordered if span.start is not None]
    for previous, span in zip(timed, timed[1:]):
        if span.start < previous.start - EDGE_SECONDS:
            raise WordTimingError(span.index, f"{span.name} starts at {span.start:.2f} s, before {previous.name} "
                                              f"at {previous.start:.2f} s; words must be in time order")
    return ordered


def _clip(spans: list[_Span], audio_seconds: float, repairs: _Repairs) -> None:
    early, late, furthest = [], [], 0.0
    for span in spans:
        if span.start is not None and span.start < 0 or span.end is not None and span.end < 0:
            early.append(span)
            span.start = None if span.start is None else max(span.start, 0.0)
            span.end = None if span.end is None else max(span.end, 0.0)
        last = max(time for time in (span.start, span.end, 0.0) if time is not None)
        if last > audio_seconds:
            late.append(span)
            furthest = max(furthest, last - audio_seconds)
            span.start = None if span.start is None else min(span.start, audio_seconds)
            span.end = None if span.end is None else min(span.end, audio_seconds)
    repairs.add("moved the start of {count} that began before the audio to 0.00 s", early)
    repairs.add("clipped {count} to the audio's end at {end} s (the furthest reached {over} s past it)",
                late, end=f"{audio_seconds:.2f}", over=f"{furthest:.2f}")


def _fill(spans: list[_Span], audio_seconds: float, repairs: _Repairs) -> None:
    """Give every word without a time, without an end, or of zero length a span of its own."""
    untimed = [span for span in spans if span.start is None and span.end is None]
    open_ended = [span for span in spans if (span.start is None) != (span.end is None)]
    zero = [span for span in spans if span.start is not None and span.end is not None and span.end <= span.start]
    first = 0
    while first < len(spans):
        if not spans[first].needs_time:
            first += 1
            continue
        last = first
        while last + 1 < len(spans) and spans[last + 1].needs_time:
            last += 1
        previous = spans[first - 1] if first > 0 else None
        following = spans[last + 1] if last + 1 < len(spans) else None
        _place(spans[first:last + 1], previous, following, audio_seconds)
        first = last + 1
    repairs.add("placed {count} without times between their timed neighbours", untimed)
    repairs.add("gave {count} with only one time a span from the time it has", open_ended)
    repairs.add("gave {count} of zero length time shared with their neighbours", zero)


def _place(run: list[_Span], previous: _Span | None, following: _Span | None, audio_seconds: float) -> None:
    """Spread `run` (consecutive words that need time) evenly over the room around their known
    times; where there is too little, the neighbours give up to half of their own."""
    low = previous.end if previous is not None else 0.0
    high = following.start if following is not None else audio_seconds
    wanted = len(run) * TYPICAL_WORD_SECONDS
    starts = [span.start for span in run if span.start is not None]
    ends = [span.end for span in run if span.end is not None]
    if not starts and not ends:
        if previous is None and following is None:
            raise WordTimingError(run[0].index, "no word has a time; to have the words aligned to the audio, "
                                                "send them as a transcript instead")
        window = (low, high) if previous is not None and following is not None else \
            (max(low, high - wanted), high) if following is not None else (low, min(high, low + wanted))
    elif not ends:
        window = (min(starts), min(starts) + wanted)
    elif not starts:
        window = (max(ends) - wanted, max(ends))
    else:
        known = starts + ends
        middle, half = (min(known) + max(known)) / 2, max(wanted, max(known) - min(known)) / 2
        window = (middle - half, middle + half)
    start, end = max(low, min(window[0], high)), min(high, max(window[1], low))
    missing = len(run) * MIN_WORD_SECONDS - (end - start)
    if missing > 0:
        floor = (previous.start + previous.end) / 2 if previous is not None else 0.0
        ceiling = (following.start + following.end) / 2 if following is not None else audio_seconds
        start, end = max(floor, start - missing / 2), min(ceiling, end + missing / 2)
        if previous is not None:
            previous.end = min(previous.end, start)
        if following is not None:
            following.start = max(following.start, end)
    if end <= start:
        raise WordTimingError(run[0].index, f"{run[0].name} has no time and no room around it to place it in")
    step = (end - start) / len(run)
    for offset, span in enumerate(run):
        span.start, span.end = start + offset * step, start + (offset + 1) * step


def _split_overlaps(spans: list[_Span], repairs: _Repairs) -> None:
    """A word starting before the one before it ends: both end and start at the middle of the
    overlap, when it is under half of the shorter word; more is not a rounding and raises."""
    split = []
    for previous, span in zip(spans, spans[1:]):
        if span.start >= previous.end:
            continue
        overlap = previous.end - span.start
        if overlap > min(previous.end - previous.start, span.end - span.start) / 2:
            raise WordTimingError(span.index, f"{span.name} starts at {span.start:.2f} s, while {previous.name} "
                                              f"lasts until {previous.end:.2f} s")
        previous.end = span.start = (previous.end + span.start) / 2
        split.append(span)
    repairs.add("split the overlap of {count} with the word before at its middle", split)


def tag_name(text: str) -> str | None:
    """A gesture tag as a client wrote it, as words carry it (speech.gesture_tags): trimmed and
    lower-cased; None for an empty one."""
    return text.strip().lower() or None
