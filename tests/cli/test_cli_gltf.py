"""generate --format glb and --format vrma on the default model, from outside the checkout."""
from __future__ import annotations

import gltfkit
from bodyformer.motion import read_bvh
from clikit import EXAMPLES

SPEECH, WORDS = str(EXAMPLES / "speech.wav"), str(EXAMPLES / "speech_words.json")


def test_glb_is_one_file_with_an_animation_per_sample_and_vrma_a_file_each(bodyformer):
    result = bodyformer("generate", SPEECH, "--words", WORDS, "-n", "2", "--seed", "4", "--format", "glb", "-o", "out.glb")
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["out.glb"]
    gltf = gltfkit.load((bodyformer.cwd / "out.glb").read_bytes())
    assert [a.name.rsplit("-", 1)[1] for a in gltf.animations] == ["seed4", "seed5"]
    extras = gltf.scenes[0].extras
    assert extras["has_words"] and extras["words"][0]["word"] == "Hello" and "LS" in extras["modes"]
    result = bodyformer("generate", SPEECH, "--words", WORDS, "-n", "2", "--seed", "4", "--format", "vrma", "-o", "out")
    assert result.returncode == 0, result.stderr
    first, second = result.stdout.split()  # the names in the service's zip
    assert first.startswith("out/demo-v") and first.endswith("-seed4.vrma") and second.endswith("-seed5.vrma")
    vrma = gltfkit.load((bodyformer.cwd / second).read_bytes())
    assert "leftHand" in vrma.extensions["VRMC_vrm_animation"]["humanoid"]["humanBones"]
    assert bodyformer("generate", SPEECH, "--words", WORDS, "--seed", "5", "-o", "one.bvh").returncode == 0
    frames = read_bvh(bodyformer.cwd / "one.bvh").num_frames
    times, _ = gltfkit.animated_positions(vrma, 0)  # sample 1 of seed 4 is seed 5's motion
    assert len(times) == frames
