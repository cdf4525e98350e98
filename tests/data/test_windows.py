import hashlib

import numpy as np
import pytest

from bodyformer.constants import SPEECH_DIM
from bodyformer.data.genea_reader import read_corpus
from bodyformer.data.windows import (NormalisationStats, TrainingWindows, featurizer_key, fit_word_pca,
                                     normalisation_stats, training_window_starts, training_windows)
from bodyformer.speech.features import SpeechFeaturizer


class HashEncoder:
    """A stand-in for MiniLM: a fixed pseudo-random vector per lower-cased word."""

    manifest = {"name": "hash-encoder"}

    def encode_utterances(self, utterances):
        return [self.encode_utterance(words) for words in utterances]

    def encode_utterance(self, words):
        seeds = [int(hashlib.sha256(w.lower().encode()).hexdigest()[:8], 16) for w in words]
        return np.array([np.random.default_rng(s).normal(size=384) for s in seeds], dtype=np.float32)


@pytest.fixture(scope="module")
def featurizer(corpus):
    encoder = HashEncoder()
    return SpeechFeaturizer(encoder, fit_word_pca(corpus, encoder))


def test_window_starts_cover_the_tail():
    assert training_window_starts(299, 300, 150) == []
    assert training_window_starts(300, 300, 150) == [0]
    assert training_window_starts(700, 300, 150) == [0, 150, 300, 400]


def test_windows_shapes_and_cache(corpus, featurizer, tmp_path):
    windows = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False)
    n, joints = len(windows), len(windows.joint_names)
    assert n >= 2 and windows.speech.shape == (n, 200, SPEECH_DIM) and windows.speech.dtype == np.float32
    assert windows.motion.shape == (n, 200, joints * 6) and windows.motion.dtype == np.float32
    assert windows.mode.shape == windows.mode_time.shape == (n, 200)
    assert windows.mode_time.dtype == np.float32 and windows.fps == 20
    assert set(np.unique(windows.mode)) <= {0, 1, 2} and len(windows.recording_ids) == n
    assert np.any(windows.speech[..., 27:] != 0)  # word vectors reach the frames
    for recording in read_corpus(corpus, "train"):
        assert recording.audio_path.with_suffix(".features.npz").is_file()
    again = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False)
    assert np.array_equal(again.speech, windows.speech)

    windows.save(tmp_path / "w.npz")
    loaded = TrainingWindows.load(tmp_path / "w.npz")
    assert loaded.joint_names == windows.joint_names and np.array_equal(loaded.motion, windows.motion)
    assert loaded.recording_ids == windows.recording_ids and np.array_equal(loaded.gesture, windows.gesture)

    stats = normalisation_stats(windows)
    assert stats.speech_std.shape == (SPEECH_DIM,) and stats.motion_std.min() >= 1e-2
    stats.save(tmp_path / "s.npz")
    assert np.array_equal(NormalisationStats.load(tmp_path / "s.npz").motion_mean, stats.motion_mean)


def test_stale_cache_is_recomputed(corpus, featurizer):
    recording = read_corpus(corpus, "val")[0]
    training_windows(corpus, "val", featurizer, length=200, hop=100, progress=False)
    cache = recording.audio_path.with_suffix(".features.npz")
    other = SpeechFeaturizer(featurizer.text_encoder, featurizer.pca, pause=0.8)
    training_windows(corpus, "val", other, length=200, hop=100, progress=False)
    with np.load(cache) as data:
        assert str(data["key"]) == featurizer_key(other)


def test_windows_mark_the_frames_of_each_labelled_gesture_clip(corpus, featurizer):
    windows = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False)
    recording = read_corpus(corpus, "train")[0]
    frames = recording.gesture_frames(10_000)
    window = next(i for i, rid in enumerate(windows.recording_ids) if rid == recording.id)
    start = int(windows.starts[window])
    expected = np.zeros(200, dtype=bool)
    for gesture in frames:
        first, stop = gesture.clip or gesture.stroke
        expected[max(first - start, 0):max(stop - start, 0)] = True
    assert expected.any() and not expected.all()  # the window holds gesture and idle frames
    assert np.array_equal(windows.gesture[window], expected)


def test_windows_saved_before_the_gesture_mask_load_with_none_marked(corpus, featurizer, tmp_path):
    windows = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False)
    fields = {k: v for k, v in np.load(_saved(windows, tmp_path)).items() if k != "gesture"}
    np.savez(tmp_path / "old.npz", **fields)
    old = TrainingWindows.load(tmp_path / "old.npz")
    assert old.gesture.shape == old.mode.shape and not old.gesture.any()


def _saved(windows: TrainingWindows, directory) -> str:
    path = str(directory / "new.npz")
    windows.save(path)
    return path


def test_word_basis_fitted_on_the_gesture_classes_of_trigger_phrases(corpus):
    encoder = HashEncoder()
    recordings = read_corpus(corpus, "train")
    classes = {gesture.gesture for recording in recordings for gesture in recording.gestures}
    assert len(classes) >= 1
    basis = fit_word_pca(corpus, encoder, fit_on="classes")
    # one discriminant row per gesture class (the other words are the last class), then the types' PCA
    types = fit_word_pca(corpus, encoder, fit_on="types")
    assert basis.dim == types.dim == 32
    np.testing.assert_allclose(basis.components[len(classes):], types.components[:32 - len(classes)], atol=1e-5)
    # in the class rows, each word lies nearest the mean of its own class (the stand-in encoder
    # gives a word the same vector in any context)
    words, labels = [], []
    for recording in recordings:
        for word in recording.read_words():
            middle = (word.start + word.end) / 2
            words.append(word.word)
            labels.append(next((g.gesture for g in recording.gestures
                                if g.phrase_span[0] <= middle <= g.phrase_span[1]), "none"))
    labels = np.array(labels)
    assert (labels != "none").any()
    projected = basis.transform(encoder.encode_utterance(words))[:, :len(classes)]
    names = np.unique(labels)
    means = np.stack([projected[labels == name].mean(axis=0) for name in names])
    nearest = names[((projected[:, None] - means[None]) ** 2).sum(-1).argmin(axis=1)]
    assert (nearest == labels).mean() > 0.95
    with pytest.raises(ValueError, match="one of tokens, types, classes"):
        fit_word_pca(corpus, encoder, fit_on="phrases")


def test_windows_carry_their_recordings_variants_cached(corpus, featurizer, tmp_path):
    windows = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False, audio_variants=2)
    n = len(windows)
    assert windows.audio_variants.shape == (2, n, 200, 27) and windows.audio_variants.dtype == np.float16
    assert not np.allclose(windows.audio_variants[0], windows.speech[..., :27], atol=0.5)
    again = training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False, audio_variants=2)
    assert np.array_equal(again.audio_variants, windows.audio_variants)
    windows.save(tmp_path / "w.npz")
    assert np.array_equal(TrainingWindows.load(tmp_path / "w.npz").audio_variants, windows.audio_variants)
    assert training_windows(corpus, "train", featurizer, length=200, hop=100, progress=False).audio_variants is None
