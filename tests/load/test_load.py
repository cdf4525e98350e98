"""The short load test (CI): the real server in its own process, locust over REST and ghz over
gRPC, the thresholds of bench/load/run_load_test.py (`make load-test` is the full run).

One server (tiny random model, max_concurrent_generations=4, 2 inference threads) for the
module; the tests run in order and the memory check comes last. gRPC needs ghz: found in
bench/load/bin/ or on PATH, else installed by bench/load/install-ghz.sh when Go is there,
else those tests fail. About 45 s in all.
"""
from __future__ import annotations

import importlib.util
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

# locust runs in its own process: never import it here (gevent would monkey-patch pytest's process)
if importlib.util.find_spec("locust") is None or importlib.util.find_spec("psutil") is None:
    pytest.fail("needs locust and psutil, which `make test` installs (the test extra)", pytrace=False)

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench" / "load"))
import run_load_test as load  # noqa: E402
from modelkit import export_random_model  # noqa: E402

SECONDS = 5.0
CONCURRENT, THREADS = 4, 2
# generous on a shared 2-core box: p95 <= 8 x solo p50 x queue depth, at least 5 s
THRESHOLDS = load.Thresholds(p95_factor=8.0, p95_floor_ms=5000.0, rss_growth_mib=150.0)


@pytest.fixture(scope="module")
def out(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("load")


def tiny_store(directory: Path) -> Path:
    """A store with one tiny random-weights model, "demo", beside the committed text encoders."""
    store = directory / "model_store"
    store.mkdir(parents=True, exist_ok=True)
    (store / "text-encoders").symlink_to(ROOT / "model_store" / "text-encoders", target_is_directory=True)
    export_random_model(store / "demo" / "1", name="demo")
    return store


def test_without_a_model_the_run_stops_and_says_how_to_get_one(tmp_path, monkeypatch):
    monkeypatch.setattr(load, "default_store", lambda: None)
    with pytest.raises(SystemExit) as stopped:
        load.run(load.QUICK, tmp_path / "out")
    assert "no model" in str(stopped.value) and "model_store/demo" in str(stopped.value)
    assert "\n" not in str(stopped.value) and not (tmp_path / "out").exists()


@pytest.fixture(scope="module")
def server(out: Path):
    store = tiny_store(out)
    live = load.Server(store, out / "server.log", CONCURRENT, THREADS)
    try:
        live.wait_ready()
        yield live
    finally:
        live.stop()
        print((out / "server.log").read_text()[-3000:])


@pytest.fixture(scope="module")
def solo(server) -> dict:
    """Warm-up, one client: the p50 the p95 bounds scale from, and the RSS after it."""
    p50 = {}
    for clip, samples in (("5s", 1), ("15s", 4), ("5s", 4)):
        p50[clip, samples] = load.solo_latency(server, clip, samples, count=3)
    p50["rss"] = server.rss()
    return p50


@pytest.fixture(scope="module")
def ghz(out) -> str:
    found = load.find_ghz()
    if not found and shutil.which("go"):
        installed = subprocess.run(["bash", str(ROOT / "bench/load/install-ghz.sh")], capture_output=True,
                                   text=True, timeout=300)
        found = load.find_ghz() if installed.returncode == 0 else None
    if not found:
        pytest.fail("no ghz: `make test` builds it with bench/load/install-ghz.sh, which needs Go", pytrace=False)
    return found


@pytest.fixture(scope="module")
def protoset(out) -> Path:
    return load.build_protoset(out)


def _assert_passed(result: load.Result) -> None:
    print(load._line(result))
    assert result.passed, load._line(result)


def test_rest_sustained(server, solo, out):
    result = load.run_locust(server, "5s", 1, CONCURRENT, SECONDS, out)
    load.check_sustained(result, load.p95_bound(solo["5s", 1], server, THRESHOLDS))
    _assert_passed(result)


def test_grpc_sustained_15s_n4(server, solo, ghz, protoset, out):
    result = load.run_ghz(ghz, server, protoset, "15s", 4, CONCURRENT, SECONDS, out)
    load.check_sustained(result, load.p95_bound(solo["15s", 4], server, THRESHOLDS))
    _assert_passed(result)


def test_live_streams_at_real_time_pace_are_on_time(server):
    """4 GenerateLive streams at once, speech in real time: every one's first frame and p95 latency
    within lookahead + 100 ms of the frame's audio."""
    _assert_passed(load.run_live(server, 4))


def test_rest_overload(server, solo, out):
    """2x the clients, offering 2x the rate one client alone gets per slot: only 429s beyond."""
    rate = CONCURRENT * 1000 / solo["5s", 4]
    result = load.run_locust(server, "5s", 4, 2 * CONCURRENT, SECONDS, out, overload=True,
                             user_rps=2 * rate / (2 * CONCURRENT))
    load.check_overload(result, server)
    _assert_passed(result)
    assert result.rejected > 0, "2x overload, yet no 429: the concurrency limit did not act"


def test_grpc_overload(server, solo, ghz, protoset, out):
    rate = CONCURRENT * 1000 / solo["5s", 1]
    result = load.run_ghz(ghz, server, protoset, "5s", 1, 2 * CONCURRENT, SECONDS, out, rps=2 * rate, kind="overload")
    load.check_overload(result, server)
    _assert_passed(result)


def test_memory_after_load(server, solo):
    """Last: the server is up and its RSS grew less than the bound since the warm-up."""
    assert server.alive() and server.get("/v2/health/ready")[0] == 200
    growth = (server.rss() - solo["rss"]) / load.MIB
    print(f"server RSS {solo['rss'] / load.MIB:.0f} -> {server.rss() / load.MIB:.0f} MiB, peak {server.peak_rss / load.MIB:.0f}")
    assert growth < THRESHOLDS.rss_growth_mib, f"RSS grew {growth:.0f} MiB"
