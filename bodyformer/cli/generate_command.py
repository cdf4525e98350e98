"""`bodyformer generate AUDIO [--words FILE | --transcript TEXT] [--model REF] [-n N] [--format F] -o OUT`:
the service's request core (service.request_core) on the default model, or the one --model names,
in this process: the same word repairs (one line each on stderr), the same answer, the same bytes
as REST for the same request and seed (the seed defaults to 0; the service picks one at random).

OUT with the format's own suffix is the answer's file: `.json` REST's JSON answer (every sample in
one document), `.glb` one glTF binary with an animation per sample, `.bvh` or `.vrma` one sample.
Any other OUT is a folder (made if missing), which gets the answer's files under the names the
service gives them: `demo-v11-seed0.bvh`, `demo-v11-seed1.bvh`, ... (the names in its zip of
several), `demo-v11-2-samples.glb`, `demo-v11-seed0.json`.

Directing (issue 41): `--continue-from PREVIOUS.json` (a JSON answer this command wrote, sample
`--continue-sample`) starts from where that sample ended, keeping its style; `--style NAME`
(`--style-strength`) or `--style-reference CLIP.bvh`, `--end-pose start`.

Your own character (issue 40): `--avatar FILE` (GLB, VRM or BVH) or `--avatar-name NAME` (the store's
avatars/NAME.glb), with `--bone-map JSON`: the answer is on the avatar's skeleton, and `--format glb`
is the avatar's own file with one animation a sample added.
"""
from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from bodyformer.cli.errors import CommandError
from bodyformer.cli.model_option import add_model_arguments, model_directory
from bodyformer.cli.word_options import add_word_arguments, print_repairs

FORMATS = ("bvh", "json", "glb", "vrma")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("audio", type=Path, help="WAV, FLAC, OGG or MP3 file")
    spoken = parser.add_mutually_exclusive_group()
    add_word_arguments(parser, spoken)
    spoken.add_argument("--transcript", help="the plain text spoken, which is aligned to the audio")
    add_model_arguments(parser)
    parser.add_argument("-n", "--num-samples", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0, help="sample i uses seed + i")
    parser.add_argument("--temperature", type=float, default=1.0, help="scales the prior's standard deviation")
    parser.add_argument("--format", choices=FORMATS, default="bvh",
                        help="json: REST's JSON answer; glb: glTF 2.0 binary; vrma: VRM Animation 1.0 (humanoid bones)")
    parser.add_argument("--threads", type=int, default=1, help="onnxruntime intra-op threads")
    parser.add_argument("--continue-from", type=Path, metavar="PREVIOUS.json",
                        help="a JSON answer (--format json) to go on from: its sample's last frames and style")
    parser.add_argument("--continue-sample", type=int, default=0, help="which sample of --continue-from (default 0)")
    parser.add_argument("--style", help="draw from this style's part of the prior (the model's `styles`)")
    parser.add_argument("--style-strength", type=float, default=1.0,
                        help="0 to 1: how far each draw moves from the whole prior towards --style")
    parser.add_argument("--style-reference", type=Path, metavar="CLIP.bvh",
                        help="a motion clip whose style the samples take (a BVH holding the model's joints)")
    parser.add_argument("--end-pose", choices=("start",), help="start: end at the model's start pose")
    character = parser.add_mutually_exclusive_group()
    character.add_argument("--avatar", type=Path, metavar="FILE",
                           help="your avatar (GLB, VRM or BVH): the answer is on its skeleton")
    character.add_argument("--avatar-name", help="an avatar baked into the store (model_store/avatars/NAME.glb)")
    parser.add_argument("--bone-map", metavar="JSON",
                        help='VRM humanoid bone names to the avatar\'s node names, e.g. \'{"leftHand": "hand_l"}\'')
    parser.add_argument("-o", "--out", type=Path, required=True,
                        help="the answer's file (OUT.json, OUT.glb, OUT.bvh or OUT.vrma for one sample), or a "
                             "folder for the answer's files under the service's names")


def run(args: argparse.Namespace) -> int:
    from bodyformer.runtime.avatar import AvatarLimits
    from bodyformer.runtime.model import GestureModel
    from service.avatars import Avatars, avatar_fields
    from service.errors import ServiceError
    from service.messages import GenerateRequest, parse_words_field
    from service.request_core import RequestCore

    one_file = _one_file(args.out, args.format, args.num_samples)
    directory = model_directory(args)
    model = GestureModel(directory, args.threads)
    model.load()
    try:
        words = parse_words_field(args.words.read_bytes(), args.words.name, args.words_format) if args.words else None
        request = GenerateRequest(model=args.model, audio=args.audio.read_bytes(), words=words,
                                  num_samples=args.num_samples, seed=args.seed, temperature=args.temperature,
                                  transcript=args.transcript, continue_from=_continuation(args),
                                  style=args.style, style_strength=args.style_strength, end_pose=args.end_pose,
                                  style_reference=args.style_reference.read_bytes() if args.style_reference else None,
                                  **avatar_fields(args.avatar.read_bytes() if args.avatar else None, args.avatar_name,
                                                  args.bone_map))
        name = Path(os.path.abspath(directory)).parent.name  # the store's name for it, the registry's: its folder
        avatars = Avatars(Path(directory).parent.parent, AvatarLimits(), cache_size=1)  # the model's store
        motion = RequestCore(max_audio_seconds=None, avatars=avatars).generate(model, name, request)
        print_repairs(motion.header.warnings)
        if args.format == "json":
            files = [(motion.name("json"), motion.json())]
        else:
            files = motion.files(args.format)
    except ServiceError as error:  # the service's message for the same mistake
        raise CommandError(error.detail) from None
    if one_file:
        files = [(args.out.name, files[0][1])]
    folder = args.out.parent if one_file else args.out
    folder.mkdir(parents=True, exist_ok=True)
    for name, content in files:
        (folder / name).write_bytes(content)
        print(folder / name)
    return 0


def _continuation(args: argparse.Namespace) -> str | None:
    """--continue-from's sample's continuation token; CommandError naming what is wrong with the file."""
    if args.continue_from is None:
        return None
    try:
        samples = json.loads(args.continue_from.read_text())["samples"]
        return samples[args.continue_sample]["continuation"]
    except OSError as error:
        raise CommandError(f"--continue-from {args.continue_from}: {error.strerror}") from None
    except (ValueError, KeyError, TypeError):
        raise CommandError(f"--continue-from {args.continue_from}: not a JSON answer of this command (--format json) "
                           "with samples and their continuations") from None
    except IndexError:
        raise CommandError(f"--continue-sample {args.continue_sample}: {args.continue_from} has "
                           f"{len(samples)} samples") from None


def _one_file(out: Path, answer_format: str, num_samples: int) -> bool:
    """Whether OUT names the answer's one file (else it is a folder); CommandError where it cannot be."""
    suffix = out.suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        return False
    if suffix != answer_format:
        raise CommandError(f"-o {out} names a .{suffix} file, but --format is {answer_format}")
    if answer_format in ("bvh", "vrma") and num_samples > 1:
        raise CommandError(f"{num_samples} samples are {num_samples} {answer_format.upper()} files: give -o a folder")
    return True
