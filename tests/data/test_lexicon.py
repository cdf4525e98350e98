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


def test_every_class_has_forty_phrasings_in_families_and_whole_families_held_out():
    for gesture, families in lexicon.FAMILIES.items():
        assert len(lexicon.PHRASES[gesture]) >= 40, gesture
        held = lexicon.phrases_for(gesture, held_out=True)
        trained = lexicon.phrases_for(gesture, held_out=False)
        assert held and trained and not set(held) & set(trained)
        assert set(held) == {p for f in families if f.held_out for p in f.phrases}
        assert all(lexicon.is_held_out(p, gesture) for p in held)
        assert not any(lexicon.is_held_out(p, gesture) for p in trained)
        assert lexicon.family_of(gesture, held[0]).held_out
    assert lexicon.clip_class("wave-left-hand") == "wave" and lexicon.clip_class("punch") is None


def test_phrases_stand_apart():
    """No phrase holds another class's phrase, and no held-out phrase holds a trained one: otherwise
    a label would name the wrong gesture, or a held-out phrasing would be heard in training."""
    phrases = [(c, p) for c in lexicon.GESTURE_CLASSES for p in lexicon.PHRASES[c]]
    for gesture, phrase in phrases:
        for other, inner in phrases:
            if inner == phrase:
                continue
            if other != gesture or (lexicon.is_held_out(phrase, gesture) and not lexicon.is_held_out(inner, other)):
                assert not _contains(phrase, inner), (gesture, phrase, other, inner)


def test_contexts_hold_no_phrase_and_put_trained_phrases_in_longer_sentences():
    for gesture, contexts in lexicon.CONTEXTS.items():
        assert lexicon.contexts_for(gesture, held_out=True) and lexicon.contexts_for(gesture, held_out=False)
        for context in contexts:
            assert context.count("{}") == 1
            for phrases in lexicon.PHRASES.values():
                assert not any(_contains(context.replace("{}", " "), p) for p in phrases), context
    rng = np.random.default_rng(2)
    seen = {lexicon.gesture_sentence(rng, "wave", "hi folks").text for _ in range(400)}
    assert "Hi folks, great to see all of you here." in seen  # the example, a trained context
    held = {lexicon.gesture_sentence(rng, "bow", "thanks a lot", held_out_context=True).context for _ in range(200)}
    assert held - {None} == set(lexicon.contexts_for("bow", held_out=True))
