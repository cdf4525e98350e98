"""Synthetic joint-position sequences for the metric tests (no corpus needed)."""
from __future__ import annotations

import numpy as np
import pytest


def swinging_motion(rng: np.random.Generator, frames: int, joints: int = 6) -> np.ndarray:
    """[T, J, 3] positions: each joint circles its rest point with a random speed and phase.

    The rest pose is the same for every call (one body), so sequences share a distribution.
    """
    rest = np.random.default_rng(123).normal(scale=20.0, size=(joints, 3))
    t = np.arange(frames)[:, None] / 20.0
    speed = rng.uniform(0.5, 2.0, size=(1, joints))
    phase = rng.uniform(0, 2 * np.pi, size=(1, joints))
    amplitude = rng.uniform(2.0, 8.0, size=(1, joints))
    circle = np.stack([np.cos(speed * t + phase), np.sin(speed * t + phase), np.zeros_like(t + phase)], -1)
    return rest + amplitude[..., None] * circle


@pytest.fixture(scope="session", autouse=True)
def one_torch_thread():
    """Small models train far faster on one thread when the cores are shared."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(0)


@pytest.fixture(scope="session")
def swing():
    """`swinging_motion` as a fixture, since test modules here are not a package."""
    return swinging_motion


# A tiny corpus in the demo layout: a 6-joint body that raises its right hand or sweeps its
# left one on the trigger phrases, over a slow idle sway. Written by the code under test's
# own readers' counterparts (write_bvh, soundfile, a TSV), so the whole pipeline runs on it.
_JOINTS = ("Hips", "Spine", "Shoulder_R", "Hand_R", "Shoulder_L", "Hand_L")
_PARENTS = (-1, 0, 1, 2, 1, 4)
_OFFSETS = ((0, 95, 0), (0, 40, 0), (-15, 0, 0), (-50, 0, 0), (15, 0, 0), (50, 0, 0))
_GESTURES = {"raise": (2, 1.2), "sweep": (4, -1.0)}  # class -> (shoulder joint, Z angle in rad)
_PHRASES = {"raise": ("excuse me", "pick me"), "sweep": ("this way", "over there")}  # second held out


def _write_recording(directory, rid, rng, placements):
    import soundfile

    from bodyformer.motion.bvh import BVH, write_bvh
    from bodyformer.motion.rotations import euler_to_matrix
    from bodyformer.motion.skeleton import Skeleton

    frames = 240
    skeleton = Skeleton(_JOINTS, _PARENTS, _OFFSETS, [("Xposition", "Yposition", "Zposition", "Zrotation",
                                                        "Xrotation", "Yrotation")] + [("Zrotation", "Xrotation",
                                                                                       "Yrotation")] * 5)
    t = np.arange(frames) / 20.0
    angles = np.zeros((frames, len(_JOINTS), 3))  # ZXY
    angles[:, 1, 0] = 0.03 * np.sin(2 * np.pi * 0.3 * t + rng.uniform(0, 6))  # idle sway
    angles[:, 2, 0] = -1.3  # arms hang
    angles[:, 4, 0] = 1.3
    words, labels = [], []
    for gesture, phrase, held_out, start in placements:
        joint, lift = _GESTURES[gesture]
        stroke = (start + 0.1, start + 1.1)
        span = (t >= stroke[0]) & (t < stroke[1])
        angles[span, joint, 0] += lift * np.sin(np.pi * (t[span] - stroke[0]) / 1.0)
        for i, word in enumerate(phrase.split()):
            words.append((word, start + 0.3 * i, start + 0.3 * i + 0.25))
        labels.append({"recording": rid, "class": gesture, "phrase": phrase, "held_out": held_out,
                       "phrase_start": start, "phrase_end": start + 0.3 * len(phrase.split()),
                       "stroke_start": stroke[0], "stroke_end": stroke[1]})
    rotations = euler_to_matrix(angles, "ZXY")
    bvh = BVH.from_rotations(skeleton, rotations, np.tile([0.0, 95.0, 0.0], (frames, 1)), 20)
    write_bvh(bvh, directory / f"{rid}.bvh")
    soundfile.write(directory / f"{rid}.wav", rng.normal(scale=0.01, size=frames * 800).astype(np.float32), 16000)
    (directory / f"{rid}.tsv").write_text("".join(f"{s:.2f}\t{e:.2f}\t{w}\n" for w, s, e in words))
    return labels


@pytest.fixture(scope="session")
def tiny_corpus(tmp_path_factory):
    root = tmp_path_factory.mktemp("corpus")
    rng = np.random.default_rng(5)
    labels = []
    for split, count, held in (("train", 6, False), ("test", 3, True)):
        (root / split).mkdir()
        for i in range(count):
            placements = []
            for k, start in enumerate((2.0, 6.0, 9.5)):
                gesture = ("raise", "sweep")[(i + k) % 2]
                held_out = held and k == 2
                placements.append((gesture, _PHRASES[gesture][int(held_out)], held_out, start))
            labels += _write_recording(root / split, f"{split}_{i:03d}", rng, placements)
    (root / "labels.json").write_text(__import__("json").dumps({"gestures": labels}))
    return root


@pytest.fixture(scope="session")
def talking_with_hands_corpus(tiny_corpus, tmp_path_factory):
    """tiny_corpus's train and test recordings in the GENEA 2022 Talking With Hands layout:
    `trn/` and `tst/` with `main-agent/{wav,bvh,tsv}/`, audio at 44.1 kHz and motion at 30 fps as
    that corpus has them, and no labels.json (a corpus without gesture labels)."""
    import shutil

    import soundfile

    from bodyformer.motion.bvh import read_bvh, write_bvh
    from bodyformer.motion.resample import resample_bvh
    from bodyformer.speech.audio import resample

    root = tmp_path_factory.mktemp("talking-with-hands")
    for split, folder in (("train", "trn"), ("test", "tst")):
        agent = root / folder / "main-agent"
        for kind in ("wav", "bvh", "tsv"):
            (agent / kind).mkdir(parents=True)
        for bvh_path in sorted((tiny_corpus / split).glob("*.bvh")):
            write_bvh(resample_bvh(read_bvh(bvh_path), 30), agent / "bvh" / bvh_path.name)
            audio, rate = soundfile.read(bvh_path.with_suffix(".wav"), dtype="float32")
            soundfile.write(agent / "wav" / f"{bvh_path.stem}.wav", resample(audio, rate, 44100), 44100)
            shutil.copy(bvh_path.with_suffix(".tsv"), agent / "tsv" / f"{bvh_path.stem}.tsv")
    return root
