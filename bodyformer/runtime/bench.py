"""Generation speed: real-time factors, batching, the research-code baseline, FLOPs and latency.

Everything is measured in one run and printed as a table; times are medians of repeats. The
baseline (torch, eager, the decoder re-run over the whole prefix every step) needs torch, which
is imported only by the caller that provides `baseline`.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Callable, Iterable

import numpy as np

from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.sessions import mean_cache_length
from bodyformer.speech.features import SpeechFeatures
from bodyformer.speech.words import Word

SECONDS = (5, 15, 60)
SAMPLES = (1, 4, 16)
TARGET_15S_SECONDS = 0.3
TARGET_FIRST_FRAME_SECONDS = 0.05
TARGET_BASELINE_RATIO = 20.0
TARGET_BATCH_RATIO = 3.0


def median_time(run: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        run()
        times.append(time.perf_counter() - started)
    return float(np.median(times))


def synthetic_speech(seconds: float, rate: int, seed: int = 0) -> tuple[np.ndarray, list[Word]]:
    """Audio with speech-like bursts (0.3 s voiced, 0.1 s gap) and one word per burst."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * rate)) / rate
    voiced = (t % 0.4) < 0.3
    audio = (0.2 * np.sin(2 * np.pi * 140 * t) * voiced + 0.01 * rng.standard_normal(len(t))).astype(np.float32)
    vocabulary = ("this", "way", "hello", "goodbye", "three", "rushing", "level", "different")
    words = [Word(vocabulary[i % len(vocabulary)], round(s, 3), round(s + 0.3, 3))
             for i, s in enumerate(np.arange(0, seconds - 0.3, 0.4))]
    return audio, words


def peak_flops(size: int = 2048, repeats: int = 5) -> float:
    """This CPU's float32 matmul rate with numpy's BLAS (all its threads)."""
    a = np.random.default_rng(0).standard_normal((size, size)).astype(np.float32)
    a @ a  # warm up the BLAS thread pool
    return 2 * size ** 3 / median_time(lambda: a @ a, repeats)


def flops_per_frame(model: GestureModel) -> float:
    """Multiply-adds x 2 to make one frame of one sample (its share of the encoder + one decoder
    step), from the manifest's architecture; cross-attention counted over the whole window,
    self-attention over the cache's mean length (runtime.sessions)."""
    m = model.manifest
    d, W, P, S, F = m.latent_dim, m.window_frames, m.pose_dim, m.speech_dim, m.network.d_ff
    L = m.network.n_decoder_layers
    cache = mean_cache_length(W, model.growing_cache)
    encoder = S * d + d * d + m.network.n_encoder_layers * (4 * d * d + 2 * d * F + 2 * W * d) + L * 2 * d * d
    decoder = P * d + d * d + L * (6 * d * d + 2 * d * F + 2 * cache * d + 2 * W * d) + d * P
    return 2.0 * (encoder + decoder)


@dataclass
class BenchReport:
    lines: list[str]

    def __str__(self) -> str:
        return "\n".join(self.lines)


def run_bench(model: GestureModel, repeats: int = 3, seconds: Iterable[int] = SECONDS,
              samples: Iterable[int] = SAMPLES, baseline: Callable[[SpeechFeatures, int], None] | None = None,
              with_words: bool = True) -> BenchReport:
    """Measure and format. `baseline(features, num_samples)` decodes the same weights the research
    way (see bench_command); without it the baseline rows are skipped."""
    m = model.manifest
    out = [f"model {m.name} v{m.version}: {m.num_joints} joints, d={m.latent_dim}, "
           f"{m.network.n_decoder_layers} decoder layers, window {m.window_frames}; onnxruntime threads {model.threads}, "
           f"cpu cores {os.cpu_count()}; medians of {repeats}"]
    features_by_length, feature_seconds = {}, {}
    for s in seconds:
        audio, words = synthetic_speech(s, m.audio_rate)
        words = words if with_words else None
        model.features(audio, words)  # warm: the text encoder session's first run
        feature_seconds[s] = median_time(lambda: model.features(audio, words), repeats)
        features_by_length[s] = model.features(audio, words)
    model.generate(features_by_length[min(seconds)], 1)  # warm the sessions
    out.append("")
    out.append(f"{'audio s':>7} {'N':>3} {'features s':>10} {'generate s':>10} {'RTF excl':>9} {'RTF incl':>9}")
    generate_seconds = {}
    for s in seconds:
        for n in samples:
            features = features_by_length[s]
            g = median_time(lambda: model.generate(features, n, seed=0), repeats)
            generate_seconds[s, n] = g
            out.append(f"{s:>7} {n:>3} {feature_seconds[s]:>10.3f} {g:>10.3f} {g / s:>9.4f} "
                       f"{(g + feature_seconds[s]) / s:>9.4f}")
    out.append("")
    ref = 15 if 15 in seconds else min(seconds)
    features = features_by_length[ref]
    one = generate_seconds.get((ref, 1)) or median_time(lambda: model.generate(features, 1), repeats)
    eight = median_time(lambda: model.generate(features, 8), repeats)
    total = one + feature_seconds[ref]
    out.append(f"{ref} s, N=1 end to end (features + generate): {total:.3f} s "
               f"(target < {TARGET_15S_SECONDS} s: {'met' if total < TARGET_15S_SECONDS else 'MISSED'})")
    out.append(f"batching: N=8 {eight:.3f} s / N=1 {one:.3f} s = {eight / one:.2f}x "
               f"(target < {TARGET_BATCH_RATIO}x: {'met' if eight / one < TARGET_BATCH_RATIO else 'MISSED'})")

    def first_frame() -> None:
        next(iter(model.generate_stream(features, 1, chunk_frames=1)))

    latency = median_time(first_frame, repeats)
    out.append(f"first frame of a stream after features: {latency * 1000:.1f} ms "
               f"(target < {TARGET_FIRST_FRAME_SECONDS * 1000:.0f} ms: "
               f"{'met' if latency < TARGET_FIRST_FRAME_SECONDS else 'MISSED'})")
    if baseline is not None:
        base = median_time(lambda: baseline(features, 1), 1)
        out.append(f"baseline (torch eager, whole prefix re-run per step) {ref} s N=1: {base:.3f} s; "
                   f"ours {one:.3f} s = {base / one:.1f}x faster (target >= {TARGET_BASELINE_RATIO:.0f}x: "
                   f"{'met' if base / one >= TARGET_BASELINE_RATIO else 'MISSED'})")
    flops = flops_per_frame(model)
    peak = peak_flops()
    cores = os.cpu_count() or 1
    for n in (1, 8):
        achieved = flops * n * ref * m.fps / (one if n == 1 else eight)
        share = achieved / (peak * min(model.threads, cores) / cores)
        out.append(f"N={n}: {flops / 1e6:.2f} MFLOP a frame a sample, achieved {achieved / 1e9:.2f} GFLOP/s = "
                   f"{100 * share:.1f}% of the peak of {model.threads} of {cores} cores "
                   f"(numpy matmul peak, all cores: {peak / 1e9:.1f} GFLOP/s)")
    return BenchReport(out)


def profile_summary(trace_file: str, top: int = 12) -> list[str]:
    """Where a decoder step's time goes, from an onnxruntime profile: per op type, the share of
    kernel time, and the session overhead beside it."""
    import json
    from collections import Counter

    events = json.load(open(trace_file))
    kernel, count = Counter(), Counter()
    runs = [e["dur"] for e in events if e.get("name") == "model_run"]
    for e in events:
        if e.get("cat") == "Node" and e["name"].endswith("_kernel_time"):
            kernel[e["args"]["op_name"]] += e["dur"]
            count[e["args"]["op_name"]] += 1
    steps = max(len(runs), 1)
    total = sum(kernel.values())
    lines = [f"profile of {len(runs)} decoder steps: median step {np.median(runs):.0f} us, kernels "
             f"{total / steps:.0f} us a step over {sum(count.values()) / steps:.0f} nodes; the rest is "
             f"session overhead"]
    for op, us in kernel.most_common(top):
        lines.append(f"  {op:<24} {us / steps:>7.1f} us a step  {100 * us / total:>5.1f}%  ({count[op] / steps:.0f} nodes)")
    return lines
