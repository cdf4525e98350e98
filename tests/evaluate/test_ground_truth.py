import numpy as np
import pytest

from bodyformer.constants import FPS
from bodyformer.evaluate.generators import runtime_generator
from bodyformer.evaluate.ground_truth import load_split


def test_a_talking_with_hands_split_reads_like_the_demo_one(tiny_corpus, talking_with_hands_corpus):
    demo = load_split(tiny_corpus, "test")
    twh = load_split(talking_with_hands_corpus, "test")
    assert [r.id for r in twh] == [f"main-agent/{r.id}" for r in demo]
    for a, b in zip(demo, twh):
        t = b.num_frames  # 30 fps motion comes back at FPS, over the same span: the last frame's time
        assert t == a.num_frames - 1
        assert np.abs(b.rotations - a.rotations[:t]).max() < 0.01  # slerped there and back
        assert np.array_equal(b.mode, a.mode[:t]) and b.words == a.words
        assert a.gestures and b.gestures is None  # no labels.json: no gesture labels, not "none placed"


def test_a_missing_split_says_what_was_looked_for(talking_with_hands_corpus):
    with pytest.raises(FileNotFoundError, match="no val recordings"):
        load_split(talking_with_hands_corpus, "val")


class _FakeModel:
    """The part of GestureModel runtime_generator uses, recording the audio it was given."""

    rate = 16000
    heard: list[int] = []  # audio lengths, on the class: runtime_generator makes the instance
    words_given: list = []

    def __init__(self, directory):
        self.manifest = type("Manifest", (), {"audio_rate": self.rate})()

    def load(self):
        pass

    def features(self, audio, words):
        self.heard.append(len(audio))
        self.words_given.append(words)
        return audio

    def generate(self, features, num_samples, seed, temperature):
        frames = len(features) * FPS // self.rate
        return type("Generation", (), {"rotations": np.tile(np.eye(3), (num_samples, frames, 6, 1, 1))})()


def test_the_model_hears_audio_at_its_own_rate_not_the_corpus_rate(talking_with_hands_corpus, monkeypatch):
    import soundfile

    import bodyformer.runtime.model

    monkeypatch.setattr(bodyformer.runtime.model, "GestureModel", _FakeModel)
    monkeypatch.setattr(_FakeModel, "heard", [])
    (recording,) = load_split(talking_with_hands_corpus, "test", limit=1)
    rotations = runtime_generator(talking_with_hands_corpus)(recording, 2, 0)
    corpus_audio = soundfile.info(recording.source.audio_path)
    assert corpus_audio.samplerate == 44100
    assert _FakeModel.heard == [round(corpus_audio.duration * _FakeModel.rate)]
    assert rotations.shape[:2] == (2, recording.num_frames)


def test_the_without_words_generator_sends_the_audio_alone(tiny_corpus, monkeypatch):
    import bodyformer.runtime.model

    monkeypatch.setattr(bodyformer.runtime.model, "GestureModel", _FakeModel)
    monkeypatch.setattr(_FakeModel, "words_given", [])
    (recording,) = load_split(tiny_corpus, "test", limit=1)
    runtime_generator(tiny_corpus)(recording, 1, 0)
    runtime_generator(tiny_corpus, with_words=False)(recording, 1, 0)
    assert recording.words and _FakeModel.words_given == [recording.words, None]


def test_a_trinity_split_with_json_transcripts_and_60_fps_motion(tiny_corpus, tmp_path):
    import json
    import shutil

    from bodyformer.data.genea_reader import read_corpus
    from bodyformer.motion.bvh import write_bvh
    from bodyformer.motion.resample import resample_bvh

    source = read_corpus(tiny_corpus, "test")[0]
    for folder in ("Audio", "Motion", "Transcripts"):
        (tmp_path / "tst" / folder).mkdir(parents=True)
    shutil.copy(source.audio_path, tmp_path / "tst" / "Audio" / "Recording_001.wav")
    write_bvh(resample_bvh(source.read_motion(), 60), tmp_path / "tst" / "Motion" / "Recording_001.bvh")
    words = [{"word": w.word, "start": w.start, "end": w.end} for w in source.read_words()]
    (tmp_path / "tst" / "Transcripts" / "Recording_001.json").write_text(json.dumps(words))
    (recording,) = load_split(tmp_path, "test")
    assert recording.id == "Recording_001" and recording.num_frames == source.read_motion().num_frames
    assert recording.words == source.read_words() and recording.gestures is None
