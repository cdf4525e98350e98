"""Beat gestures: onsets of the speech found inside words, the elbow's flexion axis taken from
the capture, and beats that make the corpus's hands move while speaking."""
from __future__ import annotations

import shutil

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from bodyformer.constants import AUDIO_RATE, FPS
from bodyformer.data import beats
from bodyformer.data.genea_reader import read_corpus
from bodyformer.data.gesture_clips import load_clips
from bodyformer.speech.words import Word


def _syllables(times: list[float], seconds: float) -> np.ndarray:
    """Silence with a 0.12 s tone burst starting at each time."""
    audio = np.zeros(int(seconds * AUDIO_RATE), dtype=np.float32)
    burst = int(0.12 * AUDIO_RATE)
    for t in times:
        start = int(t * AUDIO_RATE)
        audio[start:start + burst] = 0.3 * np.sin(2 * np.pi * 220 * np.arange(burst) / AUDIO_RATE)
    return audio


def test_stress_times_are_the_onsets_inside_words():
    audio = _syllables([0.5, 1.0, 1.6, 3.0], 4.0)
    words = [Word("one", 0.4, 1.8)]  # the burst at 3.0 s is outside every word
    found = beats.stress_times(audio, AUDIO_RATE, words)
    assert len(found) == 3 and np.allclose(found, [0.5, 1.0, 1.6], atol=0.05)
    assert len(beats.stress_times(audio, AUDIO_RATE, [])) == 0


def test_flexion_axis_is_the_main_turn_signed_by_its_usual_direction():
    angles = np.linspace(0.0, 0.8, 20)
    turns = Rotation.from_rotvec(angles[:, None] * np.array([0.0, 0.0, -1.0])).as_matrix()
    axis = beats.flexion_axes([turns], [np.eye(3)])
    assert np.allclose(axis, [0.0, 0.0, -1.0], atol=1e-6)


def test_beats_turn_only_the_chosen_arm_and_nothing_without_a_pulse():
    names = ["Hips", "LowerArm_L", "Hand_L", "LowerArm_R", "Hand_R"]
    rest = np.tile(np.eye(3), (10, 5, 1, 1))
    axes = {name: np.array([1.0, 0.0, 0.0]) for name in names[1:]}
    pulse = np.zeros(10)
    pulse[5] = 1.0
    style = beats.BeatStyle(arms=(False, True), degrees=20.0)
    out = beats.add_beats(rest, names, axes, pulse, style)
    angle = np.degrees(Rotation.from_matrix(out[5, 3]).magnitude())
    assert angle == pytest.approx(20.0) and np.allclose(out[5, 1], np.eye(3))  # right elbow only
    assert np.allclose(out[4], rest[4])  # no pulse, no turn


def test_clips_load_from_a_clone_of_the_dataset_repository_up_to_a_take(clips_dir, tmp_path):
    nested = tmp_path / "dataset" / "Bandai-Namco-Research-Motiondataset-1" / "data"
    nested.mkdir(parents=True)
    for clip in clips_dir.glob("*.bvh"):
        shutil.copy(clip, nested / clip.name)
    first = sorted(clips_dir.glob("*.bvh"))[0]
    shutil.copy(first, nested / first.name.replace("_001.bvh", "_011.bvh"))
    count = len(list(clips_dir.glob("*.bvh")))
    assert len(load_clips(tmp_path).clips) == count + 1
    assert len(load_clips(tmp_path, max_take=10).clips) == count


def test_the_corpus_hands_move_more_while_speaking_than_in_pauses(corpus):
    """Outside gesture clips, beats make the hands faster during words than in silence."""
    import json

    labels = json.loads((corpus / "labels.json").read_text())["gestures"]
    speaking_speed, pause_speed = [], []
    for recording in read_corpus(corpus, "train"):
        bvh = recording.read_motion()
        names = list(bvh.skeleton.names)
        hands = bvh.positions()[:, [names.index("Hand_L"), names.index("Hand_R")]]
        speed = np.linalg.norm(np.diff(hands, axis=0), axis=-1).max(axis=-1) * FPS
        t = np.arange(len(speed)) / FPS
        speaking = np.zeros(len(speed), bool)
        for word in recording.read_words():
            speaking |= (t >= word.start) & (t < word.end)
        free = np.ones(len(speed), bool)
        for g in labels:
            if g["recording"] == recording.id:
                free &= ~((t >= g["clip_start"] - 1.0) & (t < g["clip_end"] + 1.0))
        speaking_speed.append(speed[speaking & free])
        pause_speed.append(speed[~speaking & free])
    assert np.concatenate(speaking_speed).mean() > 1.5 * np.concatenate(pause_speed).mean()
