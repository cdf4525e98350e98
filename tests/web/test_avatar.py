"""The glTF answers in real clients, in Chromium: three.js's GLTFLoader plays the GLB; three-vrm
(VRMLoaderPlugin, VRMAnimationLoaderPlugin, createVRMAnimationClip) plays the VRMA on a VRM 1.0
avatar this test builds, whose bones rest in rotations of their own as real avatars' do; and the
page's skinned mannequins move as the BVH answer does. Positions against the BVH answer's forward
kinematics for the same seed."""
from __future__ import annotations

import base64

import numpy as np
import pygltflib as gl

import gltfkit
from bodyformer.motion import forward_kinematics, read_bvh
from bodyformer.motion.rotations import matrix_to_quaternion, quaternion_to_matrix
from servicekit import SPEECH
from test_web_ui import N, SEED, generate

HUMAN = ("head", "leftHand", "rightHand")
JOINTS = ("Head", "Hand_L", "Hand_R")
TOLERANCE = 0.03  # metres: "within a few centimetres"


def answer(server, answer_format: str, seed: int, num_samples: int = 1) -> bytes:
    response = server.rest.post("/v1/models/default/generate", files={
        "audio": ("s.wav", (SPEECH / "speech_16k.wav").read_bytes(), "audio/wav"),
        "words": ("w.json", (SPEECH / "words_whisper.json").read_bytes(), "application/json"),
    }, data={"num_samples": str(num_samples), "seed": str(seed), "format": answer_format})
    assert response.status_code == 200, response.text
    return response.content


def bvh_positions(text: str, joints=JOINTS) -> np.ndarray:
    """[T, joints, 3] world positions in metres of a BVH answer."""
    bvh = read_bvh(text)
    positions = forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations())
    return positions[:, [bvh.skeleton.names.index(j) for j in joints]] * 0.01


def in_page(data: bytes) -> str:
    return base64.b64encode(data).decode()


BYTES = "s => Uint8Array.from(atob(s), c => c.charCodeAt(0)).buffer"


def vrm_avatar(vrma: bytes, seed: int = 0) -> bytes:
    """A VRM 1.0 avatar (bones only) in the VRMA's T-pose, but with every bone, and an armature
    node above them, at a random rest rotation, the translations turned to match."""
    source = gltfkit.load(vrma)
    bones = source.extensions["VRMC_vrm_animation"]["humanoid"]["humanBones"]
    translations, _ = gltfkit.rest_matrices(source)
    parents = gltfkit.parents(source)
    world = np.zeros_like(translations)
    for b in range(len(world)):  # identity rest rotations: positions add up; parents come first
        world[b] = translations[b] + (world[parents[b]] if parents[b] >= 0 else 0)
    rng = np.random.default_rng(seed)
    rotations = quaternion_to_matrix(rng.standard_normal((len(world) + 1, 4)))  # [armature, bones...]
    armature = rotations[0]
    nodes = [gl.Node(name="Armature", rotation=_xyzw(armature), children=[1 + int(b) for b in np.flatnonzero(parents < 0)])]
    for b, node in enumerate(source.nodes):
        above, above_position = (rotations[1 + parents[b]], world[parents[b]]) if parents[b] >= 0 else (armature, np.zeros(3))
        nodes.append(gl.Node(name=f"J_{node.name}", rotation=_xyzw(above.T @ rotations[1 + b]),
                             translation=(above.T @ (world[b] - above_position)).tolist(),
                             children=[1 + int(c) for c in np.flatnonzero(parents == b)]))
    avatar = gl.GLTF2(asset=gl.Asset(version="2.0"), scene=0, scenes=[gl.Scene(nodes=[0])], nodes=nodes,
                      extensionsUsed=["VRMC_vrm"], extensions={"VRMC_vrm": {
                          "specVersion": "1.0",
                          "meta": {"name": "test avatar", "authors": ["BodyFormer tests"],
                                   "licenseUrl": "https://vrm.dev/licenses/1.0/"},
                          "humanoid": {"humanBones": {name: {"node": 1 + bone["node"]} for name, bone in bones.items()}}}})
    return b"".join(avatar.save_to_bytes())


def _xyzw(rotation: np.ndarray) -> list[float]:
    return matrix_to_quaternion(rotation)[[1, 2, 3, 0]].tolist()


def test_threejs_gltfloader_plays_every_animation_of_the_glb(page, web_server):
    glb = answer(web_server, "glb", SEED, num_samples=2)
    expected = [bvh_positions(answer(web_server, "bvh", SEED + i).decode()) for i in range(2)]
    times = (np.arange(len(expected[0])) / 20).tolist()
    played = page.evaluate(f"async ([glb, joints, times]) => window.bodyformer.avatars.posesOfGLB(({BYTES})(glb), joints, times)",
                           [in_page(glb), list(JOINTS), times])
    assert played["names"] == [f"demo-v1-seed{SEED}", f"demo-v1-seed{SEED + 1}"] and all(played["bones"])
    for poses, bvh in zip(played["poses"], expected):
        np.testing.assert_allclose(np.array(poses), bvh, atol=1e-4)


def test_three_vrm_plays_the_vrma_on_a_vrm_avatar_with_rest_rotations_of_its_own(page, web_server):
    vrma = answer(web_server, "vrma", SEED)
    expected = bvh_positions(answer(web_server, "bvh", SEED).decode())
    times = (np.arange(len(expected)) / 20).tolist()
    poses = np.array(page.evaluate(
        f"async ([vrm, vrma, bones, times]) => window.bodyformer.avatars.posesOnVRM(({BYTES})(vrm), ({BYTES})(vrma), bones, times)",
        [in_page(vrm_avatar(vrma)), in_page(vrma), list(HUMAN), times]))
    assert poses.shape == expected.shape
    # The avatar stands where VRM puts it (hips above the origin): one offset for every bone and frame.
    difference = poses - expected
    error = np.abs(difference - difference[0, 0]).max()
    assert error < TOLERANCE, f"{error * 100:.1f} cm from the BVH answer"
    assert np.abs(np.diff(poses, axis=0)).max() > 0.005  # and it moves


def test_the_pages_mannequins_play_the_vrma_answer_and_download(page, web_server, tmp_path):
    generate(page)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert "mannequins from the VRM Animation answer" in page.inner_text("#status")
    assert page.evaluate("window.bodyformer.view.avatars.length") == N
    frame = 30
    page.evaluate("t => window.bodyformer.player.seek(t)", frame / 20 + 0.01)
    page.wait_for_function("f => window.bodyformer.view.shownFrame === f", arg=frame)
    for i in range(N):
        drawn = np.array(page.evaluate("([i, bones]) => window.bodyformer.view.avatars[i].bonePositions(bones)",
                                       [i, list(HUMAN)]))
        bvh = bvh_positions(answer(web_server, "bvh", SEED + i).decode())
        start = np.array(page.evaluate("([i, bones]) => { const a = window.bodyformer.view.avatars[i]; a.showTime(0);"
                                       " const p = a.bonePositions(bones); a.showTime(30 / 20); return p; }",
                                       [i, list(HUMAN)]))
        # hips fixed: the hands and head move from frame 0 to frame 30 as the BVH's do
        np.testing.assert_allclose(drawn - start, bvh[frame] - bvh[0], atol=TOLERANCE)
    with page.expect_download() as download:
        page.click("#downloads li:nth-child(2) .download-vrma")
    assert download.value.suggested_filename == f"demo-v1-seed{SEED + 1}.vrma"
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    assert path.read_bytes() == answer(web_server, "vrma", SEED + 1)
    with page.expect_download() as download:
        page.click("#downloads li:nth-child(1) .download-glb")
    assert download.value.suggested_filename == f"demo-v1-seed{SEED}.glb"
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    assert [a.name for a in gltfkit.load(path.read_bytes()).animations] == [f"demo-v1-seed{SEED}"]
