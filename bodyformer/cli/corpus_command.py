"""`bodyformer corpus build`: build the demo speech-gesture corpus."""
from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    build = actions.add_parser("build", help="Synthesise speech and place captured gestures on its words")
    # No default: the clips live wherever the user cloned them, never at a path outside this checkout.
    build.add_argument("--source", type=Path, required=True,
                       help="folder of Bandai Namco gesture BVH clips, or a clone of "
                            "github.com/BandaiNamcoResearchInc/Bandai-Namco-Research-Motiondataset, searched "
                            "recursively")
    build.add_argument("--out", type=Path, required=True, help="corpus root to write")
    build.add_argument("--hours", type=float, default=2.0, help="total recording time (default: %(default)s)")
    build.add_argument("--seed", type=int, default=0)
    build.add_argument("--voices", nargs="+", default=None,
                       help="voices for training recordings: espeak-ng names (en-us en+f3 en-us+m3), flite:kal16 "
                            "flite:rms flite:slt flite:awb, festival:cmu_us_slt_arctic_hts")
    build.add_argument("--held-out-voices", nargs="*", default=None,
                       help="voices heard only in val and test (none: every voice is also in train)")
    build.add_argument("--fixed-test", type=Path, default=None, metavar="CORPUS",
                       help="copy this earlier demo corpus's test split unchanged (a fixed benchmark); the "
                            "recordings the plan would make for test go to the test-phrasings split")
    build.add_argument("--workers", type=int, default=1,
                       help="processes; the corpus is the same for any number (default: %(default)s)")
    build.add_argument("--whole-clips", action="store_true",
                       help="play every gesture take to its end, as demo corpus v2 did, instead of retracting "
                            "it when its utterance ends")
    build.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    from bodyformer.data.corpus_builder import CorpusConfig, build_corpus

    config = CorpusConfig(source=args.source, out=args.out, hours=args.hours, seed=args.seed,
                          workers=args.workers, fixed_test=args.fixed_test)
    if args.whole_clips:
        config = replace(config, end_after_utterance_seconds=None)
    if args.voices is not None:
        config = replace(config, voices=tuple(args.voices))
    if args.held_out_voices is not None:
        config = replace(config, held_out_voices=tuple(args.held_out_voices))
    summary = build_corpus(config, progress=not args.quiet)
    print(f"corpus: {summary.root} (seed {summary.seed}, from {summary.source})")
    for split in summary.hours:
        counts = ", ".join(f"{name} {n}" for name, n in summary.class_counts[split].items()) or "none"
        print(f"  {split:14s} {summary.recordings[split]:4d} recordings  {summary.hours[split]:.3f} h "
              f"({summary.speaking_hours[split]:.3f} h speaking)  gestures: {counts}")
    print(f"  voices (recordings): {', '.join(f'{v} {n}' for v, n in summary.voices.items())}")
    print(f"  built in {summary.build_seconds:.1f} s; licence: {summary.licence}")
    return 0

