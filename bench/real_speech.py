"""Real human speech without word timings: do the hands move while a person talks, and less in
the pauses?

    .venv/bin/python bench/real_speech.py [--models default demo@5] [--samples 4] [--corpus corpus/demo]

The speech is the 30 s two-speaker telephone conversation that pyannote.audio (MIT) ships as its
tutorial sample, with its speaker turns (RTTM): real voices, real pauses, no word timings. It is
not redistributed here: the script fetches the pyannote.audio wheel from PyPI once (`pip
download`, into the checkout's build/pyannote-sample/) and reads the two files from it; `--audio` and `--turns`
take any other recording and its RTTM instead.

For each model, N samples of the audio alone: the mean speed of both hands (cm/s) over the
frames inside a speaker turn ("speaking") and outside every turn ("pauses"; also without the
first 2 s, where every generation moves away from its start pose whatever it hears), the ratio of
the two, and the speaking speed against the capture's: the hands of the demo corpus's test split
while its words are spoken (the motion those models learned from). The issue's target: speaking
>= 0.4x the capture, and clearly more than in pauses.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np

from bodyformer.constants import FPS
from bodyformer.data.genea_reader import read_corpus
from bodyformer.evaluate.holds import HAND_NAMES
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.skeleton import Skeleton
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.store import resolve_model
from bodyformer.speech.audio import decode_audio

# Under the checkout's ignored build/, as the other benches write: no default path leaves the repository.
CACHE = Path(__file__).resolve().parents[1] / "build" / "pyannote-sample"
SAMPLE_FILES = ("pyannote/audio/sample/sample.wav", "pyannote/audio/sample/sample.rttm")
TARGET_RATIO = 0.4
# every generation starts from the model's start pose and moves away from it in its first seconds,
# whatever the audio; the pyannote sample opens with 7 s of silence, so that move lands in "pauses"
SETTLE_SECONDS = 2.0


def fetch_sample() -> tuple[Path, Path]:
    """pyannote.audio's tutorial sample (wav, rttm), from its wheel on PyPI, cached."""
    wav, rttm = (CACHE / Path(name).name for name in SAMPLE_FILES)
    if wav.is_file() and rttm.is_file():
        return wav, rttm
    CACHE.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-m", "pip", "download", "--quiet", "--no-deps", "--only-binary=:all:",
                    "-d", str(CACHE), "pyannote.audio"], check=True)
    wheel = next(CACHE.glob("pyannote_audio-*.whl"))
    with zipfile.ZipFile(wheel) as archive:
        for name, target in zip(SAMPLE_FILES, (wav, rttm)):
            target.write_bytes(archive.read(name))
    return wav, rttm


def turn_frames(rttm: Path, num_frames: int, fps: int = FPS) -> np.ndarray:
    """[T] bool: inside any speaker's turn (RTTM: SPEAKER file channel start duration ...)."""
    speaking = np.zeros(num_frames, dtype=bool)
    for line in rttm.read_text().splitlines():
        fields = line.split()
        if len(fields) >= 5 and fields[0] == "SPEAKER":
            start, duration = float(fields[3]), float(fields[4])
            speaking[int(round(start * fps)):int(round((start + duration) * fps))] = True
    return speaking


def hand_speeds(skeleton: Skeleton, rotations: np.ndarray, root: np.ndarray, fps: int = FPS) -> np.ndarray:
    """[T-1] mean speed of both hands (cm/s) between consecutive frames of rotations [T,J,3,3]."""
    hands = [next(skeleton.names.index(n) for n in names if n in skeleton.names) for names in HAND_NAMES]
    positions = forward_kinematics(skeleton, rotations, np.broadcast_to(root, (len(rotations), 3)))[:, hands]
    return np.linalg.norm(np.diff(positions, axis=0), axis=-1).mean(-1) * fps


def capture_speeds(corpus: Path) -> tuple[float, float]:
    """The capture's hand speed (cm/s) while words are spoken and between them, over the corpus's
    test split."""
    speeds, spoken_frames = [], []
    for recording in read_corpus(corpus, "test"):
        bvh = recording.read_motion(FPS)
        speed = hand_speeds(bvh.skeleton, bvh.rotations(), bvh.root_positions()[0])
        spoken = np.zeros(len(speed), dtype=bool)
        for word in recording.read_words() or ():
            spoken[int(word.start * FPS):int(np.ceil(word.end * FPS))] = True
        speeds.append(speed)
        spoken_frames.append(spoken)
    speed, spoken = np.concatenate(speeds), np.concatenate(spoken_frames)
    return float(speed[spoken].mean()), float(speed[~spoken].mean())


def model_speeds(directory: Path, audio_path: Path, rttm: Path, samples: int, seed: int) -> dict[str, float]:
    model = GestureModel(directory)
    model.load()
    audio = decode_audio(audio_path.read_bytes(), model.manifest.audio_rate)
    features = model.features(audio, None)
    rotations = model.generate(features, samples, seed).rotations  # [N,T,J,3,3]
    speaking = turn_frames(rttm, rotations.shape[1])[1:]
    root = model.skeleton.root_positions()[0]
    speed = np.stack([hand_speeds(model.skeleton.skeleton, r, root) for r in rotations])  # [N,T-1]
    settled = np.arange(len(speaking)) >= SETTLE_SECONDS * FPS
    per_sample = [(s[speaking].mean(), s[~speaking].mean(), s[~speaking & settled].mean()) for s in speed]
    talking, pausing, pausing_settled = np.array(per_sample).T
    return {"speaking": float(talking.mean()), "speaking_min": float(talking.min()),
            "speaking_max": float(talking.max()), "pauses": float(pausing.mean()),
            "pauses_settled": float(pausing_settled.mean()), "speaking_share": float(speaking.mean())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--models", nargs="+", default=["default"], help="names, name@version or version folders")
    parser.add_argument("--samples", type=int, default=4)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--corpus", type=Path, default=Path("corpus/demo"),
                        help="the demo corpus, for the capture's speed (built as docs/guides/training.md says)")
    parser.add_argument("--audio", type=Path, help="another recording instead of pyannote's sample")
    parser.add_argument("--turns", type=Path, help="its speaker turns (RTTM)")
    args = parser.parse_args()
    if (args.audio is None) != (args.turns is None):
        parser.error("--audio and --turns go together")
    audio, rttm = (args.audio, args.turns) if args.audio else fetch_sample()
    capture, capture_silent = capture_speeds(args.corpus) if args.corpus.is_dir() else (float("nan"),) * 2
    print(f"speech: {audio.name} (speaker turns from {rttm.name}); the capture's hands ({args.corpus} test "
          f"split): {capture:.1f} cm/s while words are spoken, {capture_silent:.1f} between them")
    print(f"| model | hands while speaking (cm/s, sample range) | in pauses | pauses after the first "
          f"{SETTLE_SECONDS:g} s | speaking / pauses | speaking / capture |")
    print("| --- | --- | --- | --- | --- | --- |")
    for ref in args.models:
        s = model_speeds(resolve_model(ref), audio, rttm, args.samples, args.seed)
        print(f"| {ref} | {s['speaking']:.1f} ({s['speaking_min']:.1f}-{s['speaking_max']:.1f}) | "
              f"{s['pauses']:.1f} | {s['pauses_settled']:.1f} | {s['speaking'] / s['pauses']:.2f}x | "
              f"{s['speaking'] / capture:.2f}x |")
    print(f"target: speaking / capture >= {TARGET_RATIO}, and speaking clearly above pauses")


if __name__ == "__main__":
    main()
