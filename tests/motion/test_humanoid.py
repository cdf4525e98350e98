"""VRM humanoid bone names from joint names, the T-pose found by posing a capture rig, and motion
on the normalized humanoid: the same joint positions as the rig's, unmapped joints folded in."""
from __future__ import annotations

import numpy as np
import pytest

from bodyformer.motion import forward_kinematics, read_bvh
from bodyformer.motion.humanoid import NormalizedHumanoid
from bodyformer.humanoid_bones import VRM_PARENTS, check_humanoid_bones, humanoid_bones_from_names
from bodyformer.motion.rotations import axis_rotation
from bodyformer.motion.skeleton import Skeleton


def test_names_of_the_bandai_mixamo_and_genea_rigs():
    assert humanoid_bones_from_names(["Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L",
                                      "LowerArm_L", "Hand_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"]) == (
        "hips", "spine", "chest", "neck", "head", "leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand",
        "rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes")
    assert humanoid_bones_from_names(["mixamorig:Hips", "mixamorig:Spine1", "mixamorig:Spine2", "mixamorig:LeftArm",
                                      "mixamorig:LeftForeArm", "mixamorig:RightUpLeg", "mixamorig:RightLeg",
                                      "mixamorig:LeftToeBase", "mixamorig:LeftHandIndex1"]) == (
        "hips", "chest", "upperChest", "leftUpperArm", "leftLowerArm", "rightUpperLeg", "rightLowerLeg", "leftToes", "")
    # GENEA Trinity: Spine3 and Neck1 have no VRM bone; a name claimed twice goes to the first joint
    assert humanoid_bones_from_names(["Hips", "Spine", "Spine1", "Spine2", "Spine3", "Neck", "Neck1", "joint_Root",
                                      "hips"]) == ("hips", "spine", "chest", "upperChest", "", "neck", "", "", "")


def test_checked_names():
    check_humanoid_bones(("a", "b"), ("hips", ""))
    with pytest.raises(ValueError, match="not VRM 1.0 humanoid bones"):
        check_humanoid_bones(("a",), ("pelvis",))
    with pytest.raises(ValueError, match="more than one joint"):
        check_humanoid_bones(("a", "b"), ("hips", "hips"))
    with pytest.raises(ValueError, match="2 humanoid bone names for 1 joints"):
        check_humanoid_bones(("a",), ("hips", ""))


@pytest.fixture
def capture(fixtures_dir):
    return read_bvh(fixtures_dir / "dataset-1_byebye_angry_001.bvh")


def test_the_t_pose_of_the_bandai_rig(capture):
    skeleton = capture.skeleton
    humanoid = NormalizedHumanoid.build(skeleton, humanoid_bones_from_names(skeleton.names), capture.rotations()[0])
    tpose = forward_kinematics(skeleton, humanoid.tpose_local, np.zeros(3))
    at = {name: tpose[j] for j, name in enumerate(skeleton.names)}
    direction = lambda a, b: (at[b] - at[a]) / np.linalg.norm(at[b] - at[a])  # noqa: E731
    np.testing.assert_allclose(direction("UpperArm_L", "Hand_L"), [1, 0, 0], atol=1e-6)  # the left arm along +X
    np.testing.assert_allclose(direction("UpperArm_R", "Hand_R"), [-1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(direction("UpperLeg_L", "Foot_L"), [0, -1, 0], atol=1e-6)
    np.testing.assert_allclose(direction("Hips", "Head"), [0, 1, 0], atol=1e-6)
    assert direction("Foot_L", "Toes_L")[2] > 0.5  # toes forward, +Z
    assert np.dot(at["UpperLeg_L"] - at["UpperLeg_R"], [1, 0, 0]) > 0.1  # left is +X: facing +Z


def test_motion_on_the_normalized_humanoid_moves_every_joint_as_the_rig_does(capture):
    skeleton, rotations = capture.skeleton, capture.rotations()
    humanoid = NormalizedHumanoid.build(skeleton, humanoid_bones_from_names(skeleton.names), rotations[0])
    rotations[:, 0] = axis_rotation(np.linspace(0, 0.5, len(rotations)), 1)  # joint_Root turns: the hips move
    local = humanoid.local_rotations(skeleton, rotations)
    np.testing.assert_allclose(humanoid.local_rotations(skeleton, humanoid.tpose_local[None])[0],
                               np.tile(np.eye(3), (len(humanoid.bones), 1, 1)), atol=1e-6)  # the T-pose is the rest
    normalized = Skeleton(humanoid.bones, humanoid.parents, humanoid.offsets, [()] * len(humanoid.bones))
    hips = humanoid.hips_translations(skeleton, rotations)
    assert hips is not None
    positions = forward_kinematics(normalized, local, hips)
    expected = forward_kinematics(skeleton, rotations, np.zeros(3))[:, humanoid.joints]
    difference = positions - expected
    np.testing.assert_allclose(difference, np.broadcast_to(difference[0, 0], difference.shape), atol=1e-6)
    for bone, parent in zip(humanoid.bones, humanoid.parents):  # VRM's hierarchy, less the bones the rig lacks
        above = VRM_PARENTS[bone]
        while above is not None and above not in humanoid.bones:
            above = VRM_PARENTS[above]
        assert (humanoid.bones[parent] if parent >= 0 else None) == above, bone


def test_an_unmapped_joint_folds_into_its_parent(capture):
    """Chest renamed to a name VRM has no bone for: the neck and shoulders hang from the spine, and
    keep their world rotations; positions move only by what the folded joint's own motion adds."""
    skeleton = capture.skeleton
    bones = tuple("" if b == "chest" else b for b in humanoid_bones_from_names(skeleton.names))
    rotations = capture.rotations()
    humanoid = NormalizedHumanoid.build(skeleton, bones, rotations[0])
    assert "chest" not in humanoid.bones
    neck = humanoid.bones.index("neck")
    assert humanoid.bones[humanoid.parents[neck]] == "spine"
    still = rotations.copy()
    still[:, skeleton.names.index("Chest")] = humanoid.tpose_local[skeleton.names.index("Chest")]
    normalized = Skeleton(humanoid.bones, humanoid.parents, humanoid.offsets, [()] * len(humanoid.bones))
    positions = forward_kinematics(normalized, humanoid.local_rotations(skeleton, still),
                                   humanoid.hips_translations(skeleton, still))
    expected = forward_kinematics(skeleton, still, np.zeros(3))[:, humanoid.joints]
    difference = positions - expected  # exact while the folded joint holds its T-pose rotation
    np.testing.assert_allclose(difference, np.broadcast_to(difference[0, 0], difference.shape), atol=1e-6)


def test_a_rig_without_legs_is_not_a_vrm_humanoid(capture):
    skeleton = capture.skeleton
    bones = tuple("" if "Leg" in b or "Foot" in b else b for b in humanoid_bones_from_names(skeleton.names))
    with pytest.raises(ValueError, match="required humanoid bones .*leftUpperLeg"):
        NormalizedHumanoid.build(skeleton, bones, capture.rotations()[0])
