"""Forward kinematics: local joint rotations -> global joint positions and rotations."""

import numpy as np

from bodyformer.motion.skeleton import Skeleton


def forward_kinematics(skeleton: Skeleton, rotations: np.ndarray, root_positions: np.ndarray,
                       translations: np.ndarray | None = None) -> np.ndarray:
    """Global joint positions [..., J, 3] from local rotations [..., J, 3, 3] and root positions
    [..., 3]. A joint's local transform is its translation then its rotation; the translation is
    translations[..., j, :] when given (BVH position channels), else the skeleton's offset."""
    rotations = np.asarray(rotations, dtype=np.float64)
    if translations is None:
        translations = skeleton.offsets
    translations = np.broadcast_to(translations, rotations.shape[:-1])  # [..., J, 3]
    world_rot = global_rotations(skeleton, rotations)
    positions = np.empty(rotations.shape[:-1])
    positions[..., 0, :] = root_positions
    for j in range(1, skeleton.num_joints):  # parents come first, so they are already done
        p = skeleton.parents[j]
        local = np.einsum("...ab,...b->...a", world_rot[..., p, :, :], translations[..., j, :])
        positions[..., j, :] = positions[..., p, :] + local
    return positions


def global_rotations(skeleton: Skeleton, rotations: np.ndarray) -> np.ndarray:
    """World rotations [..., J, 3, 3] of each joint from local rotations [..., J, 3, 3]."""
    rotations = np.asarray(rotations, dtype=np.float64)
    world_rot = np.empty_like(rotations)
    world_rot[..., 0, :, :] = rotations[..., 0, :, :]
    for j in range(1, skeleton.num_joints):
        world_rot[..., j, :, :] = world_rot[..., skeleton.parents[j], :, :] @ rotations[..., j, :, :]
    return world_rot
