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


def test_the_page_shows_your_character_gesturing(page, web_server, tmp_path):
    from test_web_ui import N, SEED as PAGE_SEED, generate

    rig = build_rigs(tmp_path) / "mixamo.glb"
    page.set_input_files("#avatar-file", str(rig))
    generate(page)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert "your character mixamo.glb gesturing" in page.inner_text("#status")
    assert page.evaluate("window.bodyformer.view.avatars.length") == N
    response = web_server.rest.post("/v1/models/default/generate", files={
        "audio": ("s.wav", (SPEECH / "speech_16k.wav").read_bytes(), "audio/wav"),
        "words": ("w.json", (SPEECH / "words_whisper.json").read_bytes(), "application/json"),
        "avatar": ("me.glb", rig.read_bytes(), "model/gltf-binary"),
    }, data={"seed": str(PAGE_SEED + 1), "format": "bvh"})
    bvh = read_bvh(response.text)
    expected = forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations())
    expected = expected[:, [bvh.skeleton.names.index(n) for n in WATCHED]] / 100
    frame = 40
    page.evaluate("t => window.bodyformer.player.seek(t)", frame / 20 + 0.01)
    page.wait_for_function("f => window.bodyformer.view.shownFrame === f", arg=frame)
    shown = np.array(page.evaluate("names => window.bodyformer.view.avatars[1].nodePositions(names)",
                                   [n.replace(":", "") for n in WATCHED]))
    np.testing.assert_allclose(shown, expected[frame], atol=1e-3)  # sample 1 on its own copy of the character
