import re

import numpy as np

from bodyformer.data import lexicon


def _words(text: str) -> str:
    return " ".join(re.findall(r"[a-z']+", text.lower()))


def _contains(text: str, phrase: str) -> bool:
    return re.search(rf"\b{_words(phrase)}\b", _words(text)) is not None


def test_neutral_sentences_hold_no_phrase():
    rng = np.random.default_rng(0)
    for _ in range(300):
        for sentence in (lexicon.neutral_sentence(rng), lexicon.short_neutral_sentence(rng)):
            for phrases in lexicon.PHRASES.values():
                assert not any(_contains(sentence.text, p) for p in phrases), sentence.text


def test_gesture_sentence_marks_its_phrase():
    rng = np.random.default_rng(1)
    for gesture in lexicon.GESTURE_CLASSES:
        for phrase in lexicon.PHRASES[gesture]:
            sentence = lexicon.gesture_sentence(rng, gesture, phrase)
            a, b = sentence.phrase_chars
            assert sentence.text[a:b].lower() == phrase.lower()


def test_one_phrase_per_class_is_held_out():
    for gesture, phrases in lexicon.PHRASES.items():
        held = lexicon.phrases_for(gesture, held_out=True)
        assert len(held) == 1 and lexicon.is_held_out(held[0])
        assert held[0] not in lexicon.phrases_for(gesture, held_out=False)
    assert lexicon.clip_class("wave-left-hand") == "wave" and lexicon.clip_class("punch") is None
