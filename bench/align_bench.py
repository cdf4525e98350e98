"""Transcript alignment accuracy and time on espeak-ng speech whose true word times are known.

    .venv/bin/python bench/align_bench.py [--corpus corpus/demo] [--split test] [--repeats 5]

Each recording of the demo corpus's split is aligned from its words alone (the transcript, no
times) by bodyformer.speech.align; prints the median and 90th percentile of |aligned start - true
start| over every word the aligner placed, how many it could not place, and the time to align
15 s of speech (the first 15 s of each recording, cut between words; median over recordings and
repeats, after one warm-up call), wall-clock and CPU (the aligner uses one core). Targets: median <= 50 ms, p90 <= 120 ms, < 0.5 s per 15 s.

The demo corpus is built by `bodyformer corpus build` (docs/guides/training.md); without one
the script says so and stops.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

from bodyformer.constants import AUDIO_RATE
from bodyformer.data.genea_reader import Recording, read_corpus
from bodyformer.speech.align import TranscriptAligner
from bodyformer.speech.words import Word

ROOT = Path(__file__).resolve().parents[1]
SECONDS = 15.0
TARGET_MEDIAN, TARGET_P90, TARGET_SECONDS = 0.050, 0.120, 0.5  # the targets, in seconds


def first_seconds(audio: np.ndarray, words: list[Word], seconds: float) -> tuple[np.ndarray, list[Word]]:
    """The audio up to the first gap between words after `seconds`, and the words inside it."""
    inside = [word for word in words if word.end <= seconds]
    later = [word for word in words if word.end > seconds]
    cut = (inside[-1].end + later[0].start) / 2 if inside and later else seconds
    return audio[:int(cut * AUDIO_RATE)], inside


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--corpus", type=Path, default=ROOT / "corpus" / "demo")
    parser.add_argument("--split", default="test")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    recordings: list[Recording] = read_corpus(args.corpus, args.split) if args.corpus.is_dir() else []
    recordings = [recording for recording in recordings if recording.words_path is not None]
    if not recordings:
        print(f"no recordings with word timings in {args.corpus}/{args.split}: build the demo corpus first, "
              "e.g. `.venv/bin/bodyformer corpus build --source ../bandai-namco --out corpus/demo` (docs/guides/"
              "training.md)", file=sys.stderr)
        return 2
    aligner = TranscriptAligner()
    errors, unplaced, total_words, wall, cpu = [], 0, 0, [], []
    for recording in recordings:
        audio, words = recording.read_audio(AUDIO_RATE), recording.read_words()
        aligned = aligner.align(audio, AUDIO_RATE, " ".join(word.word for word in words))
        total_words += len(words)
        for truth, word in zip(words, aligned.words):
            if word.start is None:
                unplaced += 1
            else:
                errors.append(abs(word.start - truth.start))
        clip, clip_words = first_seconds(audio, words, SECONDS)
        transcript = " ".join(word.word for word in clip_words)
        scale = SECONDS / (len(clip) / AUDIO_RATE)
        for _ in range(args.repeats):
            started, started_cpu = time.perf_counter(), time.process_time()
            aligner.align(clip, AUDIO_RATE, transcript)
            wall.append((time.perf_counter() - started) * scale)
            cpu.append((time.process_time() - started_cpu) * scale)
    errors = np.array(errors)
    median, p90 = float(np.median(errors)), float(np.percentile(errors, 90))
    print(f"{len(recordings)} recordings of {args.corpus.name}/{args.split}, {total_words} words, "
          f"{unplaced} not placed")
    print(f"|aligned start - true start|: median {median * 1000:.0f} ms (target <= {TARGET_MEDIAN * 1000:.0f}), "
          f"p90 {p90 * 1000:.0f} ms (target <= {TARGET_P90 * 1000:.0f})")
    print(f"alignment time for {SECONDS:.0f} s of speech: {np.median(wall):.3f} s wall, {np.median(cpu):.3f} s CPU "
          f"(target < {TARGET_SECONDS} s; wall time grows when other work shares the cores, load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
