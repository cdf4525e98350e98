import numpy as np
import pytest

from bodyformer.motion import Skeleton, euler_to_matrix, forward_kinematics, read_bvh


@pytest.fixture
def chain() -> Skeleton:
    return Skeleton(names=["root", "elbow", "hand"], parents=[-1, 0, 1],
                    offsets=[[0, 0, 0], [0, 1, 0], [0, 1, 0]],
                    channels=[("Xposition", "Yposition", "Zposition", "Zrotation"),
                              ("Xposition", "Yposition", "Zposition", "Xrotation"), ()])


def chain_rotations() -> np.ndarray:
    # root 90 degrees about Z, elbow 90 degrees about X, hand unrotated
    return np.stack([euler_to_matrix([np.pi / 2], "Z"), euler_to_matrix([np.pi / 2], "X"),
                     np.eye(3)])[None]


def test_three_joint_chain_by_hand(chain):
    positions = forward_kinematics(chain, chain_rotations(), np.array([[1.0, 2.0, 3.0]]))
    # elbow: root + Rz90 (0,1,0) = (1,2,3) + (-1,0,0); hand: elbow + Rz90 Rx90 (0,1,0) = + (0,0,1)
    np.testing.assert_allclose(positions[0], [[1, 2, 3], [0, 2, 3], [0, 2, 4]], atol=1e-12)


def test_translations_replace_offsets(chain):
    translations = np.array([[[9, 9, 9], [0, 2, 0], [0, 1, 0]]], dtype=float)  # root row unused
    positions = forward_kinematics(chain, chain_rotations(), np.array([[1.0, 2.0, 3.0]]), translations)
    np.testing.assert_allclose(positions[0], [[1, 2, 3], [-1, 2, 3], [-1, 2, 4]], atol=1e-12)


def test_leading_dimensions(chain):
    rotations = np.broadcast_to(chain_rotations(), (2, 5, 3, 3, 3))
    positions = forward_kinematics(chain, rotations, np.zeros((2, 5, 3)))
    assert positions.shape == (2, 5, 3, 3)


def test_agrees_with_bvhio(fixtures_dir):
    import bvhio
    path = fixtures_dir / "dataset-1_byebye_angry_001.bvh"
    positions = read_bvh(path).positions()
    root = bvhio.readAsHierarchy(str(path))
    for frame in (0, 20, 54):
        root.loadPose(frame)
        theirs = np.array([joint.PositionWorld for joint, _, _ in root.layout()])
        np.testing.assert_allclose(positions[frame], theirs, atol=1e-3)  # bvhio is float32
