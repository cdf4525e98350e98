"""The quality cost of streaming: a model (the default one) on the demo corpus's test split, offline (the whole
clip at once, as REST and GenerateStream) against live at lookaheads 0.25, 0.5 and 1.0 s (the audio
in 100 ms chunks, each word once its end has been spoken, as GenerateLive gets them):

    .venv/bin/python bench/live_quality.py [--model default] [--corpus corpus/demo] [--limit 20] [--samples 2]

Prints FGD, the semantic gesture accuracy (held-out phrasings) and the summed velocity per mode,
with the same evaluator as `bodyformer evaluate` (torch for the FGD autoencoder). The shipped
default was trained with the encoder hearing its whole window; a live frame's encoder hears
`lookahead` past it (a model trained with `right_context_cut` heard that in training too).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from bodyformer.constants import MODE_NAMES
from bodyformer.evaluate.evaluation import evaluate_system, train_classifier
from bodyformer.evaluate.fgd import DEFAULT_STEM
from bodyformer.evaluate.generators import fit_length, runtime_generator
from bodyformer.evaluate.ground_truth import EvaluationRecording, load_split
from bodyformer.evaluate.pipeline import load_or_train_fgd
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.store import resolve_model

CHUNK_SECONDS = 0.1


def live_generator(model: GestureModel, lookahead: float, words_ahead: bool = False):
    """A MotionGenerator streaming each recording through a LiveGeneration; `words_ahead`: every word
    is sent before the first audio, as a TTS engine that knows its text and timings can."""
    rate = model.manifest.audio_rate

    def generate(recording: EvaluationRecording, num_samples: int, seed: int) -> np.ndarray:
        audio, step = recording.read_audio(rate), int(CHUNK_SECONDS * rate)
        live = model.live(rate, num_samples, seed, 1.0, lookahead, chunk_frames=20)
        pending, chunks = list(recording.words), []
        if words_ahead:
            for word in pending:
                live.add_word(word)
            pending = []
        for first in range(0, len(audio), step):
            live.add_audio(audio[first:first + step])
            while pending and pending[0].end <= (first + step) / rate:
                live.add_word(pending.pop(0))
            chunks += [c.rotations for c in live.advance()]
        for word in pending:  # ends a little past the audio (aligners round)
            live.add_word(word)
        live.end()
        chunks += [c.rotations for c in live.advance()]
        live.close()
        return fit_length(np.concatenate(chunks, axis=1), recording.num_frames)

    return generate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", default="default", help="a name in the store, NAME@VERSION or a version directory")
    parser.add_argument("--corpus", type=Path, default=Path("corpus/demo"))
    parser.add_argument("--limit", type=int, default=20, help="test recordings (the split's first)")
    parser.add_argument("--samples", type=int, default=2)
    parser.add_argument("--words-ahead", action="store_true",
                        help="send every word before the audio (a TTS engine), not each once it has been spoken")
    parser.add_argument("--lookaheads", default="0.25,0.5,1.0", help="live lookaheads in seconds")
    args = parser.parse_args()
    test, train = load_split(args.corpus, "test", args.limit), load_split(args.corpus, "train")
    fgd = load_or_train_fgd(DEFAULT_STEM, train, epochs=15)
    classifier = train_classifier(train)
    directory = resolve_model(args.model)
    model = GestureModel(directory)
    model.load()
    systems = [("offline", runtime_generator(directory))] + [
        (f"live, lookahead {lookahead:g} s", live_generator(model, lookahead, args.words_ahead))
        for lookahead in map(float, args.lookaheads.split(","))]
    print(f"{directory}, {len(test)} test recordings x {args.samples} samples")
    print(f"{'system':24s} {'FGD':>7s} {'semantic':>9s} " + " ".join(f"{'vel ' + m:>8s}" for m in MODE_NAMES))
    for name, generate in systems:
        result = evaluate_system(name, generate, test, fgd, classifier, args.samples, seed=0)
        semantic = result.semantic.accuracy_held_out if result.semantic else float("nan")
        velocities = " ".join(f"{v:8.2f}" for v in result.velocity.mean)
        print(f"{name:24s} {result.fgd:7.1f} {100 * semantic:8.1f}% {velocities}", flush=True)


if __name__ == "__main__":
    main()
