"""The image, built from the Dockerfile and run for real with podman, the way a machine without a
registry builds it: a Python base made from Debian's packages (deploy/image/debian-base.sh,
mmdebstrap), the wheels made on this host (deploy/image/wheelhouse.sh, at the versions this
environment tested), then `podman build` with no network at all. The container runs as the Helm
chart runs it (its ConfigMap's settings and container ports, published on the loopback) and is
checked from outside: its own HEALTHCHECK and /v2/health/ready, a REST BVH (the bytes this
environment's `bodyformer generate` writes), gRPC health and ListModels, the user, no torch, every
file of the packages, SIGTERM with a request in flight, and another store mounted read-only.

The base tarball and the wheelhouse are cached in ~/.cache/bodyformer/image ($XDG_CACHE_HOME), each
keyed on what makes it; the image is built afresh every run (no layer cache: the sources as they
are) and removed after. The run prints the image's size, its start-up time to ready and its RSS
after the first request. podman and mmdebstrap come from deploy/install-tools.sh (make test).
"""
from __future__ import annotations

import hashlib
import io
import itertools
import os
import re
import shutil
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
import zipfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import grpc
import httpx
import numpy as np
import pytest
import soundfile as sf
from grpc_health.v1 import health_pb2, health_pb2_grpc

from bodyformer.motion import read_bvh
from deploykit import ROOT, VENV_BIN, by_kind, documents, export_model, free_port, helm_template, tool

# Only this file is podman's configuration (see it for why each setting)
PODMAN_ENV = {**os.environ, "CONTAINERS_CONF": str(Path(__file__).with_name("containers.conf"))}
CACHE = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "bodyformer" / "image"
IMAGE = "localhost/bodyformer:test"
BASE = "localhost/bodyformer-test-base"
SPEECH, WORDS = ROOT / "examples" / "speech.wav", ROOT / "examples" / "speech_words.json"
NAMES = (f"bodyformer-test-{os.getpid()}-{n}" for n in itertools.count())


def podman(*args: str, timeout: float = 120, check: bool = True) -> subprocess.CompletedProcess:
    result = subprocess.run([tool("podman"), *args], env=PODMAN_ENV, capture_output=True, text=True, timeout=timeout)
    if check:
        assert result.returncode == 0, f"podman {' '.join(args)}:\n{result.stdout[-4000:]}\n{result.stderr[-4000:]}"
    return result


def script(*args: str | Path, timeout: float) -> None:
    """One of deploy/image/'s scripts, with this environment's Python."""
    result = subprocess.run(["bash", *map(str, args)], cwd=ROOT, env={**os.environ, "PYTHON": sys.executable},
                            capture_output=True, text=True, timeout=timeout)
    assert result.returncode == 0, f"{args}:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"


def remove(path: Path) -> None:
    if path.is_dir():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)


def cached(name: str, inputs: list[bytes], make: Callable[[Path], None]) -> Path:
    """CACHE/<stem>-<key><suffix>, made by `make` if missing; the key is a hash of `inputs`. One of
    each is kept: a new key removes the old one (a base is 135 MB, a wheelhouse 200 MB)."""
    stem, dot, suffix = name.partition(".")
    key = hashlib.sha256(b"\0".join(inputs)).hexdigest()[:16]
    path = CACHE / f"{stem}-{key}{dot}{suffix}"
    if not path.exists():
        CACHE.mkdir(parents=True, exist_ok=True)
        for old in CACHE.glob(f"{stem}-*"):
            remove(old)
        # made beside it and renamed, so an interrupted run leaves no half-made one behind; the
        # suffix stays last, as mmdebstrap picks its output format from it
        partial = CACHE / f".{stem}-{key}.partial{dot}{suffix}"
        remove(partial)
        make(partial)
        partial.rename(path)
    return path


def base_image() -> str:
    """The Debian base, imported into podman as BASE:<its key>."""
    tool("mmdebstrap")
    maker = ROOT / "deploy" / "image" / "debian-base.sh"
    tarball = cached("debian-base.tar", [maker.read_bytes()], lambda out: script(maker, out, timeout=900))
    tag = f"{BASE}:{tarball.stem.rsplit('-', 1)[1]}"
    if podman("image", "exists", tag, check=False).returncode != 0:
        for old in podman("images", "--format", "{{.Repository}}:{{.Tag}}", BASE).stdout.split():
            podman("rmi", old, check=False)
        podman("import", "--quiet", str(tarball), tag, timeout=300)
    return tag


def wheelhouse(scratch: Path) -> Path:
    """The wheels at the versions this environment has (hence tested): its pip freeze constrains them."""
    frozen = subprocess.run([sys.executable, "-m", "pip", "freeze", "--exclude-editable"],
                            capture_output=True, text=True, check=True).stdout
    pins = "".join(f"{line}\n" for line in sorted(frozen.splitlines())
                   if "==" in line and not line.lower().startswith("bodyformer=="))
    constraints = scratch / "constraints.txt"
    constraints.write_text(pins)
    maker = ROOT / "deploy" / "image" / "wheelhouse.sh"
    return cached("wheelhouse", [maker.read_bytes(), (ROOT / "pyproject.toml").read_bytes(), pins.encode()],
                  lambda out: script(maker, out, "--constraint", constraints, timeout=900))


@pytest.fixture(scope="module")
def figures(request) -> Iterator[dict[str, str]]:
    """What the run measured, printed as one line at the end of the module's tests."""
    measured: dict[str, str] = {}
    yield measured
    if measured:
        line = "the image (tests/deploy/test_image.py): " + ", ".join(f"{k} {v}" for k, v in measured.items())
        reporter = request.config.pluginmanager.get_plugin("terminalreporter")
        capture = request.config.pluginmanager.get_plugin("capturemanager")
        if reporter and capture:
            with capture.global_and_fixture_disabled():  # on the terminal, not in the captured output
                reporter.ensure_newline()
                reporter.write_line(line)
        else:
            print(line)


@pytest.fixture(scope="module")
def image(tmp_path_factory, figures) -> Iterator[str]:
    tool("podman")
    base = base_image()
    wheels = wheelhouse(tmp_path_factory.mktemp("wheelhouse"))
    # --network none: pip reaches no index, so the build must take everything from the wheelhouse;
    # --layers=false: nothing cached from an earlier build; --format docker: OCI images drop HEALTHCHECK
    build = podman("build", "--format", "docker", "--network", "none", "--layers=false",
                   "--build-arg", f"PYTHON_IMAGE={base}", "--build-context", f"wheelhouse={wheels}",
                   "--tag", IMAGE, str(ROOT), timeout=1500, check=False)
    assert build.returncode == 0, f"podman build failed:\n{build.stdout[-6000:]}\n{build.stderr[-3000:]}"
    figures["size"] = f"{int(podman('image', 'inspect', '--format', '{{.Size}}', IMAGE).stdout) / 1e6:.0f} MB"
    yield IMAGE
    podman("rmi", "--force", IMAGE, check=False)


@dataclass(frozen=True)
class Chart:
    """What the chart gives the container: its ConfigMap (envFrom), container ports, grace period."""
    env: dict[str, str]
    http: int
    grpc: int
    grace_seconds: int


@pytest.fixture(scope="module")
def chart() -> Chart:
    docs = documents(helm_template())
    (deployment,) = by_kind(docs, "Deployment")
    pod = deployment["spec"]["template"]["spec"]
    (container,) = pod["containers"]
    ports = {p["name"]: p["containerPort"] for p in container["ports"]}
    (config,) = by_kind(docs, "ConfigMap")
    return Chart(config["data"], ports["http"], ports["grpc"], pod["terminationGracePeriodSeconds"])


@dataclass(frozen=True)
class Container:
    name: str
    http: int  # the published ports, on the loopback
    grpc: int

    def url(self, path: str) -> str:
        return f"http://127.0.0.1:{self.http}{path}"

    def state(self, field: str) -> str:
        return podman("inspect", "--format", f"{{{{.State.{field}}}}}", self.name).stdout.strip()

    def exec(self, *command: str) -> subprocess.CompletedProcess:
        return podman("exec", self.name, *command, check=False)

    def logs(self) -> str:
        result = podman("logs", self.name, check=False)
        return (result.stdout + result.stderr)[-4000:]

    def remove(self) -> None:
        podman("rm", "--force", "--time", "0", self.name, check=False)


def run(image: str, chart: Chart, *options: str) -> Container:
    container = Container(next(NAMES), free_port(), free_port())
    # Without systemd podman starts no timer for the HEALTHCHECK (it logs why and runs the container
    # all the same): wait_ready runs the check itself.
    podman("run", "--detach", "--name", container.name,
           "--publish", f"127.0.0.1:{container.http}:{chart.http}",
           "--publish", f"127.0.0.1:{container.grpc}:{chart.grpc}",
           *(f"--env={key}={value}" for key, value in chart.env.items()), *options, image)
    return container


def http_status(url: str) -> int | None:
    try:
        with urllib.request.urlopen(url, timeout=5) as answer:
            return answer.status
    except urllib.error.HTTPError as error:
        return error.code
    except OSError:
        return None


def wait_ready(container: Container, started: float, seconds: float = 300) -> float:
    """Seconds from `started` to the first 200 from /v2/health/ready; then the image's own
    HEALTHCHECK must pass and podman must call the container healthy."""
    while http_status(container.url("/v2/health/ready")) != 200:
        if container.state("Running") != "true":
            pytest.fail(f"the container exited ({container.state('ExitCode')}):\n{container.logs()}")
        if time.monotonic() - started > seconds:
            pytest.fail(f"not ready {seconds} s after podman run:\n{container.logs()}")
        time.sleep(0.2)
    ready = time.monotonic() - started
    check = podman("healthcheck", "run", container.name, check=False)
    assert check.returncode == 0, f"HEALTHCHECK failed on a ready server: {check.stdout}{check.stderr}"
    assert container.state("Health.Status") == "healthy"
    return ready


def generate(container: Container, model: str = "default", **fields: str) -> httpx.Response:
    return httpx.post(container.url(f"/v1/models/{model}/generate"), data={"seed": "7", **fields},
                      files={"audio": ("speech.wav", SPEECH.read_bytes()), "words": ("words.json", WORDS.read_bytes())},
                      timeout=300)


@pytest.fixture(scope="module")
def served(chart, image, figures) -> Iterator[Container]:
    """The image on its baked-in store."""
    started = time.monotonic()
    container = run(image, chart)
    try:
        figures["start-up to ready"] = f"{wait_ready(container, started):.1f} s"
        yield container
    finally:
        container.remove()


def rss_mib(container: Container) -> float:
    status = container.exec("cat", "/proc/1/status").stdout
    return int(re.search(r"^VmRSS:\s+(\d+) kB$", status, re.M).group(1)) / 1024


def test_rest_gives_the_tested_environment_s_bvh(served, figures, tmp_path):
    answer = generate(served, format="bvh")
    assert answer.status_code == 200, answer.text
    figures["RSS after the first request"] = f"{rss_mib(served):.0f} MiB"
    bvh = read_bvh(answer.text)
    assert bvh.fps == 20 and bvh.num_frames == pytest.approx(7.38 * 20, abs=2)  # speech.wav is 7.38 s
    # The same request through this environment's CLI on the same store: the same bytes, so the
    # image serves what the other tests checked.
    env = {k: v for k, v in os.environ.items() if not k.startswith("BODYFORMER_")}
    local = subprocess.run([str(VENV_BIN / "bodyformer"), "generate", str(SPEECH), "--words", str(WORDS),
                            "--seed", "7", "-o", "here.bvh"], cwd=tmp_path, env=env,
                           capture_output=True, text=True, timeout=300)
    assert local.returncode == 0, local.stderr
    assert (tmp_path / "here.bvh").read_bytes() == answer.content


def test_grpc_health_and_list_models(served):
    from service.grpc_server import pb, pb_grpc

    with grpc.insecure_channel(f"127.0.0.1:{served.grpc}") as channel:
        health = health_pb2_grpc.HealthStub(channel).Check(health_pb2.HealthCheckRequest(service=""), timeout=10)
        models = pb_grpc.GestureServiceStub(channel).ListModels(pb.ListModelsRequest(), timeout=10).models
    assert health.status == health_pb2.HealthCheckResponse.SERVING
    baked = {path.parent.parent.name for path in (ROOT / "model_store").glob("*/*/model.json")} - {"text-encoders"}
    assert {model.name for model in models} == baked
    assert all(model.ready for model in models) and [m.name for m in models if m.is_default]


def test_runs_as_a_non_root_user_without_torch(served):
    uid = re.search(r"^Uid:\s+(\d+)", served.exec("cat", "/proc/1/status").stdout, re.M).group(1)
    assert uid == "10001"  # the server itself (pid 1), not only what podman exec runs
    probe = served.exec("python", "-c", "import importlib.util as u; print(u.find_spec('torch'), u.find_spec('grpc_tools'))")
    assert probe.stdout.split() == ["None", "None"], probe.stdout + probe.stderr
    assert served.exec("touch", "/models/written").returncode != 0, "the baked-in store is writable by the service user"


def test_every_file_of_the_packages_is_installed(served):
    """Static files need package-data in pyproject.toml; the stubs come from the wheel's build."""
    listing = served.exec("python", "-c", "import pathlib, bodyformer, service\n"
                          "for m in (bodyformer, service):\n"
                          "    root = pathlib.Path(m.__file__).parent\n"
                          "    print(*(p.relative_to(root.parent) for p in root.rglob('*') if p.is_file()), sep='\\n')")
    installed = set(listing.stdout.split())
    assert "service/_generated/gesture_pb2_grpc.py" in installed, listing.stderr
    sources = {str(path.relative_to(ROOT)) for package in ("bodyformer", "service") for path in (ROOT / package).rglob("*")
               if path.is_file() and "__pycache__" not in path.parts and "_generated" not in path.parts}
    missing = sorted(sources - installed)
    assert not missing, f"not in the image (add them to [tool.setuptools.package-data] in pyproject.toml): {missing}"


def in_flight(container: Container) -> float:
    with urllib.request.urlopen(container.url("/metrics"), timeout=5) as answer:
        text = answer.read().decode()
    return sum(float(v) for v in re.findall(r"^bodyformer_generations_in_flight(?:\{[^}]*\})? (\S+)$", text, re.M))


def test_sigterm_drains_and_exits_0_within_the_grace_period(served, chart, figures, tmp_path):
    """As the kubelet stops the pod: SIGTERM while a request is in flight, which still gets its
    answer; the process exits 0 before terminationGracePeriodSeconds would have it killed."""
    # Six times the example (44 s) and four samples: seconds of work, so SIGTERM lands mid-request
    samples, rate = sf.read(SPEECH, dtype="int16")
    long_speech = tmp_path / "long.wav"
    sf.write(long_speech, np.concatenate([samples] * 6), rate)
    answers: list[httpx.Response] = []

    def post() -> None:
        answers.append(httpx.post(served.url("/v1/models/default/generate"), timeout=300,
                                  data={"seed": "7", "num_samples": "4", "format": "bvh"},
                                  files={"audio": ("long.wav", long_speech.read_bytes())}))

    request = threading.Thread(target=post)
    request.start()
    deadline = time.monotonic() + 60
    while not in_flight(served):
        assert request.is_alive() and time.monotonic() < deadline, "the request never showed as in flight"
        time.sleep(0.05)
    podman("kill", "--signal", "TERM", served.name)
    signalled = time.monotonic()
    try:
        code = podman("wait", served.name, timeout=chart.grace_seconds).stdout.strip()
    except subprocess.TimeoutExpired:
        pytest.fail(f"still running {chart.grace_seconds} s after SIGTERM:\n{served.logs()}")
    figures["SIGTERM to exit"] = f"{time.monotonic() - signalled:.1f} s (grace {chart.grace_seconds} s)"
    request.join(timeout=60)
    assert code == "0", served.logs()
    assert answers and answers[0].status_code == 200, answers and answers[0].text
    assert len(zipfile.ZipFile(io.BytesIO(answers[0].content)).namelist()) == 4


def link_or_copy(source: str, dest: str) -> None:
    try:
        os.link(source, dest)
    except OSError:  # another file system
        shutil.copy2(source, dest)


def test_serves_another_store_mounted_read_only(chart, image, tmp_path):
    store = tmp_path / "store"
    export_model(store)  # tiny/1: random weights
    # The export links the text encoder it shares (out of the store: the container cannot follow
    # that link), so the store gets the files themselves, hard links where it can.
    for shared in (store / "text-encoders").iterdir():
        if shared.is_symlink():
            source = shared.resolve()
            shared.unlink()
            shutil.copytree(source, shared, copy_function=link_or_copy)
    started = time.monotonic()
    container = run(image, chart, f"--volume={store}:{chart.env['BODYFORMER_MODEL_STORE']}:ro")
    try:
        wait_ready(container, started)
        listed = httpx.get(container.url("/v1/models"), timeout=10).json()
        assert [model["name"] for model in listed["models"]] == ["tiny"], listed
        answer = generate(container, "tiny", format="json")
        assert answer.status_code == 200, answer.text
        assert answer.json()["model"] == "tiny" and len(answer.json()["samples"]) == 1
        assert container.exec("touch", "/models/written").returncode != 0, "the store is mounted writable"
    finally:
        container.remove()
