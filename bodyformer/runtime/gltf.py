"""glTF 2.0 binary answers, written with pygltflib: GLB (the model's own skeleton) and VRM Animation
1.0 (`.vrma`: the normalized humanoid, VRMC_vrm_animation).

Both are metres, Y up, one node per bone with its rest translation and rotation, and per sample
one animation of rotation channels sampled at the model's fps (LINEAR). The models make no root
translation, so the GLB's root stays where the rest pose puts it; a VRMA's hips get a translation
channel only where joints above them (folded into the hips) move them. The
speech's words and modes travel in the scene's `extras`, each sample's seed in its animation's.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pygltflib as gl

from bodyformer.motion.humanoid import NormalizedHumanoid
from bodyformer.motion.kinematics import global_rotations
from bodyformer.motion.rotations import matrix_to_quaternion
from bodyformer.motion.skeleton import Skeleton

# The reference skeletons (Bandai Namco, GENEA-style BVH) are in centimetres.
METRES_PER_UNIT = 0.01
VRMA_EXTENSION = "VRMC_vrm_animation"
GENERATOR = "BodyFormer gesture service"


@dataclass(frozen=True)
class Clip:
    """One sample as one glTF animation."""

    name: str
    rotations: np.ndarray  # [T, B, 3, 3] local rotations of the file's bones, in node order
    extras: dict = field(default_factory=dict)
    root_translations: np.ndarray | None = None  # [T, 3] node 0's translation in metres, where it moves


def gltf_quaternions(rotations: np.ndarray) -> np.ndarray:
    """Rotations [T, ..., 3, 3] -> float32 quaternions [T, ..., 4] as glTF orders them (x, y, z, w),
    each frame on the same hemisphere as the one before, so interpolation takes the short way."""
    q = matrix_to_quaternion(rotations)[..., [1, 2, 3, 0]]
    flips = np.sum(q[1:] * q[:-1], axis=-1) < 0  # [T-1, ...]
    sign = np.concatenate([np.ones_like(q[:1, ..., 0]), np.cumprod(np.where(flips, -1.0, 1.0), axis=0)])
    return (q * sign[..., None]).astype(np.float32)


class _Writer:
    """A glTF document and its one binary buffer, arrays appended as views with their accessors."""

    def __init__(self, extras: dict) -> None:
        self.gltf = gl.GLTF2(asset=gl.Asset(version="2.0", generator=GENERATOR), scene=0)
        self.extras = extras
        self.blob = bytearray()

    def accessor(self, values: np.ndarray, kind: str, bounds: bool = False) -> int:
        """Float32 `values` [count, ...] as an accessor of type `kind` (SCALAR, VEC3, VEC4, MAT4)."""
        data = np.ascontiguousarray(values, dtype=np.float32)
        self.gltf.bufferViews.append(gl.BufferView(buffer=0, byteOffset=len(self.blob), byteLength=data.nbytes))
        self.blob += data.tobytes()  # float32 views stay 4-byte aligned
        flat = data.reshape(len(data), -1)
        self.gltf.accessors.append(gl.Accessor(
            bufferView=len(self.gltf.bufferViews) - 1, componentType=gl.FLOAT, count=len(data), type=kind,
            min=flat.min(axis=0).tolist() if bounds else None, max=flat.max(axis=0).tolist() if bounds else None))
        return len(self.gltf.accessors) - 1

    def skeleton(self, names: list[str], parents: np.ndarray, translations: np.ndarray,
                 rotations: np.ndarray) -> None:
        """Nodes 0..B-1: names, parents [B] (-1 for a root: the scene's nodes), rest translations [B, 3] in
        metres and rest rotations [B, 3, 3]."""
        quaternions = gltf_quaternions(rotations[None])[0]
        for b, name in enumerate(names):
            is_identity = np.allclose(quaternions[b], (0, 0, 0, 1), atol=1e-7)
            self.gltf.nodes.append(gl.Node(name=name, translation=translations[b].tolist(),
                                           rotation=None if is_identity else quaternions[b].tolist()))
        for b, parent in enumerate(parents.tolist()):
            if parent >= 0:
                self.gltf.nodes[parent].children.append(b)
        self.gltf.scenes.append(gl.Scene(name="motion", nodes=np.flatnonzero(parents < 0).tolist(), extras=self.extras))

    def animations(self, clips: list[Clip], fps: float) -> None:
        """One animation per clip, a rotation channel per node, all on one time accessor."""
        frames = len(clips[0].rotations)
        times = self.accessor(np.arange(frames) / fps, gl.SCALAR, bounds=True)  # the spec wants its min and max
        for clip in clips:
            quaternions = gltf_quaternions(clip.rotations)  # [T, B, 4]
            animation = gl.Animation(name=clip.name, extras=clip.extras)
            for b in range(quaternions.shape[1]):
                animation.samplers.append(gl.AnimationSampler(
                    input=times, output=self.accessor(quaternions[:, b], gl.VEC4), interpolation=gl.ANIM_LINEAR))
                animation.channels.append(gl.AnimationChannel(
                    sampler=b, target=gl.AnimationChannelTarget(node=b, path=gl.ROTATION)))
            if clip.root_translations is not None:
                animation.samplers.append(gl.AnimationSampler(
                    input=times, output=self.accessor(clip.root_translations, gl.VEC3), interpolation=gl.ANIM_LINEAR))
                animation.channels.append(gl.AnimationChannel(
                    sampler=len(animation.samplers) - 1, target=gl.AnimationChannelTarget(node=0, path=gl.TRANSLATION)))
            self.gltf.animations.append(animation)

    def glb(self) -> bytes:
        self.gltf.buffers.append(gl.Buffer(byteLength=len(self.blob)))
        self.gltf.set_binary_blob(bytes(self.blob))
        return b"".join(self.gltf.save_to_bytes())


def to_glb(skeleton: Skeleton, root_position: np.ndarray, rest: np.ndarray, clips: list[Clip], fps: float,
           extras: dict) -> bytes:
    """The model's skeleton as a skinned armature (nodes in joint order, rest local rotations
    `rest` [J, 3, 3], the root at `root_position` [3] in skeleton units) and one animation per clip
    of its local rotations [T, J, 3, 3]: the BVH answer's motion, in metres. The skin (no mesh) makes
    importers such as Blender's build one armature; its inverse bind matrices are the rest pose's."""
    writer = _Writer(extras)
    translations = skeleton.offsets.copy()
    translations[0] = root_position
    translations *= METRES_PER_UNIT
    writer.skeleton(list(skeleton.names), skeleton.parents, translations, rest)
    world = np.tile(np.eye(4), (skeleton.num_joints, 1, 1))
    world[:, :3, :3] = global_rotations(skeleton, rest)
    for j in range(skeleton.num_joints):  # rest positions, parents first
        p = skeleton.parents[j]
        world[j, :3, 3] = translations[j] if p < 0 else world[p, :3, 3] + world[p, :3, :3] @ translations[j]
    # glTF matrices are column-major: the transpose of each matrix, flattened row by row
    writer.gltf.skins.append(gl.Skin(name="skeleton", skeleton=0, joints=list(range(skeleton.num_joints)),
                                     inverseBindMatrices=writer.accessor(np.linalg.inv(world).transpose(0, 2, 1),
                                                                         gl.MAT4)))
    writer.animations(clips, fps)
    return writer.glb()


def to_vrma(humanoid: NormalizedHumanoid, clip: Clip, fps: float, extras: dict) -> bytes:
    """One clip of normalized local rotations [T, K, 3, 3] (NormalizedHumanoid.local_rotations) as
    VRM Animation 1.0: the humanoid bones as nodes in the VRM T-pose with identity rest rotations,
    named and mapped by their VRM names."""
    writer = _Writer(extras)
    rest = np.tile(np.eye(3), (len(humanoid.bones), 1, 1))
    writer.skeleton(list(humanoid.bones), humanoid.parents, humanoid.offsets * METRES_PER_UNIT, rest)
    writer.animations([clip], fps)
    writer.gltf.extensionsUsed = [VRMA_EXTENSION]
    writer.gltf.extensions = {VRMA_EXTENSION: {
        "specVersion": "1.0", "humanoid": {"humanBones": {bone: {"node": k} for k, bone in enumerate(humanoid.bones)}}}}
    return writer.glb()
