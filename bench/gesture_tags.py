"""Gesture tags: does a tagged word get its class's gesture, and does `none` take a trigger phrase's away?

    .venv/bin/python bench/gesture_tags.py [--model demo@11] [--corpus corpus/demo] [--sentences 4]
        [--samples 4] [--seed 0] [--out build/gesture-tags.json]

A model version without gesture_tags.npz is measured on a scratch copy (in a temporary directory)
with the directions computed from `--corpus` in the version's own word PCA
(data.gesture_directions), as `bodyformer export --corpus` writes them.

Speech is espeak-ng's (data.espeak), with its exact word times; each sentence goes through the model
as a request would (runtime.model: features, N samples with seeds seed .. seed + N - 1). The
detector is the evaluation's (evaluate.semantic, trained on `--corpus`'s train split as `bodyformer
evaluate` trains it), on forward kinematics of the samples on a test recording's body.

- tags: for each class, `--sentences` neutral sentences (data.lexicon.neutral_sentence, two joined so
  the clip runs a few seconds), one word tagged with the class (the word starting nearest 1.5 s);
  recognised: the detector's class is the tag's, its stroke starting within WINDOW_S of the tagged
  word's start (family: bye, byebye and wave counting as one). Untagged: the same sentences and seeds without the tag (how often the class shows up
  there anyway).
- ground truth: the same detection around the start of every trained phrasing of the class in the
  corpus's test split, on the capture itself: the reference the issue holds tags to (at least this,
  less 10 points); within WINDOW_S as for tags, and in `bodyformer evaluate`'s window.
- none: for each class, `--sentences` sentences holding a trained phrasing of it, every word of the
  phrase tagged `none`; no gesture: the detector finds none where `bodyformer evaluate` searches
  (SEARCH_BEFORE_S before the phrase to SEARCH_AFTER_S after its start). Untagged: the same without
  the tags (the cue's own effect: how often the class is recognised, how often nothing is).
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from bodyformer.constants import FPS
from bodyformer.data.espeak import Espeak, Voice
from bodyformer.data.gesture_directions import gesture_directions
from bodyformer.data.lexicon import GESTURE_CLASSES, gesture_sentence, neutral_sentence, phrases_for
from bodyformer.evaluate.evaluation import SEARCH_AFTER_S, SEARCH_BEFORE_S, train_classifier
from bodyformer.evaluate.ground_truth import EvaluationRecording, load_split
from bodyformer.evaluate.semantic import NONE, GestureClassifier
from bodyformer.export.version_dir import add_gesture_tags, share_text_encoder
from bodyformer.runtime.manifest import ModelManifest
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.store import resolve_model, text_encoder_dir
from bodyformer.speech.gesture_tags import NONE as TAG_NONE
from bodyformer.speech.pca import WordPCA
from bodyformer.speech.text_encoder import TextEncoder
from bodyformer.speech.words import Word

WINDOW_S = 0.5  # a tagged class counts where its stroke starts within this of the tagged word's start
TAG_AT_S = 1.5  # the tagged word: the one starting nearest this (room before it for the search window)
VOICE = Voice("en-us", rate=170)
FAMILY = {"bye", "byebye", "wave"}  # the issue lets these count as one family


def tagged_version(model_dir: Path, corpus: Path, scratch: Path) -> Path:
    """`model_dir` itself where it has gesture tags, else a copy under `scratch` with the corpus's."""
    manifest = ModelManifest.load(model_dir)
    if manifest.gesture_tags:
        return model_dir
    copy = scratch / manifest.name / str(manifest.version)
    shutil.copytree(model_dir, copy)
    share_text_encoder(scratch, manifest.text_encoder, model_dir.parent.parent)
    tags = gesture_directions(corpus, TextEncoder.load(text_encoder_dir(model_dir, manifest)),
                              WordPCA.load(model_dir / "word_pca.npz"), manifest.pause_seconds)
    add_gesture_tags(copy, tags)
    print(f"{model_dir} has no gesture tags: measuring a copy with {corpus}'s ({', '.join(tags.classes)})")
    return copy


def speak(espeak: Espeak, text: str, rate: int, seed: int) -> tuple[np.ndarray, list[Word], list[int]]:
    """(audio, words, each word's character offset in `text`)."""
    utterance = espeak.synthesize(text, VOICE, rate, seed)
    return (utterance.audio, [Word(w.word, w.start, w.end) for w in utterance.words],
            [w.char_start for w in utterance.words])


def with_gestures(words: list[Word], tagged: dict[int, str]) -> list[Word]:
    return [Word(w.word, w.start, w.end, tagged.get(i)) for i, w in enumerate(words)]


class Bench:
    def __init__(self, model: GestureModel, body: EvaluationRecording, classifier: GestureClassifier,
                 samples: int, seed: int) -> None:
        self.model, self.body, self.classifier = model, body, classifier
        self.samples, self.seed = samples, seed

    def detections(self, audio: np.ndarray, words: list[Word], start_s: float, before_s: float,
                   after_s: float) -> list[str]:
        """The detector's class in each sample, over strokes starting from `before_s` before `start_s`
        to `after_s` after it."""
        features = self.model.features(audio, words)
        rotations = self.model.generate(features, self.samples, self.seed).rotations
        lo, hi = int((start_s - before_s) * FPS), int((start_s + after_s) * FPS) + 1
        return [self.classifier.detect(positions, lo, hi).label for positions in self.body.positions(rotations)]


def ground_truth_rates(classifier: GestureClassifier, test: list[EvaluationRecording], before_s: float,
                       after_s: float) -> dict[str, float]:
    """Per class, how often the detector recognises it on the capture in strokes starting from `before_s`
    before a trained phrasing's start to `after_s` after it."""
    hits: dict[str, list[bool]] = {c: [] for c in GESTURE_CLASSES}
    for recording in test:
        positions = recording.ground_truth_positions
        for label in recording.gestures or ():
            if label.held_out or label.gesture not in hits:
                continue
            start = label.phrase_span[0]
            lo, hi = int((start - before_s) * FPS), int((start + after_s) * FPS) + 1
            hits[label.gesture].append(classifier.detect(positions, lo, hi).label == label.gesture)
    return {c: float(np.mean(v)) if v else float("nan") for c, v in hits.items()}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", default="demo@11", help="a model reference or version directory")
    parser.add_argument("--corpus", type=Path, default=Path("corpus/demo"),
                        help="its train split trains the detector (and gives a version without tags its "
                             "directions); its test split the ground truth")
    parser.add_argument("--sentences", type=int, default=4, help="sentences per class")
    parser.add_argument("--samples", type=int, default=4, help="samples per sentence")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="write the figures as JSON here")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="gesture-tags-") as scratch:
        model_dir = tagged_version(resolve_model(args.model), args.corpus, Path(scratch))
        model = GestureModel(model_dir)
        model.load()
        rate = model.manifest.audio_rate
        print("training the detector on", args.corpus, "train ...", file=sys.stderr)
        classifier = train_classifier(load_split(args.corpus, "train"))
        test = load_split(args.corpus, "test")
        bench = Bench(model, test[0], classifier, args.samples, args.seed)
        truth = ground_truth_rates(classifier, test, WINDOW_S, WINDOW_S)
        truth_evaluate = ground_truth_rates(classifier, test, SEARCH_BEFORE_S, SEARCH_AFTER_S)
        espeak = Espeak()
        rng = np.random.default_rng(args.seed)
        rows = {}
        for gesture in GESTURE_CLASSES:
            tagged, family, untagged, none_tagged, none_plain, cue_plain = [], [], [], [], [], []
            kin = FAMILY if gesture in FAMILY else {gesture}
            for k in range(args.sentences):
                text = f"{neutral_sentence(rng).text} {neutral_sentence(rng).text}"
                audio, words, _ = speak(espeak, text, rate, k)
                target = int(np.argmin([abs(w.start - TAG_AT_S) for w in words]))
                at = words[target].start
                found = bench.detections(audio, with_gestures(words, {target: gesture}), at, WINDOW_S, WINDOW_S)
                tagged += [label == gesture for label in found]
                family += [label in kin for label in found]
                found = bench.detections(audio, words, at, WINDOW_S, WINDOW_S)
                untagged += [label == gesture for label in found]

                phrases = phrases_for(gesture, held_out=False)
                sentence = gesture_sentence(rng, gesture, phrases[int(rng.integers(len(phrases)))])
                audio, words, chars = speak(espeak, sentence.text, rate, k)
                first, stop = sentence.phrase_chars
                inside = [i for i, c in enumerate(chars) if first <= c < stop]
                at = words[inside[0]].start
                found = bench.detections(audio, with_gestures(words, {i: TAG_NONE for i in inside}), at,
                                         SEARCH_BEFORE_S, SEARCH_AFTER_S)
                none_tagged += [label == NONE for label in found]
                found = bench.detections(audio, words, at, SEARCH_BEFORE_S, SEARCH_AFTER_S)
                none_plain += [label == NONE for label in found]
                cue_plain += [label == gesture for label in found]
            rows[gesture] = {"tagged": float(np.mean(tagged)), "tagged_family": float(np.mean(family)),
                             "untagged": float(np.mean(untagged)),
                             "ground_truth": truth[gesture], "ground_truth_evaluate": truth_evaluate[gesture],
                             "none_tagged_no_gesture": float(np.mean(none_tagged)),
                             "phrase_untagged_no_gesture": float(np.mean(none_plain)),
                             "phrase_untagged_recognised": float(np.mean(cue_plain)), "count": len(tagged)}
            print(f"{gesture}: {rows[gesture]}", file=sys.stderr)

    print(f"\n{model_dir.parent.name} v{model.manifest.version}: {args.sentences} sentences x {args.samples} samples "
          f"per class, seed {args.seed}; recognised within {WINDOW_S} s of the tagged word\n")
    print("| class | tagged: recognised | tagged: family | untagged: recognised | ground truth, trained phrasings | "
          "ground truth, evaluate's window | phrase tagged none: no gesture | phrase untagged: no gesture | "
          "phrase untagged: recognised |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    columns = ("tagged", "tagged_family", "untagged", "ground_truth", "ground_truth_evaluate", "none_tagged_no_gesture",
               "phrase_untagged_no_gesture", "phrase_untagged_recognised")
    for gesture, row in rows.items():
        print(f"| {gesture} | " + " | ".join(f"{100 * row[c]:.0f}%" for c in columns) + " |")
    means = {c: float(np.nanmean([row[c] for row in rows.values()])) for c in columns}
    print("| mean | " + " | ".join(f"{100 * means[c]:.0f}%" for c in columns) + " |")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"model": args.model, "sentences": args.sentences, "samples": args.samples,
                                        "seed": args.seed, "window_s": WINDOW_S, "classes": rows, "mean": means},
                                       indent=2) + "\n")


if __name__ == "__main__":
    main()
