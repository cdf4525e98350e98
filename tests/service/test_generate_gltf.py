"""format=glb and format=vrma over REST and gRPC, humanoid bone names in every answer, and unknown
formats refused by both transports alike."""
from __future__ import annotations

import io
import zipfile

import grpc
import numpy as np
import pytest
import soundfile as sf

import gltfkit
from bodyformer.humanoid_bones import humanoid_bones_from_names
from service.errors import InvalidInput
from service.header import MotionHeader
from service.messages import Motion
from servicekit import grpc_request, multipart


def post(server, speech, **fields):
    return server.rest.post("/v1/models/default/generate", **multipart(speech, **fields))


def test_humanoid_bones_in_the_model_metadata_and_the_answers(server, speech):
    info = server.rest.get("/v1/models/default").json()
    bones = humanoid_bones_from_names(info["joints"])
    assert info["humanoid_bones"] == list(bones) and "hips" in bones and "leftHand" in bones
    assert post(server, speech, seed=1).json()["humanoid_bones"] == list(bones)
    from service.grpc_server import pb
    assert list(server.stub().GetModel(pb.GetModelRequest(model="default")).humanoid_bones) == list(bones)
    header = next(iter(server.stub().GenerateStream(grpc_request(speech, seed=1)))).header
    assert list(header.humanoid_bones) == list(bones)
    pcm = sf.read(io.BytesIO(speech.wav), dtype="int16")[0].tobytes()
    live = iter([pb.LiveRequest(start=pb.LiveStart(encoding=pb.AUDIO_ENCODING_PCM_S16LE, sample_rate=speech.rate)),
                 pb.LiveRequest(audio=pcm[: speech.rate]), pb.LiveRequest(end=pb.LiveEnd())])
    assert list(next(iter(server.stub().GenerateLive(live, timeout=60))).header.humanoid_bones) == list(bones)


def test_rest_glb_holds_one_named_animation_per_sample_with_the_speech(server, speech):
    answer = post(server, speech, format="glb", seed=5, num_samples=3)
    assert answer.status_code == 200, answer.text
    assert answer.headers["content-type"] == "model/gltf-binary"
    assert 'filename="demo-v1-3-samples.glb"' in answer.headers["content-disposition"]
    gltf = gltfkit.load(answer.content)
    assert [a.name for a in gltf.animations] == [f"demo-v1-seed{s}" for s in (5, 6, 7)]
    extras = gltf.scenes[0].extras
    json_answer = post(server, speech, seed=5).json()
    assert extras["words"] == json_answer["words"] and extras["modes"] == json_answer["modes"]
    assert extras["fps"] == 20 and extras["has_words"] is True
    times, _ = gltfkit.animated_positions(gltf, 2)
    assert len(times) == len(json_answer["samples"][0]["frames"])
    one = post(server, speech, format="glb", seed=6)
    assert 'filename="demo-v1-seed6.glb"' in one.headers["content-disposition"]
    _, alone = gltfkit.animated_positions(gltfkit.load(one.content), 0)
    _, second = gltfkit.animated_positions(gltf, 1)
    np.testing.assert_allclose(alone, second, atol=1e-6)  # sample i uses seed + i, whatever N is


def test_rest_vrma_one_file_or_a_zip(server, speech):
    one = post(server, speech, format="vrma", seed=5)
    assert one.status_code == 200, one.text
    assert one.headers["content-type"] == "model/gltf-binary"
    assert 'filename="demo-v1-seed5.vrma"' in one.headers["content-disposition"]
    assert gltfkit.load(one.content).extensions["VRMC_vrm_animation"]["specVersion"] == "1.0"
    several = post(server, speech, format="vrma", seed=5, num_samples=2)
    assert several.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(several.content)) as archive:
        assert archive.namelist() == ["demo-v1-seed5.vrma", "demo-v1-seed6.vrma"]
        assert archive.read("demo-v1-seed5.vrma") == one.content


@pytest.mark.parametrize("answer_format", ["glb", "vrma", "bvh"])
def test_grpc_files_are_the_rest_files(server, speech, answer_format):
    response = server.stub().Generate(grpc_request(speech, seed=9, format=answer_format))
    rest = post(server, speech, format=answer_format, seed=9)
    assert response.file == rest.content and not any(sample.frames for sample in response.samples)  # seeds, tokens
    assert f'filename="{response.file_name}"' in rest.headers["content-disposition"]
    assert list(response.humanoid_bones) == list(humanoid_bones_from_names(response.joints))


def test_an_unknown_format_names_the_formats_on_both_transports(server, speech):
    answer = post(server, speech, format="fbx")
    assert answer.status_code == 400
    body = answer.json()
    assert body["field"] == "format" and all(f in body["detail"] for f in ("json", "bvh", "glb", "vrma"))
    with pytest.raises(grpc.RpcError) as error:
        server.stub().Generate(grpc_request(speech, format="fbx"))
    assert error.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert all(f in error.value.details() for f in ("json", "bvh", "glb", "vrma"))


def test_a_model_that_is_not_humanoid_answers_vrma_with_the_reason():
    class LeglessModel:  # what GestureModel.vrma raises for a skeleton without VRM's required bones
        def vrma(self, rotations, seed, extras):
            raise ValueError("no VRM Animation for this model: the skeleton has no joint for ['leftUpperLeg']")

    header = MotionHeader(model="legless", version=1, fps=20.0, joints=["Hips"], parents=[-1], humanoid_bones=["hips"],
                          has_words=False, modes=["NS", "NS"], words=[], words_format="", warnings=[], seeds=[3],
                          styles=[""], total_frames=2, audio_seconds=0.1)
    with pytest.raises(InvalidInput) as error:
        Motion(header, np.tile(np.eye(3), (1, 2, 1, 1, 1)), LeglessModel()).file("vrma")
    assert error.value.field == "format" and "leftUpperLeg" in error.value.detail
