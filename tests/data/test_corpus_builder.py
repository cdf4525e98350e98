import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from bodyformer.constants import AUDIO_RATE, FPS
from bodyformer.data.gesture_clips import LICENCE, Motion, joint_speed
from bodyformer.data.genea_reader import read_corpus
from bodyformer.motion.bvh import read_bvh
from bodyformer.speech.modes import split_utterances


def _recordings(corpus: Path):
    return [r for split in ("train", "val", "test") for r in read_corpus(corpus, split)]


def test_layout_and_summary(corpus):
    summary = json.loads((corpus / "corpus.json").read_text())
    assert summary["licence"] == LICENCE and summary["seed"] == 0
    assert all(summary["recordings"][s] >= 1 for s in ("train", "val", "test"))
    assert sum(summary["hours"].values()) >= 0.02
    labels = json.loads((corpus / "labels.json").read_text())
    assert len(labels["recordings"]) == len(_recordings(corpus))
    assert labels["gestures"], "the small corpus places gestures"
    for gesture in labels["gestures"]:
        assert {"class", "phrase", "held_out", "phrase_start", "phrase_end", "stroke_start", "stroke_end",
                "clip"} <= set(gesture)
        assert gesture["stroke_start"] < gesture["stroke_end"]
        assert -0.31 <= gesture["stroke_start"] - gesture["phrase_start"] <= 0.21
        if gesture["split"] == "train":
            assert not gesture["held_out"]


def test_words_lie_in_audio_with_energy_and_silent_gaps(corpus):
    for recording in _recordings(corpus):
        audio, rate = sf.read(recording.audio_path, dtype="float32")
        assert rate == AUDIO_RATE and audio.ndim == 1
        words = recording.read_words()
        assert words and words[-1].end <= len(audio) / rate
        loud = [np.sqrt(np.mean(audio[int(w.start * rate):int(w.end * rate)] ** 2)) for w in words]
        assert min(loud) > 1e-3 and np.median(loud) > 0.02
        for before, after in zip(words, words[1:]):
            if after.start - before.end > 0.3:
                gap = audio[int((before.end + 0.03) * rate):int((after.start - 0.03) * rate)]
                # no speech in it: espeak-ng's pauses are digital silence, Flite's a floor near -60 dBFS
                assert np.sqrt(np.mean(gap ** 2)) < 2e-3, (before, after)


def test_bvh_is_20_fps_and_as_long_as_the_audio(corpus, clips_dir):
    source = read_bvh(next(clips_dir.glob("*.bvh")))
    for recording in _recordings(corpus):
        bvh = recording.read_motion()
        assert bvh.fps == FPS
        assert bvh.skeleton.names == source.skeleton.names[1:]  # rooted at Hips: joint_Root folded in
        samples = sf.info(recording.audio_path).frames
        assert samples == bvh.num_frames * (AUDIO_RATE // FPS)


def test_strokes_move_more_than_neutral_speech(corpus):
    labels = json.loads((corpus / "labels.json").read_text())
    compared = 0
    for recording in _recordings(corpus):
        bvh = recording.read_motion()
        speed = joint_speed(bvh.skeleton, Motion(bvh.rotations(), bvh.translations()), FPS)
        gestures = [g for g in labels["gestures"] if g["recording"] == recording.id]
        busy = np.zeros(len(speed), bool)  # frames near any gesture clip
        for g in gestures:
            busy[max(int(g["clip_start"] * FPS) - FPS, 0):int(g["clip_end"] * FPS) + FPS] = True
        speaking = np.zeros(len(speed), bool)
        for word in recording.read_words():
            speaking[int(word.start * FPS):int(word.end * FPS) + 1] = True
        neutral = speaking & ~busy
        for g in gestures:
            near = neutral.copy()
            near[:max(int(g["stroke_start"] * FPS) - 10 * FPS, 0)] = False
            near[int(g["stroke_end"] * FPS) + 10 * FPS:] = False
            if near.sum() < FPS:
                continue
            stroke = speed[int(g["stroke_start"] * FPS):int(g["stroke_end"] * FPS)]
            assert stroke.mean() > 2 * speed[near].mean(), g
            compared += 1
    assert compared >= 1


def test_gestures_retract_when_their_utterance_ends(corpus):
    """A take runs on for seconds after its phrase; nothing in the speech says when it ends, so the
    corpus ends it with its utterance and the hands are down half a second later."""
    labels = json.loads((corpus / "labels.json").read_text())
    checked = 0
    for recording in _recordings(corpus):
        words = recording.read_words()
        ends = [words[u[-1]].end for u in split_utterances(words)]
        bvh = recording.read_motion()
        names = bvh.skeleton.names
        positions = bvh.positions()
        gestures = sorted((g for g in labels["gestures"] if g["recording"] == recording.id),
                          key=lambda g: g["clip_start"])
        for g, following in zip(gestures, [*gestures[1:], None]):
            utterance_end = min(e for e in ends if e >= g["phrase_end"] - 1e-3)
            assert g["clip_end"] <= max(utterance_end + 0.3, g["stroke_start"] + 1.5) + 0.01, g
            after = slice(int((g["clip_end"] + 0.5) * FPS) + 1, int((g["clip_end"] + 1.0) * FPS))
            if following is not None and following["clip_start"] < g["clip_end"] + 1.0 or after.stop > len(positions):
                continue
            for hand, shoulder in (("Hand_L", "UpperArm_L"), ("Hand_R", "UpperArm_R")):
                below = positions[after, names.index(hand), 1] < positions[after, names.index(shoulder), 1] - 20
                assert below.all(), (g, hand)
            checked += 1
    assert checked >= 1


def test_same_seed_gives_identical_files(corpus, build_small, tmp_path):
    again = build_small(tmp_path / "again")
    files = sorted(p.relative_to(corpus) for p in corpus.rglob("*") if p.suffix in {".wav", ".bvh", ".tsv"})
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.suffix in {".wav", ".bvh", ".tsv"})
    for name in files + [Path("labels.json")]:
        assert (corpus / name).read_bytes() == (again / name).read_bytes(), name


def test_another_seed_differs(corpus, build_small, tmp_path):
    other = build_small(tmp_path / "other", seed=1)
    assert (other / "labels.json").read_bytes() != (corpus / "labels.json").read_bytes()


def test_root_folded_into_hips_keeps_every_joint_position():
    from bodyformer.data.corpus_builder import root_at_first_child
    from bodyformer.data.gesture_clips import Motion
    from bodyformer.motion import forward_kinematics, read_bvh
    from bodyformer.motion.rotations import axis_rotation

    clip = read_bvh(Path(__file__).resolve().parents[1] / "fixtures" / "bvh" / "dataset-1_byebye_angry_001.bvh")
    motion = Motion(clip.rotations(), clip.translations())
    motion.rotations[:, 0] = axis_rotation(0.3, 1) @ motion.rotations[:, 0]  # a turned, moved world root
    motion.translations[:, 0] += [10.0, 0.0, 5.0]
    before = forward_kinematics(clip.skeleton, motion.rotations, motion.translations[:, 0], motion.translations)
    skeleton, folded = root_at_first_child(clip.skeleton, motion)
    after = forward_kinematics(skeleton, folded.rotations, folded.translations[:, 0], folded.translations)
    assert skeleton.names[0] == "Hips" and skeleton.num_joints == clip.skeleton.num_joints - 1
    np.testing.assert_allclose(after, before[:, 1:], atol=1e-6)


def _built_on_fixed_test(clips: Path, corpus: Path, out: Path) -> Path:
    from bodyformer.data.corpus_builder import CorpusConfig, build_corpus

    build_corpus(CorpusConfig(source=clips, out=out, hours=0.02, seed=1, recording_seconds=(20.0, 25.0),
                              fixed_test=corpus), progress=False)
    return out


def test_a_fixed_test_split_is_copied_unchanged_and_new_phrasings_get_their_own_split(corpus, clips_dir, tmp_path):
    built = _built_on_fixed_test(clips_dir, corpus, tmp_path / "v13")
    old = sorted(p.name for p in (corpus / "test").iterdir())
    assert old and sorted(p.name for p in (built / "test").iterdir()) == old
    for name in old:
        assert (built / "test" / name).read_bytes() == (corpus / "test" / name).read_bytes(), name
    labels, old_labels = (json.loads((root / "labels.json").read_text()) for root in (built, corpus))
    for key in ("recordings", "gestures"):
        assert [r for r in labels[key] if r["split"] == "test"] == [r for r in old_labels[key] if r["split"] == "test"]
    phrasings = read_corpus(built, "test-phrasings")
    assert phrasings and {r.id for r in phrasings}.isdisjoint(r.id for r in read_corpus(built, "test"))
    trained = read_corpus(built, "train")  # what the training windows read: no held-out split in it
    assert trained and all(r.split == "train" and "phrasings" not in r.id for r in trained)
    summary = json.loads((built / "corpus.json").read_text())
    assert summary["recordings"]["test-phrasings"] == len(phrasings) and summary["held_out"]["fixed_test"] == str(corpus)
    for gesture in labels["gestures"]:
        if gesture["split"] == "train":
            assert not gesture["held_out"] and not gesture.get("held_out_context")
    for record in labels["recordings"]:
        if record["split"] == "train":
            assert not record["held_out_voice"] and record["voice"] not in summary["held_out"]["voices"]


def test_a_fixed_test_split_must_keep_its_held_out_phrasings_out_of_training(corpus, clips_dir, tmp_path):
    changed = tmp_path / "changed"
    shutil.copytree(corpus, changed)
    labels = json.loads((changed / "labels.json").read_text())
    labels["gestures"].append(dict(next(g for g in labels["gestures"]), split="test", held_out=True,
                                   recording=next(r["id"] for r in labels["recordings"] if r["split"] == "test"),
                                   phrase="thank you", **{"class": "bow"}))
    (changed / "labels.json").write_text(json.dumps(labels))
    with pytest.raises(ValueError, match="'thank you'"):
        _built_on_fixed_test(clips_dir, changed, tmp_path / "out")
    with pytest.raises(ValueError, match="test-phrasings"):
        read_corpus(corpus, "no-such-split")


def test_recordings_name_their_voice_engine(corpus):
    from bodyformer.data.tts import engine_of

    for record in json.loads((corpus / "labels.json").read_text())["recordings"]:
        assert record["engine"] == engine_of(record["voice"])
        assert (record["pitch"] is None) == (record["engine"] != "espeak")
