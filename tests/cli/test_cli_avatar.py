"""generate --avatar FILE (and --bone-map) on the default model, from outside the checkout: the answer on
the avatar's skeleton, the user's own GLB back with the animation added; a bad avatar one line."""
from __future__ import annotations

import json

import gltfkit
from clikit import EXAMPLES, one_line_error

SPEECH, WORDS = str(EXAMPLES / "speech.wav"), str(EXAMPLES / "speech_words.json")


def test_generate_on_an_avatar(bodyformer):
    # the model's own GLB answer, renamed as a user's rig would be: mixamorig names
    assert bodyformer("generate", SPEECH, "--words", WORDS, "--format", "glb", "-o", "model.glb").returncode == 0
    gltf = gltfkit.load((bodyformer.cwd / "model.glb").read_bytes())
    for node in gltf.nodes:
        node.name = "mixamorig:" + node.name
    gltf.animations = []
    (bodyformer.cwd / "me.glb").write_bytes(b"".join(gltf.save_to_bytes()))
    result = bodyformer("generate", SPEECH, "--words", WORDS, "--seed", "2", "--avatar", "me.glb", "--format", "json",
                        "-o", "me.json")
    assert result.returncode == 0, result.stderr
    answer = json.loads((bodyformer.cwd / "me.json").read_text())
    assert answer["joints"] == [n.name for n in gltf.nodes] and "leftHand" in answer["humanoid_bones"]
    result = bodyformer("generate", SPEECH, "--words", WORDS, "--seed", "2", "--avatar", "me.glb", "--format", "glb",
                        "--bone-map", '{"head": "mixamorig:Neck"}', "-o", "animated.glb")
    assert result.returncode == 0, result.stderr
    animated = gltfkit.load((bodyformer.cwd / "animated.glb").read_bytes())
    assert [n.name for n in animated.nodes] == [n.name for n in gltf.nodes] and len(animated.animations) == 1
    (bodyformer.cwd / "box.glb").write_bytes(b"glTF" + b"\2\0\0\0" + b"\0" * 4)
    bad = bodyformer("generate", SPEECH, "--avatar", "box.glb", "-o", "x.bvh")
    assert bad.returncode != 0 and "the GLB is truncated" in one_line_error(bad)
