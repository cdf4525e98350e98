"""Generation over both transports: answer shapes, BVH, streaming, and REST/gRPC agreement."""
from __future__ import annotations

import base64
import io
import re
import sys
import zipfile

import numpy as np
import pytest

from bodyformer.motion.bvh import read_bvh
from bodyformer.speech.mel import num_frames
from servicekit import MODEL, grpc_request, multipart


def expected_frames(speech) -> int:
    return num_frames(round(speech.seconds * speech.rate), speech.rate, 20)


def rest_quaternions(body: dict) -> np.ndarray:
    return np.array([s["frames"] for s in body["samples"]], np.float32)  # [N, T, J, 4]


def grpc_quaternions(samples) -> np.ndarray:
    return np.array([[[[q.w, q.x, q.y, q.z] for q in f.rotations] for f in s.frames] for s in samples], np.float32)


def test_rest_json(server, speech):
    response = server.rest.post("/v1/models/default/generate", headers={"X-Request-ID": "abc-123"},
                                **multipart(speech, num_samples=2, seed=7))
    assert response.status_code == 200, response.text
    assert response.headers["x-request-id"] == "abc-123"
    body = response.json()
    assert (body["model"], body["version"], body["fps"], body["has_words"]) == (MODEL, 1, 20.0, True)
    assert [s["seed"] for s in body["samples"]] == [7, 8]
    q = rest_quaternions(body)
    assert q.shape == (2, expected_frames(speech), len(body["joints"]), 4)
    assert len(body["parents"]) == len(body["joints"]) and body["parents"][0] == -1
    assert np.allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-4)
    assert not np.allclose(q[0], q[1]), "different seeds give different motion"
    # six decimals, as documented, not a float32's 17-digit double
    numbers = re.findall(r"-?\d+\.\d+", response.text.split('"samples"', 1)[1])
    assert numbers and max(len(n.split(".")[1]) for n in numbers) <= 6


def test_same_seed_same_motion_and_no_words(server, speech):
    first = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=3)).json()
    again = server.rest.post(f"/v1/models/{MODEL}@1/generate", **multipart(speech, seed=3)).json()
    assert np.array_equal(rest_quaternions(first), rest_quaternions(again))
    wordless = server.rest.post("/v1/models/default/generate", **multipart(speech, words=False, seed=3)).json()
    assert wordless["has_words"] is False
    assert rest_quaternions(wordless).shape == rest_quaternions(first).shape


def test_server_picks_a_seed_and_reports_it(server, speech):
    body = server.rest.post("/v1/models/default/generate", **multipart(speech)).json()
    seed = body["samples"][0]["seed"]
    again = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=seed)).json()
    assert np.array_equal(rest_quaternions(body), rest_quaternions(again))


def test_json_body_with_base64_audio_matches_multipart(server, speech):
    form = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=11)).json()
    payload = {"audio_base64": base64.b64encode(speech.wav).decode(), "words": speech.words, "seed": 11}
    as_json = server.rest.post("/v1/models/default/generate", json=payload)
    assert as_json.status_code == 200, as_json.text
    assert np.array_equal(rest_quaternions(form), rest_quaternions(as_json.json()))
    words_as_text = server.rest.post("/v1/models/default/generate",
                                     json={**payload, "words": speech.words_json}).json()
    assert np.array_equal(rest_quaternions(form), rest_quaternions(words_as_text))


@pytest.mark.parametrize("fixture", ["speech_22k_stereo.ogg", "speech_16k.flac", "speech_16k.mp3"])
def test_other_containers_and_word_formats(server, speech, fixture):
    from servicekit import SPEECH
    files = {"audio": (fixture, (SPEECH / fixture).read_bytes()),
             "words": ("words_short.TextGrid", (SPEECH / "words_short.TextGrid").read_bytes())}
    response = server.rest.post("/v1/models/default/generate", files=files, data={"seed": "1"})
    assert response.status_code == 200, response.text
    assert response.json()["has_words"] is True


def test_word_timings_are_checked_once_per_request(server, speech, monkeypatch):
    from bodyformer.speech import words

    checks = []
    check = words.validate_words
    for module in list(sys.modules.values()):  # wherever it was imported to
        if getattr(module, "validate_words", None) is check:
            monkeypatch.setattr(module, "validate_words", lambda *args: (checks.append(args), check(*args))[1])
    response = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=1))
    assert response.status_code == 200, response.text
    assert len(checks) == 1


def test_rest_bvh_one_and_zip_of_several(server, speech):
    one = server.rest.post("/v1/models/default/generate", **multipart(speech, format="bvh", seed=5))
    assert one.status_code == 200, one.text
    assert one.headers["content-type"].startswith("text/plain")
    assert "seed5.bvh" in one.headers["content-disposition"]
    bvh = read_bvh(one.text)
    assert bvh.num_frames == expected_frames(speech) and bvh.fps == 20.0
    json_body = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=5)).json()
    assert list(bvh.skeleton.names) == json_body["joints"]

    several = server.rest.post("/v1/models/default/generate", **multipart(speech, format="bvh", seed=5, num_samples=3))
    assert several.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(several.content)) as archive:
        names = archive.namelist()
        assert len(names) == 3 and names[0].endswith("seed5.bvh")
        assert archive.read(names[0]).decode() == one.text
        assert read_bvh(archive.read(names[2]).decode()).num_frames == expected_frames(speech)


def test_grpc_unary_agrees_with_rest(server, speech):
    rest = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=21, num_samples=2)).json()
    call = server.stub().Generate.with_call(grpc_request(speech, seed=21, num_samples=2),
                                            metadata=(("x-request-id", "grpc-1"),))
    response, info = call
    assert ("x-request-id", "grpc-1") in tuple(info.initial_metadata())
    assert (response.model, response.version, response.fps) == (rest["model"], rest["version"], rest["fps"])
    assert list(response.joints) == rest["joints"] and list(response.parents) == rest["parents"]
    assert [s.seed for s in response.samples] == [21, 22]
    assert np.allclose(grpc_quaternions(response.samples), rest_quaternions(rest), atol=2e-6)
    frames = response.samples[0].frames
    assert [f.index for f in frames] == list(range(expected_frames(speech)))
    assert frames[-1].time == pytest.approx((len(frames) - 1) / 20)


def test_grpc_stream(server, speech):
    events = list(server.stub().GenerateStream(grpc_request(speech, seed=21, num_samples=2, chunk_frames=8)))
    kinds = [e.WhichOneof("event") for e in events]
    assert kinds[0] == "header" and kinds[-1] == "status" and set(kinds[1:-1]) == {"chunk"}
    header, status = events[0].header, events[-1].status
    total = expected_frames(speech)
    assert header.total_frames == total and header.audio_seconds == pytest.approx(speech.seconds, abs=1e-3)
    assert list(header.seeds) == [21, 22] and header.fps == 20.0 and header.parents[0] == -1
    assert (status.code, status.frames) == (0, total)
    per_sample: dict[int, list] = {0: [], 1: []}
    for event in events[1:-1]:
        assert len(event.chunk.frames) <= 8
        per_sample[event.chunk.sample].extend(event.chunk.frames)
    for frames in per_sample.values():
        assert [f.index for f in frames] == list(range(total))
        assert all(f.time == pytest.approx(f.index / 20) for f in frames)
        assert frames[-1].time < speech.seconds
    unary = server.stub().Generate(grpc_request(speech, seed=21, num_samples=2))
    streamed = np.array([[[[q.w, q.x, q.y, q.z] for q in f.rotations] for f in per_sample[i]] for i in (0, 1)])
    assert np.allclose(streamed, grpc_quaternions(unary.samples), atol=1e-5)


def test_grpc_raw_pcm_matches_the_wav(server, speech):
    import soundfile as sf
    from service.grpc_server import pb
    samples, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    wav = server.stub().Generate(grpc_request(speech, seed=2))
    request = grpc_request(speech, seed=2)
    request.audio, request.encoding, request.sample_rate = samples.tobytes(), pb.AUDIO_ENCODING_PCM_S16LE, rate
    raw = server.stub().Generate(request)
    assert np.array_equal(grpc_quaternions(raw.samples), grpc_quaternions(wav.samples))
    as_float = grpc_request(speech, seed=2)
    as_float.audio = (samples.astype(np.float32) / 32768).tobytes()
    as_float.encoding, as_float.sample_rate = pb.AUDIO_ENCODING_PCM_F32LE, rate
    assert np.allclose(grpc_quaternions(server.stub().Generate(as_float).samples), grpc_quaternions(wav.samples),
                       atol=1e-5)


def test_grpc_models_health_and_reflection(server):
    from grpc_health.v1 import health_pb2, health_pb2_grpc
    from grpc_reflection.v1alpha import reflection_pb2, reflection_pb2_grpc
    from service.grpc_server import SERVICE_NAME, pb
    models = server.stub().ListModels(pb.ListModelsRequest()).models
    assert [m.name for m in models] == [MODEL] and models[0].ready and models[0].is_default
    info = server.stub().GetModel(pb.GetModelRequest(model="default"))
    assert info.name == MODEL and info.limits.max_num_samples == server.settings.max_num_samples
    rest = server.rest.get(f"/v1/models/{MODEL}").json()
    assert list(info.joints) == rest["joints"] and info.fps == rest["fps"]
    health = health_pb2_grpc.HealthStub(server.channel)
    for service in ("", SERVICE_NAME, f"{SERVICE_NAME}/{MODEL}"):
        assert health.Check(health_pb2.HealthCheckRequest(service=service)).status == health_pb2.HealthCheckResponse.SERVING
    stub = reflection_pb2_grpc.ServerReflectionStub(server.channel)
    answer = next(stub.ServerReflectionInfo(iter([reflection_pb2.ServerReflectionRequest(list_services="")])))
    names = {s.name for s in answer.list_services_response.service}
    assert {SERVICE_NAME, "grpc.health.v1.Health"} <= names


def test_rest_models_and_metrics(server, speech):
    listing = server.rest.get("/v1/models").json()["models"]
    assert [m["name"] for m in listing] == [MODEL]
    model = server.rest.get("/v1/models/default").json()
    assert model["ready"] and model["versions"] == [{"version": 1, "state": "READY", "reason": ""}]
    assert model["limits"]["max_audio_seconds"] == server.settings.max_audio_seconds
    server.rest.post("/v1/models/default/generate", **multipart(speech, seed=1))
    text = server.rest.get("/metrics").text
    assert f'bodyformer_requests_total{{model="{MODEL}",transport="rest",version="1"}}' in text
    assert "bodyformer_compute_seconds_bucket" in text and "bodyformer_frames_generated_total" in text
    assert f'bodyformer_models_loaded{{model="{MODEL}"}} 1.0' in text
    # the step engine decoded that request: at least one step, each serving at least one row
    steps = float(re.search(rf'bodyformer_engine_steps_total{{model="{MODEL}",version="1"}} (\S+)', text)[1])
    rows = float(re.search(rf'bodyformer_engine_rows_total{{model="{MODEL}",version="1"}} (\S+)', text)[1])
    busy = float(re.search(rf'bodyformer_engine_busy_seconds_total{{model="{MODEL}",version="1"}} (\S+)', text)[1])
    assert steps >= 1 and rows >= steps and busy > 0
    assert server.rest.get("/docs").status_code == 200
    schema = server.rest.get("/openapi.json").json()
    assert "multipart/form-data" in schema["paths"]["/v1/models/{model}/generate"]["post"]["requestBody"]["content"]
