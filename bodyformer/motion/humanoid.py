"""VRM 1.0 humanoid bones: which joint of a skeleton is which humanoid bone, and motion re-expressed
on the normalized humanoid that VRM Animation (VRMC_vrm_animation 1.0) files carry.

The normalized humanoid stands in the VRM T-pose (facing +Z, Y up, arms along +-X, legs straight
down) with every bone's rest rotation the identity in world space. A capture rig's joints have
frames of their own (the Bandai Namco rig's bones all point along their local X), so each joint's
T-pose world rotation P is found once, by posing the rig: from a natural standing pose (the
model's mean pose), each chain bone swings to its T-pose direction and the others keep their pose
relative to their parent. A frame's world rotation G then plays on the normalized bone as G P^-1,
which is the identity in the T-pose and moves every child exactly as the rig does. Joints without
a humanoid counterpart are folded into their parents: their bones are dropped and the mapped
children keep their own world rotations.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bodyformer.humanoid_bones import REQUIRED_BONES, check_humanoid_bones
from bodyformer.motion.kinematics import forward_kinematics, global_rotations
from bodyformer.motion.skeleton import Skeleton

# The T-pose direction of each chain bone, towards the first of its chain children the rig has.
_UP, _LEFT, _DOWN = (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (0.0, -1.0, 0.0)
_CHAINS: dict[str, tuple[tuple[str, ...], tuple[float, float, float] | None]] = {
    "spine": (("chest", "upperChest", "neck", "head"), _UP),
    "chest": (("upperChest", "neck", "head"), _UP),
    "upperChest": (("neck", "head"), _UP),
    "neck": (("head",), _UP),
    **{f"{side}{part}": ((f"{side}{child}",), direction)
       for side, sign in (("left", 1.0), ("right", -1.0))
       for part, child, direction in (("UpperArm", "LowerArm", (sign, 0.0, 0.0)), ("LowerArm", "Hand", (sign, 0.0, 0.0)),
                                      ("UpperLeg", "LowerLeg", _DOWN), ("LowerLeg", "Foot", _DOWN),
                                      ("Foot", "Toes", None))},  # None: toes forward (+Z), the foot's pitch kept
}


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation [3,3] that turns direction a into direction b."""
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    axis, cos = np.cross(a, b), float(np.dot(a, b))
    if cos < -1 + 1e-9:  # opposite: half a turn about any axis perpendicular to a
        axis = np.cross(a, (1.0, 0.0, 0.0) if abs(a[0]) < 0.9 else (0.0, 1.0, 0.0))
        axis /= np.linalg.norm(axis)
        return 2 * np.outer(axis, axis) - np.eye(3)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + k + k @ k / (1 + cos)


@dataclass(frozen=True)
class NormalizedHumanoid:
    """A skeleton's humanoid bones on the normalized VRM T-pose rest (identity rest rotations).

    Bones are the mapped joints in skeleton order, so a parent comes before its children; their
    parent is the nearest mapped ancestor, which for any sane rig is VRM's parent (or its nearest
    present ancestor) as three-vrm's VRMAnimationLoaderPlugin assumes."""

    joints: np.ndarray  # [K] the skeleton joint of each bone
    bones: tuple[str, ...]  # [K] VRM humanoid bone names
    parents: np.ndarray  # [K] parent bone, -1 for the hips
    offsets: np.ndarray  # [K, 3] T-pose translation from the parent bone; the hips' from the ground
    tpose_world: np.ndarray  # [J, 3, 3] every skeleton joint's world rotation in the T-pose
    tpose_local: np.ndarray  # [J, 3, 3] the same as the rig's local rotations
    reference_hips: np.ndarray  # [3] where the reference pose puts the hips, the root at the origin

    @classmethod
    def build(cls, skeleton: Skeleton, bones: tuple[str, ...], reference: np.ndarray,
              required: tuple[str, ...] = REQUIRED_BONES) -> "NormalizedHumanoid":
        """reference: local rotations [J, 3, 3] of a natural standing pose facing +Z with Y up
        (a model's mean pose); ValueError when the rig lacks a `required` humanoid bone (VRM's
        by default; an avatar needs no legs)."""
        check_humanoid_bones(skeleton.names, bones)
        missing = [b for b in required if b not in bones]
        if missing:
            raise ValueError(f"the skeleton has no joint for the required humanoid bones {missing}")
        if next(b for b in bones if b) != "hips":
            raise ValueError("the hips must come before every other humanoid joint")
        joint_of = {b: j for j, b in enumerate(bones) if b}
        world = global_rotations(skeleton, reference)
        positions = forward_kinematics(skeleton, reference, np.zeros(3))
        swings = np.empty_like(world)
        for j, bone in enumerate(bones):
            parent = int(skeleton.parents[j])
            if bone == "hips":
                up = positions[joint_of["spine"]] - positions[j]
                side = "UpperLeg" if "leftUpperLeg" in joint_of and "rightUpperLeg" in joint_of else "UpperArm"
                left = positions[joint_of[f"left{side}"]] - positions[joint_of[f"right{side}"]]
                y = up / np.linalg.norm(up)
                x = left - np.dot(left, y) * y
                x /= np.linalg.norm(x)
                swings[j] = np.stack([x, y, np.cross(x, y)])  # the inverse of the frame (x, y, z): onto the axes
            elif bone in _CHAINS and any(c in joint_of for c in _CHAINS[bone][0]):
                children, target = _CHAINS[bone]
                child = next(joint_of[c] for c in children if c in joint_of)
                direction = positions[child] - positions[j]
                if target is None:
                    target = (0.0, direction[1], float(np.hypot(direction[0], direction[2])))
                swings[j] = _rotation_between(direction, np.asarray(target))
            else:  # keeps its pose relative to its parent
                swings[j] = swings[parent] if parent >= 0 else np.eye(3)
        tpose_world = swings @ world
        tpose_local = tpose_world.copy()
        tpose_local[1:] = np.swapaxes(tpose_world[skeleton.parents[1:]], -1, -2) @ tpose_world[1:]
        tpose = forward_kinematics(skeleton, tpose_local, np.zeros(3))
        mapped = np.array([j for j, b in enumerate(bones) if b])
        bone_index = {int(j): k for k, j in enumerate(mapped)}
        parents = []
        for j in mapped:
            ancestor = int(skeleton.parents[j])
            while ancestor >= 0 and ancestor not in bone_index:
                ancestor = int(skeleton.parents[ancestor])
            parents.append(bone_index.get(ancestor, -1))
        parents = np.array(parents)
        offsets = tpose[mapped] - np.where(parents[:, None] >= 0, tpose[mapped[np.maximum(parents, 0)]], 0.0)
        hips = bone_index[joint_of["hips"]]
        # the hips above the ground: the lowest bone of the T-pose (a foot or toe, if any) at height 0
        offsets[hips] = (0.0, tpose[joint_of["hips"], 1] - tpose[mapped, 1].min(), 0.0)
        return cls(mapped, tuple(bones[j] for j in mapped), parents, offsets, tpose_world, tpose_local,
                   positions[joint_of["hips"]])

    def hips_translations(self, skeleton: Skeleton, rotations: np.ndarray) -> np.ndarray | None:
        """The hips bone's translation [T, 3] for local rotations [T, J, 3, 3] with the root fixed,
        when joints above the hips move them (the Bandai Namco rig's joint_Root); None when the
        hips stay at their rest translation."""
        hips = self.joints[0]
        moved = forward_kinematics(skeleton, rotations, np.zeros(3))[:, hips] - self.reference_hips
        if np.abs(moved).max() < 1e-4 * np.abs(self.offsets[0]).max():
            return None
        return self.offsets[0] + moved

    def world_rotations(self, skeleton: Skeleton, rotations: np.ndarray) -> np.ndarray:
        """The rig's local rotations [..., J, 3, 3] as normalized world rotations [..., K, 3, 3]: each
        bone's rotation from the T-pose, the identity in it (what retargeting plays on another rig)."""
        return global_rotations(skeleton, rotations)[..., self.joints, :, :] \
            @ np.swapaxes(self.tpose_world[self.joints], -1, -2)

    def local_rotations(self, skeleton: Skeleton, rotations: np.ndarray) -> np.ndarray:
        """The rig's local rotations [..., J, 3, 3] as normalized local rotations [..., K, 3, 3]."""
        world = self.world_rotations(skeleton, rotations)
        local = world.copy()
        child = self.parents >= 0
        local[..., child, :, :] = np.swapaxes(world[..., self.parents[child], :, :], -1, -2) @ world[..., child, :, :]
        return local
