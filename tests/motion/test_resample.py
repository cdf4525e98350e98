import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from bodyformer.motion import read_bvh, resample_bvh, resample_rotations
from bodyformer.motion.resample import resampled_frames
from bodyformer.motion.rotations import matrix_to_quaternion, quaternion_to_matrix, slerp


@pytest.mark.parametrize("frames, src, dst, expected", [
    (31, 30, 20, 21), (91, 30, 20, 61), (128, 30, 20, 85), (21, 20, 30, 31), (1, 30, 20, 1),
    (0, 30, 20, 0),
])
def test_frame_count(frames, src, dst, expected):
    i0, i1, w = resampled_frames(frames, src, dst)
    assert len(i0) == len(i1) == len(w) == expected
    assert np.all((w >= 0) & (w <= 1 + 1e-9))


def test_slerp_not_per_angle():
    # constant angular velocity about an oblique axis: only slerp reproduces it exactly
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    times = np.arange(31) / 30
    rotations = Rotation.from_rotvec(np.outer(3.0 * times, axis)).as_matrix()[:, None]  # [31,1,3,3]
    root = np.outer(times, [1.0, -2.0, 0.5])
    out_rot, out_root = resample_rotations(rotations, root, 30, 20)
    out_times = np.arange(21) / 20
    expected = Rotation.from_rotvec(np.outer(3.0 * out_times, axis)).as_matrix()[:, None]
    np.testing.assert_allclose(out_rot, expected, atol=1e-10)
    np.testing.assert_allclose(out_root, np.outer(out_times, [1.0, -2.0, 0.5]), atol=1e-12)


def test_resample_bvh_midpoints(fixtures_dir):
    bvh = read_bvh(fixtures_dir / "dataset-1_byebye_angry_001.bvh")
    out = resample_bvh(bvh, 20)
    assert out.fps == 20
    assert out.num_frames == (bvh.num_frames - 1) * 2 // 3 + 1
    rotations, translations = bvh.rotations(), bvh.translations()
    np.testing.assert_allclose(out.rotations()[0], rotations[0], atol=1e-9)
    np.testing.assert_allclose(out.rotations()[2], rotations[3], atol=1e-9)
    # output frame 1 (0.05 s) is halfway between source frames 1 and 2
    q = matrix_to_quaternion(rotations)
    np.testing.assert_allclose(out.rotations()[1], quaternion_to_matrix(slerp(q[1], q[2], 0.5)),
                               atol=1e-9)
    np.testing.assert_allclose(out.translations()[1], (translations[1] + translations[2]) / 2,
                               atol=1e-9)
