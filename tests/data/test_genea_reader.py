import json
import shutil

import numpy as np
import pytest

from bodyformer.constants import FPS
from bodyformer.data.genea_reader import SPLITS, find_recordings, read_corpus
from bodyformer.motion.bvh import write_bvh
from bodyformer.motion.resample import resample_bvh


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


def test_the_demo_corpus_has_gesture_labels_in_seconds_and_frames(corpus):
    labels = json.loads((corpus / "labels.json").read_text())["gestures"]
    recordings = [r for split in SPLITS for r in read_corpus(corpus, split)]
    assert sum(len(r.gestures) for r in recordings) == len(labels)
    recording = next(r for r in recordings if r.gestures)
    label = recording.gestures[0]
    entry = next(g for g in labels if g["recording"] == recording.id)
    assert label.gesture == entry["class"] and label.stroke_span == (entry["stroke_start"], entry["stroke_end"])
    frames = recording.read_motion().num_frames
    (first, *_) = recording.gesture_frames(frames, FPS)
    assert first.stroke == (round(entry["stroke_start"] * FPS), round(entry["stroke_end"] * FPS))
    assert first.clip[0] <= first.stroke[0] < first.stroke[1] <= first.clip[1] <= frames


def test_a_corpus_without_labels_has_no_gestures_rather_than_none_placed(corpus, tmp_path):
    source = read_corpus(corpus, "test")[0]
    for path in (source.audio_path, source.motion_path, source.words_path):
        shutil.copy(path, tmp_path / path.name)
    (found,) = find_recordings(tmp_path, default_split="test")
    assert found.gestures is None and found.gesture_frames(100) is None


def test_damaged_labels_say_how_to_fix_them(corpus, tmp_path):
    shutil.copytree(corpus / "test", tmp_path / "test")
    (tmp_path / "labels.json").write_text(json.dumps({"gestures": [{"recording": "x"}]}))
    with pytest.raises(ValueError, match="remove the file"):
        read_corpus(tmp_path, "test")


def test_motion_is_read_at_the_rate_asked_for(corpus, tmp_path):
    source = read_corpus(corpus, "test")[0]
    at_corpus_rate = source.read_motion()
    write_bvh(resample_bvh(at_corpus_rate, 60), tmp_path / "x.bvh")  # Trinity's rate
    shutil.copy(source.audio_path, tmp_path / "x.wav")
    (found,) = find_recordings(tmp_path)
    back = found.read_motion(FPS)
    assert back.fps == FPS and abs(back.num_frames - at_corpus_rate.num_frames) <= 1
