"""Retargeting onto users' rigs: bones mapped by the families' names, by the tree's shape and by
bone_map; a clear error for a rig without the bones it needs; and the Bandai capture played on rigs
unlike it (A-pose, five spine bones, random bone rolls, Z up in centimetres, no neck) pointing
where the capture's bones point. Rigs made in Blender are tests/runtime/test_avatar_retarget.py's."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.humanoid_bones import humanoid_bones_from_names
from bodyformer.motion import forward_kinematics, read_bvh
from bodyformer.motion.humanoid import NormalizedHumanoid
from bodyformer.motion.retarget import MissingBones, Retargeter, Rig, map_bones
from bodyformer.motion.rotations import axis_rotation, quaternion_to_matrix

Z_UP = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # Y up, facing +Z -> Z up, facing -Y


def test_names_of_unreal_rigify_character_creator_and_blender_rigs():
    assert humanoid_bones_from_names(["pelvis", "spine_01", "neck_01", "head", "clavicle_l", "upperarm_l", "lowerarm_l",
                                      "hand_l", "thigh_r", "calf_r", "ball_r"]) == (
        "hips", "", "neck", "head", "leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperLeg",
        "rightLowerLeg", "rightToes")
    assert humanoid_bones_from_names(["DEF-spine", "DEF-spine.001", "DEF-spine.004", "DEF-spine.006", "DEF-upper_arm.L",
                                      "DEF-upper_arm.L.001", "DEF-forearm.R", "DEF-shin.L"]) == (
        "hips", "spine", "neck", "head", "leftUpperArm", "", "rightLowerArm", "leftLowerLeg")
    assert humanoid_bones_from_names(["CC_Base_Hip", "CC_Base_Pelvis", "CC_Base_Waist", "CC_Base_NeckTwist01",
                                      "CC_Base_L_Upperarm", "CC_Base_R_Forearm", "CC_Base_L_Calf"]) == (
        "hips", "", "spine", "neck", "leftUpperArm", "rightLowerArm", "leftLowerLeg")
    assert humanoid_bones_from_names(["hips", "spine", "upper_arm.L", "forearm.L", "hand.R", "thigh.L"]) == (
        "hips", "spine", "leftUpperArm", "leftLowerArm", "rightHand", "leftUpperLeg")


# A body in the capture's frame (Y up, facing +Z, left +X), metres: (name, parent, position)
def body(spine_bones: int, arm_down_degrees: float, neck: bool = True) -> list[tuple[str, str | None, tuple]]:
    a = np.radians(arm_down_degrees)
    joints: list[tuple[str, str | None, tuple]] = [("pelvis", None, (0, 1.0, 0))]
    for k in range(spine_bones):
        joints.append((f"spine_0{k + 1}", joints[-1][0], (0, 1.08 + 0.37 * k / spine_bones, 0)))
    top = joints[-1][0]
    if neck:
        joints.append(("neck_01", top, (0, 1.45, 0)))
    joints.append(("head", joints[-1][0] if neck else top, (0, 1.55, 0)))
    for side, s in (("l", 1), ("r", -1)):
        def arm(r: float) -> tuple:
            return (s * (0.17 + r * np.cos(a)), 1.40 - r * np.sin(a), 0)
        joints += [(f"clavicle_{side}", top, (s * 0.03, 1.4, 0)), (f"upperarm_{side}", f"clavicle_{side}", arm(0)),
                   (f"lowerarm_{side}", f"upperarm_{side}", arm(0.28)), (f"hand_{side}", f"lowerarm_{side}", arm(0.53)),
                   (f"index_01_{side}", f"hand_{side}", arm(0.62)), (f"index_02_{side}", f"index_01_{side}", arm(0.66)),
                   (f"thigh_{side}", "pelvis", (s * 0.1, 0.95, 0)), (f"calf_{side}", f"thigh_{side}", (s * 0.1, 0.5, 0)),
                   (f"foot_{side}", f"calf_{side}", (s * 0.1, 0.08, 0)), (f"ball_{side}", f"foot_{side}", (s * 0.1, 0.02, 0.15))]
    return joints


def rig_of(joints, turn=np.eye(3), scale=1.0, seed=0, names=None) -> Rig:
    """The body as a file would hold it: every bone at a random rest rotation (a roll), turned and scaled."""
    index = {name: b for b, (name, _, _) in enumerate(joints)}
    parents = np.array([index[p] if p else -1 for _, p, _ in joints])
    positions = np.array([p for _, _, p in joints], dtype=float) @ turn.T * scale
    world = quaternion_to_matrix(np.random.default_rng(seed).standard_normal((len(joints), 4)))
    rest = world.copy()
    rest[parents >= 0] = np.swapaxes(world[parents[parents >= 0]], -1, -2) @ world[parents >= 0]
    return Rig(tuple(names or index), parents, rest, np.tile(np.eye(3), (len(joints), 1, 1)), positions)


def test_the_trees_shape_maps_a_rig_whose_names_say_nothing():
    joints = body(3, 0)
    rig = rig_of(joints, names=[f"b{k:02d}" for k in range(len(joints))])
    bones, how = map_bones(rig)
    assert how == "by the skeleton's shape"
    named = dict(zip([name for name, _, _ in joints], bones))
    assert (named["pelvis"], named["spine_01"], named["neck_01"], named["head"]) == ("hips", "spine", "neck", "head")
    assert (named["upperarm_l"], named["lowerarm_l"], named["hand_l"]) == ("leftUpperArm", "leftLowerArm", "leftHand")
    assert (named["upperarm_r"], named["thigh_r"], named["ball_l"]) == ("rightUpperArm", "rightUpperLeg", "leftToes")


def test_bone_map_overrides_and_a_rig_without_forearms_is_told_what_it_lacks():
    armless = rig_of([j for j in body(3, 0) if not j[0].startswith(("lowerarm", "hand", "index"))])
    with pytest.raises(MissingBones, match=r"no leftLowerArm, leftHand, rightLowerArm, rightHand \(by the joints' "
                                           r"names\); found hips='pelvis', .*leftUpperArm='upperarm_l'.*bone_map"):
        map_bones(armless)
    rig = rig_of(body(3, 0))
    bones, how = map_bones(rig, {"leftHand": "index_01_l"})
    assert how == "by the joints' names and bone_map"
    assert bones[rig.names.index("index_01_l")] == "leftHand" and bones[rig.names.index("hand_l")] == ""
    with pytest.raises(ValueError, match=r"no joints named \['palm'\]"):
        map_bones(rig, {"leftHand": "palm"})
    with pytest.raises(ValueError, match=r"\['leftPaw'\] are not VRM humanoid bone names"):
        map_bones(rig, {"leftPaw": "hand_l"})


@pytest.fixture
def capture(fixtures_dir):
    bvh = read_bvh(fixtures_dir / "dataset-1_byebye_angry_001.bvh")
    skeleton = bvh.skeleton
    humanoid = NormalizedHumanoid.build(skeleton, humanoid_bones_from_names(skeleton.names), bvh.rotations()[0])
    return skeleton, humanoid, bvh.rotations()


def directions(positions: np.ndarray, pairs: list[tuple[int, int]]) -> np.ndarray:
    d = np.stack([positions[:, b] - positions[:, a] for a, b in pairs], 1)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


@pytest.mark.parametrize("spine_bones, arm_down, turn, scale, neck", [
    (3, 0.0, np.eye(3), 1.0, True),  # a T-pose
    (5, 45.0, Z_UP, 100.0, True),  # an A-pose of five spine bones, Z up in centimetres
    (1, 30.0, axis_rotation(np.radians(90), 1), 1.0, False),  # one spine bone, no neck, facing +X
])
def test_the_capture_on_rigs_unlike_it_points_where_the_capture_points(capture, spine_bones, arm_down, turn, scale, neck):
    skeleton, humanoid, rotations = capture
    rig = rig_of(body(spine_bones, arm_down, neck), turn, scale)
    bones, _ = map_bones(rig)
    retarget = Retargeter(skeleton, humanoid, rig, bones)
    local = retarget(rotations)
    world = np.empty_like(local)  # the file's own forward kinematics: node rotations and rest positions
    positions = np.empty(local.shape[:-1])
    for b, p in enumerate(rig.parents.tolist()):
        if p < 0:
            world[:, b], positions[:, b] = local[:, b], rig.positions[b]
        else:
            world[:, b] = world[:, p] @ local[:, b]
            offset = (np.linalg.inv(rig.world_rotations()[p]) @ (rig.positions[b] - rig.positions[p]))
            positions[:, b] = positions[:, p] + world[:, p] @ offset
    capture_at = forward_kinematics(skeleton, rotations, np.zeros(3))
    c = {n: j for j, n in enumerate(skeleton.names)}
    r = {n: j for j, n in enumerate(rig.names)}
    top = "neck_01" if neck else "head"
    theirs = directions(capture_at, [(c["UpperArm_L"], c["LowerArm_L"]), (c["LowerArm_R"], c["Hand_R"]),
                                     (c["Hips"], c["Neck"]), (c["UpperLeg_L"], c["LowerLeg_L"])])
    ours = directions(positions, [(r["upperarm_l"], r["lowerarm_l"]), (r["lowerarm_r"], r["hand_r"]),
                                  (r["pelvis"], r[top]), (r["thigh_l"], r["calf_l"])]) @ turn  # back to Y up, +Z
    degrees = np.degrees(np.arccos(np.clip(np.sum(theirs * ours, -1), -1, 1)))  # [T, 4]
    assert np.median(degrees[:, [0, 1, 3]]) < 0.01  # limbs: exactly
    assert np.median(degrees[:, 2]) < 5 and np.percentile(degrees[:, 2], 95) < 15  # the torso, bent otherwise
