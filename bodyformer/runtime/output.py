"""Generated rotations to the output formats: BVH on the model's reference skeleton, quaternions
(what the service's JSON and gRPC answers carry), and the CLI's JSON frames."""
from __future__ import annotations

import numpy as np

from bodyformer.motion.bvh import BVH, write_bvh
from bodyformer.motion.rotations import matrix_to_quaternion, sixd_to_matrix


def sixd_to_rotations(sixd: np.ndarray) -> np.ndarray:
    """A model's 6D output [..., J*6] (denormalised) -> rotation matrices [..., J, 3, 3] float32."""
    return sixd_to_matrix(sixd.reshape(*sixd.shape[:-1], -1, 6)).astype(np.float32)


def to_bvh(skeleton_bvh: BVH, rotations: np.ndarray, fps: float) -> str:
    """BVH text: local rotations [T,J,3,3] as Euler channels in each joint's order on the reference
    skeleton; the root stays where the reference's first frame puts it."""
    T = len(rotations)
    root = np.repeat(skeleton_bvh.root_positions()[:1], T, axis=0)  # [T,3]
    return write_bvh(BVH.from_rotations(skeleton_bvh.skeleton, rotations, root, fps))


def to_quaternions(rotations: np.ndarray) -> np.ndarray:
    """Rotations [..., J, 3, 3] -> float32 unit quaternions [..., J, 4] (w, x, y, z), w >= 0."""
    return matrix_to_quaternion(rotations).astype(np.float32)


def to_json_frames(rotations: np.ndarray) -> list[list[list[float]]]:
    """Rotations [T,J,3,3] -> per frame, per joint, a unit quaternion [w, x, y, z]."""
    return np.round(matrix_to_quaternion(rotations), 6).tolist()
