"""Avatars made in Blender (tests/runtime/blender_rigs.py: Mixamo names in a T-pose, Unreal names in an
A-pose with random bone rolls, Rigify names exported Z up in centimetres, names that say nothing) sent to
the real service with the repository's default model: Blender's own glTF importer loads each answer as
that character (its meshes and bones), the Khronos validator finds no error in it, and over the whole clip
the upper arms, forearms, torso and neck point where the model's own skeleton's do for the same seed
(median under 5 degrees, 95th percentile under 15, per bone). `pytest -s` prints the table."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import gltfkit
from bodyformer.motion import forward_kinematics, read_bvh
from blenderkit import BLENDER_PYTHON, build_rigs
from servicekit import multipart

ROOT = Path(__file__).resolve().parents[2]
RUNTIME_TESTS = ROOT / "tests" / "runtime"
SEED = 7
# per bone: the model's joints, then each rig's (start, end) of the same bone
MODEL_BONES = {"left upper arm": ("UpperArm_L", "LowerArm_L"), "left forearm": ("LowerArm_L", "Hand_L"),
               "right upper arm": ("UpperArm_R", "LowerArm_R"), "right forearm": ("LowerArm_R", "Hand_R"),
               "torso": ("Hips", "Neck"), "neck": ("Neck", "Head")}
RIG_BONES = {
    "mixamo": [("mixamorig:LeftArm", "mixamorig:LeftForeArm"), ("mixamorig:LeftForeArm", "mixamorig:LeftHand"),
               ("mixamorig:RightArm", "mixamorig:RightForeArm"), ("mixamorig:RightForeArm", "mixamorig:RightHand"),
               ("mixamorig:Hips", "mixamorig:Neck"), ("mixamorig:Neck", "mixamorig:Head")],
    "unreal": [("upperarm_l", "lowerarm_l"), ("lowerarm_l", "hand_l"), ("upperarm_r", "lowerarm_r"),
               ("lowerarm_r", "hand_r"), ("pelvis", "neck_01"), ("neck_01", "head")],
    "rigify": [("DEF-upper_arm.L", "DEF-forearm.L"), ("DEF-forearm.L", "DEF-hand.L"), ("DEF-upper_arm.R", "DEF-forearm.R"),
               ("DEF-forearm.R", "DEF-hand.R"), ("DEF-spine", "DEF-spine.004"), ("DEF-spine.004", "DEF-spine.006")],
    # blender_rigs.py's Mixamo tree, numbered: b08 the left arm, b19 the right, b04 the neck
    "shape": [("b08", "b09"), ("b09", "b10"), ("b19", "b20"), ("b20", "b21"), ("b00", "b04"), ("b04", "b05")],
}
FRAME_OF = {"mixamo": ("mixamorig:Hips", "mixamorig:Head", "mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"),
            "unreal": ("pelvis", "head", "thigh_l", "thigh_r"),
            "rigify": ("DEF-spine", "DEF-spine.006", "DEF-thigh.L", "DEF-thigh.R"), "shape": ("b00", "b05", "b14", "b25")}


@pytest.fixture(scope="module")
def rigs(tmp_path_factory) -> Path:
    return build_rigs(tmp_path_factory.mktemp("rigs"))


@pytest.fixture(scope="module")
def demo_server(tmp_path_factory):
    """The real service on the repository's default model (the committed demo)."""
    from servicekit import LiveServer, settings_for

    live = LiveServer(settings_for(ROOT / "model_store"))
    live.wait_ready()
    yield live
    live.stop()


def generate(server, speech, avatar: bytes | None = None, **fields):
    request = multipart(speech, seed=SEED, **fields)
    if avatar is not None:
        request["files"]["avatar"] = ("avatar.glb", avatar, "model/gltf-binary")
    answer = server.rest.post("/v1/models/default/generate", **request)
    assert answer.status_code == 200, answer.text
    return answer


def directions(positions: np.ndarray, pairs, index) -> np.ndarray:
    d = np.stack([positions[:, index[b]] - positions[:, index[a]] for a, b in pairs], 1)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def rest_frame(gltf, names) -> np.ndarray:
    """Rows: a rig's left, up and forward in its file's world (glTF's), from its rest positions."""
    translations, rotations = gltfkit.rest_matrices(gltf)
    parents = gltfkit.parents(gltf)
    world = [None] * len(gltf.nodes)

    def at(n: int) -> np.ndarray:
        if world[n] is None:
            node = gltf.nodes[n]
            m = np.eye(4)
            m[:3, :3] = rotations[n] * np.asarray(node.scale or [1.0, 1.0, 1.0])
            m[:3, 3] = translations[n]
            world[n] = m if parents[n] < 0 else at(parents[n]) @ m
        return world[n]
    node = {n.name: k for k, n in enumerate(gltf.nodes)}
    hips, head, left, right = (at(node[name])[:3, 3] for name in names)
    up = (head - hips) / np.linalg.norm(head - hips)
    x = (left - right) - np.dot(left - right, up) * up
    x /= np.linalg.norm(x)
    return np.stack([x, up, np.cross(x, up)])


@pytest.mark.parametrize("family", list(RIG_BONES))
def test_blender_rigs_gesture_as_the_model_does(demo_server, speech, rigs, family, tmp_path):
    avatar = (rigs / f"{family}.glb").read_bytes()
    answer = generate(demo_server, speech, avatar, format="glb")
    path = tmp_path / f"{family}-answer.glb"
    path.write_bytes(answer.content)
    bones = [b for pair in RIG_BONES[family] for b in pair] + list(FRAME_OF[family])
    out = subprocess.run([str(BLENDER_PYTHON), str(RUNTIME_TESTS / "blender_import.py"), str(path), "20",
                          *dict.fromkeys(bones)], capture_output=True, text=True, timeout=300)
    line = next((x for x in out.stdout.splitlines() if x.startswith("BLENDER_RESULT ")), None)
    assert line, out.stdout[-2000:] + out.stderr[-2000:]
    result = json.loads(line.removeprefix("BLENDER_RESULT "))
    source = gltfkit.load(avatar)
    meshes = [m for m in result["meshes"] if not m.startswith("Icosphere")]  # Blender's own bone display shape
    assert result["armatures"] == 1 and meshes == [f"{family}_body"]  # that character, its mesh
    assert sorted(result["bones"]) == sorted(n.name for n in source.nodes if n.name not in (f"{family}_rig", f"{family}_body"))
    (action,) = result["actions"].values()
    index = {b: k for k, b in enumerate(dict.fromkeys(bones))}
    frame = rest_frame(source, FRAME_OF[family])
    ours = directions(gltfkit.y_up(action["positions"]), RIG_BONES[family], index) @ frame.T
    model = read_bvh(generate(demo_server, speech, format="bvh").text)
    at = forward_kinematics(model.skeleton, model.rotations(), model.root_positions(), model.translations())
    theirs = directions(at, MODEL_BONES.values(), {n: j for j, n in enumerate(model.skeleton.names)})
    assert len(ours) == len(theirs)
    degrees = np.degrees(np.arccos(np.clip(np.sum(ours * theirs, -1), -1, 1)))  # [T, bones]
    print(f"\n{family} ({len(degrees)} frames): bone, median, 95th percentile (degrees)")
    for k, bone in enumerate(MODEL_BONES):
        print(f"  {bone:16s} {np.median(degrees[:, k]):6.2f} {np.percentile(degrees[:, k], 95):6.2f}")
    assert (np.median(degrees, 0) < 5).all() and (np.percentile(degrees, 95, 0) < 15).all()
    if (ROOT / "web" / "node_modules" / "gltf-validator").is_dir():
        issues = gltfkit.validate(path)
        assert issues["numErrors"] == 0, [m for m in issues["messages"] if m["severity"] == 0]
