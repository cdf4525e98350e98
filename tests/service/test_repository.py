"""The registry over a real store: health during load/unload, broken versions, new versions
while requests run, an empty store, admin-only control."""
from __future__ import annotations

import json
import shutil
import threading
from concurrent.futures import ThreadPoolExecutor

import grpc
from grpc_health.v1 import health_pb2, health_pb2_grpc

from servicekit import MODEL, multipart

TOKEN = "s3cret"
ADMIN = {"Authorization": f"Bearer {TOKEN}"}


def add_version(store, version: int, source: int = 1):
    """A copy of `source` as version `version` (its manifest says so)."""
    directory = store / MODEL / str(version)
    shutil.copytree(store / MODEL / str(source), directory)
    manifest = json.loads((directory / "model.json").read_text())
    manifest["version"] = version
    (directory / "model.json").write_text(json.dumps(manifest))
    return directory


def grpc_health(live, service: str = "") -> int:
    return health_pb2_grpc.HealthStub(live.channel).Check(health_pb2.HealthCheckRequest(service=service)).status


def test_control_is_disabled_without_a_token(server):
    response = server.rest.post(f"/v2/repository/models/{MODEL}/unload")
    assert response.status_code == 403 and "admin-token" in response.json()["detail"]
    assert server.rest.get("/v2/health/ready").status_code == 200


def test_wrong_token_is_refused(store_copy, make_server):
    live = make_server(store_copy, admin_token=TOKEN)
    for headers in ({}, {"Authorization": "Bearer nope"}, {"Authorization": f"Basic {TOKEN}"}):
        response = live.rest.post("/v2/repository/index", headers=headers)
        assert response.status_code == 401 and response.headers["www-authenticate"] == "Bearer"


def test_health_follows_unload_and_load(store_copy, make_server, speech):
    live = make_server(store_copy, admin_token=TOKEN)
    assert grpc_health(live) == health_pb2.HealthCheckResponse.SERVING
    unloaded = live.rest.post(f"/v2/repository/models/{MODEL}/unload", headers=ADMIN)
    assert unloaded.status_code == 200 and unloaded.json()["ready"] is False
    assert live.rest.get("/v2/health/ready").status_code == 503
    assert live.rest.get(f"/v2/models/{MODEL}/ready").json()["ready"] is False
    generate = live.rest.post("/v1/models/default/generate", **multipart(speech))
    assert generate.status_code == 503 and generate.json()["error"] == "model_not_ready"
    # gRPC health agrees with the REST ready path at once, not a loop hop later
    assert grpc_health(live) == health_pb2.HealthCheckResponse.NOT_SERVING
    loaded = live.rest.post(f"/v2/repository/models/{MODEL}/load", headers=ADMIN)
    assert loaded.status_code == 200 and loaded.json()["ready"] is True
    assert live.rest.get("/v2/health/ready").status_code == 200
    assert live.rest.get(f"/v2/models/{MODEL}@1/ready").status_code == 200
    assert grpc_health(live) == health_pb2.HealthCheckResponse.SERVING
    assert live.rest.post("/v1/models/default/generate", **multipart(speech)).status_code == 200


def test_a_broken_version_is_reported_and_the_rest_keep_serving(store_copy, make_server, speech):
    broken = add_version(store_copy, 2)
    (broken / "encoder.onnx").write_bytes(b"not an onnx graph")
    missing = add_version(store_copy, 3)
    (missing / "prior.npz").unlink()
    live = make_server(store_copy, wait="loaded")
    model = live.rest.get(f"/v1/models/{MODEL}").json()
    states = {v["version"]: (v["state"], v["reason"]) for v in model["versions"]}
    assert states[1] == ("READY", "")
    assert states[2][0] == "UNAVAILABLE" and states[2][1]
    assert states[3][0] == "UNAVAILABLE" and "prior.npz" in states[3][1]
    assert model["ready"] and model["version"] == 1
    assert live.rest.get("/v2/health/ready").status_code == 200
    named = live.rest.post(f"/v1/models/{MODEL}@3/generate", **multipart(speech))
    assert named.status_code == 503 and "prior.npz" in named.json()["detail"]
    assert live.rest.get(f"/v1/models/{MODEL}@3").json()["reason"]
    answer = live.rest.post("/v1/models/default/generate", **multipart(speech))
    assert answer.status_code == 200 and answer.json()["version"] == 1


def test_new_version_while_requests_run(store_copy, make_server, speech):
    live = make_server(store_copy, admin_token=TOKEN, inference_threads=2)
    stop = threading.Event()

    def keep_generating() -> list[tuple[int, int]]:
        answers = []
        while not stop.is_set():
            response = live.rest.post("/v1/models/default/generate", **multipart(speech, seed=1))
            answers.append((response.status_code, response.json().get("version")))
        return answers

    with ThreadPoolExecutor(2) as pool:
        clients = [pool.submit(keep_generating) for _ in range(2)]
        add_version(store_copy, 2)
        loaded = live.rest.post(f"/v2/repository/models/{MODEL}/load", headers=ADMIN).json()
        assert loaded["version"] == 2
        live.rest.post("/v1/models/default/generate", **multipart(speech))  # at least one after the load
        stop.set()
        answers = [a for c in clients for a in c.result()]
    assert answers and all(status == 200 for status, _ in answers), answers
    assert live.rest.post("/v1/models/default/generate", **multipart(speech)).json()["version"] == 2


def test_in_flight_request_survives_unload(store_copy, make_server, speech, gate):
    live = make_server(store_copy, admin_token=TOKEN)
    with gate(live) as hold:
        with ThreadPoolExecutor(1) as pool:
            pending = pool.submit(live.rest.post, "/v1/models/default/generate", **multipart(speech))
            hold.wait_entered()
            assert live.rest.post(f"/v2/repository/models/{MODEL}/unload", headers=ADMIN).status_code == 200
            hold.release()
            response = pending.result()
    assert response.status_code == 200 and response.json()["version"] == 1


def test_empty_store_starts_unready_then_serves(model_store, tmp_path, make_server, speech):
    store = tmp_path / "store"
    live = make_server(store, wait=None, admin_token=TOKEN)
    ready = live.rest.get("/v2/health/ready")
    assert ready.status_code == 503 and "no model" in ready.json()["reason"]
    assert live.rest.get("/v2/health/live").json() == {"live": True}
    assert live.rest.get("/v1/models").json() == {"models": []}
    shutil.copytree(model_store, store, symlinks=True, dirs_exist_ok=True)  # a model arrives
    listing = live.rest.post("/v2/repository/index", headers=ADMIN).json()
    assert listing["models"][0]["versions"][0]["state"] == "UNLOADED"
    assert live.rest.post(f"/v2/repository/models/{MODEL}/load", headers=ADMIN).json()["ready"]
    assert live.rest.get("/v2/health/ready").status_code == 200
    assert live.rest.post("/v1/models/default/generate", **multipart(speech)).status_code == 200


def test_names_cannot_escape_the_store(store_copy, make_server):
    live = make_server(store_copy, admin_token=TOKEN)
    for name in ("%2E%2E", ".ssh", "a..b", "text-encoders"):
        response = live.rest.post(f"/v2/repository/models/{name}/load", headers=ADMIN)
        assert response.status_code in (400, 404), (name, response.text)
        assert response.json()["field"] == "model"
    from service.grpc_server import pb
    try:
        live.stub().GetModel(pb.GetModelRequest(model="../etc"))
    except grpc.RpcError as error:
        assert error.code() == grpc.StatusCode.INVALID_ARGUMENT
    else:
        raise AssertionError("no error for ../etc")
