"""The step engine and live streams, measured on the real server (`bodyformer serve` child processes):

    .venv/bin/python bench/engine_bench.py [--seconds 10] [--clients 8] [--streams 4,8,16,24]

1. REST throughput and latency with `--clients` clients sending the 5 s clip (N=1) back to back,
   the step engine off and on, alternated over two rounds so both see the same machine; with the
   server's and the clients' CPU time per request (they share the cores), the engine's mean batch
   and the share of the round the one thread running the batches spent in steps.
2. Live streams at real-time pace (the 5 s clip in 100 ms chunks, words as they end, lookahead
   0.5 s), more at once until one is late: each stream's first frame and the p95 of (frame sent -
   its own audio sent, i.e. the chunk holding its last sample) against lookahead + 100 ms, and the
   same measured from the frame's end in real time (stricter, by 50 ms for a chunk's first frame);
   the most streams held on time.
3. The engine's arithmetic: demo/4 through it against the unbatched decoder, and a request among
   neighbours against the same request alone (max |difference| of a rotation matrix entry).
4. Where a request's time goes, in process (`--parts cost`): features with and without words (the
   difference is the text encoder), generation at N=1 (and of it the decoder steps) and N=8, and
   `--clients` threads each running whole requests with the engine off and on. From them, the most
   the engine can give: batching shares the decoder steps, never the features, the speech encoder
   or the rest of a request; and where the one thread running the batches spends its time (in
   steps, and of that in decoder_batch.onnx).

Ratios in one run are what to compare; absolute figures depend on what else the machine runs.
"""
from __future__ import annotations

import argparse
import json
import re
import resource
import sys
import threading
import time
from pathlib import Path

import grpc
import httpx
import numpy as np
import soundfile as sf

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "bench" / "load"), str(ROOT / "examples")]
from live_client import LiveTimes, live_requests, read_responses  # noqa: E402
from run_load_test import Server  # noqa: E402

CLIP, WORDS = ROOT / "bench" / "load" / "clips" / "speech_5s.wav", ROOT / "bench" / "load" / "clips" / "words_5s.json"
LOOKAHEAD, CHUNK = 0.5, 0.1


def rest_round(server: Server, clients: int, seconds: float) -> dict:
    audio, words = CLIP.read_bytes(), WORDS.read_text()
    latencies, errors, stop_at = [], [], time.monotonic() + seconds

    def client() -> None:
        with httpx.Client(base_url=server.base, timeout=60) as http:
            while time.monotonic() < stop_at:
                started = time.monotonic()
                response = http.post("/v1/models/default/generate", files={"audio": ("a.wav", audio, "audio/wav")},
                                     data={"words": words, "num_samples": "1", "seed": "1"})
                (latencies if response.status_code == 200 else errors).append(time.monotonic() - started)

    threads = [threading.Thread(target=client) for _ in range(clients)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return {"requests_per_second": len(latencies) / seconds, "p50_ms": 1000 * np.median(latencies),
            "p95_ms": 1000 * np.percentile(latencies, 95), "errors": len(errors)}


def engine_counts(server: Server) -> tuple[float, float, float]:
    """The default model's step-engine counters from /metrics: (steps, rows served, seconds the thread
    running the batches spent in steps); zeros when off."""
    text = server.get("/metrics")[1].decode()

    def total(name: str) -> float:
        found = re.search(rf"^bodyformer_engine_{name}_total{{[^}}]*}} (\S+)$", text, re.MULTILINE)
        return float(found[1]) if found else 0.0

    return total("steps"), total("rows"), total("busy_seconds")


def client_cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def live_round(server: Server, streams: int) -> dict:
    pcm, rate = sf.read(CLIP, dtype="int16")
    words = [{k: w[k] for k in ("word", "start", "end")} for w in json.loads(WORDS.read_text())]
    results: list[tuple[float, float, float]] = []  # first frame, p95, p95 after the frame's end
    channel = grpc.insecure_channel(f"127.0.0.1:{server.grpc_port}")
    from service.protos import gesture_pb2_grpc

    def stream(index: int) -> None:
        time.sleep(index * CHUNK / streams)  # streams out of phase, as independent speakers are
        times = LiveTimes(rate)
        try:
            header, status = read_responses(gesture_pb2_grpc.GestureServiceStub(channel).GenerateLive(
                live_requests(pcm, rate, words, times, seed=index, lookahead_seconds=LOOKAHEAD), timeout=120), times)
            latencies = times.latencies(header.fps)
            strict = times.latencies_after_frame_end(header.fps)
            results.append((float(latencies[0]), float(np.percentile(latencies, 95)), float(np.percentile(strict, 95))))
        except grpc.RpcError as error:
            results.append((float("inf"), float("inf"), float("inf")))
            print(f"  stream {index}: {error.code().name} {error.details()}")

    threads = [threading.Thread(target=stream, args=(i,)) for i in range(streams)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    channel.close()
    first, p95, strict = (np.array([r[k] for r in results]) for k in range(3))
    bound = LOOKAHEAD + CHUNK
    return {"streams": streams, "on_time": int(((first <= bound) & (p95 <= bound)).sum()),
            "worst_first_ms": 1000 * first.max(), "worst_p95_ms": 1000 * p95.max(), "median_p95_ms": 1000 * np.median(p95),
            "on_time_after_frame_end": int(((first <= bound) & (strict <= bound)).sum()),
            "worst_p95_after_frame_end_ms": 1000 * strict.max()}


def arithmetic() -> dict:
    from bodyformer.runtime.model import GestureModel
    from bodyformer.runtime.store import resolve_model

    directory = resolve_model("default")
    batched, alone = GestureModel(directory), GestureModel(directory, step_engine=False)
    batched.load()
    alone.load()
    audio, rate = sf.read(ROOT / "bench" / "load" / "clips" / "speech_15s.wav", dtype="float32")
    features = batched.features(audio)
    one = batched.generate(features, 2, seed=3).rotations
    neighbours: dict[int, np.ndarray] = {}

    def run(i: int) -> None:
        time.sleep(0.01 * i)
        neighbours[i] = batched.generate(features, 2 if i == 0 else 1, seed=3 if i == 0 else 50 + i).rotations

    threads = [threading.Thread(target=run, args=(i,)) for i in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return {"engine_vs_unbatched": float(np.abs(one - alone.generate(features, 2, seed=3).rotations).max()),
            "with_neighbours_vs_alone": float(np.abs(neighbours[0] - one).max()),
            "alone_twice_same_bytes": one.tobytes() == batched.generate(features, 2, seed=3).rotations.tobytes()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--streams", default="4,8,16,24")
    parser.add_argument("--out", type=Path, default=ROOT / "build" / "engine")
    parser.add_argument("--parts", default="rest,live,arithmetic,cost", help="which of the four to run")
    args = parser.parse_args()
    parts = args.parts.split(",")
    args.out.mkdir(parents=True, exist_ok=True)
    store = ROOT / "model_store"
    report: dict = {"rest": {"off": [], "on": []}, "live": []}

    if "rest" in parts:
        rest(args, store, report)
    if "live" in parts:
        live(args, store, report)
    if "arithmetic" in parts:
        report["arithmetic"] = a = arithmetic()
        print(f"engine arithmetic (default model, 15 s clip, N=2): vs unbatched {a['engine_vs_unbatched']:.1e}, "
              f"among 7 neighbours vs alone {a['with_neighbours_vs_alone']:.1e}, alone twice the same bytes: "
              f"{a['alone_twice_same_bytes']}")
    if "cost" in parts:
        report["cost"] = request_costs(args.clients)
    (args.out / "results.json").write_text(json.dumps(report, indent=2))


def request_costs(clients: int) -> dict:
    from bodyformer.runtime.bench import median_time
    from bodyformer.runtime.model import GestureModel
    from bodyformer.runtime.sessions import limit_blas_threads
    from bodyformer.runtime.store import resolve_model
    from bodyformer.speech.words import Word

    repeats = 15

    def median_ms(work) -> float:
        return 1000 * median_time(work, repeats)

    directory = resolve_model("default")
    models = {engine: GestureModel(directory, step_engine=engine) for engine in (False, True)}
    for model in models.values():
        model.load()
    limit_blas_threads(1)  # as `bodyformer serve` does
    audio, _ = sf.read(CLIP, dtype="float32")
    words = [Word(w["word"], w["start"], w["end"]) for w in json.loads(WORDS.read_text())]
    model = models[True]
    engine = model._engine
    features = model.features(audio, words)
    c = {"features_ms": median_ms(lambda: model.features(audio, words)),
         "features_audio_only_ms": median_ms(lambda: model.features(audio))}
    before = engine.step_seconds
    c["generate_n1_ms"] = median_ms(lambda: model.generate(features, 1, seed=1))
    c["steps_alone_ms"] = 1000 * (engine.step_seconds - before) / repeats  # a request's decoder steps, alone (mean)
    c["generate_n8_ms"] = median_ms(lambda: model.generate(features, 8, seed=1))

    def concurrent(engine: bool) -> float:  # requests per second, `clients` threads, 3 requests each
        def client() -> None:
            for _ in range(3):
                models[engine].generate(models[engine].features(audio, words), 1, seed=1)
        threads = [threading.Thread(target=client) for _ in range(clients)]
        started = time.perf_counter()
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        return 3 * clients / (time.perf_counter() - started)

    def counters() -> tuple[float, ...]:
        return engine.batches, engine.rows_served, engine.step_seconds, engine.graph_seconds, engine.let_in_seconds

    runner_seconds = wall_seconds = let_in_seconds = 0.0
    rounds = (False, True, False, True)
    for on in rounds:
        before, started = counters(), time.perf_counter()
        c.setdefault(f"in_process_rps_{'on' if on else 'off'}", []).append(concurrent(on))
        if on:
            wall_seconds += time.perf_counter() - started
            steps, rows, step_seconds, graph_seconds, let_in = (after - first for after, first in zip(counters(), before))
            runner_seconds += step_seconds
            let_in_seconds += let_in
            c.setdefault("steps", []).append({"steps": steps, "mean_batch": rows / steps,
                                              "graph_ms_per_step": 1000 * graph_seconds / steps,
                                              "bookkeeping_ms_per_step": 1000 * (step_seconds - graph_seconds) / steps})
    # the runner is one thread: the share of the wall time it spends in steps is how close it is to the ceiling
    c["runner_busy_share"] = runner_seconds / wall_seconds
    c["runner_let_in_share"] = let_in_seconds / wall_seconds
    f, g1, g8 = c["features_ms"], c["generate_n1_ms"], c["generate_n8_ms"]
    # Batching shares a request's decoder steps, nothing else: its features, speech encoder, latent and
    # answer cost what they cost alone. With both cores busy either way, a request costs f + g1 off and
    # f + (g1 - alone) + shared on, where `shared` is its part of the batched steps at the batch reached.
    alone = c["steps_alone_ms"]
    c["outside_steps_ms"] = outside = f + g1 - alone
    c["steps_shared_ms"] = shared = 1000 * runner_seconds / (3 * clients * rounds.count(True))
    c["engine_ceiling"] = (f + g1) / (outside + shared)
    on, off = np.mean(c["in_process_rps_on"]), np.mean(c["in_process_rps_off"])
    print(f"one request in process (5 s clip, N=1, 1 thread each): features {f:.1f} ms "
          f"({f - c['features_audio_only_ms']:.1f} of them the text encoder), generation {g1:.1f} ms "
          f"({alone:.1f} of them decoder steps); N=8 in one generation {g8:.1f} ms ({g8 / g1:.2f}x N=1)")
    # 2x needs outside + shared <= (outside + alone) / 2, i.e. outside <= alone - 2 * shared
    needs = (f"2x needs the work outside the steps under {alone - 2 * shared:.1f} ms" if alone > 2 * shared else
             f"2x is out of reach even with nothing outside the steps: it needs the batched part under half "
             f"the steps alone, {alone / 2:.1f} ms")
    print(f"  {clients} threads of whole requests: engine off {off:.1f}, on {on:.1f} req/s ({on / off:.2f}x); "
          f"a request's part of the batched steps {shared:.1f} ms, against {alone:.1f} alone, and "
          f"{outside:.1f} ms outside the steps, which do not batch: with the cores busy either way the engine "
          f"can give at most {c['engine_ceiling']:.2f}x; {needs}")
    s = c["steps"]
    print(f"  engine on: the runner spent {100 * c['runner_busy_share']:.0f}% of the wall time in steps; a step of "
          f"{np.mean([x['mean_batch'] for x in s]):.1f} rows took {np.mean([x['graph_ms_per_step'] for x in s]):.2f} ms "
          f"in the graph and {np.mean([x['bookkeeping_ms_per_step'] for x in s]):.2f} ms around it; "
          f"{100 * c['runner_let_in_share']:.0f}% of the wall time it waited between steps while threads wrote their rows")
    return c


def rest(args: argparse.Namespace, store: Path, report: dict) -> None:
    print(f"REST, {args.clients} clients, 5 s clip, N=1, {args.seconds:g} s per round")
    for round_ in range(2):
        for engine in ("off", "on"):
            server = Server(store, args.out / f"serve-{engine}.log", args.clients, 2, ("--step-engine", engine))
            try:
                server.wait_ready()
                rest_round(server, args.clients, 2.0)  # warm-up
                counts, server_cpu, client_cpu = engine_counts(server), server.cpu_seconds(), client_cpu_seconds()
                started = time.monotonic()
                figures = rest_round(server, args.clients, args.seconds)
                wall, requests = time.monotonic() - started, figures["requests_per_second"] * args.seconds
                steps, rows, busy = (after - before for after, before in zip(engine_counts(server), counts))
                figures["mean_batch"] = rows / steps if steps else None
                # one thread runs the batches: near 1, it bounds the throughput
                figures["runner_busy_share"] = busy / wall if steps else None
                # the 2 cores are shared by the server and this process's clients
                figures["server_cpu_ms_per_request"] = 1000 * (server.cpu_seconds() - server_cpu) / requests
                figures["client_cpu_ms_per_request"] = 1000 * (client_cpu_seconds() - client_cpu) / requests
            finally:
                server.stop()
            report["rest"][engine].append(figures)
            batch = (f", mean batch {figures['mean_batch']:.1f}, the batches' thread in steps "
                     f"{100 * figures['runner_busy_share']:.0f}% of the round" if figures["mean_batch"] else "")
            print(f"  round {round_ + 1}, engine {engine:3s}: {figures['requests_per_second']:5.1f} req/s, "
                  f"p50 {figures['p50_ms']:4.0f} ms, p95 {figures['p95_ms']:4.0f} ms, {figures['errors']} errors; "
                  f"CPU per request: server {figures['server_cpu_ms_per_request']:.0f} ms, "
                  f"clients {figures['client_cpu_ms_per_request']:.0f} ms{batch}")
    on = np.mean([r["requests_per_second"] for r in report["rest"]["on"]])
    off = np.mean([r["requests_per_second"] for r in report["rest"]["off"]])
    print(f"  throughput with the engine on / off: {on / off:.2f}x")


def live(args: argparse.Namespace, store: Path, report: dict) -> None:

    print(f"live streams, real time, lookahead {LOOKAHEAD:g} s, {CHUNK * 1000:.0f} ms chunks "
          f"(on time: first frame and p95 within {1000 * (LOOKAHEAD + CHUNK):.0f} ms of the chunk that carried the "
          "frame's audio; in brackets, of the frame's end in real time, up to 50 ms earlier)")
    server = Server(store, args.out / "serve-live.log", args.clients, 2, ("--max-live-streams", "256"))
    held = 0
    try:
        server.wait_ready()
        for streams in (int(s) for s in args.streams.split(",")):
            figures = live_round(server, streams)
            report["live"].append(figures)
            print(f"  {streams:3d} streams: {figures['on_time']:3d} on time; worst first frame "
                  f"{figures['worst_first_ms']:4.0f} ms, worst p95 {figures['worst_p95_ms']:4.0f} ms, "
                  f"median p95 {figures['median_p95_ms']:4.0f} ms  ({figures['on_time_after_frame_end']} on time, "
                  f"worst p95 {figures['worst_p95_after_frame_end_ms']:4.0f} ms)")
            if figures["on_time"] == streams:
                held = max(held, streams)
    finally:
        server.stop()
    report["most_live_streams_on_time"] = held
    print(f"  most live streams held, every one on time: {held}")


if __name__ == "__main__":
    main()
