"""Directing the gestures (issue 41): joins of sentences sent one by one with continue_from, styles by
name, and what each costs.

    .venv/bin/python bench/direction.py [--model model_store/demo/11] [--corpus corpus/demo]
        [--recording demo_0002] [--sentences 10] [--chains 4] [--samples 8] [--out build/direction]
    /work/runs/quiet.sh .venv/bin/python bench/direction.py ...   (for the cost figures)

Every generation goes through the service's request core (service.request_core), as a REST request
would: WAV bytes and their words in, the answer's rotations and continuation tokens out.

- Joins: a test recording's speech cut at the word gaps into `--sentences` pieces, sent one by one,
  each with the previous answer's continuation (`--chains` chains, seeds 0..), and the same pieces
  without it. Hand positions by forward kinematics (cm). At each join: the hands' jump from the last
  frame to the next answer's first, against the 95th percentile of the hands' frame-to-frame movement
  inside the answers; the hands' speed in the second after the join against the same second of the
  whole speech sent as one request (same seeds); the concatenated answers' summed joint velocity per
  mode and jerk against the one request's.
- Styles by name: demo v11's prior has one component per training recording (sorted by id, as
  runtime.prior.recording_mixture_prior makes them) but predates named styles, so the bench names
  them as `bodyformer export --prior styles --corpus` now does (export.styles over the corpus's
  labels.json) in a copy of the version in a temporary store, style_dims 64 (demo v10's and v11's
  style half, their model card). Per style, `--samples` samples of one 15 s stretch of the test
  recording: hand speed (cm/s), hand height above the hips (cm), diversity (mm, evaluate.diversity).
- Style by example (`--references DIR`, a version exported with posterior.onnx and a style half):
  two takes of each style among the BVH files of DIR that the corpus never used (labels.json's clips),
  each sent as style_reference with the 15 s stretch, `--samples` samples: the Spearman correlation
  between the clips' hand speed and their samples', and the same for hand height above the hips.
- Cost: a 15 s request with N=1, plain, with continue_from, style=NAME and end_pose=start, each
  timed 9 times alternating, medians.
"""
from __future__ import annotations

import argparse
import io
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile as sf

from bodyformer.evaluate.diversity import diversity
from bodyformer.evaluate.holds import hand_joints
from bodyformer.evaluate.velocity import summed_difference_norm, velocity_per_mode
from bodyformer.export.styles import named_styles
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.words import EngineWord, WordTimings
from service.messages import GenerateRequest, Motion
from service.request_core import RequestCore

RATE = 16000
STYLE_DIMS = 64  # demo v10's and v11's style half (their model card)


def styled_copy(model_dir: Path, labels: Path, store: Path, style_dims: int) -> Path:
    """model_dir copied into `store` (files linked) with its recording mixture's components named."""
    target = store / model_dir.parent.name / model_dir.name
    target.mkdir(parents=True)
    for path in model_dir.iterdir():
        if path.name != "model.json":
            (target / path.name).symlink_to(path.resolve())
    (store / "text-encoders").symlink_to((model_dir.parent.parent / "text-encoders").resolve())
    manifest = json.loads((model_dir / "model.json").read_text())
    train = sorted(r["id"] for r in json.loads(labels.read_text())["recordings"] if r["split"] == "train")
    with np.load(model_dir / "prior.npz") as prior:
        if len(prior["component_mu"]) != len(train):
            raise SystemExit(f"{model_dir}: {len(prior['component_mu'])} components, {len(train)} train recordings")
    manifest |= {"styles": list(named_styles(np.asarray(train), labels)), "style_dims": style_dims}
    (target / "model.json").write_text(json.dumps(manifest, indent=2))
    return target


def pieces(audio: np.ndarray, words: list[tuple[float, float, str]], count: int, seconds: float):
    """The first `seconds` of speech cut into `count` pieces in the word gaps nearest equal shares:
    [(wav bytes, words relative to the piece)], and the whole stretch the same way."""
    words = [w for w in words if w[1] <= seconds]
    end = words[-1][1] + 0.3
    gaps = [(a[1] + b[0]) / 2 for a, b in zip(words, words[1:])]
    cuts = [0.0] + [min(gaps, key=lambda g: abs(g - end * k / count)) for k in range(1, count)] + [end]
    result = []
    for a, b in zip(cuts, cuts[1:]):
        inside = [(s - a, e - a, w) for s, e, w in words if a <= s < b]
        result.append((wav(audio[int(a * RATE):int(b * RATE)]), inside))
    whole = (wav(audio[:int(end * RATE)]), [(s, e, w) for s, e, w in words])
    return result, whole


def wav(audio: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    sf.write(buffer, audio, RATE, format="WAV", subtype="PCM_16")
    return buffer.getvalue()


def request(model_ref: str, audio: bytes, words, **fields) -> GenerateRequest:
    timings = WordTimings("json-seconds", tuple(EngineWord(w, s, e) for s, e, w in words))
    return GenerateRequest(model=model_ref, audio=audio, words=timings, **fields)


class Bench:
    def __init__(self, model: GestureModel, name: str) -> None:
        self.model, self.name, self.core = model, name, RequestCore(None)
        skeleton = model.skeleton
        self.skeleton, self.root = skeleton.skeleton, skeleton.root_positions()[:1]
        self.hands = hand_joints(self.skeleton)
        self.hips = 0

    def run(self, req: GenerateRequest) -> Motion:
        return self.core.generate(self.model, self.name, req)

    def positions(self, rotations: np.ndarray) -> np.ndarray:
        """Rotations [..., T, J, 3, 3] -> positions [..., T, J, 3] (cm), the root where the skeleton puts it."""
        return forward_kinematics(self.skeleton, rotations, np.broadcast_to(self.root[0], (*rotations.shape[:-3], 3)))

    def hand_steps(self, positions: np.ndarray) -> np.ndarray:
        """[T-1, 2] each hand's movement per frame (cm)."""
        return np.linalg.norm(np.diff(positions[:, self.hands], axis=0), axis=-1)


def joins(bench: Bench, ref: str, parts, whole, chains: int) -> dict:
    fps = bench.model.manifest.fps
    one, chained, fresh = [], [], []
    for seed in range(chains):
        motion = bench.run(request(ref, *whole, seed=seed))
        one.append((bench.positions(motion.rotations[0]), np.asarray([["NS", "SS", "LS"].index(m)
                                                                      for m in motion.header.modes])))
        token, clips, plain = None, [], []
        for k, (audio, words) in enumerate(parts):
            motion = bench.run(request(ref, audio, words, seed=seed * 100 + k, continue_from=token))
            clips.append((bench.positions(motion.rotations[0]), motion.header.modes))
            token = motion.continuations[0]
            alone = bench.run(request(ref, audio, words, seed=seed * 100 + k))
            plain.append(bench.positions(alone.rotations[0]))
        chained.append(clips)
        fresh.append(plain)
    inside = np.concatenate([bench.hand_steps(p).ravel() for clips in chained for p, _ in clips])
    p95 = float(np.percentile(inside, 95))

    def jump(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.linalg.norm(b[0, bench.hands] - a[-1, bench.hands], axis=-1).max())

    with_token = [jump(a[0], b[0]) for clips in chained for a, b in zip(clips, clips[1:])]
    without = [jump(a, b) for plain in fresh for a, b in zip(plain, plain[1:])]
    # the second after each join against the same frames of the one request, each averaged over the chains
    after_chained, after_one, concatenated = [], [], []
    for (whole_positions, whole_modes), clips in zip(one, chained):
        joined = np.concatenate([p for p, _ in clips])
        modes = np.concatenate([[["NS", "SS", "LS"].index(m) for m in modes] for _, modes in clips])
        concatenated.append((joined, modes, whole_positions, whole_modes))
        starts = np.cumsum([len(p) for p, _ in clips[:-1]])
        after_chained.append([bench.hand_steps(joined[s:s + fps + 1]).mean() for s in starts])
        after_one.append([bench.hand_steps(whole_positions[s:s + fps + 1]).mean() for s in starts])
    ratios = (np.mean(after_chained, axis=0) / np.mean(after_one, axis=0)).tolist()  # [joins]
    v_chain = velocity_per_mode([summed_difference_norm(j, 1) for j, _, _, _ in concatenated],
                                [m for _, m, _, _ in concatenated])
    v_one = velocity_per_mode([summed_difference_norm(w, 1) for _, _, w, _ in concatenated],
                              [m for _, _, _, m in concatenated])
    jerk_chain = float(np.mean([summed_difference_norm(j, 3).mean() for j, _, _, _ in concatenated]))
    jerk_one = float(np.mean([summed_difference_norm(w, 3).mean() for _, _, w, _ in concatenated]))
    return {"p95_step_cm": p95, "jump_with_cm": with_token, "jump_without_cm": without,
            "after_join_speed_ratio": ratios, "velocity_per_mode_chain": v_chain.mean,
            "velocity_per_mode_one": v_one.mean, "jerk_chain": jerk_chain, "jerk_one": jerk_one}


def styles(bench: Bench, ref: str, stretch, samples: int) -> list[dict]:
    rows = []
    fps = bench.model.manifest.fps
    for style in bench.model.style_names:
        motion = bench.run(request(ref, *stretch, seed=0, num_samples=samples, style=style))
        positions = bench.positions(motion.rotations)  # [N,T,J,3]
        speed = np.linalg.norm(np.diff(positions[:, :, bench.hands], axis=1), axis=-1).mean() * fps
        height = (positions[:, :, bench.hands, 1] - positions[:, :, bench.hips, None, 1]).mean()
        rows.append({"style": style, "hand_speed_cm_s": float(speed), "hand_height_cm": float(height),
                     "diversity_mm": diversity(positions)})
    return rows


def unused_takes(directory: Path, labels: Path, per_style: int) -> list[Path]:
    """`per_style` takes of each style in `directory` that no recording of the corpus used."""
    used: set[str] = set()

    def walk(value) -> None:
        if isinstance(value, dict):
            used.update(v for k, v in value.items() if k in ("clip", "idle_clip") and isinstance(v, str))
            for v in value.values():
                walk(v)
        elif isinstance(value, list):
            for v in value:
                walk(v)

    walk(json.loads(labels.read_text()))
    by_style: dict[str, list[Path]] = {}
    for path in sorted(directory.glob("*.bvh")):
        if path.stem not in used:
            parts = path.stem.split("_")  # dataset-2_bow_active_001
            by_style.setdefault(f"{parts[0]}/{parts[-2]}", []).append(path)
    return [path for paths in by_style.values() for path in paths[:per_style]]


def references(bench: Bench, ref: str, stretch, clips: list[Path], samples: int) -> dict:
    from scipy.stats import spearmanr

    from bodyformer.motion.bvh import read_bvh

    fps = bench.model.manifest.fps
    rows = []
    for path in clips:
        clip = read_bvh(path).subset(list(bench.model.manifest.joint_names))
        positions = forward_kinematics(clip.skeleton, clip.rotations(), clip.root_positions())
        clip_speed = np.linalg.norm(np.diff(positions[:, bench.hands], axis=0), axis=-1).mean() * clip.fps
        clip_height = (positions[:, bench.hands, 1] - positions[:, bench.hips, None, 1]).mean()
        motion = bench.run(request(ref, *stretch, seed=0, num_samples=samples, style_reference=path.read_bytes()))
        generated = bench.positions(motion.rotations)
        rows.append({"clip": path.stem, "clip_speed": float(clip_speed), "clip_height": float(clip_height),
                     "sample_speed": float(np.linalg.norm(np.diff(generated[:, :, bench.hands], axis=1),
                                                          axis=-1).mean() * fps),
                     "sample_height": float((generated[:, :, bench.hands, 1]
                                             - generated[:, :, bench.hips, None, 1]).mean())})
    speed = spearmanr([r["clip_speed"] for r in rows], [r["sample_speed"] for r in rows]).statistic
    height = spearmanr([r["clip_height"] for r in rows], [r["sample_height"] for r in rows]).statistic
    return {"rows": rows, "spearman_speed": float(speed), "spearman_height": float(height)}


def cost(bench: Bench, ref: str, stretch, token: str, style: str, rounds: int = 9) -> dict:
    variants = {"plain": {}, "continue_from": {"continue_from": token}, "style": {"style": style},
                "end_pose=start": {"end_pose": "start"}}
    times: dict[str, list[float]] = {k: [] for k in variants}
    bench.run(request(ref, *stretch, seed=0))  # warm
    for _ in range(rounds):
        for name, fields in variants.items():
            started = time.perf_counter()
            bench.run(request(ref, *stretch, seed=1, **fields))
            times[name].append(time.perf_counter() - started)
    return {k: float(np.median(v)) for k, v in times.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--model", type=Path, default=Path("model_store/demo/11"))
    parser.add_argument("--corpus", type=Path, default=Path("corpus/demo"))
    parser.add_argument("--recording", default="demo_0002", help="a test recording of --corpus")
    parser.add_argument("--sentences", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=40.0, help="how much of the recording the sentences cover")
    parser.add_argument("--chains", type=int, default=4)
    parser.add_argument("--samples", type=int, default=8, help="samples per style")
    parser.add_argument("--style-dims", type=int, default=STYLE_DIMS,
                        help="the style half a continuation keeps (0: the whole latent)")
    parser.add_argument("--references", type=Path, help="a folder of BVH takes for style by example (e.g. the "
                        "Bandai Namco dataset); needs a --model exported with posterior.onnx")
    parser.add_argument("--out", type=Path, default=Path("build/direction"))
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as scratch:
        named = json.loads((args.model / "model.json").read_text()).get("styles")
        directory = args.model if named else styled_copy(args.model, args.corpus / "labels.json", Path(scratch),
                                                         args.style_dims)
        model = GestureModel(directory)
        model.load()
        bench = Bench(model, directory.parent.name)
        audio, rate = sf.read(args.corpus / "test" / f"{args.recording}.wav", dtype="float32")
        assert rate == RATE, rate
        words = [(float(s), float(e), w) for s, e, w in
                 (line.split("\t") for line in (args.corpus / "test" / f"{args.recording}.tsv").read_text().splitlines()
                  if line.strip())]
        parts, whole = pieces(audio, words, args.sentences, args.seconds)
        _, stretch = pieces(audio, words, 1, 15.0)
        ref = str(directory)
        results = {}
        if args.references:
            clips = unused_takes(args.references, args.corpus / "labels.json", 2)
            results["references"] = references(bench, ref, stretch, clips, args.samples)
            report_references(results["references"])
        results["joins"] = joins(bench, ref, parts, whole, args.chains)
        results["styles"] = styles(bench, ref, stretch, args.samples)
        token = bench.run(request(ref, *stretch, seed=0)).continuations[0]
        results["cost_seconds"] = cost(bench, ref, stretch, token, results["styles"][0]["style"])
    report(results, args)


def report_references(r: dict) -> None:
    print(f"## Style by example ({len(r['rows'])} takes no corpus used)")
    print("| take | its hand speed (cm/s) | samples' | its hand height (cm) | samples' |\n| --- | --- | --- | --- | --- |")
    for row in r["rows"]:
        print(f"| {row['clip']} | {row['clip_speed']:.1f} | {row['sample_speed']:.1f} | {row['clip_height']:.1f} | "
              f"{row['sample_height']:.1f} |")
    print(f"Spearman: hand speed {r['spearman_speed']:.2f}, hand height {r['spearman_height']:.2f}\n")


def report(results: dict, args: argparse.Namespace) -> None:
    j = results["joins"]
    within = np.mean(np.asarray(j["jump_with_cm"]) <= j["p95_step_cm"])
    print(f"## Joins ({args.recording}, {args.sentences} sentences over {args.seconds:g} s, {args.chains} chains)")
    print(f"p95 of the hands' frame-to-frame movement inside the answers: {j['p95_step_cm']:.2f} cm")
    print(f"jump at a join with continue_from: mean {np.mean(j['jump_with_cm']):.2f}, max {np.max(j['jump_with_cm']):.2f} cm "
          f"({within:.0%} within the p95); without: mean {np.mean(j['jump_without_cm']):.2f}, "
          f"max {np.max(j['jump_without_cm']):.2f} cm")
    ratios = np.asarray(j["after_join_speed_ratio"])
    print(f"hand speed in the second after a join / the same second of the one request (each join's mean over the "
          f"chains): mean {ratios.mean():.2f}, "
          f"min {ratios.min():.2f}, {np.mean(ratios >= 0.8):.0%} of joins at least 0.8")
    names = ("NS", "SS", "LS")
    for name, a, b in zip(names, j["velocity_per_mode_chain"], j["velocity_per_mode_one"]):
        print(f"velocity {name}: chained {a:.2f}, one request {b:.2f} cm/frame ({a / b:.2f}x)")
    print(f"jerk: chained {j['jerk_chain']:.3f}, one request {j['jerk_one']:.3f} ({j['jerk_chain'] / j['jerk_one']:.2f}x)")
    print(f"\n## Styles by name ({args.samples} samples of 15 s each)")
    print("| style | hand speed (cm/s) | hand height above hips (cm) | diversity (mm) |\n| --- | --- | --- | --- |")
    rows = sorted(results["styles"], key=lambda r: -r["hand_speed_cm_s"])
    for r in rows:
        print(f"| {r['style']} | {r['hand_speed_cm_s']:.1f} | {r['hand_height_cm']:.1f} | {r['diversity_mm']:.1f} |")
    print(f"most / least energetic: {rows[0]['style']} / {rows[-1]['style']}: "
          f"{rows[0]['hand_speed_cm_s'] / rows[-1]['hand_speed_cm_s']:.2f}x")
    c = results["cost_seconds"]
    print("\n## Cost (15 s, N=1, median of 9)")
    for name, seconds in c.items():
        print(f"{name}: {seconds * 1000:.0f} ms ({seconds / c['plain'] - 1:+.1%})")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(results, indent=2))
    print(f"\nwritten: {args.out / 'results.json'}")


if __name__ == "__main__":
    main()
