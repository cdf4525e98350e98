"""`bodyformer features AUDIO [--words FILE] -o OUT.npz`: the model's speech inputs for one file.

Word timings are read as `generate` and the service read them: any format, repaired to fit the
audio, each repair a line on stderr.

Writes `features` [T, 59] float32, `mode` [T] int8, `mode_time` [T] float32, `fps` and
`has_words` as a pickle-free .npz. Word vectors need the text encoder and a word PCA: the default
model's (or `--model`'s), or given one by one (`--pca`, `--text-encoder`). Without words no model
is needed, unless --model names one: then its audio rate, frame rate and pause are used.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from bodyformer.cli.errors import CommandError
from bodyformer.cli.model_option import add_store_argument, model_directory
from bodyformer.cli.word_options import add_word_arguments, print_repairs
from bodyformer.runtime.store import DEFAULT_TEXT_ENCODER


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("audio", type=Path, help="WAV, FLAC, OGG or MP3 file")
    add_word_arguments(parser)
    parser.add_argument("-o", "--out", type=Path, required=True, help="output .npz")
    parser.add_argument("--model", "--model-dir", dest="model", default=None,
                        help="the model whose PCA, text encoder, audio rate and pause to use: a name in the "
                             "store, NAME@VERSION, 'default' or a version directory (default: the default "
                             "model, when --words needs a PCA)")
    add_store_argument(parser)
    parser.add_argument("--pca", type=Path, help="word PCA .npz (WordPCA.save), instead of a model's")
    parser.add_argument("--text-encoder", type=Path, default=None,
                        help=f"text encoder directory, with --pca (default: the store's {DEFAULT_TEXT_ENCODER})")
    parser.add_argument("--max-seconds", type=float, default=None, help="refuse longer audio")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from bodyformer.constants import AUDIO_RATE, DEFAULT_FRONT_END, FPS
    from bodyformer.runtime.manifest import ModelManifest
    from bodyformer.runtime.store import store_path, text_encoder_dir
    from bodyformer.speech.align import TranscriptAligner, words_for_audio
    from bodyformer.speech.audio import decode_audio
    from bodyformer.speech.features import SpeechFeaturizer
    from bodyformer.speech.modes import DEFAULT_PAUSE
    from bodyformer.speech.pca import WordPCA
    from bodyformer.speech.text_encoder import TextEncoder
    from bodyformer.speech.word_formats import read_word_timings

    if args.model and args.pca:
        raise CommandError("give --model or --pca, not both")
    timings = read_word_timings(args.words.read_bytes(), args.words.name, args.words_format) if args.words else None
    rate, fps, pause, front_end = AUDIO_RATE, FPS, DEFAULT_PAUSE, DEFAULT_FRONT_END
    pca_path, encoder_dir = args.pca, args.text_encoder or store_path(args.store) / DEFAULT_TEXT_ENCODER
    if args.model or (timings and timings.words and args.pca is None):
        directory = _model_for(args)
        manifest = ModelManifest.load(directory)
        rate, fps, pause, front_end = manifest.audio_rate, manifest.fps, manifest.pause_seconds, manifest.speech_front_end
        pca_path = directory / "word_pca.npz"
        encoder_dir = text_encoder_dir(directory, manifest)
    audio = decode_audio(args.audio.read_bytes(), rate, args.max_seconds)
    fitted = words_for_audio(audio, rate, timings, None, TranscriptAligner())
    print_repairs(fitted.warnings if fitted else [])
    words = fitted.words if fitted else None
    text_encoder = pca = None
    if words:
        pca = WordPCA.load(pca_path)
        text_encoder = TextEncoder.load(encoder_dir)
    result = SpeechFeaturizer(text_encoder, pca, rate, fps, pause, front_end).compute(audio, words)
    with open(args.out, "wb") as file:  # a file object: np.savez would append ".npz" to other names
        np.savez(file, features=result.features, mode=result.mode, mode_time=result.mode_time,
                 fps=np.int32(result.fps), has_words=np.bool_(result.has_words))
    frames = len(result.features)
    source = f"{len(result.words)} words" if result.has_words else "no words: modes from voice activity"
    print(f"{args.out}: {frames} frames ({frames / fps:.2f} s at {fps} fps), {source}")
    return 0


def _model_for(args: argparse.Namespace) -> Path:
    """--model's version directory, or the default model's, which word timings need for its PCA."""
    from bodyformer.runtime.store import ModelNotInStore

    try:
        return model_directory(args)
    except ModelNotInStore as error:
        if args.model:
            raise
        raise CommandError(f"word timings need a word PCA, the default model's unless given: {error}; "
                           "or pass --model NAME|DIR, or --pca FILE (without --words no PCA is needed)") from None
