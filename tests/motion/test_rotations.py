import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from bodyformer.motion import (euler_to_matrix, matrix_to_euler, matrix_to_quaternion,
                               matrix_to_sixd, quaternion_to_matrix, sixd_to_matrix, slerp)

ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(7)


def random_matrices(rng, shape=(5, 4)) -> np.ndarray:
    return Rotation.random(int(np.prod(shape)), random_state=rng).as_matrix().reshape(shape + (3, 3))


@pytest.mark.parametrize("order", ORDERS)
def test_euler_matrix_euler(rng, order):
    angles = rng.uniform(-np.pi, np.pi, (6, 7, 3))
    angles[..., 1] = rng.uniform(-1.4, 1.4, (6, 7))  # away from gimbal lock at +-pi/2
    matrices = euler_to_matrix(angles, order)
    assert matrices.shape == (6, 7, 3, 3)
    np.testing.assert_allclose(matrix_to_euler(matrices, order), angles, atol=1e-10)
    # scipy's uppercase orders are intrinsic, the BVH convention
    np.testing.assert_allclose(matrices, Rotation.from_euler(order, angles.reshape(-1, 3))
                               .as_matrix().reshape(matrices.shape), atol=1e-12)


@pytest.mark.parametrize("order", ORDERS)
def test_gimbal_lock_still_reproduces_the_matrix(rng, order):
    angles = rng.uniform(-np.pi, np.pi, (10, 3))
    angles[:, 1] = np.pi / 2 * rng.choice([-1, 1], 10)
    matrices = euler_to_matrix(angles, order)
    np.testing.assert_allclose(euler_to_matrix(matrix_to_euler(matrices, order), order), matrices,
                               atol=1e-9)


def test_bvh_order_is_intrinsic_product():
    z, x, y = 0.3, -0.5, 1.1
    expected = (Rotation.from_euler("z", z) * Rotation.from_euler("x", x)
                * Rotation.from_euler("y", y)).as_matrix()
    np.testing.assert_allclose(euler_to_matrix([z, x, y], "ZXY"), expected, atol=1e-12)


def test_bad_order():
    with pytest.raises(ValueError, match="order"):
        euler_to_matrix(np.zeros(3), "ZXW")
    with pytest.raises(ValueError, match="different axes"):
        matrix_to_euler(np.eye(3), "ZXZ")


def test_matrix_quaternion_round_trip(rng):
    matrices = random_matrices(rng)
    q = matrix_to_quaternion(matrices)
    assert q.shape == (5, 4, 4)
    assert np.all(q[..., 0] >= 0)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(q), matrices, atol=1e-12)
    scipy_q = Rotation.from_matrix(matrices.reshape(-1, 3, 3)).as_quat()[:, [3, 0, 1, 2]]
    scipy_q *= np.sign(scipy_q[:, :1])
    np.testing.assert_allclose(q.reshape(-1, 4), scipy_q, atol=1e-12)


def test_quaternion_of_half_turns():
    # trace -1: the w-based formula breaks down, the other branches must take over
    for axis in np.eye(3):
        matrix = Rotation.from_rotvec(np.pi * axis).as_matrix()
        np.testing.assert_allclose(quaternion_to_matrix(matrix_to_quaternion(matrix)), matrix,
                                   atol=1e-12)


def test_sixd_round_trip(rng):
    matrices = random_matrices(rng)
    sixd = matrix_to_sixd(matrices)
    assert sixd.shape == (5, 4, 6)
    np.testing.assert_allclose(sixd[..., :3], matrices[..., :, 0])
    np.testing.assert_allclose(sixd_to_matrix(sixd), matrices, atol=1e-12)


def test_gram_schmidt_of_perturbed_sixd_is_a_rotation(rng):
    sixd = matrix_to_sixd(random_matrices(rng)) + rng.normal(0, 0.3, (5, 4, 6))
    matrices = sixd_to_matrix(sixd)
    np.testing.assert_allclose(matrices @ np.swapaxes(matrices, -1, -2),
                               np.broadcast_to(np.eye(3), matrices.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(matrices), 1, atol=1e-12)
    # the first column keeps the first vector's direction
    first = sixd[..., :3] / np.linalg.norm(sixd[..., :3], axis=-1, keepdims=True)
    np.testing.assert_allclose(matrices[..., :, 0], first, atol=1e-12)


def test_slerp_midpoint():
    q0 = matrix_to_quaternion(euler_to_matrix([0.0], "Z"))
    q1 = matrix_to_quaternion(euler_to_matrix([np.pi / 2], "Z"))
    mid = quaternion_to_matrix(slerp(q0, q1, 0.5))
    np.testing.assert_allclose(mid, euler_to_matrix([np.pi / 4], "Z"), atol=1e-12)
    np.testing.assert_allclose(slerp(q0, q1, 0.0), q0, atol=1e-12)
    np.testing.assert_allclose(slerp(q0, q1, 1.0), q1, atol=1e-12)


def test_slerp_takes_the_short_way_and_matches_scipy(rng):
    q0 = matrix_to_quaternion(random_matrices(rng, (8,)))
    q1 = -matrix_to_quaternion(random_matrices(rng, (8,)))  # sign flipped: same rotations
    t = rng.uniform(0, 1, 8)
    got = quaternion_to_matrix(slerp(q0, q1, t))
    for k in range(8):
        pair = Rotation.from_quat(np.stack([q0[k], q1[k]])[:, [1, 2, 3, 0]])
        np.testing.assert_allclose(got[k], Slerp([0, 1], pair)(t[k]).as_matrix(), atol=1e-10)


def test_slerp_of_equal_quaternions():
    q = matrix_to_quaternion(euler_to_matrix([0.2, 0.1, -0.3], "XYZ"))
    np.testing.assert_allclose(slerp(q, q, 0.3), q, atol=1e-12)
