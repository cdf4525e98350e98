import numpy as np
import pytest

from bodyformer.motion import Skeleton, read_bvh, select_joints, sub_skeleton

UPPER_BODY = ["joint_Root", "Hips", "Spine", "Chest", "Neck", "Head",
              "Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L",
              "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R"]


@pytest.fixture
def bandai(fixtures_dir):
    return read_bvh(fixtures_dir / "dataset-2_raise-up-left-hand_active_009.bvh")


def test_select_joints_in_given_order(bandai):
    np.testing.assert_array_equal(select_joints(bandai.skeleton, ["Head", "Hips"]), [5, 1])


def test_unknown_joint_names_are_all_reported(bandai):
    with pytest.raises(ValueError, match=r"unknown joint names \['Hed', 'Tail'\]"):
        select_joints(bandai.skeleton, ["Hed", "Hips", "Tail"])


def test_upper_body(bandai):
    upper = sub_skeleton(bandai.skeleton, list(reversed(UPPER_BODY)))
    assert upper.names == tuple(UPPER_BODY)
    kept = select_joints(bandai.skeleton, UPPER_BODY)
    np.testing.assert_array_equal(upper.offsets, bandai.skeleton.offsets[kept])
    assert sorted(upper.end_sites) == [5, 9, 13]
    assert upper.parents[upper.names.index("Hand_L")] == upper.names.index("LowerArm_L")
    # the sub-skeleton's positions are the full skeleton's, for the kept joints
    np.testing.assert_allclose(bandai.subset(UPPER_BODY).positions(), bandai.positions()[:, kept])


def test_sub_skeleton_may_drop_the_root(bandai):
    arm = sub_skeleton(bandai.skeleton, ["UpperArm_L", "LowerArm_L", "Hand_L"])
    np.testing.assert_array_equal(arm.parents, [-1, 0, 1])


def test_disconnected_selection(bandai):
    with pytest.raises(ValueError, match=r"\['Hand_L', 'Hand_R'\] each lack their parent"):
        sub_skeleton(bandai.skeleton, ["Hand_L", "Hand_R"])


@pytest.mark.parametrize("parents, message", [([0, 0], "root"), ([-1, 1], "parent listed before")])
def test_skeleton_checks_parents(parents, message):
    with pytest.raises(ValueError, match=message):
        Skeleton(["a", "b"], parents, np.zeros((2, 3)), [(), ()])


def test_skeleton_checks_channel_names():
    with pytest.raises(ValueError, match="channels"):
        Skeleton(["a"], [-1], np.zeros((1, 3)), [("Wrotation",)])
