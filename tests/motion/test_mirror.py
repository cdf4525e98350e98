"""Mirroring left for right on the Bandai Namco skeleton, whose joints carry their own orientations."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from bodyformer.motion.bvh import read_bvh
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.mirror import fit_mirror, mirror_partners
from bodyformer.motion.rotations import matrix_to_sixd, sixd_to_matrix

CLIPS = Path(__file__).resolve().parents[1] / "fixtures" / "data" / "bandai-namco"


@pytest.fixture(scope="module")
def capture():
    bvhs = [read_bvh(path) for path in sorted(CLIPS.glob("*.bvh"))]
    return bvhs[0].skeleton, [bvh.rotations() for bvh in bvhs]


def test_the_mirrored_pose_puts_every_joint_where_the_partner_is_reflected(capture):
    skeleton, clips = capture
    mirror = fit_mirror(skeleton, np.concatenate(clips))
    left_hand = clips[2]  # raise-up-left-hand
    zero = np.zeros((len(left_hand), 3))
    positions = forward_kinematics(skeleton, left_hand, zero)
    mirrored = forward_kinematics(skeleton, mirror.rotations(left_hand), zero)
    reflect = np.diag(mirror.outer[0])  # the world's reflection
    error = np.linalg.norm(mirrored[:, mirror.partner] - positions @ reflect.T, axis=-1)
    assert error.max() < 0.5  # cm: the capture's offsets are symmetric to about a millimetre
    # the raised hand is now the right one
    hand_l, hand_r = skeleton.names.index("Hand_L"), skeleton.names.index("Hand_R")
    assert positions[:, hand_l, 1].max() > positions[:, hand_r, 1].max() + 20
    assert mirrored[:, hand_r, 1].max() > mirrored[:, hand_l, 1].max() + 20


def test_mirroring_twice_gives_the_motion_back_and_6d_agrees_with_matrices(capture):
    skeleton, clips = capture
    mirror = fit_mirror(skeleton, np.concatenate(clips))
    rotations = clips[0]
    assert np.allclose(mirror.rotations(mirror.rotations(rotations)), rotations)
    source, signs = mirror.sixd()
    sixd = matrix_to_sixd(rotations)
    assert np.allclose(sixd_to_matrix(signs * sixd[:, source]), mirror.rotations(rotations), atol=1e-9)


def test_partners_by_name_and_a_skeleton_that_is_not_symmetric(capture):
    assert mirror_partners(["Hips", "Arm_L", "Arm_R", "LeftHand", "RightHand"]).tolist() == [0, 2, 1, 4, 3]
    with pytest.raises(ValueError, match="Arm_L.*no mirror partner 'Arm_R'"):
        mirror_partners(["Hips", "Arm_L"])
    skeleton, clips = capture
    offsets = skeleton.offsets.copy()
    offsets[skeleton.names.index("LowerArm_L")] *= 1.5  # a longer left upper arm
    with pytest.raises(ValueError, match="not left-right symmetric"):
        fit_mirror(replace(skeleton, offsets=offsets), clips[0])
