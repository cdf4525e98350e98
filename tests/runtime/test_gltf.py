"""GLB and VRM Animation answers: read back by our glTF reader (tests/gltfkit.py), by the Khronos glTF
validator, and by Blender's own glTF importer, against the BVH answer's forward kinematics for
the same rotations."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import gltfkit
from toolcheck import tool_unavailable
from bodyformer.motion import forward_kinematics, read_bvh
from bodyformer.humanoid_bones import REQUIRED_BONES, VRM_PARENTS, humanoid_bones_from_names
from bodyformer.runtime.gltf import VRMA_EXTENSION
from bodyformer.runtime.manifest import ModelFileError, ModelManifest
from bodyformer.runtime.output import AnimationFiles

ROOT = Path(__file__).resolve().parents[2]
BLENDER_PYTHON = Path(os.environ.get("BODYFORMER_BLENDER_PYTHON", ROOT / ".venv-blender" / "bin" / "python"))
EXTRAS = {"model": "random", "version": 1, "words": [{"word": "hello", "start": 0.1, "end": 0.4}], "modes": ["NS", "SS"]}
WATCHED = ("Head", "Hand_L", "Hand_R")  # the joints a viewer's eye follows


@pytest.fixture
def samples(model, features):
    return model.generate(features(45), 2, seed=3)


def bvh_positions(model, rotations: np.ndarray) -> np.ndarray:
    """World positions [T, J, 3] in metres of the BVH answer for one sample's rotations."""
    bvh = read_bvh(model.bvh(rotations))
    return forward_kinematics(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.translations()) * 0.01


def test_glb_holds_the_skeleton_and_one_animation_per_sample(model, samples):
    gltf = gltfkit.load(model.glb(samples.rotations, list(samples.seeds), EXTRAS))
    names = list(model.manifest.joint_names)
    assert [n.name for n in gltf.nodes] == names
    np.testing.assert_array_equal(gltfkit.parents(gltf), model.manifest.parents)
    assert gltf.skins[0].joints == list(range(len(names)))
    assert [a.name for a in gltf.animations] == [f"random-v1-seed{s}" for s in samples.seeds]
    assert [a.extras for a in gltf.animations] == [{"seed": s} for s in samples.seeds]
    assert gltf.scenes[0].extras == EXTRAS
    for i, rotations in enumerate(samples.rotations):
        times, positions = gltfkit.animated_positions(gltf, i)
        np.testing.assert_allclose(times, np.arange(45) / 20, atol=1e-6)
        np.testing.assert_allclose(positions, bvh_positions(model, rotations), atol=1e-5)  # metres


def test_vrma_moves_the_normalized_humanoid_as_the_bvh_moves_the_rig(model, samples):
    rotations = samples.rotations[1]
    gltf = gltfkit.load(model.vrma(rotations, samples.seeds[1], EXTRAS))
    extension = gltf.extensions[VRMA_EXTENSION]
    assert gltf.extensionsUsed == [VRMA_EXTENSION] and extension["specVersion"] == "1.0"
    bones = {name: bone["node"] for name, bone in extension["humanoid"]["humanBones"].items()}
    mapped = [(j, b) for j, b in zip(model.manifest.joint_names, model.manifest.humanoid_bones) if b]
    assert set(bones) == {b for _, b in mapped} and set(REQUIRED_BONES) <= set(bones)
    assert all(gltf.nodes[node].name == name for name, node in bones.items())
    up = gltfkit.parents(gltf)
    for name, node in bones.items():  # the node tree is VRM's bone hierarchy
        parent = VRM_PARENTS[name]
        while parent is not None and parent not in bones:
            parent = VRM_PARENTS[parent]
        assert up[node] == (bones[parent] if parent else -1), name
    # The normalized rest pose: identity rotations, the VRM T-pose, the feet on the ground.
    translations, rest = gltfkit.rest_matrices(gltf)
    np.testing.assert_allclose(rest, np.tile(np.eye(3), (len(rest), 1, 1)), atol=1e-6)
    world = np.zeros_like(translations)
    for node in range(len(translations)):  # parents come first
        world[node] = translations[node] + (world[up[node]] if up[node] >= 0 else 0)
    arm = world[bones["leftHand"]] - world[bones["leftUpperArm"]]
    leg = world[bones["leftFoot"]] - world[bones["leftUpperLeg"]]
    torso = world[bones["head"]] - world[bones["hips"]]
    assert arm[0] > 0.3 and np.abs(arm[1:]).max() < 0.02, arm  # the left arm along +X
    assert leg[1] < -0.6 and np.abs(leg[[0, 2]]).max() < 0.02, leg  # legs straight down
    assert torso[1] > 0.4 and np.abs(torso[[0, 2]]).max() < 0.02, torso
    assert abs(world[:, 1].min()) < 1e-6 and world[bones["hips"], 1] > 0.7
    # Every humanoid bone moves with its joint: world positions differ by one constant offset.
    _, positions = gltfkit.animated_positions(gltf, 0)
    expected = bvh_positions(model, rotations)[:, [model.manifest.joint_names.index(j) for j, _ in mapped]]
    difference = positions[:, [bones[b] for _, b in mapped]] - expected
    np.testing.assert_allclose(difference, np.broadcast_to(difference[0, 0], difference.shape), atol=1e-5)


def test_the_khronos_validator_finds_no_error_or_warning(model, samples, tmp_path):
    if not (ROOT / "web" / "node_modules" / "gltf-validator").is_dir():
        tool_unavailable("the glTF validator is not installed: cd web && npm ci")
    files = {"motion.glb": model.glb(samples.rotations, list(samples.seeds), EXTRAS),
             "motion.vrma": model.vrma(samples.rotations[0], samples.seeds[0], EXTRAS)}
    for name, data in files.items():
        (tmp_path / name).write_bytes(data)
        issues = gltfkit.validate(tmp_path / name)
        problems = [m for m in issues["messages"] if m["severity"] <= 1]  # 0 errors, 1 warnings
        assert issues["numErrors"] == issues["numWarnings"] == 0, (name, problems)


def test_blender_imports_the_glb_as_one_armature_that_moves_as_the_bvh(model, samples, tmp_path):
    """Blender's own glTF importer (bpy from PyPI in .venv-blender: bpy pins numpy < 2)."""
    if not BLENDER_PYTHON.exists():
        tool_unavailable(f"no Blender Python at {BLENDER_PYTHON}: make venv-blender")
    path = tmp_path / "motion.glb"
    path.write_bytes(model.glb(samples.rotations, list(samples.seeds), EXTRAS))
    out = subprocess.run([str(BLENDER_PYTHON), str(Path(__file__).with_name("blender_import.py")), str(path), "20",
                          *WATCHED], capture_output=True, text=True, timeout=300)
    line = next((x for x in out.stdout.splitlines() if x.startswith("BLENDER_RESULT ")), None)
    assert line, out.stdout[-2000:] + out.stderr[-2000:]
    result = json.loads(line.removeprefix("BLENDER_RESULT "))
    assert result["armatures"] == 1 and result["fps"] == 20
    assert sorted(result["bones"]) == sorted(model.manifest.joint_names)
    assert sorted(result["actions"]) == sorted(f"random-v1-seed{s}" for s in samples.seeds)
    watched = [model.manifest.joint_names.index(j) for j in WATCHED]
    for seed, rotations in zip(samples.seeds, samples.rotations):
        action = result["actions"][f"random-v1-seed{seed}"]
        assert action["frame_range"] == [0, 44]
        error = np.abs(gltfkit.y_up(action["positions"]) - bvh_positions(model, rotations)[:, watched]).max()
        assert error < 0.01, f"seed {seed}: {error * 100:.2f} cm from the BVH answer"


def test_manifests_without_humanoid_bones_get_them_from_the_joint_names(model_dir, tmp_path):
    copy = tmp_path / "random" / "1"
    shutil.copytree(model_dir, copy)
    values = json.loads((copy / "model.json").read_text())
    assert values["humanoid_bones"] == list(humanoid_bones_from_names(values["joint_names"]))  # export writes them
    (copy / "model.json").write_text(json.dumps({k: v for k, v in values.items() if k != "humanoid_bones"}))
    assert ModelManifest.load(copy).humanoid_bones == tuple(values["humanoid_bones"])
    (copy / "model.json").write_text(json.dumps({**values, "humanoid_bones": ["hips"] * len(values["joint_names"])}))
    with pytest.raises(ModelFileError, match="humanoid_bones: .*more than one joint"):
        ModelManifest.load(copy)


def test_a_skeleton_without_the_required_humanoid_bones_gets_a_glb_but_no_vrma(model, samples):
    bones = tuple("" if "Leg" in b else b for b in model.manifest.humanoid_bones)
    files = AnimationFiles(model.skeleton, bones, model.animation_files.humanoid.tpose_local, 20, "legless-v1")
    gltf = gltfkit.load(files.glb(samples.rotations, list(samples.seeds), {}))
    assert all(n.rotation is None for n in gltf.nodes)  # resting in the BVH's own rest pose
    _, positions = gltfkit.animated_positions(gltf, 0)
    np.testing.assert_allclose(positions, bvh_positions(model, samples.rotations[0]), atol=1e-5)
    with pytest.raises(ValueError, match="no VRM Animation for this model: .*leftUpperLeg"):
        files.vrma(samples.rotations[0], samples.seeds[0], {})
