"""Load test of the real server: REST with locust, gRPC with ghz, thresholds that fail the run.

    .venv/bin/python bench/load/run_load_test.py            # the full run (make load-test)
    .venv/bin/python bench/load/run_load_test.py --quick    # a short one, ~1 min

It starts `bodyformer serve` as its own process on free loopback ports (so its RSS is the
server's alone), with the default model of model_store/ (the repository ships model_store/demo)
or the store --model-store names. Then, per transport:

- sustained: C = max_concurrent_generations clients sending back to back (a closed loop at
  the server's capacity) for 5 s and 15 s clips at N = 1 and N = 4; must see zero errors and
  a p95 latency under the bound;
- overload: 2C clients offering twice the sustained rate; the only failures allowed are 429
  (REST) / RESOURCE_EXHAUSTED (gRPC), some requests must still succeed, and the server must
  stay up and ready;
- live: 4 GenerateLive streams at real-time pace (100 ms chunks, lookahead 0.5 s); each one's first
  frame and p95 latency after a frame's audio must be within lookahead + 100 ms;
- memory: the server's RSS after a warm-up and after everything; growth under a bound.

It prints a table and writes results.json under --out (default build/load/). Exit status 1
when any threshold fails. Needs locust (pip) and ghz (bench/load/install-ghz.sh; --no-grpc or
a missing ghz skips gRPC with a note).
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from dataclasses import asdict, dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))
from payload import CLIPS, median, solo_requests  # noqa: E402
PYTHON = Path(sys.executable)
VENV_BIN = PYTHON.parent
LOCUSTFILE = HERE / "locustfile.py"
GHZ_CONFIG = HERE / "ghz.json"
MIB = 1024 * 1024


# --- the server ---------------------------------------------------------------------------
def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def default_store() -> Path | None:
    """model_store/ when it holds a loadable model version (not only text encoders)."""
    store = ROOT / "model_store"
    found = [p for p in store.glob("*/*/model.json") if p.parts[-3] != "text-encoders"]
    return store if found else None


NO_MODEL = ("model_store/ has no model, only text encoders: restore the one the repository ships "
            "(git checkout -- model_store/demo), export one (bodyformer export), or pass --model-store")


class Server:
    """`bodyformer serve` in a child process, on free loopback ports."""

    def __init__(self, store: Path, log_path: Path, max_concurrent: int, inference_threads: int,
                 flags: tuple[str, ...] = ()) -> None:
        """`flags`: more `bodyformer serve` flags (bench/engine_bench.py's --step-engine)."""
        self.port, self.grpc_port = free_port(), free_port()
        self.max_concurrent, self.inference_threads = max_concurrent, inference_threads
        self.base = f"http://127.0.0.1:{self.port}"
        command = [str(VENV_BIN / "bodyformer"), "serve", "--host", "127.0.0.1", "--port", str(self.port),
                   "--grpc-host", "127.0.0.1", "--grpc-port", str(self.grpc_port), "--model-store", str(store),
                   "--max-concurrent", str(max_concurrent), "--inference-threads", str(inference_threads),
                   "--log-level", "WARNING", *flags]
        self._log = open(log_path, "wb")
        env = {k: v for k, v in os.environ.items() if not k.startswith("BODYFORMER_")}
        self.process = subprocess.Popen(command, cwd=ROOT, stdout=self._log, stderr=subprocess.STDOUT, env=env)
        import psutil
        self.ps = psutil.Process(self.process.pid)
        self.peak_rss = 0
        self._sampling = threading.Event()
        self._sampler = threading.Thread(target=self._sample, daemon=True)
        self._sampler.start()

    def _sample(self) -> None:
        while not self._sampling.wait(0.1):
            try:
                self.peak_rss = max(self.peak_rss, self.ps.memory_info().rss)
            except Exception:  # the process ended
                return

    def cpu_seconds(self) -> float:
        """User and system CPU time the server process has used."""
        times = self.ps.cpu_times()
        return times.user + times.system

    def rss(self) -> int:
        return self.ps.memory_info().rss

    def alive(self) -> bool:
        return self.process.poll() is None

    def get(self, path: str, timeout: float = 10) -> tuple[int, bytes]:
        try:
            with urllib.request.urlopen(self.base + path, timeout=timeout) as response:
                return response.status, response.read()
        except urllib.error.HTTPError as error:
            return error.code, error.read()
        except OSError:
            return 0, b""

    def wait_ready(self, timeout: float = 180) -> None:
        deadline = time.monotonic() + timeout
        while self.get("/v2/health/ready", 2)[0] != 200:
            if not self.alive():
                raise RuntimeError(f"the server exited ({self.process.returncode}); see {self._log.name}")
            if time.monotonic() > deadline:
                raise RuntimeError(f"the server was not ready in {timeout:.0f} s; see {self._log.name}")
            time.sleep(0.2)

    def model_info(self) -> dict:
        return json.loads(self.get("/v1/models/default")[1])

    def stop(self) -> int | None:
        self._sampling.set()
        if self.alive():
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(30)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._log.close()
        return self.process.returncode


# --- results ------------------------------------------------------------------------------
@dataclass
class Result:
    transport: str  # REST | gRPC
    kind: str  # sustained | overload | warmup
    clip: str
    samples: int
    clients: int
    seconds: float
    ok: int = 0
    rejected: int = 0  # 429 / RESOURCE_EXHAUSTED
    errors: int = 0  # anything else
    rps: float = 0.0  # successful requests per second
    p50_ms: float = 0.0
    p95_ms: float = 0.0
    error_kinds: dict = field(default_factory=dict)
    failures: list = field(default_factory=list)  # threshold checks that failed

    @property
    def passed(self) -> bool:
        return not self.failures


# --- REST: locust ------------------------------------------------------------------------
def run_locust(server: Server, clip: str, samples: int, users: int, seconds: float, out: Path,
               overload: bool = False, user_rps: float = 0.0, kind: str | None = None) -> Result:
    kind = kind or ("overload" if overload else "sustained")
    prefix = out / f"locust-{kind}-{clip}-n{samples}"
    env = {**os.environ, "LOAD_CLIP": clip, "LOAD_SAMPLES": str(samples), "LOAD_OVERLOAD": "1" if overload else "0",
           "LOAD_USER_RPS": str(user_rps), "PYTHONWARNINGS": "ignore"}
    command = [str(VENV_BIN / "locust"), "-f", str(LOCUSTFILE), "--headless", "--host", server.base,
               "-u", str(users), "-r", str(users), "-t", f"{max(1, round(seconds))}s", "--stop-timeout", "60",
               "--csv", str(prefix), "--only-summary", "--loglevel", "WARNING", "--exit-code-on-error", "0"]
    completed = subprocess.run(command, env=env, cwd=ROOT, capture_output=True, text=True, timeout=seconds + 180)
    (prefix.parent / f"{prefix.name}.log").write_text(completed.stdout + completed.stderr)
    result = Result("REST", kind, clip, samples, users, seconds)
    stats = {row["Name"]: row for row in csv.DictReader(open(f"{prefix}_stats.csv"))}
    name = f"generate {clip} N={samples}"
    row = stats.get(name)
    if row is None and not stats.get(f"{name} 429"):
        result.errors = 1
        result.error_kinds = {"locust ran no request": 1}
        result.failures.append(f"locust failed: {completed.stderr[-500:]}")
        return result
    if row is not None:
        result.errors = int(row["Failure Count"])
        result.ok = int(row["Request Count"]) - result.errors
        result.p50_ms, result.p95_ms = float(row["50%"]), float(row["95%"])
    rejected = stats.get(f"{name} 429")
    result.rejected = int(rejected["Request Count"]) if rejected else 0
    for failure in csv.DictReader(open(f"{prefix}_failures.csv")):
        result.error_kinds[failure["Error"][:120]] = int(failure["Occurrences"])
    result.rps = result.ok / seconds
    return result


# --- gRPC: ghz ----------------------------------------------------------------------------
def find_ghz() -> str | None:
    local = HERE / "bin" / "ghz"
    return str(local) if local.exists() else shutil.which("ghz")


def build_protoset(out: Path) -> Path:
    """The descriptor set ghz needs: Python servers' reflection does not resolve method symbols."""
    from grpc_tools import protoc

    path = out / "gesture.protoset"
    include = Path(protoc.__file__).parent / "_proto"
    code = protoc.main(["grpc_tools.protoc", f"-I{ROOT / 'proto'}", f"-I{include}", f"--descriptor_set_out={path}",
                        "--include_imports", "bodyformer/v1/gesture.proto"])
    if code != 0:
        raise RuntimeError(f"protoc failed ({code})")
    return path


def grpc_message(clip: str, samples: int, out: Path) -> Path:
    """A serialized GenerateRequest for ghz --binary-file."""
    from service.grpc_server import pb

    wav, words = CLIPS[clip]
    request = pb.GenerateRequest(model="default", audio=wav.read_bytes(), num_samples=samples, seed=7,
                                 words=[pb.Word(**w) for w in json.loads(words.read_text())])
    path = out / f"generate-{clip}-n{samples}.bin"
    path.write_bytes(request.SerializeToString())
    return path


def run_ghz(ghz: str, server: Server, protoset: Path, clip: str, samples: int, clients: int, seconds: float,
            out: Path, rps: float = 0.0, kind: str = "sustained") -> Result:
    report = out / f"ghz-{kind}-{clip}-n{samples}.json"
    command = [ghz, "--config", str(GHZ_CONFIG), "--protoset", str(protoset),
               "--binary-file", str(grpc_message(clip, samples, out)), "--concurrency", str(clients),
               "--duration", f"{seconds:g}s", "--output", str(report), "--format", "json",
               f"127.0.0.1:{server.grpc_port}"]
    if rps > 0:
        command[1:1] = ["--rps", str(max(1, round(rps)))]
    completed = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=seconds + 180)
    result = Result("gRPC", kind, clip, samples, clients, seconds)
    if not report.exists() or report.stat().st_size == 0:
        result.errors = 1
        result.failures.append(f"ghz failed ({completed.returncode}): {(completed.stderr or completed.stdout)[-500:]}")
        return result
    summary = json.loads(report.read_text())
    codes = summary.get("statusCodeDistribution") or {}
    result.ok = codes.get("OK", 0)
    result.rejected = codes.get("ResourceExhausted", 0)
    result.errors = sum(n for code, n in codes.items() if code not in ("OK", "ResourceExhausted"))
    result.error_kinds = {k[:120]: v for k, v in (summary.get("errorDistribution") or {}).items()
                          if "ResourceExhausted" not in k and "RESOURCE_EXHAUSTED" not in k}
    if result.errors == 0:
        result.error_kinds = {}
    # ghz's latencies include the rejected calls; the sustained runs have none
    latencies = {round(d["percentage"]): d["latency"] / 1e6 for d in summary.get("latencyDistribution") or []}
    result.p50_ms, result.p95_ms = latencies.get(50, 0.0), latencies.get(95, 0.0)
    result.rps = result.ok / (summary.get("total", seconds * 1e9) / 1e9)
    return result


# --- thresholds ---------------------------------------------------------------------------
@dataclass
class Thresholds:
    p95_factor: float = 4.0  # p95 under load <= factor x solo p50 x queue depth (C / inference threads) ...
    p95_floor_ms: float = 2000.0  # ... but never less than this, on a noisy box
    p95_cap_ms: float = 60000.0  # and never more than this, whatever the solo latency
    rss_growth_mib: float = 150.0  # server RSS, after warm-up vs after everything


def p95_bound(solo_p50_ms: float, server: Server, t: Thresholds) -> float:
    depth = math.ceil(server.max_concurrent / server.inference_threads)
    return min(t.p95_cap_ms, max(t.p95_floor_ms, t.p95_factor * solo_p50_ms * depth))


def check_sustained(result: Result, bound_ms: float) -> None:
    if result.errors or result.rejected:
        result.failures.append(f"{result.errors} errors and {result.rejected} rejections at a sustained load "
                               f"(none allowed): {result.error_kinds}")
    if result.ok == 0:
        result.failures.append("no request succeeded")
    elif result.p95_ms > bound_ms:
        result.failures.append(f"p95 {result.p95_ms:.0f} ms over the bound {bound_ms:.0f} ms")


def check_overload(result: Result, server: Server) -> None:
    if result.errors:
        result.failures.append(f"{result.errors} failures other than 429 / RESOURCE_EXHAUSTED: {result.error_kinds}")
    if result.ok == 0:
        result.failures.append("no request succeeded under overload")
    if not server.alive():
        result.failures.append(f"the server died (exit {server.process.returncode})")
    elif server.get("/v2/health/ready")[0] != 200:
        result.failures.append("the server is not ready after the overload")


def solo_latency(server: Server, clip: str, samples: int, count: int = 3) -> float:
    """One client, one request after another: the warm-up, and the p50 the p95 bound scales from."""
    return median(solo_requests(server.base, clip, samples, count))


# --- the whole run -----------------------------------------------------------------------
@dataclass
class Plan:
    scenarios: list  # (clip, samples)
    sustained_seconds: float
    overload: list  # (clip, samples)
    overload_seconds: float
    warmup_requests: int
    grpc: bool = True
    live_streams: int = 4  # GenerateLive streams at real-time pace at once, every one on time; 0 skips


FULL = Plan([("5s", 1), ("5s", 4), ("15s", 1), ("15s", 4)], 20, [("5s", 4), ("15s", 1)], 15, 5)
QUICK = Plan([("5s", 1), ("15s", 4)], 6, [("5s", 4)], 6, 3)


def run(plan: Plan, out: Path, store: Path | None = None, max_concurrent: int = 4, inference_threads: int = 2,
        thresholds: Thresholds | None = None, log=print) -> dict:
    thresholds = thresholds or Thresholds()
    which = "given"
    if store is None:
        store, which = default_store(), "model_store/ (default model)"
    if store is None:
        raise SystemExit(NO_MODEL)
    out.mkdir(parents=True, exist_ok=True)
    ghz = find_ghz() if plan.grpc else None
    server = Server(store, out / "server.log", max_concurrent, inference_threads)
    results: list[Result] = []
    try:
        server.wait_ready()
        info = server.model_info()
        model = f"{info.get('name')} v{info.get('version')} ({which}; training data: {info.get('training_data')})"
        log(f"model: {model}")
        log(f"server pid {server.process.pid}: REST {server.port}, gRPC {server.grpc_port}, "
            f"max_concurrent_generations={max_concurrent}, inference_threads={inference_threads}")
        # warm-up: every clip and N once, alone; its p50 sets the p95 bounds
        solo = {}
        for clip, samples in dict.fromkeys(plan.scenarios + plan.overload):
            solo[clip, samples] = solo_latency(server, clip, samples, plan.warmup_requests)
            log(f"warm-up {clip} N={samples}: {plan.warmup_requests} requests, p50 {solo[clip, samples]:.0f} ms")
        rss_before = server.rss()
        bounds = {key: p95_bound(p50, server, thresholds) for key, p50 in solo.items()}
        protoset = build_protoset(out) if ghz else None
        sustained_rps = {}
        for clip, samples in plan.scenarios:
            result = run_locust(server, clip, samples, max_concurrent, plan.sustained_seconds, out)
            check_sustained(result, bounds[clip, samples])
            results.append(result)
            sustained_rps["REST", clip, samples] = result.rps
            log(_line(result))
            if ghz:
                result = run_ghz(ghz, server, protoset, clip, samples, max_concurrent, plan.sustained_seconds, out)
                check_sustained(result, bounds[clip, samples])
                results.append(result)
                sustained_rps["gRPC", clip, samples] = result.rps
                log(_line(result))
        for clip, samples in plan.overload:
            rate = sustained_rps.get(("REST", clip, samples)) or 1000 / max(solo[clip, samples], 1)
            # 2x the clients, offering 2x the sustained rate (each client paces itself)
            result = run_locust(server, clip, samples, 2 * max_concurrent, plan.overload_seconds, out,
                                overload=True, user_rps=2 * rate / (2 * max_concurrent))
            check_overload(result, server)
            results.append(result)
            log(_line(result))
            if ghz:
                rate = sustained_rps.get(("gRPC", clip, samples)) or rate
                result = run_ghz(ghz, server, protoset, clip, samples, 2 * max_concurrent, plan.overload_seconds,
                                 out, rps=2 * rate, kind="overload")
                check_overload(result, server)
                results.append(result)
                log(_line(result))
        if plan.live_streams:
            result = run_live(server, plan.live_streams)
            results.append(result)
            log(_line(result))
        time.sleep(1)  # let the last answers' buffers go
        rss_after = server.rss() if server.alive() else 0
        memory = {"rss_before_mib": rss_before / MIB, "rss_after_mib": rss_after / MIB,
                  "peak_rss_mib": server.peak_rss / MIB, "growth_mib": (rss_after - rss_before) / MIB,
                  "bound_mib": thresholds.rss_growth_mib}
        memory_failures = []
        if not server.alive():
            memory_failures.append("the server died")
        elif memory["growth_mib"] > thresholds.rss_growth_mib:
            memory_failures.append(f"RSS grew {memory['growth_mib']:.0f} MiB (bound {thresholds.rss_growth_mib:.0f})")
    finally:
        code = server.stop()
    report = {"model": model, "ghz": ghz, "max_concurrent_generations": max_concurrent,
              "inference_threads": inference_threads, "solo_p50_ms": {f"{c} N={n}": v for (c, n), v in solo.items()},
              "p95_bounds_ms": {f"{c} N={n}": v for (c, n), v in bounds.items()},
              "results": [{**asdict(r), "passed": r.passed} for r in results], "memory": memory,
              "memory_failures": memory_failures, "server_exit": code,
              "passed": all(r.passed for r in results) and not memory_failures}
    (out / "results.json").write_text(json.dumps(report, indent=2))
    return report


def run_live(server: Server, streams: int) -> Result:
    """`streams` GenerateLive calls at real-time pace (bench/engine_bench.py's live round, the 5 s clip in
    100 ms chunks): each one's first frame and p95 latency must be within lookahead + 100 ms."""
    sys.path.insert(0, str(HERE.parent))
    from engine_bench import CHUNK, LOOKAHEAD, live_round, short_clip

    started = time.monotonic()
    figures = live_round(server, streams, *short_clip())
    result = Result("live", "realtime", "5s", 1, streams, time.monotonic() - started, ok=figures["on_time"],
                    errors=streams - figures["on_time"], p50_ms=figures["median_p95_ms"],
                    p95_ms=figures["worst_p95_ms"])
    if figures["on_time"] < streams:
        result.failures.append(f"{streams - figures['on_time']} of {streams} live streams late (first frame or p95 "
                               f"over {1000 * (LOOKAHEAD + CHUNK):.0f} ms; worst first frame "
                               f"{figures['worst_first_ms']:.0f} ms)")
    return result


def _line(r: Result) -> str:
    state = "ok" if r.passed else "FAIL: " + "; ".join(r.failures)
    return (f"{r.transport:4} {r.kind:9} {r.clip:>3} N={r.samples} x{r.clients}: {r.ok} ok, {r.rejected} rejected, "
            f"{r.errors} errors, {r.rps:.2f} req/s, p50 {r.p50_ms:.0f} ms, p95 {r.p95_ms:.0f} ms  {state}")


def table(report: dict) -> str:
    bounds = report["p95_bounds_ms"]
    head = ("transport", "scenario", "clip", "N", "clients", "ok req/s", "p50 ms", "p95 ms", "p95 bound",
            "ok", "429/RE", "errors", "result")
    rows = [head]
    for r in report["results"]:
        key = "{} N={}".format(r["clip"], r["samples"])
        bound = f"{bounds[key]:.0f}" if r["kind"] == "sustained" else "-"
        rows.append((r["transport"], r["kind"], r["clip"], str(r["samples"]), str(r["clients"]), f"{r['rps']:.2f}",
                     f"{r['p50_ms']:.0f}", f"{r['p95_ms']:.0f}", bound, str(r["ok"]), str(r["rejected"]),
                     str(r["errors"]), "pass" if r["passed"] else "FAIL"))
    widths = [max(len(row[i]) for row in rows) for i in range(len(head))]
    lines = ["  ".join(cell.rjust(w) if i >= 3 else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths)))
             for row in rows]
    lines.insert(1, "-" * len(lines[0]))
    m = report["memory"]
    lines.append(f"server RSS: {m['rss_before_mib']:.0f} MiB after warm-up, {m['rss_after_mib']:.0f} MiB at the end "
                 f"(growth {m['growth_mib']:+.0f} MiB, bound {m['bound_mib']:.0f}), peak {m['peak_rss_mib']:.0f} MiB"
                 + ("" if not report["memory_failures"] else "  FAIL: " + "; ".join(report["memory_failures"])))
    lines.append(f"model: {report['model']}")
    if not report["ghz"]:
        lines.append("gRPC: skipped (no ghz: bash bench/load/install-ghz.sh)")
    lines.append("PASSED" if report["passed"] else "FAILED")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="the short version (CI): fewer scenarios, 6 s each")
    parser.add_argument("--seconds", type=float, help="seconds per sustained scenario (full: 20)")
    parser.add_argument("--model-store", type=Path, help="default: model_store/ (it ships model_store/demo)")
    parser.add_argument("--max-concurrent", type=int, default=4, help="the server's max_concurrent_generations")
    parser.add_argument("--inference-threads", type=int, default=2)
    parser.add_argument("--no-grpc", action="store_true", help="skip the ghz scenarios")
    parser.add_argument("--live-streams", type=int, help="GenerateLive streams at once (default 4; 0 skips)")
    parser.add_argument("--rss-growth-mib", type=float, default=Thresholds.rss_growth_mib)
    parser.add_argument("--p95-factor", type=float, default=Thresholds.p95_factor)
    parser.add_argument("--out", type=Path, default=ROOT / "build" / "load")
    args = parser.parse_args(argv)
    plan = QUICK if args.quick else FULL
    if args.seconds:
        plan.sustained_seconds = plan.overload_seconds = args.seconds
    plan.grpc = not args.no_grpc
    if args.live_streams is not None:
        plan.live_streams = args.live_streams
    if plan.grpc and not find_ghz():
        print("ghz not found: gRPC scenarios skipped (bash bench/load/install-ghz.sh)", file=sys.stderr)
    thresholds = Thresholds(p95_factor=args.p95_factor, rss_growth_mib=args.rss_growth_mib)
    report = run(plan, args.out, args.model_store, args.max_concurrent, args.inference_threads, thresholds)
    print()
    print(table(report))
    print(f"(details: {args.out / 'results.json'})")
    return 0 if report["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
