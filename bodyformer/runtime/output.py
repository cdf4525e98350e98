"""Generated rotations to the output formats: BVH on the model's reference skeleton, quaternions
(what the service's JSON and gRPC answers carry), the CLI's JSON frames, and glTF: GLB on the
reference skeleton and VRM Animation on the normalized humanoid (runtime.gltf)."""
from __future__ import annotations

import numpy as np

from bodyformer.motion.bvh import BVH, write_bvh
from bodyformer.motion.humanoid import NormalizedHumanoid
from bodyformer.motion.rotations import matrix_to_quaternion, sixd_to_matrix
from bodyformer.runtime.gltf import METRES_PER_UNIT, Clip, to_glb, to_vrma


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


class AnimationFiles:
    """One model's glTF answers. `reference` [J, 3, 3] is a natural standing pose of its skeleton
    (its mean pose), from which the T-pose is found (motion.humanoid): the GLB's rest pose, and
    the rest the VRMA's rotations are relative to. A skeleton without the humanoid bones VRM
    requires still gets GLBs, resting in the BVH's own rest pose (no rotation)."""

    def __init__(self, skeleton_bvh: BVH, humanoid_bones: tuple[str, ...], reference: np.ndarray, fps: float,
                 stem: str) -> None:
        self.skeleton = skeleton_bvh.skeleton
        self.root_position = skeleton_bvh.root_positions()[0]  # where to_bvh keeps the root
        self.fps, self.stem = fps, stem
        try:
            self.humanoid: NormalizedHumanoid | None = NormalizedHumanoid.build(self.skeleton, humanoid_bones, reference)
            self.not_humanoid = ""
        except ValueError as error:
            self.humanoid, self.not_humanoid = None, str(error)

    def name(self, seed: int) -> str:
        """A sample's animation (and file) name."""
        return f"{self.stem}-seed{seed}"

    def glb(self, rotations: np.ndarray, seeds: list[int] | tuple[int, ...], extras: dict) -> bytes:
        """Samples' local rotations [N, T, J, 3, 3] as one GLB with one animation each."""
        rest = self.humanoid.tpose_local if self.humanoid else np.tile(np.eye(3), (self.skeleton.num_joints, 1, 1))
        clips = [Clip(self.name(seed), r, {"seed": seed}) for r, seed in zip(rotations, seeds)]
        return to_glb(self.skeleton, self.root_position, rest, clips, self.fps, extras)

    def vrma(self, rotations: np.ndarray, seed: int, extras: dict) -> bytes:
        """One sample's local rotations [T, J, 3, 3] as VRM Animation 1.0; ValueError for a
        skeleton without the humanoid bones VRM requires."""
        if self.humanoid is None:
            raise ValueError(f"no VRM Animation for this model: {self.not_humanoid}")
        hips = self.humanoid.hips_translations(self.skeleton, rotations)
        clip = Clip(self.name(seed), self.humanoid.local_rotations(self.skeleton, rotations), {"seed": seed},
                    None if hips is None else hips * METRES_PER_UNIT)
        return to_vrma(self.humanoid, clip, self.fps, extras)
