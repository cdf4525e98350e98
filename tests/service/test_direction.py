"""Directing the gestures (issue 41, items 1 and 2) over the real server: continuation tokens in every
answer and `continue_from` on every way in, `end_pose=start`, styles by name; and the CLI's flags."""
from __future__ import annotations

import io
import json
import subprocess
import sys

import numpy as np
import pytest
import soundfile as sf

from bodyformer.export.styles import named_styles
from bodyformer.runtime.prior import recording_mixture_prior
from bodyformer.speech.audio import pcm_sample_bytes
from modelkit import export_random_model
from servicekit import MODEL, TEXT_ENCODERS, grpc_request, multipart

# four training recordings, two of one style recorded in both datasets (one name, "normal")
LABELS = {"recordings": [{"id": "r0", "style": "dataset-1/normal"}, {"id": "r1", "style": "dataset-2/normal"},
                         {"id": "r2", "style": "dataset-1/active"}, {"id": "r3", "style": "dataset-1/sad"}]}
STYLED = f"{MODEL}@2"  # the version with named styles; version 1 (the shared store's) has none


@pytest.fixture(scope="module")
def styled_server(tmp_path_factory, make_server_module):
    """A store with version 1 (no named styles) and version 2, a recording mixture with named styles."""
    store = tmp_path_factory.mktemp("styled_store")
    (store / "text-encoders").symlink_to(TEXT_ENCODERS, target_is_directory=True)
    export_random_model(store / MODEL / "1", name=MODEL)
    labels = tmp_path_factory.mktemp("corpus") / "labels.json"
    labels.write_text(json.dumps(LABELS))
    rng = np.random.default_rng(0)
    recordings = np.repeat(["r0", "r1", "r2", "r3"], 5)
    mu = rng.standard_normal((len(recordings), 32)) + 3 * rng.standard_normal((4, 32)).repeat(5, axis=0)
    prior = recording_mixture_prior(mu, np.full_like(mu, -4.0), recordings)
    export_random_model(store / MODEL / "2", name=MODEL, prior=prior, styles=named_styles(recordings, labels),
                        style_dims=16)
    return make_server_module(store)


@pytest.fixture(scope="module")
def make_server_module():
    from servicekit import LiveServer, settings_for
    started = []

    def make(store):
        live = LiveServer(settings_for(store))
        live.wait_ready()
        live.wait_loaded()  # version 1 too, which loads after the newest
        started.append(live)
        return live

    yield make
    for live in started:
        live.stop()


def post(server, speech, **fields):
    return server.rest.post(f"/v1/models/{fields.pop('model', 'default')}/generate", **multipart(speech, **fields))


def jump(previous: list, following: list) -> float:
    """The largest quaternion change between the last frame of one answer's sample and the first of the next."""
    a, b = np.asarray(previous[-1]), np.asarray(following[0])
    return float(np.abs(np.abs((a * b).sum(-1)) - 1).max())


def test_every_sample_carries_a_small_token_that_the_next_request_continues_from(server, speech):
    first = post(server, speech, seed=1, num_samples=2)
    assert first.status_code == 200, first.text
    samples = first.json()["samples"]
    tokens = [s["continuation"] for s in samples]
    assert len(set(tokens)) == 2 and all(0 < len(t) < 4096 for t in tokens)
    assert all(s["style"] == "" for s in samples)  # a version without named styles
    joined = post(server, speech, seed=5, continue_from=tokens[1]).json()["samples"][0]
    fresh = post(server, speech, seed=5).json()["samples"][0]
    assert jump(samples[1]["frames"], joined["frames"]) < jump(samples[1]["frames"], fresh["frames"])
    assert len(joined["frames"]) == len(fresh["frames"])  # the carried frames are not sent again


@pytest.mark.parametrize("token", ["not a token", "AQ", "AAAA"])  # not base64, format 1 cut short, format 0
def test_a_token_that_does_not_decode_is_a_400_naming_continue_from(server, speech, token):
    response = post(server, speech, continue_from=token)
    assert response.status_code == 400 and response.json()["field"] == "continue_from", response.text


def test_a_token_of_another_version_is_refused(styled_server, speech):
    first = post(styled_server, speech, model=f"{MODEL}@1", seed=0)
    assert first.status_code == 200, first.text
    token = first.json()["samples"][0]["continuation"]
    response = post(styled_server, speech, model=STYLED, continue_from=token)
    assert response.status_code == 400 and response.json()["field"] == "continue_from"
    assert "v1" in response.json()["detail"] and "v2" in response.json()["detail"]


def test_one_sample_files_carry_x_continuation(server, speech):
    for answer_format in ("bvh", "glb"):
        response = post(server, speech, seed=2, format=answer_format)
        assert response.status_code == 200
        token = response.headers["x-continuation"]
        assert post(server, speech, continue_from=token).status_code == 200
    assert "x-continuation" not in post(server, speech, num_samples=2, format="bvh").headers  # a zip: use JSON


def test_end_pose_start_ends_every_sample_on_one_pose(server, speech):
    samples = post(server, speech, seed=3, num_samples=3, end_pose="start").json()["samples"]
    last = np.asarray([s["frames"][-1] for s in samples])  # [N,J,4]
    assert np.abs(np.abs((last[0] * last[1:]).sum(-1)) - 1).max() < 1e-4
    loose = np.asarray([s["frames"][-1] for s in post(server, speech, seed=3, num_samples=3).json()["samples"]])
    assert np.abs(np.abs((loose[0] * loose[1:]).sum(-1)) - 1).max() > 1e-4
    assert post(server, speech, end_pose="middle").json()["field"] == "end_pose"


def test_styles_are_listed_and_drawn_by_name(styled_server, speech):
    info = styled_server.rest.get(f"/v1/models/{MODEL}").json()
    assert [s["name"] for s in info["styles"]] == ["active", "normal", "sad"] and all(s["description"]
                                                                                     for s in info["styles"])
    from service.grpc_server import pb
    grpc_styles = styled_server.stub().GetModel(pb.GetModelRequest(model=MODEL)).styles
    assert [(s.name, s.description) for s in grpc_styles] == [(s["name"], s["description"]) for s in info["styles"]]
    samples = post(styled_server, speech, model=STYLED, seed=0, num_samples=4, style="sad").json()["samples"]
    assert [s["style"] for s in samples] == ["sad"] * 4
    drawn = post(styled_server, speech, model=STYLED, seed=0, num_samples=8).json()["samples"]
    assert {s["style"] for s in drawn} <= {"active", "normal", "sad"} and len({s["style"] for s in drawn}) > 1
    # a continuation keeps the style it drew
    token = samples[0]["continuation"]
    assert post(styled_server, speech, model=STYLED, continue_from=token).json()["samples"][0]["style"] == "sad"


def test_style_mistakes_are_400s_naming_the_field(styled_server, speech):
    unknown = post(styled_server, speech, model=STYLED, style="giant").json()
    assert unknown["field"] == "style" and "active, normal, sad" in unknown["detail"]
    none = post(styled_server, speech, model=f"{MODEL}@1", style="sad").json()
    assert none["field"] == "style" and "no named styles" in none["detail"]
    strength = post(styled_server, speech, model=STYLED, style="sad", style_strength=1.5).json()
    assert strength["field"] == "style_strength"


def test_grpc_generate_stream_and_live_carry_and_take_tokens(server, speech):
    from service.grpc_server import pb
    stub = server.stub()
    unary = stub.Generate(grpc_request(speech, seed=1, num_samples=2), timeout=60)
    tokens = [s.continuation for s in unary.samples]
    assert len(set(tokens)) == 2
    files = stub.Generate(grpc_request(speech, seed=1, num_samples=2, format="bvh"), timeout=60)
    assert [s.continuation for s in files.samples] == tokens and not any(s.frames for s in files.samples)
    stream = list(stub.GenerateStream(grpc_request(speech, seed=1, num_samples=2), timeout=60))
    assert list(stream[-1].status.continuations) == tokens  # the same sample, the same token
    continued = stub.Generate(grpc_request(speech, seed=1, continue_from=tokens[0]), timeout=60)
    assert continued.samples[0].continuation
    pcm, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    data = pcm.astype("<i2").tobytes()
    step = pcm_sample_bytes("pcm_s16le") * rate // 10
    requests = [pb.LiveRequest(start=pb.LiveStart(model="default", encoding=pb.AUDIO_ENCODING_PCM_S16LE,
                                                  sample_rate=rate, seed=1, continue_from=tokens[0]))]
    requests += [pb.LiveRequest(audio=data[i:i + step]) for i in range(0, len(data), step)]
    requests.append(pb.LiveRequest(end=pb.LiveEnd()))
    live = list(stub.GenerateLive(iter(requests), timeout=60))
    assert len(live[-1].status.continuations) == 1 and live[-1].status.continuations[0]
    import grpc
    with pytest.raises(grpc.RpcError) as refused:
        stub.Generate(grpc_request(speech, continue_from="garbage"), timeout=60)
    assert refused.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "continue_from" in refused.value.details()


def test_cli_continues_from_its_own_json_answer(model_store, speech, tmp_path):
    audio = tmp_path / "speech.wav"
    audio.write_bytes(speech.wav)
    version = model_store / MODEL / "1"

    def generate(out, *flags):
        done = subprocess.run([sys.executable, "-m", "bodyformer.cli", "generate", str(audio), "--model", str(version),
                               "--format", "json", "-n", "2", "-o", str(out), *flags], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return json.loads(out.read_text())

    first = generate(tmp_path / "first.json")
    second = generate(tmp_path / "second.json", "--continue-from", str(tmp_path / "first.json"),
                      "--continue-sample", "1", "--end-pose", "start")
    assert all(s["continuation"] for s in second["samples"])
    fresh = generate(tmp_path / "fresh.json")
    assert jump(first["samples"][1]["frames"], second["samples"][0]["frames"]) < \
        jump(first["samples"][1]["frames"], fresh["samples"][0]["frames"])
    bad = subprocess.run([sys.executable, "-m", "bodyformer.cli", "generate", str(audio), "--model", str(version),
                          "-o", str(tmp_path / "x.bvh"), "--continue-from", str(audio)], capture_output=True, text=True)
    assert bad.returncode != 0 and "--continue-from" in bad.stderr


def test_a_style_reference_styles_every_sample(styled_server, speech):
    """Item 3: a BVH on the model's skeleton, encoded by the version's posterior graph."""
    from modelkit import FIXTURE_SKELETON
    clip = FIXTURE_SKELETON.read_bytes()

    def with_reference(data: bytes, **fields):
        files = {**multipart(speech)["files"], "style_reference": ("clip.bvh", data, "text/plain")}
        return styled_server.rest.post(f"/v1/models/{fields.pop('model', STYLED)}/generate", files=files,
                                       data={"seed": "0", "num_samples": "2", **fields})

    styled = with_reference(clip)
    assert styled.status_code == 200, styled.text
    assert [s["style"] for s in styled.json()["samples"]] == ["reference"] * 2
    plain = post(styled_server, speech, model=STYLED, seed=0, num_samples=2).json()["samples"]
    assert styled.json()["samples"][0]["frames"] != plain[0]["frames"]
    from service.grpc_server import pb
    unary = styled_server.stub().Generate(grpc_request(speech, model=STYLED, seed=0, num_samples=2,
                                                       style_reference=clip), timeout=60)
    assert [s.style for s in unary.samples] == ["reference"] * 2
    for data, model, words in ((b"HIERARCHY\nROOT nothing", STYLED, "style_reference"),
                               (clip, f"{MODEL}@1", "no posterior graph")):
        refused = with_reference(data, model=model).json()
        assert refused["field"] == "style_reference" and words in refused["detail"] + refused["field"], refused
    both = with_reference(clip, style="sad").json()
    assert both["field"] == "style_reference" and "not both" in both["detail"]


def test_the_websocket_takes_and_gives_tokens(server, speech):
    import asyncio

    from test_live_websocket import _stream
    first, _ = asyncio.run(_stream(server, speech, False, seed=1))
    token = first[-1]["continuations"][0]
    continued, _ = asyncio.run(_stream(server, speech, False, seed=1, continue_from=token))
    assert continued[-1]["type"] == "end" and continued[-1]["continuations"][0] != token
    from livekit import last_answer
    start = json.dumps({"type": "start", "sample_rate": 16000, "continue_from": "garbage"})
    refused, code = asyncio.run(last_answer(server, start))
    assert refused["type"] == "error" and refused["field"] == "continue_from" and code == 4400, refused
