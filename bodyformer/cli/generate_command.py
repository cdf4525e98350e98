"""`bodyformer generate AUDIO [--words FILE | --transcript TEXT] [--model REF] [-n N] -o OUT`: one file per sample
(OUT_0.bvh, OUT_1.bvh, ...; OUT_0.vrma ... with --format vrma), or with --format glb one OUT.glb
holding an animation per sample, on the default model unless --model names another."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bodyformer.cli.model_option import add_model_arguments, model_directory
from bodyformer.speech.word_formats import WORD_FORMATS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("audio", type=Path, help="WAV, FLAC, OGG or MP3 file")
    spoken = parser.add_mutually_exclusive_group()
    spoken.add_argument("--words", type=Path, help="word timings in any format the service reads (README)")
    spoken.add_argument("--transcript", help="the plain text spoken, which is aligned to the audio")
    parser.add_argument("--words-format", choices=WORD_FORMATS, help="the format of --words; default: detected")
    add_model_arguments(parser)
    parser.add_argument("-n", "--num-samples", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0, help="sample i uses seed + i")
    parser.add_argument("--temperature", type=float, default=1.0, help="scales the prior's standard deviation")
    parser.add_argument("--format", choices=("bvh", "json", "glb", "vrma"), default="bvh",
                        help="glb: glTF 2.0 binary; vrma: VRM Animation 1.0 (humanoid bones)")
    parser.add_argument("--threads", type=int, default=1, help="onnxruntime intra-op threads")
    parser.add_argument("-o", "--out", type=Path, required=True, help="output stem: OUT_0.bvh ...")


def run(args: argparse.Namespace) -> int:
    import json

    from bodyformer.runtime.model import GestureModel
    from bodyformer.runtime.output import to_json_frames
    from bodyformer.speech.audio import decode_audio
    from bodyformer.speech.align import TranscriptAligner, words_for_audio
    from bodyformer.speech.word_formats import read_word_timings

    model = GestureModel(model_directory(args), args.threads)
    model.load()
    m = model.manifest
    audio = decode_audio(args.audio.read_bytes(), m.audio_rate, None)
    timings = read_word_timings(args.words.read_bytes(), args.words.name, args.words_format) if args.words else None
    fitted = words_for_audio(audio, m.audio_rate, timings, args.transcript, TranscriptAligner())
    for warning in fitted.warnings if fitted else []:
        print(f"word timings: {warning}", file=sys.stderr)
    words = fitted.words if fitted else None
    features = model.features(audio, words)
    generation = model.generate(features, args.num_samples, args.seed, args.temperature)
    stem = args.out.with_suffix("") if args.out.suffix in (".bvh", ".json", ".glb", ".vrma") else args.out
    stem.parent.mkdir(parents=True, exist_ok=True)
    extras = {"model": m.name, "version": m.version, "fps": m.fps, "has_words": bool(features.has_words),
              "words": features.word_dicts(), "modes": features.mode_names()}
    if args.format == "glb":
        path = stem.parent / f"{stem.name}.glb"
        path.write_bytes(model.glb(generation.rotations, list(generation.seeds), extras))
        print(path)
        return 0
    for i, rotations in enumerate(generation.rotations):
        path = stem.parent / f"{stem.name}_{i}.{args.format}"
        if args.format == "bvh":
            path.write_text(model.bvh(rotations))
        elif args.format == "vrma":
            path.write_bytes(model.vrma(rotations, generation.seeds[i], extras))
        else:
            # Not model.quaternions(): it gives float32 (the service's answers), and rounding those to
            # 6 decimals differs in the last digit from rounding the float64 quaternions this file
            # has always held (about 1 value in 120), so the JSON would change.
            path.write_text(json.dumps({"model": m.name, "version": m.version, "fps": m.fps, "seed": generation.seeds[i],
                                        "joints": list(m.joint_names), "parents": list(m.parents),
                                        "humanoid_bones": list(m.humanoid_bones), "frames": to_json_frames(rotations)}))
        print(path)
    return 0
