"""Your own character over the service: an `avatar` upload (or `avatar_name` baked into the store) and the
answers on its skeleton, JSON, BVH and the user's own GLB with the animations added; and bad avatars
refused with a 400 (413 for size) that says what is wrong. The avatar here is the service's own GLB answer
(a skinned skeleton that rests in the T-pose), so the motion on it must equal the model's own; rigs made in
Blender are tests/runtime/test_avatar_retarget.py's."""
from __future__ import annotations

import json
import struct

import numpy as np
import pytest

import gltfkit
from bodyformer.motion import forward_kinematics, read_bvh
from servicekit import multipart

SEED = 3


def post(server, speech, avatar: bytes | None = None, **fields):
    request = multipart(speech, **fields)
    if avatar is not None:
        request["files"]["avatar"] = ("me.glb", avatar, "model/gltf-binary")
    return server.rest.post("/v1/models/default/generate", **request)


@pytest.fixture(scope="module")
def avatar(server, speech) -> bytes:
    """The model's own skeleton as a GLB (format=glb), with its animation taken out: a user's file."""
    answer = post(server, speech, format="glb", seed=SEED)
    assert answer.status_code == 200, answer.text
    return answer.content


def chunks(glb: bytes) -> tuple[dict, bytes]:
    length = struct.unpack_from("<I", glb, 12)[0]
    return json.loads(glb[20:20 + length]), glb[28 + length:]


def test_on_the_models_own_skeleton_the_motion_is_the_models_own(server, speech, avatar):
    plain = post(server, speech, seed=SEED).json()
    answer = post(server, speech, avatar, seed=SEED)
    assert answer.status_code == 200, answer.text
    body = answer.json()
    assert body["joints"] == plain["joints"] and body["parents"] == plain["parents"]
    assert body["humanoid_bones"] == plain["humanoid_bones"]
    ours, theirs = np.array(body["samples"][0]["frames"]), np.array(plain["samples"][0]["frames"])
    # the avatar's nodes rest in the T-pose, the model's BVH rotations are from its own rest: compare where bones go
    document, _ = chunks(avatar)
    rest = gltfkit.rest_matrices(gltfkit.load(avatar))[1]
    assert ours.shape == theirs.shape and np.isfinite(ours).all()
    bvh = read_bvh(post(server, speech, avatar, seed=SEED, format="bvh").text)
    model = read_bvh(post(server, speech, seed=SEED, format="bvh").text)
    assert bvh.skeleton.names == model.skeleton.names
    at = forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations())
    expected = forward_kinematics(model.skeleton, model.rotations(), model.root_positions(), model.translations())
    # the same motion: every joint below the hips where the model puts it relative to them, in centimetres
    # (joints above the hips, folded into them, stay at rest on an avatar)
    hips = body["humanoid_bones"].index("hips")
    np.testing.assert_allclose((at - at[:, hips:hips + 1])[:, hips:], (expected - expected[:, hips:hips + 1])[:, hips:],
                               atol=1e-3)
    assert len(document["nodes"]) == len(rest)


def test_glb_is_the_users_own_file_with_one_animation_a_sample_added(server, speech, avatar):
    answer = post(server, speech, avatar, seed=SEED, num_samples=2, format="glb")
    assert answer.status_code == 200, answer.text
    before, before_bin = chunks(avatar)
    after, after_bin = chunks(answer.content)
    assert after_bin[:len(before_bin)] == before_bin  # every byte of the user's binary kept
    for key in before:
        if key not in ("animations", "accessors", "bufferViews", "buffers"):
            assert after[key] == before[key], key
        elif key != "buffers":
            assert after[key][:len(before[key])] == before[key], key
    names = [a["name"] for a in after["animations"]]
    assert names == [a["name"] for a in before["animations"]] + ["demo-v1-seed3", "demo-v1-seed4"]
    gltf = gltfkit.load(answer.content)
    _, positions = gltfkit.animated_positions(gltf, len(before["animations"]))
    bvh = read_bvh(post(server, speech, avatar, seed=SEED, format="bvh").text)
    at = forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations()) / 100
    np.testing.assert_allclose(positions - positions[:, :1], at - at[:, :1], atol=1e-4)


def test_vrma_needs_a_vrm_avatar(server, speech, avatar):
    answer = post(server, speech, avatar, format="vrma")
    assert answer.status_code == 400 and answer.json()["field"] == "format"
    assert "VRM" in answer.json()["detail"] and "format=glb" in answer.json()["detail"]


def _with_document(avatar: bytes, change) -> bytes:
    document, binary = chunks(avatar)
    change(document)
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    return b"".join([struct.pack("<4sII", b"glTF", 2, 28 + len(text) + len(binary)),
                     struct.pack("<II", len(text), 0x4E4F534A), text, struct.pack("<II", len(binary), 0x004E4942),
                     binary])


def _cycle(document: dict) -> None:
    document["nodes"][0]["children"] = document["nodes"][0].get("children", []) + [0]


def _loop(document: dict) -> None:
    document["nodes"][3]["children"] = [1]
    document["nodes"][0]["children"] = [c for c in document["nodes"][0].get("children", []) if c != 1]


@pytest.mark.parametrize("damage, says", [
    (lambda a: a[:len(a) // 2], "truncated"),
    (lambda a: a[:12] + struct.pack("<I", 10**7) + a[16:], "past the file's end"),
    (lambda a: _with_document(a, lambda d: d["accessors"][0].update(count=10**6)), "past the end of its bufferView"),
    (lambda a: _with_document(a, _cycle), "own child"),
    (lambda a: _with_document(a, _loop), "two parents or is its own child|cycle"),
    (lambda a: _with_document(a, lambda d: d.pop("skins")), "no skin"),
    (lambda a: b"solid box\nfacet normal 0 0 1\n", "glTF binary"),
    (lambda a: _with_document(a, lambda d: [n.update(name=f"thing{k}") for k, n in enumerate(d["nodes"])] and None),
     None),
])
def test_bad_avatars_get_a_400_that_says_what_is_wrong(server, speech, avatar, damage, says):
    answer = post(server, speech, damage(avatar))
    if says is None:  # names that say nothing: mapped by the tree's shape instead
        assert answer.status_code == 200, answer.text
        return
    assert answer.status_code == 400, answer.text
    assert answer.json()["field"] == "avatar"
    import re
    assert re.search(says, answer.json()["detail"]), answer.json()["detail"]


def test_names_that_say_nothing_map_by_shape_and_bone_map_overrides_with_a_clear_error(server, speech, avatar):
    def rename(document: dict) -> None:
        for node in document["nodes"]:
            node["name"] = {"Hand_L": "paw_left", "Hand_R": "paw_right"}.get(node.get("name"), node.get("name"))
    answer = post(server, speech, _with_document(avatar, rename))
    assert answer.status_code == 200, answer.text
    assert answer.json()["humanoid_bones"][answer.json()["joints"].index("paw_left")] == "leftHand"
    swapped = post(server, speech, avatar, bone_map=json.dumps({"rightHand": "Hand_L"}))
    assert swapped.status_code == 400 and swapped.json()["field"] == "avatar"
    detail = swapped.json()["detail"]
    assert "no leftHand (by the joints' names and bone_map)" in detail and "rightHand='Hand_L'" in detail, detail
    wrong = post(server, speech, avatar, bone_map=json.dumps({"leftHand": "nothing"}))
    assert wrong.status_code == 400 and wrong.json()["field"] == "bone_map" and "'nothing'" in wrong.json()["detail"]
    not_json = post(server, speech, avatar, bone_map="{leftHand")
    assert not_json.status_code == 400 and not_json.json()["field"] == "bone_map"


def test_limits_on_size_and_nodes_are_settings(make_server, model_store, speech, avatar):
    small = make_server(model_store, max_avatar_bytes=len(avatar) - 1, max_avatar_nodes=5)
    answer = post(small, speech, avatar)
    assert answer.status_code == 413 and answer.json()["field"] == "avatar", answer.text
    few = make_server(model_store, max_avatar_nodes=5, max_avatar_bvh_joints=5)
    answer = post(few, speech, avatar)
    assert answer.status_code == 413 and "nodes; the limit is 5" in answer.json()["detail"]
    rig = post(few, speech, format="bvh").content
    answer = post(few, speech, rig)
    assert answer.status_code == 413 and "joints; the limit is 5" in answer.json()["detail"]


def test_the_default_body_limit_admits_a_64_mib_avatar(server, speech):
    big = b"glTF" + b"\0" * (64 * 1024 * 1024 - 4)  # refused for what it is, not for its size
    answer = post(server, speech, big)
    assert answer.status_code == 400 and answer.json()["field"] == "avatar", answer.text
    too_big = post(server, speech, big + b"\0")
    assert too_big.status_code == 413 and too_big.json()["field"] == "avatar"


def test_avatars_baked_into_the_store(make_server, store_copy, speech, avatar):
    (store_copy / "avatars").mkdir()
    (store_copy / "avatars" / "mannequin.glb").write_bytes(avatar)
    server = make_server(store_copy)
    assert server.rest.get("/v1/avatars").json() == {"avatars": ["mannequin"]}
    assert [m["name"] for m in server.rest.get("/v1/models").json()["models"]] == ["demo"]  # not taken for a model
    named = post(server, speech, seed=SEED, avatar_name="mannequin")
    uploaded = post(server, speech, avatar, seed=SEED)
    assert named.status_code == 200 and named.json()["samples"] == uploaded.json()["samples"]
    unknown = post(server, speech, avatar_name="nobody")
    assert unknown.status_code == 400 and unknown.json()["field"] == "avatar_name"
    assert "mannequin" in unknown.json()["detail"]


def test_grpc_unary_stream_and_live_answer_on_the_avatar(server, speech, avatar):
    import io

    import grpc
    import soundfile as sf

    from livekit import LiveTimes, collect, live_requests, rotations
    from servicekit import grpc_request

    rest = post(server, speech, avatar, seed=SEED).json()
    stub = server.stub()
    unary = stub.Generate(grpc_request(speech, avatar=avatar, seed=SEED, format="glb"))
    assert unary.file == post(server, speech, avatar, seed=SEED, format="glb").content
    stream = list(stub.GenerateStream(grpc_request(speech, avatar=avatar, seed=SEED)))
    assert list(stream[0].header.joints) == rest["joints"] and list(stream[0].header.parents) == rest["parents"]
    frames = [f for m in stream[1:] if m.WhichOneof("event") == "chunk" for f in m.chunk.frames]
    np.testing.assert_allclose(rotations(frames), np.array(rest["samples"][0]["frames"]), atol=2e-6)
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    header, samples, _ = collect(stub, live_requests(audio, rate, speech.words, LiveTimes(rate), real_time=False,
                                                     seed=SEED, avatar=avatar))
    assert list(header.joints) == rest["joints"] and list(header.humanoid_bones) == rest["humanoid_bones"]
    assert rotations(samples[0]).shape[1] == len(rest["joints"])
    with pytest.raises(grpc.RpcError) as refused:
        stub.Generate(grpc_request(speech, avatar=avatar[:100]))
    assert refused.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "truncated" in refused.value.details()


def test_the_websocket_takes_the_avatar_after_its_start(server, speech, avatar):
    import asyncio
    import io

    import soundfile as sf
    from websockets.asyncio.client import connect

    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")

    async def stream() -> list[dict]:
        async with connect(f"ws://127.0.0.1:{server.port}/v1/models/default/live") as socket:
            await socket.send(json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": rate, "seed": SEED,
                                          "avatar": True}))
            await socket.send(avatar)
            await socket.send(audio.astype("<i2").tobytes())
            await socket.send(json.dumps({"type": "end"}))
            return [json.loads(m) async for m in socket]

    messages = asyncio.run(stream())
    header = messages[0]
    assert header["type"] == "header", header
    rest = post(server, speech, avatar, seed=SEED).json()
    assert header["joints"] == rest["joints"]
    frames = [m for m in messages if m["type"] == "frames"]
    assert frames and np.array(frames[0]["samples"]).shape[2] == len(rest["joints"])
    assert messages[-1]["type"] == "end"


def _vrm(avatar: bytes, version: str) -> bytes:
    """The avatar with its names made meaningless and a VRM humanoid (1.0's VRMC_vrm, or 0.x's VRM) naming its bones."""
    from bodyformer.humanoid_bones import humanoid_bones_from_names

    def change(document: dict) -> None:
        bones = humanoid_bones_from_names([n.get("name", "") for n in document["nodes"]])
        for k, node in enumerate(document["nodes"]):
            node["name"] = f"J_{k}"
        mapped = {bone: k for k, bone in enumerate(bones) if bone}
        if version == "1.0":
            document["extensions"] = {"VRMC_vrm": {"specVersion": "1.0", "humanoid": {
                "humanBones": {bone: {"node": k} for bone, k in mapped.items()}}}}
        else:
            document["extensions"] = {"VRM": {"humanoid": {"humanBones": [{"bone": b, "node": k} for b, k in mapped.items()]}}}
    return _with_document(avatar, change)


@pytest.mark.parametrize("version", ["1.0", "0.x"])
def test_vrm_avatars_map_by_their_humanoid_and_take_vrma(server, speech, avatar, version):
    vrm = _vrm(avatar, version)
    named = post(server, speech, avatar, seed=SEED).json()
    answer = post(server, speech, vrm, seed=SEED)
    assert answer.status_code == 200, answer.text
    assert answer.json()["humanoid_bones"] == named["humanoid_bones"] and answer.json()["joints"][1] == "J_1"
    np.testing.assert_allclose(answer.json()["samples"][0]["frames"], named["samples"][0]["frames"], atol=1e-6)
    vrma = post(server, speech, vrm, seed=SEED, format="vrma")
    assert vrma.status_code == 200 and vrma.content == post(server, speech, seed=SEED, format="vrma").content


def test_a_bvh_avatar_answers_on_its_hierarchy(server, speech):
    rig = post(server, speech, seed=1, format="bvh").text.replace("Hand_L", "LeftHand").replace("Hand_R", "RightHand")
    request = multipart(speech, seed=SEED, format="bvh")
    request["files"]["avatar"] = ("me.bvh", rig.encode(), "text/plain")
    answer = server.rest.post("/v1/models/default/generate", **request)
    assert answer.status_code == 200, answer.text
    bvh, source = read_bvh(answer.text), read_bvh(rig)
    assert bvh.skeleton.names == source.skeleton.names and "LeftHand" in bvh.skeleton.names
    np.testing.assert_allclose(bvh.skeleton.offsets, source.skeleton.offsets, atol=1e-4)
    request["data"]["format"] = "glb"
    glb = server.rest.post("/v1/models/default/generate", **request)
    assert glb.status_code == 200 and [n.name for n in gltfkit.load(glb.content).nodes] == list(source.skeleton.names)


def test_compressed_meshes_pass_through_untouched_and_json_bodies_carry_the_avatar(server, speech, avatar):
    """A meshopt-style fallback buffer (no data of its own) and a Draco-style accessor (no bufferView)
    are the user's: kept as they came. A JSON body sends the avatar in base64."""
    import base64

    def compress(document: dict) -> None:
        document["buffers"].append({"byteLength": 64, "extensions": {"EXT_meshopt_compression": {"fallback": True}}})
        document["bufferViews"].append({"buffer": 1, "byteLength": 64, "extensions": {"EXT_meshopt_compression": {
            "buffer": 0, "byteLength": 16, "byteStride": 4, "count": 16, "mode": "ATTRIBUTES"}}})
        document["accessors"].append({"componentType": 5126, "count": 3, "type": "VEC3",
                                      "extensions": {"KHR_draco_mesh_compression": {}}})
        document["extensionsUsed"] = ["EXT_meshopt_compression", "KHR_draco_mesh_compression"]
    compressed = _with_document(avatar, compress)
    answer = post(server, speech, compressed, format="glb")
    assert answer.status_code == 200, answer.text
    before, after = chunks(compressed)[0], chunks(answer.content)[0]
    assert after["buffers"][1] == before["buffers"][1] and after["extensionsUsed"] == before["extensionsUsed"]
    assert after["bufferViews"][:len(before["bufferViews"])] == before["bufferViews"]
    body = {"audio_base64": base64.b64encode(speech.wav).decode(), "words": speech.words, "seed": SEED,
            "avatar_base64": base64.b64encode(avatar).decode()}
    as_json = server.rest.post("/v1/models/default/generate", json=body)
    assert as_json.status_code == 200, as_json.text
    assert as_json.json()["samples"] == post(server, speech, avatar, seed=SEED).json()["samples"]
    bad = server.rest.post("/v1/models/default/generate", json={**body, "avatar_base64": "not base64!"})
    assert bad.status_code == 400 and bad.json()["field"] == "avatar_base64"
