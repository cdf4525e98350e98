"""`bodyformer features AUDIO [--words FILE] -o OUT.npz`: the model's speech inputs for one file.

Writes `features` [T, 59] float32, `mode` [T] int8, `mode_time` [T] float32, `fps` and
`has_words` as a pickle-free .npz. Word vectors need the text encoder and a word PCA, from a
model version directory (`--model-dir`) or given one by one (`--pca`, `--text-encoder`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

DEFAULT_TEXT_ENCODER = Path("model_store/text-encoders/all-minilm-l6-v2")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("audio", type=Path, help="WAV, FLAC, OGG or MP3 file")
    parser.add_argument("--words", type=Path, help="word timings: JSON (Whisper or Google), TextGrid or TSV")
    parser.add_argument("-o", "--out", type=Path, required=True, help="output .npz")
    parser.add_argument("--model-dir", type=Path,
                        help="model version directory (model_store/NAME/VERSION): its PCA, text encoder, "
                             "audio rate and pause")
    parser.add_argument("--pca", type=Path, help="word PCA .npz (WordPCA.save), when not using --model-dir")
    parser.add_argument("--text-encoder", type=Path, default=DEFAULT_TEXT_ENCODER,
                        help=f"text encoder directory, with --pca (default {DEFAULT_TEXT_ENCODER})")
    parser.add_argument("--max-seconds", type=float, default=None, help="refuse longer audio")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from bodyformer.constants import AUDIO_RATE, FPS
    from bodyformer.runtime.manifest import ModelFileError, ModelManifest
    from bodyformer.speech.audio import AudioError, decode_audio
    from bodyformer.speech.features import SpeechFeaturizer
    from bodyformer.speech.modes import DEFAULT_PAUSE
    from bodyformer.speech.pca import WordPCA
    from bodyformer.speech.text_encoder import TextEncoder
    from bodyformer.speech.words import WordTimingError, parse_words

    def fail(message: str) -> int:
        print(f"bodyformer features: {message}", file=sys.stderr)
        return 2

    if args.model_dir and args.pca:
        return fail("give --model-dir or --pca, not both")
    rate, fps, pause, pca_path, encoder_dir = AUDIO_RATE, FPS, DEFAULT_PAUSE, args.pca, args.text_encoder
    try:
        if args.model_dir:
            manifest = ModelManifest.load(args.model_dir)
            rate, fps, pause = manifest.audio_rate, manifest.fps, manifest.pause_seconds
            pca_path = args.model_dir / "word_pca.npz"
            encoder_dir = args.model_dir.resolve().parent.parent / manifest.text_encoder
        audio = decode_audio(args.audio.read_bytes(), rate, args.max_seconds)
        words = parse_words(args.words.read_bytes(), args.words.name) if args.words else None
        text_encoder = pca = None
        if words:
            if pca_path is None:
                return fail("word timings need a word PCA: pass --model-dir (a model version directory "
                            "with word_pca.npz) or --pca FILE; without --words no PCA is needed")
            pca = WordPCA.load(pca_path)
            text_encoder = TextEncoder.load(encoder_dir)
        result = SpeechFeaturizer(text_encoder, pca, rate, fps, pause).compute(audio, words)
    except (OSError, AudioError, WordTimingError, ModelFileError) as error:
        return fail(str(error))
    with open(args.out, "wb") as file:  # a file object: np.savez would append ".npz" to other names
        np.savez(file, features=result.features, mode=result.mode, mode_time=result.mode_time,
                 fps=np.int32(result.fps), has_words=np.bool_(result.has_words))
    frames = len(result.features)
    source = f"{len(result.words)} words" if result.has_words else "no words: modes from voice activity"
    print(f"{args.out}: {frames} frames ({frames / fps:.2f} s at {fps} fps), {source}")
    return 0
