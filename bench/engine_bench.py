"""The step engine and live streams, measured on the real server (`bodyformer serve` child processes):

    .venv/bin/python bench/engine_bench.py [--seconds 10] [--clients 8] [--streams 1,8,16,32,48,64]
        [--long-minutes 10] [--encoder-context-frames manifest,100]

1. REST throughput and latency with `--clients` clients sending the 5 s clip (N=1) back to back,
   the step engine off and on, alternated over two rounds so both see the same machine; with the
   server's and the clients' CPU time per request (they share the cores), the engine's mean batch
   and the share of the round the one thread running the batches spent in steps.
2. Live streams (`--parts live`, issue 43), on a long stream: 64 s of espeak-ng sentences with pauses
   between them, with their words (built once into --out), in 100 ms chunks, each word once it has
   ended, lookahead 0.5 s, for each encoder context asked for (the manifest's, or live windows of so
   many frames):
   - one stream of --long-minutes in process, fed as fast as it takes it: each chunk's CPU time on its
     thread and where it goes (mel, the text encoder's words, modes, the speech encoder, decoder steps,
     the answer's rotations), at minute 1 and the last, the cost of a second of stream at each and
     the process's RSS then;
   - rounds of --streams at real-time pace over gRPC, out of phase: each stream's first frame and the
     p95 of (frame sent - its own audio sent, i.e. the chunk holding its last sample) against
     lookahead + 100 ms, and the same measured from the frame's end in real time (stricter, by 50 ms
     for a chunk's first frame); a stream that skips frames or fails counts as late; the server's
     peak RSS over the round less its RSS before, a stream; the most streams held on time.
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
import os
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
FPS = 20  # the default model's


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


# The long stream (issue 43): a conversation's turn, sentences with pauses between them, synthesised by
# espeak-ng with its own word timings, built once into --out.
LONG_SENTENCES = (
    "Hello there, and welcome.", "Thank you so much for coming today.", "How are you doing?",
    "Well, the report looks much better than before.", "Our team talked about the numbers this week.",
    "Could you tell me where the library is?", "Over there, this way, past the market.",
    "Honestly, the new plan seems fairly expensive.", "Okay.", "Let me think about it for a moment.",
    "The meeting turned out rather busy, as usual.", "What do you think about the schedule?",
    "I agree, that makes sense.", "By the way, the coffee was still warm.", "Goodbye, my friend.",
    "See you tomorrow.", "Sorry to interrupt, quick question.", "The forecast changed again today.",
    "Yes, absolutely, of course.", "Thanks again, and have a nice evening.")
PAUSES = (0.6, 1.1, 0.8, 1.4, 0.7)  # seconds of silence after each sentence, in turn
LONG_SECONDS = 64.0


def short_clip() -> tuple[np.ndarray, int, list[dict]]:
    """int16 PCM and the words of the 5 s load-test clip (CLIP, WORDS): CI's live round."""
    pcm, rate = sf.read(CLIP, dtype="int16")
    return pcm, rate, [{k: w[k] for k in ("word", "start", "end")} for w in json.loads(WORDS.read_text())]


def long_stream(out: Path) -> tuple[np.ndarray, int, list[dict]]:
    """int16 PCM at 16 kHz and its words: LONG_SENTENCES spoken in turn with PAUSES between them, again
    from the first until LONG_SECONDS are full (cached in `out`)."""
    wav, words_path = out / "long_stream.wav", out / "long_stream.json"
    if not wav.is_file():
        from bodyformer.data.espeak import Espeak, Voice

        engine, rate = Espeak(), 16000
        pieces, words, cursor, k = [], [], 0.0, 0
        while cursor < LONG_SECONDS:
            spoken = engine.synthesize(LONG_SENTENCES[k % len(LONG_SENTENCES)], Voice("en-us", rate=160), rate)
            words += [{"word": w.word.lower(), "start": round(cursor + w.start, 3), "end": round(cursor + w.end, 3)}
                      for w in spoken.words]
            pause = np.zeros(round(PAUSES[k % len(PAUSES)] * rate), np.float32)
            pieces += [spoken.audio, pause]
            cursor += spoken.seconds + len(pause) / rate
            k += 1
        audio = np.concatenate(pieces)
        sf.write(wav, np.round(np.clip(audio, -1, 1) * 32767).astype(np.int16), rate, subtype="PCM_16")
        words_path.write_text(json.dumps(words))
    pcm, rate = sf.read(wav, dtype="int16")
    return pcm, rate, json.loads(words_path.read_text())


def tiled(pcm: np.ndarray, rate: int, words: list[dict], seconds: float) -> tuple[np.ndarray, list[dict]]:
    """The stream laid end to end until `seconds`, its words shifted by whole copies."""
    copies, length = int(np.ceil(seconds * rate / len(pcm))), len(pcm) / rate
    return np.tile(pcm, copies), [{**w, "start": w["start"] + k * length, "end": w["end"] + k * length}
                                  for k in range(copies) for w in words]


def open_streams(server: Server) -> float:
    found = re.search(r"^bodyformer_live_streams_open\S* (\S+)$", server.get("/metrics")[1].decode(), re.MULTILINE)
    return float(found[1]) if found else 0.0


def live_round(server: Server, streams: int, pcm: np.ndarray, rate: int, words: list[dict]) -> dict:
    """`streams` streams of the clip at real-time pace, out of phase; a stream is on time when its first
    frame and its p95 are within lookahead + one chunk and it skipped no frame (one that fails counts as
    late). Memory: the server's peak RSS over the round, less its RSS before it, a stream."""
    results: list[tuple[float, float, float, bool]] = []  # first frame, p95, p95 after the frame's end, skipped
    failures: list[str] = []  # the gRPC codes of streams that ended in an error
    channel = grpc.insecure_channel(f"127.0.0.1:{server.grpc_port}")
    seconds = len(pcm) / rate
    from service.protos import gesture_pb2_grpc

    def stream(index: int) -> None:
        time.sleep(index * CHUNK / streams)  # streams out of phase, as independent speakers are
        times = LiveTimes(rate)
        try:
            _, status = read_responses(gesture_pb2_grpc.GestureServiceStub(channel).GenerateLive(
                live_requests(pcm, rate, words, times, seed=index, lookahead_seconds=LOOKAHEAD),
                timeout=seconds + 15), times)
            skipped = len(times.frames) != status.frames or max(times.frames) != status.frames - 1
        except grpc.RpcError as error:  # late past its deadline, or refused: its p95 over the frames it got
            skipped = True
            failures.append(error.code().name)
        if times.frames:
            latencies, strict = times.latencies(FPS), times.latencies_after_frame_end(FPS)
            results.append((float(latencies[0]), float(np.percentile(latencies, 95)),
                            float(np.percentile(strict, 95)), skipped))
        else:
            results.append((float("inf"), float("inf"), float("inf"), True))

    before = server.rss()
    server.peak_rss = 0
    threads = [threading.Thread(target=stream, args=(i,)) for i in range(streams)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    channel.close()
    peak = server.peak_rss
    while open_streams(server) > 0:  # streams given up on by their client end once their step is done
        time.sleep(0.5)
    first, p95, strict, skipped = (np.array([r[k] for r in results]) for k in range(4))
    bound = LOOKAHEAD + CHUNK
    return {"streams": streams, "on_time": int(((first <= bound) & (p95 <= bound) & ~skipped).sum()),
            "skipped": int(skipped.sum()),
            "worst_first_ms": 1000 * first.max(), "worst_p95_ms": 1000 * p95.max(), "median_p95_ms": 1000 * np.median(p95),
            "on_time_after_frame_end": int(((first <= bound) & (strict <= bound) & ~skipped).sum()),
            "worst_p95_after_frame_end_ms": 1000 * strict.max(),
            "rss_mib_per_stream": (peak - before) / 2**20 / streams,
            "failed": {code: failures.count(code) for code in sorted(set(failures))}}


class PartTimes:
    """Where one in-process live stream's time goes: each part's CPU seconds on the stream's thread
    (onnxruntime runs a session on its caller's thread with one intra-op thread), added up by wrapping
    the function that does it (the bench's own instrumentation; the runtime is unchanged). CPU time,
    not wall time: other work on the machine slows it far less."""

    PARTS = ("mel", "words", "modes", "encoder", "steps", "answer")

    def __init__(self) -> None:
        self.seconds = dict.fromkeys(self.PARTS, 0.0)

    def wrap(self, part: str, fn):
        def timed(*args, **kwargs):
            started = time.thread_time()
            try:
                return fn(*args, **kwargs)
            finally:
                self.seconds[part] += time.thread_time() - started
        return timed


class _TimedSession:
    def __init__(self, session, run) -> None:
        self._session, self.run = session, run

    def __getattr__(self, name: str):
        return getattr(self._session, name)


def live_costs(pcm: np.ndarray, rate: int, words: list[dict], minutes: float, context: int | None) -> dict:
    """One stream in process, its chunks fed as fast as it takes them (each word once its end is in), as
    the server's live thread feeds them: per chunk, the CPU milliseconds of each part, at the first
    minute and the last; the cost of a second of stream at minute 1 and at the last; the process's RSS
    then. `context`: the encoder context (None: the manifest's)."""
    import psutil

    import bodyformer.speech.streaming as streaming
    from bodyformer.runtime.model import GestureModel
    from bodyformer.runtime.sessions import limit_blas_threads
    from bodyformer.runtime.store import resolve_model
    from bodyformer.speech.words import Word

    pcm, words = tiled(pcm, rate, words, 60 * minutes)
    pcm = pcm[:int(60 * minutes * rate)]
    model = GestureModel(resolve_model("default"), **({} if context is None else {"encoder_context_frames": context}))
    model.load()
    limit_blas_threads(1)
    parts = PartTimes()
    streaming.log_mel = parts.wrap("mel", streaming.log_mel)
    streaming.speaking_modes = parts.wrap("modes", streaming.speaking_modes)
    text = model.featurizer.text_encoder
    text.encode_utterances = parts.wrap("words", text.encode_utterances)
    model._encoder = _TimedSession(model._encoder, parts.wrap("encoder", model._encoder.run))
    model.motion_chunk = parts.wrap("answer", model.motion_chunk)
    generation = model.live(rate, 1, 7, 1.0, LOOKAHEAD, 2)
    stepper = generation._decoder._decoder
    stepper.run = parts.wrap("steps", stepper.run)
    audio, step = pcm.astype(np.float32) / 32768, int(CHUNK * rate)
    pending = [Word(w["word"], w["start"], w["end"]) for w in words]
    per_chunk: list[tuple[float, dict]] = []  # each chunk's wall seconds and its parts'
    rss: dict[int, float] = {}
    process = psutil.Process()
    frames = 0
    for first in range(0, len(audio), step):
        before, started = dict(parts.seconds), time.thread_time()
        generation.add_audio(audio[first:first + step])
        while pending and pending[0].end <= (first + step) / rate:
            generation.add_word(pending.pop(0))
        for chunk in generation.advance():
            frames += chunk.rotations.shape[1]
        per_chunk.append((time.thread_time() - started, {k: parts.seconds[k] - before[k] for k in parts.PARTS}))
        minute = int(first / rate // 60)
        rss.setdefault(minute, process.memory_info().rss / 2**20)
    generation.end()
    for chunk in generation.advance():
        frames += chunk.rotations.shape[1]
    per_minute = int(60 / CHUNK)
    last = max(0, len(per_chunk) // per_minute - 1)

    def minute_figures(m: int) -> dict:
        chunks = per_chunk[m * per_minute:(m + 1) * per_minute]
        return {"ms_per_stream_second": 1000 * sum(c[0] for c in chunks) / (len(chunks) * CHUNK),
                "chunk_ms": 1000 * np.mean([c[0] for c in chunks]),
                "chunk_p95_ms": 1000 * np.percentile([c[0] for c in chunks], 95),
                **{f"{k}_ms": 1000 * np.mean([c[1][k] for c in chunks]) for k in parts.PARTS},
                "rss_mib": rss.get(m, float("nan"))}

    return {"minutes": minutes, "frames": frames, "first_minute": minute_figures(0), "last_minute": minute_figures(last),
            "last_minute_index": last + 1}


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
    parser.add_argument("--streams", default="1,8,16,32,48,64", help="live streams at once, each round ('' for none)")
    parser.add_argument("--long-minutes", type=float, default=10.0,
                        help="the in-process stream's length, for its cost over time (0: none)")
    parser.add_argument("--encoder-context-frames", default="manifest",
                        help="live windows' frames to compare, comma-separated: 'manifest' for the model's own, "
                             "a number to override it (issue 43)")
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
    """The long stream, for each encoder context asked for: its cost in process over --long-minutes, then
    rounds of --streams at real-time pace, the contexts' servers side by side, their rounds alternated so
    both see the same machine."""
    pcm, rate, words = long_stream(args.out)
    seconds = len(pcm) / rate
    contexts = [None if c == "manifest" else int(c) for c in args.encoder_context_frames.split(",")]

    def named(context: int | None) -> str:
        return "the manifest's encoder context" if context is None else f"encoder context {context} frames"

    if args.long_minutes > 0:
        print(f"one {args.long_minutes:g}-minute stream in process, fed as fast as it takes it; CPU ms on its thread")
        print("  a 100 ms chunk, mean ms:                         total  p95    "
              + "  ".join(f"{k:>7s}" for k in PartTimes.PARTS) + "   RSS MiB")
        for context in contexts:
            c = live_costs(pcm, rate, words, args.long_minutes, context)
            report.setdefault("live_cost", {})[named(context)] = c
            a, b = c["first_minute"], c["last_minute"]
            for label, m in (("minute 1", a), (f"minute {c['last_minute_index']}", b)):
                print(f"  {named(context) + ', ' + label:47s} {m['chunk_ms']:6.2f} {m['chunk_p95_ms']:6.2f} "
                      + "  ".join(f"{m[k + '_ms']:7.2f}" for k in PartTimes.PARTS) + f"   {m['rss_mib']:5.0f}")
            print(f"  {named(context)}: a second of stream costs {a['ms_per_stream_second']:.1f} ms at minute 1, "
                  f"{b['ms_per_stream_second']:.1f} ms at minute {c['last_minute_index']} "
                  f"({b['ms_per_stream_second'] / a['ms_per_stream_second']:.2f}x)", flush=True)
    if not args.streams:
        return
    print(f"live streams, real time, the long stream ({seconds:.1f} s, {len(words)} words), lookahead "
          f"{LOOKAHEAD:g} s, {CHUNK * 1000:.0f} ms chunks (on time: first frame and p95 within "
          f"{1000 * (LOOKAHEAD + CHUNK):.0f} ms of the chunk that carried the frame's audio, no frame skipped; in "
          "brackets, of the frame's end in real time, up to 50 ms earlier; load: the machine's 1-minute load "
          "average after the round, 2 of it this bench's own at most)")
    servers = {}
    held = dict.fromkeys(contexts, 0)
    try:
        for context in contexts:
            flags = ("--live-encoder-context-frames", str(context)) if context is not None else ()
            servers[context] = Server(store, args.out / f"serve-live-{context or 'manifest'}.log", args.clients, 2,
                                      ("--max-live-streams", "256", *flags))
        for server in servers.values():
            server.wait_ready()
        for streams in (int(s) for s in args.streams.split(",")):
            for context, server in servers.items():
                figures = live_round(server, streams, pcm, rate, words)
                figures["context"], figures["load"] = context, os.getloadavg()[0]
                report["live"].append(figures)
                print(f"  {streams:3d} streams, {named(context)}: {figures['on_time']:3d} on time, "
                      f"{figures['skipped']} skipped or failed; worst first frame {figures['worst_first_ms']:6.0f} ms, "
                      f"worst p95 {figures['worst_p95_ms']:6.0f} ms, median p95 {figures['median_p95_ms']:6.0f} ms "
                      f"({figures['on_time_after_frame_end']} on time, worst p95 "
                      f"{figures['worst_p95_after_frame_end_ms']:6.0f} ms); RSS {figures['rss_mib_per_stream']:.1f} "
                      f"MiB a stream; load {figures['load']:.1f}"
                      + "".join(f"; {n} ended {code}" for code, n in figures["failed"].items()), flush=True)
                if figures["on_time"] == streams:
                    held[context] = max(held[context], streams)
    finally:
        for server in servers.values():
            server.stop()
    report["most_live_streams_on_time"] = {named(c): n for c, n in held.items()}
    for context, n in held.items():
        print(f"  most live streams held, every one on time, {named(context)}: {n}")


if __name__ == "__main__":
    main()
