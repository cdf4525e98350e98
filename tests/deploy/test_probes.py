"""The chart's probes hit what the server really serves: the real `bodyformer serve` from this
environment, configured by the rendered ConfigMap (so its settings must be valid ones), is
probed the way the kubelet would probe it: an HTTP GET per httpGet probe, a grpc.health.v1
Check for the grpc probe. The ports are free ones, mapped from the chart's container ports."""
from __future__ import annotations

import os
import signal
import subprocess
import urllib.error
import urllib.request

import grpc
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc

from deploykit import VENV_BIN, by_kind, documents, export_model, free_port, helm_template, stop, wait_http

PROBES = ("startupProbe", "livenessProbe", "readinessProbe")


@pytest.fixture(scope="module")
def rendered():
    docs = documents(helm_template())
    (deployment,) = by_kind(docs, "Deployment")
    (container,) = deployment["spec"]["template"]["spec"]["containers"]
    (config,) = by_kind(docs, "ConfigMap")
    return container, config["data"]


def test_probe_paths_are_routes_of_the_app(rendered, tmp_path):
    from service.app import create_app
    from service.settings import Settings

    container, _ = rendered
    app = create_app(Settings(model_store=tmp_path, port=0, grpc_port=0))
    # The OpenAPI document lists every route the app serves (app.routes may hold routers that
    # resolve lazily, depending on the FastAPI version).
    served = {path for path, methods in app.openapi()["paths"].items() if "get" in methods}
    paths = [container[p]["httpGet"]["path"] for p in PROBES if "httpGet" in container[p]]
    paths.append("/metrics")  # the prometheus.io/path annotation and the ServiceMonitor
    assert paths and set(paths) <= served, (paths, sorted(served))


@pytest.mark.slow
def test_probes_against_the_real_server(rendered, tmp_path):
    container, config = rendered
    store = tmp_path / "model_store"
    store.mkdir()
    export_model(store)  # ready needs a model

    # The container's ports, by name and number, mapped to free ports on the loopback.
    ports = {p["name"]: p["containerPort"] for p in container["ports"]}
    local = {number: free_port() for number in ports.values()}
    assert int(config["BODYFORMER_PORT"]) == ports["http"] and int(config["BODYFORMER_GRPC_PORT"]) == ports["grpc"]
    env = {k: v for k, v in os.environ.items() if not k.startswith("BODYFORMER_")}
    env.update(config)  # every chart setting, as the pod gets it through envFrom
    env.update(BODYFORMER_HOST="127.0.0.1", BODYFORMER_PORT=str(local[ports["http"]]),
               BODYFORMER_GRPC_HOST="127.0.0.1", BODYFORMER_GRPC_PORT=str(local[ports["grpc"]]),
               BODYFORMER_MODEL_STORE=str(store), BODYFORMER_SHUTDOWN_GRACE_SECONDS="2",
               NUMBA_CACHE_DIR=str(tmp_path / "numba-cache"))
    proc = subprocess.Popen([str(VENV_BIN / "bodyformer"), "serve"], cwd=tmp_path, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        http = f"http://127.0.0.1:{local[ports['http']]}"
        assert wait_http(f"{http}/v2/health/live", proc) == 200
        # The startup probe gates the others: wait for it as the kubelet would.
        assert wait_http(f"{http}{container['startupProbe']['httpGet']['path']}", proc) == 200
        checked = []
        for name in PROBES:
            probe = container[name]
            if "httpGet" in probe:
                port = probe["httpGet"]["port"]
                number = ports[port] if isinstance(port, str) else port
                url = f"http://127.0.0.1:{local[number]}{probe['httpGet']['path']}"
                try:
                    with urllib.request.urlopen(url, timeout=probe.get("timeoutSeconds", 1)) as answer:
                        status = answer.status
                except urllib.error.HTTPError as error:
                    status = error.code
                assert status == 200, (name, url, status)
            elif "grpc" in probe:
                number = probe["grpc"]["port"]
                assert number == ports["grpc"], "the gRPC probe must target the grpc container port"
                with grpc.insecure_channel(f"127.0.0.1:{local[number]}") as channel:
                    answer = health_pb2_grpc.HealthStub(channel).Check(
                        health_pb2.HealthCheckRequest(service=probe["grpc"].get("service", "")),
                        timeout=probe.get("timeoutSeconds", 1))
                assert answer.status == health_pb2.HealthCheckResponse.SERVING, (name, answer)
            else:
                pytest.fail(f"{name}: a probe kind this test does not know: {probe}")
            checked.append(name)
        assert checked == list(PROBES)

        # SIGTERM, as the kubelet sends it after preStop: a clean exit well within the grace
        # period (tests/service covers the drain itself; uvicorn re-raises the signal after a
        # clean shutdown, hence -SIGTERM).
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=30) in (0, -signal.SIGTERM)
    finally:
        stop(proc)
