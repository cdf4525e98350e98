"""Motion layer: BVH files, skeletons, rotations, forward kinematics, resampling.

Imports only numpy and scipy.
"""

from bodyformer.motion.bvh import BVH, BVHError, read_bvh, write_bvh
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.resample import resample_bvh, resample_rotations
from bodyformer.motion.rotations import (euler_to_matrix, matrix_to_euler, matrix_to_quaternion,
                                         matrix_to_sixd, quaternion_to_matrix, sixd_to_matrix, slerp)
from bodyformer.motion.skeleton import Skeleton, select_joints, sub_skeleton

__all__ = [
    "BVH", "BVHError", "Skeleton", "euler_to_matrix", "forward_kinematics", "matrix_to_euler",
    "matrix_to_quaternion", "matrix_to_sixd", "quaternion_to_matrix", "read_bvh", "resample_bvh",
    "resample_rotations", "select_joints", "sixd_to_matrix", "slerp", "sub_skeleton", "write_bvh",
]
