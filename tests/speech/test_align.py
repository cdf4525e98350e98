"""Transcript alignment on the espeak-ng fixture, whose word times are exact by construction."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.speech.align import AlignmentError, TranscriptAligner, words_for_audio
from bodyformer.speech.audio import decode_audio


@pytest.fixture(scope="module")
def aligner() -> TranscriptAligner:
    return TranscriptAligner()


def test_the_transcript_lands_on_the_spoken_words(aligner, speech_16k, speech_words):
    fitted = words_for_audio(speech_16k, 16_000, None, "Hello there. Goodbye, my friend, see you tomorrow!", aligner)
    assert fitted.format == "transcript" and fitted.warnings == []
    assert [w.word for w in fitted.words] == ["Hello", "there.", "Goodbye,", "my", "friend,", "see", "you",
                                              "tomorrow!"]
    errors = np.abs([w.start - truth.start for w, truth in zip(fitted.words, speech_words)])
    assert np.median(errors) <= 0.05 and errors.max() <= 0.2, errors


def test_another_rate_gives_the_same_times(aligner, speech_dir, speech_16k):
    native = decode_audio((speech_dir / "speech_22k.wav").read_bytes(), 22_050)
    transcript = "hello there goodbye my friend see you tomorrow"
    at_16k = aligner.align(speech_16k, 16_000, transcript).words
    at_22k = aligner.align(native, 22_050, transcript).words
    assert [w.start for w in at_22k] == pytest.approx([w.start for w in at_16k], abs=0.03)


def test_words_the_dictionary_lacks_are_placed_and_reported(aligner, speech_16k):
    fitted = words_for_audio(speech_16k, 16_000, None, "hello there goodbye my Zorblax see you tomorrow", aligner)
    placed = fitted.words[4]
    assert placed.word == "Zorblax" and fitted.words[3].end <= placed.start < placed.end <= fitted.words[5].start
    assert fitted.warnings == ["the aligner's dictionary cannot pronounce 1 word (spelling numbers and names as "
                               "they sound gets them aligned): word 4 ('Zorblax')",
                               "placed 1 word without times between their timed neighbours: word 4 ('Zorblax')"]


@pytest.mark.parametrize("transcript, message", [
    ("  ...  ", "the transcript has no words"),
    ("Zorblax Quuxly", "knows none of the transcript's words"),
    ("hello " * 110, "the transcript's 110 words could not be aligned to 5.91 s of audio"),
    ("hello " * 400, "the transcript has 400 words for 5.91 s of audio: more than 20 a second"),  # not tried
])
def test_a_transcript_that_cannot_be_aligned_says_why(aligner, speech_16k, transcript, message):
    with pytest.raises(AlignmentError, match=message):
        aligner.align(speech_16k, 16_000, transcript)
