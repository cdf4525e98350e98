"""A user's rig in Chromium: the GLB answer on the Mixamo-named avatar tests/runtime/blender_rigs.py builds
in Blender is played by three.js's GLTFLoader and an AnimationMixer (the page's posesOfGLB), its hands and
head where the BVH answer on the same avatar puts them."""
from __future__ import annotations

import numpy as np

from blenderkit import build_rigs
from bodyformer.motion import forward_kinematics, read_bvh
from test_avatar import BYTES, in_page
from servicekit import SPEECH

SEED = 4
WATCHED = ("mixamorig:LeftHand", "mixamorig:RightHand", "mixamorig:Head")


def on_avatar(server, avatar: bytes, answer_format: str) -> bytes:
    response = server.rest.post("/v1/models/default/generate", files={
        "audio": ("s.wav", (SPEECH / "speech_16k.wav").read_bytes(), "audio/wav"),
        "avatar": ("me.glb", avatar, "model/gltf-binary"),
    }, data={"seed": str(SEED), "format": answer_format})
    assert response.status_code == 200, response.text
    return response.content


def test_threejs_plays_the_answer_on_a_users_rig(page, web_server, tmp_path):
    avatar = (build_rigs(tmp_path) / "mixamo.glb").read_bytes()
    glb = on_avatar(web_server, avatar, "glb")
    bvh = read_bvh(on_avatar(web_server, avatar, "bvh").decode())
    expected = forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations())
    expected = expected[:, [bvh.skeleton.names.index(n) for n in WATCHED]] / 100  # centimetres
    times = (np.arange(len(expected)) / 20).tolist()
    played = page.evaluate(f"async ([glb, joints, times]) => window.bodyformer.avatars.posesOfGLB(({BYTES})(glb), joints, times)",
                           [in_page(glb), [n.replace(":", "") for n in WATCHED], times])  # three.js drops the ":"
    assert played["names"] == [f"demo-v1-seed{SEED}"] and all(played["bones"])
    np.testing.assert_allclose(np.array(played["poses"][0]), expected, atol=1e-4)
