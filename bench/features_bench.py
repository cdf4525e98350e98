"""Speech feature time for 15 s of speech: mel + text + modes, the text encoder loaded once.

    .venv/bin/python bench/features_bench.py [--repeats 30] [--threads 1]

The speech is the committed example (examples/speech.wav, examples/speech_words.json) repeated
to 15 s with its word timings; the PCA is a random 384 -> 32 basis, which costs the same as a fitted one. Prints the
median and 90th percentile of each stage; the target is a median under 50 ms for the whole.
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

# One request runs on one core, as in the service: BLAS worker threads only add wake-up time to
# these small matrix products (17 ms instead of 0.2 ms for the mel filter bank on a busy machine).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

# numpy reads the setting on import, hence the late imports (E402)
import numpy as np  # noqa: E402

from bodyformer.constants import AUDIO_RATE, FPS, WORD_DIM  # noqa: E402
from bodyformer.speech.audio import decode_audio  # noqa: E402
from bodyformer.speech.features import SpeechFeaturizer  # noqa: E402
from bodyformer.speech.mel import log_mel, num_frames  # noqa: E402
from bodyformer.speech.modes import speaking_modes, split_utterances  # noqa: E402
from bodyformer.speech.pca import WordPCA  # noqa: E402
from bodyformer.speech.text_encoder import TextEncoder  # noqa: E402
from bodyformer.speech.word_formats import parse_words  # noqa: E402
from bodyformer.speech.words import Word  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SECONDS = 15.0
TARGET_MS = 50.0


def speech(seconds: float) -> tuple[np.ndarray, list[Word]]:
    """The example clip repeated to `seconds`, with the words that fit."""
    clip = decode_audio((EXAMPLES / "speech.wav").read_bytes(), AUDIO_RATE)
    clip_words = parse_words((EXAMPLES / "speech_words.json").read_bytes(), "speech_words.json")
    copies = int(np.ceil(seconds * AUDIO_RATE / len(clip)))
    length = len(clip) / AUDIO_RATE
    words = [Word(w.word, w.start + k * length, w.end + k * length) for k in range(copies) for w in clip_words]
    return np.tile(clip, copies)[:int(seconds * AUDIO_RATE)], [w for w in words if w.end <= seconds]


def timed(stage, repeats: int) -> np.ndarray:
    """Milliseconds of each of `repeats` calls, after two warm-up calls."""
    stage(), stage()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        stage()
        times.append((time.perf_counter() - start) * 1000)
    return np.array(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--threads", type=int, default=1, help="onnxruntime intra-op threads")
    parser.add_argument("--encoder-dir", type=Path, default=ROOT / "model_store/text-encoders/all-minilm-l6-v2")
    args = parser.parse_args()

    start = time.perf_counter()
    encoder = TextEncoder.load(args.encoder_dir, threads=args.threads)
    load_ms = (time.perf_counter() - start) * 1000
    pca = WordPCA.fit(np.random.default_rng(0).standard_normal((256, 384)), dim=WORD_DIM)
    featurizer = SpeechFeaturizer(encoder, pca)
    audio, words = speech(SECONDS)
    total = num_frames(len(audio), AUDIO_RATE, FPS)
    utterances = [[words[i].word for i in u] for u in split_utterances(words)]

    stages = {
        "log-mel": lambda: log_mel(audio, AUDIO_RATE),
        "text (encoder + PCA)": lambda: pca.transform(np.concatenate(encoder.encode_utterances(utterances))),
        "modes": lambda: speaking_modes(words, total),
        "features, with words": lambda: featurizer.compute(audio, words),
        "features, no words (VAD)": lambda: featurizer.compute(audio),
    }
    print(f"{SECONDS:g} s of speech, {len(words)} words in {len(utterances)} utterances, {total} frames; "
          f"text encoder loaded in {load_ms:.0f} ms, {args.threads} thread(s), {args.repeats} repeats")
    medians = {}
    for name, stage in stages.items():
        times = timed(stage, args.repeats)
        medians[name] = np.median(times)
        print(f"  {name:26s} median {medians[name]:7.2f} ms   p90 {np.percentile(times, 90):7.2f} ms")
    whole = medians["features, with words"]
    print(f"features with words: median {whole:.1f} ms, target < {TARGET_MS:g} ms: "
          f"{'met' if whole < TARGET_MS else 'MISSED'}")


if __name__ == "__main__":
    main()
