"""`bodyformer bench [--model REF --checkpoint PT | --random small]`: generation speed.

Prints real-time factors for 5, 15 and 60 s of speech at N = 1, 4, 16 (features included and
excluded), the research-code baseline ratio, batching, FLOPs against this CPU's peak and first-frame
latency; with --profile, where a decoder step's time goes. The baseline needs the same weights in
torch: the checkpoint the model was exported from, or --random, which exports random weights of a
shipped size (with --model's joints, word PCA and normalisation) to a temporary directory and
benches those.
"""
from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from bodyformer.cli.model_option import add_model_arguments, model_directory
from bodyformer.nn.config import MODEL_CONFIGS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_model_arguments(parser)
    parser.add_argument("--checkpoint", type=Path, help="the model's checkpoint, for the torch baseline")
    parser.add_argument("--random", choices=tuple(MODEL_CONFIGS),
                        help="bench random weights of this size (nn.config.MODEL_CONFIGS) instead of --model's")
    parser.add_argument("--threads", type=int, default=1, help="onnxruntime intra-op threads")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seconds", type=int, nargs="+", default=[5, 15, 60])
    parser.add_argument("--samples", type=int, nargs="+", default=[1, 4, 16])
    parser.add_argument("--no-words", action="store_true", help="features without word timings")
    parser.add_argument("--profile", action="store_true", help="profile 300 decoder steps with onnxruntime")


def run(args: argparse.Namespace) -> int:
    from bodyformer.runtime.bench import profile_summary, run_bench
    from bodyformer.runtime.model import GestureModel
    from bodyformer.runtime.store import text_encoder_dir

    with tempfile.TemporaryDirectory() as scratch:
        torch_model = None
        directory = model_directory(args)
        if args.random:
            source, directory = directory, Path(scratch) / "store" / f"random-{args.random}" / "1"
            torch_model = _export_random(args.random, source, directory)
        elif args.checkpoint:
            from bodyformer.train.checkpoint import load_model

            torch_model = load_model(args.checkpoint)[0]
        model = GestureModel(directory, args.threads)
        model.load()
        text_encoder = text_encoder_dir(directory, model.manifest)
        with_words = not args.no_words and text_encoder.is_dir()
        if not with_words and not args.no_words:
            print(f"(no text encoder at {text_encoder}: features without words)")
        baseline = _baseline(torch_model, model, args.threads) if torch_model is not None else None
        print(run_bench(model, args.repeats, args.seconds, args.samples, baseline, with_words))
        if args.profile:
            _profile(model, directory, args.threads, scratch, profile_summary)
    return 0


def _export_random(size: str, source: Path, directory: Path):
    """Random weights of MODEL_CONFIGS[size] on `source`'s joints, word PCA and normalisation, exported
    to `directory`; returns the torch model, for the baseline."""
    import numpy as np
    import torch

    from bodyformer.export.version_dir import ModelFacts, write_version_dir
    from bodyformer.motion.bvh import read_bvh
    from bodyformer.nn.model import BodyFormer
    from bodyformer.runtime.manifest import ModelManifest

    manifest = ModelManifest.load(source)
    torch.manual_seed(0)
    torch_model = BodyFormer(MODEL_CONFIGS[size].with_(pose_dim=6 * manifest.num_joints)).eval()
    with np.load(source / "normalisation.npz", allow_pickle=False) as normalisation:
        facts = ModelFacts(name=directory.parent.name, normalisation=dict(normalisation),
                           word_pca=source / "word_pca.npz", skeleton=read_bvh(source / "skeleton.bvh"),
                           joint_names=manifest.joint_names, training_data="none: random weights for bench",
                           licence="benchmark model, not for use")
    write_version_dir(torch_model, facts, directory, text_encoders=source.parent.parent)
    return torch_model


def _baseline(torch_model, model, threads: int):
    """Research-style decoding of the same weights: torch eager, the decoder over the whole prefix
    at every step (BodyFormer.sample_without_cache)."""
    import numpy as np
    import torch

    torch.set_num_threads(threads)

    def decode(features, num_samples: int) -> None:
        speech = torch.from_numpy(model.normalised_speech(features))
        torch_model.sample_without_cache(speech, torch.from_numpy(features.mode.astype(np.int64)),
                                         torch.from_numpy(features.mode_time.astype(np.float32)), num_samples)

    return decode


def _profile(model, directory: Path, threads: int, scratch: str, summarise) -> None:
    from bodyformer.runtime.bench import synthetic_speech
    from bodyformer.runtime.model import GestureModel

    profiled = GestureModel(directory, threads)
    profiled.load(profile_prefix=str(Path(scratch) / "decoder"))
    audio, _ = synthetic_speech(profiled.manifest.window_frames / profiled.manifest.fps, profiled.manifest.audio_rate)
    profiled.generate(profiled.features(audio, None), 1)
    print("\n".join(summarise(profiled.end_profiling())))
