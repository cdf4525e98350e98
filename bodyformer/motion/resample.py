"""Frame-rate conversion: slerp for rotations, linear for translations."""

import numpy as np

from bodyformer.motion.bvh import BVH
from bodyformer.motion.rotations import matrix_to_quaternion, quaternion_to_matrix, slerp


def resampled_frames(num_frames: int, src_fps: float,
                     dst_fps: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Output frames over the same duration as (i0, i1, w) [F'] each: output frame k lies
    between source frames i0[k] and i1[k] at fraction w[k]."""
    # the 1e-6 keeps a last frame that lands exactly on the end despite float rounding
    count = max(int(np.floor((num_frames - 1) * dst_fps / src_fps + 1e-6)) + 1, 0)
    source = np.arange(count) * (src_fps / dst_fps)
    i0 = np.clip(np.floor(source).astype(np.int64), 0, max(num_frames - 2, 0))
    return i0, np.minimum(i0 + 1, num_frames - 1), source - i0


def resample_rotations(rotations: np.ndarray, root_positions: np.ndarray, src_fps: float,
                       dst_fps: float) -> tuple[np.ndarray, np.ndarray]:
    """Rotations [F, J, 3, 3] and root positions [F, 3] at dst_fps: (rotations [F', J, 3, 3],
    root positions [F', 3]), rotations slerped as quaternions."""
    i0, i1, w = resampled_frames(len(rotations), src_fps, dst_fps)
    q = matrix_to_quaternion(rotations)  # [F, J, 4]
    q = slerp(q[i0], q[i1], w[:, None])
    return quaternion_to_matrix(q), _lerp(root_positions, i0, i1, w)


def resample_bvh(bvh: BVH, fps: float) -> BVH:
    """The clip at another frame rate; every joint's position channels are interpolated too."""
    translations = _lerp(bvh.translations(), *resampled_frames(bvh.num_frames, bvh.fps, fps))
    rotations, root = resample_rotations(bvh.rotations(), bvh.root_positions(), bvh.fps, fps)
    return BVH.from_rotations(bvh.skeleton, rotations, root, fps, translations)


def _lerp(x: np.ndarray, i0: np.ndarray, i1: np.ndarray, w: np.ndarray) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    w = w.reshape((-1,) + (1,) * (x.ndim - 1))
    return (1 - w) * x[i0] + w * x[i1]
