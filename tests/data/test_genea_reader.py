import json
import shutil

import numpy as np
import pytest

from bodyformer.data.genea_reader import find_recordings, read_corpus


def _same(a, b):
    assert np.array_equal(a.read_audio(), b.read_audio())
    assert a.read_words() == b.read_words()
    assert np.array_equal(a.read_motion().values, b.read_motion().values)


def test_talking_with_hands_layout_gives_the_demo_recordings(corpus, tmp_path):
    demo = read_corpus(corpus, "train")
    for r in demo:  # GENEA 2022: trn/main-agent/{wav,bvh,tsv}/<id>.*
        for folder, path in (("wav", r.audio_path), ("bvh", r.motion_path), ("tsv", r.words_path)):
            (tmp_path / "trn" / "main-agent" / folder).mkdir(parents=True, exist_ok=True)
            shutil.copy(path, tmp_path / "trn" / "main-agent" / folder / path.name)
    twh = read_corpus(tmp_path, "train")
    assert [r.id for r in twh] == [f"main-agent/{r.id}" for r in demo]
    for a, b in zip(demo, twh):
        _same(a, b)


def test_trinity_layout_with_json_transcripts(corpus, tmp_path):
    r = read_corpus(corpus, "test")[0]  # GENEA 2020: Audio/, Motion/, Transcripts/*.json
    for folder in ("Audio", "Motion", "Transcripts"):
        (tmp_path / folder).mkdir()
    shutil.copy(r.audio_path, tmp_path / "Audio" / "Recording_001.wav")
    shutil.copy(r.motion_path, tmp_path / "Motion" / "Recording_001.bvh")
    words = [{"word": w.word, "start": w.start, "end": w.end} for w in r.read_words()]
    (tmp_path / "Transcripts" / "Recording_001.json").write_text(json.dumps(words))
    (found,) = find_recordings(tmp_path, default_split="test")
    assert found.id == "Recording_001" and found.split == "test"
    _same(r, found)


def test_unknown_split_is_refused(corpus):
    with pytest.raises(ValueError, match="split"):
        read_corpus(corpus, "everything")
