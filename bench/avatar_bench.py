"""What retargeting onto an avatar adds to a generation: 15 s of speech, N=1, the avatar already parsed and
mapped (as the service's cache holds it), against the generation itself measured in the same run.

    .venv/bin/python bench/avatar_bench.py [--model model_store/demo/11] [--avatar FILE ...] [--repeats 5]

Without --avatar the model's own GLB answer is the avatar. Per avatar: what retargeting adds to the
generation's median time (the avatar's node rotations and their quaternions, less the model's own
quaternions, which an answer without an avatar computes instead), what writing the GLB answer takes (the
user's file with the animation added), and each as a share of the generation.
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from bodyformer.runtime.avatar import AvatarAnimation, read_avatar
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.output import to_quaternions
from bodyformer.speech.audio import decode_audio

ROOT = Path(__file__).resolve().parents[1]
SECONDS = 15.0


def median_seconds(call, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", type=Path, default=ROOT / "model_store" / "demo" / "11")
    parser.add_argument("--avatar", type=Path, action="append", default=[])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    model = GestureModel(args.model)
    model.load()
    speech = decode_audio((ROOT / "examples" / "speech.wav").read_bytes(), model.manifest.audio_rate, None)
    audio = np.tile(speech, int(np.ceil(SECONDS * model.manifest.audio_rate / len(speech))))
    audio = audio[:int(SECONDS * model.manifest.audio_rate)]
    features = model.features(audio)
    generation = model.generate(features, 1, 0, 1.0)
    generate_s = median_seconds(lambda: model.generate(features, 1, 0, 1.0), args.repeats)
    files = model.animation_files
    avatars = {path.name: path.read_bytes() for path in args.avatar} or \
        {"the model's own GLB": files.glb(generation.rotations, [0], {})}
    print(f"{args.model}: {len(generation.rotations[0])} frames ({SECONDS:.0f} s), N=1; generation {generate_s * 1000:.0f} ms "
          f"(median of {args.repeats})")
    print(f"{'avatar':24s} {'joints':>6s} {'added ms':>12s} {'share':>7s} {'glb ms':>8s} {'share':>7s}")
    for name, data in avatars.items():
        avatar = read_avatar(data)
        animation = AvatarAnimation(files.skeleton, files.humanoid, avatar, None, model.manifest.fps)
        retarget_s = median_seconds(lambda: to_quaternions(animation.rotations(generation.rotations)), args.repeats) \
            - median_seconds(lambda: to_quaternions(generation.rotations), args.repeats)
        on_avatar = animation.rotations(generation.rotations)
        glb_s = median_seconds(lambda: animation.glb(on_avatar, ["take"], [{}]), args.repeats)
        print(f"{name:24s} {len(avatar.rig.names):6d} {retarget_s * 1000:12.1f} {retarget_s / generate_s:7.1%} "
              f"{glb_s * 1000:8.1f} {glb_s / generate_s:7.1%}")


if __name__ == "__main__":
    main()
