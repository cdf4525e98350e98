"""The demo corpus's word times, as each voice engine reported them, against the forced aligner.

    .venv/bin/python bench/voice_word_times.py [--corpus corpus/demo-v13] [--per-voice 6]

Demo corpus v4 (corpus/demo-v13) speaks with espeak-ng, Flite and Festival voices, each word timed by its engine's
own events or segments (bodyformer/data/espeak.py, tts.py). Each recording's transcript (its words
without times) is aligned to its audio by bodyformer.speech.align; this prints, per voice and per
engine, the median and 90th percentile of |aligned - engine| for word starts and ends, over the
first `--per-voice` recordings of each voice in every split, the recordings the aligner could not
align at all, and the words it could not place. A large figure for one engine means its times (or the aligner on that voice) are off.
"""
from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from bodyformer.constants import AUDIO_RATE
from bodyformer.data.genea_reader import LABELS_FILE, find_recordings
from bodyformer.data.tts import engine_of
from bodyformer.speech.align import AlignmentError, TranscriptAligner

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--corpus", type=Path, default=ROOT / "corpus" / "demo-v13")
    parser.add_argument("--per-voice", type=int, default=6)
    args = parser.parse_args()
    labels_path = args.corpus / LABELS_FILE
    if not labels_path.is_file():
        print(f"{labels_path} not found: build the demo corpus first (docs/guides/training.md)", file=sys.stderr)
        return 2
    voice_of = {r["id"]: r["voice"] for r in json.loads(labels_path.read_text())["recordings"]}
    chosen: dict[str, list] = defaultdict(list)
    for recording in find_recordings(args.corpus):
        voice = voice_of.get(recording.id)
        if voice is not None and recording.words_path is not None and len(chosen[voice]) < args.per_voice:
            chosen[voice].append(recording)
    aligner = TranscriptAligner()
    starts, ends, unplaced, failed = defaultdict(list), defaultdict(list), defaultdict(int), defaultdict(int)
    for voice, recordings in sorted(chosen.items()):
        for recording in recordings:
            words = recording.read_words()
            try:
                aligned = aligner.align(recording.read_audio(AUDIO_RATE), AUDIO_RATE,
                                        " ".join(w.word for w in words))
            except AlignmentError:  # the aligner found no path through the whole recording
                for key in (voice, engine_of(voice), "all"):
                    failed[key] += 1
                continue
            for engine_word, found in zip(words, aligned.words):
                for key in (voice, engine_of(voice), "all"):
                    if found.start is None:
                        unplaced[key] += 1
                        continue
                    starts[key].append(abs(found.start - engine_word.start))
                    ends[key].append(abs(found.end - engine_word.end))
    print(f"{args.corpus.name}: |aligned - engine| in ms, up to {args.per_voice} recordings a voice")
    print("| voice or engine | recordings | not aligned | words | start median | start p90 | end median | end p90 "
          "| words not placed |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    engines = sorted({engine_of(v) for v in chosen})
    for key in [*sorted(chosen), *engines, "all"]:
        count = len(chosen[key]) if key in chosen else sum(len(chosen[v]) for v in chosen
                                                           if key in ("all", engine_of(v)))
        s, e = np.array(starts[key]) * 1000, np.array(ends[key]) * 1000
        if not len(s):
            print(f"| {key} | {count} | {failed[key]} | 0 | | | | | |")
            continue
        print(f"| {key} | {count} | {failed[key]} | {len(s) + unplaced[key]} | {np.median(s):.0f} | "
              f"{np.percentile(s, 90):.0f} | "
              f"{np.median(e):.0f} | {np.percentile(e, 90):.0f} | {unplaced[key]} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
