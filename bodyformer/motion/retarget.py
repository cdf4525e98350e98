"""Retargeting onto a user's rig: which of its joints is which humanoid bone, and the model's motion
played on it by world-space bone directions, so that its own rest pose (T or A, bone rolls, Z up,
centimetres) comes out right.

Both skeletons are brought to the normalized VRM T-pose (motion.humanoid): the model's frames
become normalized world rotations N (each bone's rotation from its T-pose), and the rig's T-pose
world rotation P is found from its rest by the same swings. A mapped rig bone then plays N P, so
it points where the model's bone points and keeps its own roll. The rig's spine (1 to 5 bones from
the hips to the neck) takes the model's spine rotation spread along it, its neck chain the model's
neck; twist bones, fingers and every other joint keep their rest relative to their parent,
fingers half curled.

The rig is first turned to face +Z with Y up (its left, told by where its arms are, along +X), the
frame the model's motion is in: a virtual root joint above the rig's own tops holds that turn.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bodyformer.humanoid_bones import VRM_PARENTS, humanoid_bones_from_names
from bodyformer.motion.humanoid import NormalizedHumanoid
from bodyformer.motion.rotations import axis_rotation, matrix_to_quaternion, quaternion_to_matrix, slerp
from bodyformer.motion.skeleton import Skeleton

# An avatar needs these to gesture (legs are retargeted where it has them).
AVATAR_BONES = ("hips", "spine", "head", *(f"{side}{part}" for side in ("left", "right")
                                           for part in ("UpperArm", "LowerArm", "Hand")))
_FINGER_WORDS = ("thumb", "index", "middle", "ring", "pinky", "little", "finger")
FINGER_CURL_DEGREES = 25.0  # each finger joint of a relaxed hand; thumbs half as much
_ROOT = "(scene)"  # the virtual root's name in the rig's Skeleton


class MissingBones(ValueError):
    """A rig without a required humanoid bone: what was found and what is missing."""

    def __init__(self, found: dict[str, str], missing: list[str], how: str) -> None:
        listed = ", ".join(f"{bone}={node!r}" for bone, node in found.items()) or "none"
        super().__init__(f"the avatar's skeleton has no {', '.join(missing)} ({how}); found {listed}. "
                         "Name them in bone_map, e.g. {\"leftUpperArm\": \"<node name>\"}")
        self.found, self.missing = found, missing


@dataclass(frozen=True)
class Rig:
    """A user's skeleton as its file holds it: joints with parents first, `parents` -1 for a top joint.
    Rotations are the nodes' own (rest local rotations, the value set on a node); `above` is the world
    rotation of whatever lies above each top joint (the file's armature and scene nodes; identity
    below a top). `positions` are rest world positions in the file's units."""

    names: tuple[str, ...]
    parents: np.ndarray  # [B]
    rest: np.ndarray  # [B, 3, 3]
    above: np.ndarray  # [B, 3, 3]
    positions: np.ndarray  # [B, 3]
    humanoid: dict[str, int] | None = None  # the file's own VRM humanBones: bone -> joint

    def world_rotations(self) -> np.ndarray:
        world = np.empty_like(self.rest)
        for b, p in enumerate(self.parents.tolist()):
            world[b] = (world[p] if p >= 0 else self.above[b]) @ self.rest[b]
        return world

    def children(self) -> list[list[int]]:
        found: list[list[int]] = [[] for _ in self.names]
        for b, p in enumerate(self.parents.tolist()):
            if p >= 0:
                found[p].append(b)
        return found


def map_bones(rig: Rig, bone_map: dict[str, str] | None = None) -> tuple[tuple[str, ...], str]:
    """Each joint's VRM humanoid bone ("" for none) and how they were found: the file's VRM humanoid,
    else the names (Mixamo, Unreal, Rigify, Character Creator, Blender), else the tree's shape;
    `bone_map` (VRM bone -> node name) overrides any of it. MissingBones without AVATAR_BONES;
    ValueError for a bone_map naming what is not there."""
    if rig.humanoid:
        bones, how = [""] * len(rig.names), "the file's VRM humanoid"
        for bone, joint in rig.humanoid.items():
            bones[joint] = bone
    else:
        bones, how = list(humanoid_bones_from_names(rig.names)), "by the joints' names"
        _derive_spine(rig, bones)
        if any(b not in bones for b in AVATAR_BONES):
            shaped = _bones_by_shape(rig)
            if shaped is not None and all(b in shaped for b in AVATAR_BONES):
                bones, how = shaped, "by the skeleton's shape"
    if bone_map:
        how += " and bone_map"
        unknown = sorted(b for b in bone_map if b not in VRM_PARENTS)
        if unknown:
            raise ValueError(f"bone_map: {unknown} are not VRM humanoid bone names (hips, spine, leftUpperArm, ...)")
        absent = sorted(n for n in bone_map.values() if n not in rig.names)
        if absent:
            raise ValueError(f"bone_map: the avatar has no joints named {absent}")
        for bone, node in bone_map.items():
            bones = ["" if b == bone else b for b in bones]
            bones[rig.names.index(node)] = bone
    _derive_spine(rig, bones)
    missing = [b for b in AVATAR_BONES if b not in bones]
    if missing:
        found = {b: rig.names[j] for j, b in enumerate(bones) if b}
        raise MissingBones(found, missing, how)
    return tuple(bones), how


def _path(rig: Rig, top: int, joint: int) -> list[int]:
    """Joints from `top` (excluded) down to `joint` (included); [] when `joint` is not below `top`."""
    path = []
    while joint >= 0 and joint != top:
        path.append(joint)
        joint = int(rig.parents[joint])
    return path[::-1] if joint == top else []


def _derive_spine(rig: Rig, bones: list[str]) -> None:
    """The spine, where no name said it: the hips' child on the way to the neck or head (Unreal's spine_01)."""
    if "spine" in bones or "hips" not in bones:
        return
    hips = bones.index("hips")
    top = next((bones.index(b) for b in ("chest", "upperChest", "neck", "head") if b in bones), None)
    path = [] if top is None else _path(rig, hips, top)
    if len(path) >= 2 and not bones[path[0]]:
        bones[path[0]] = "spine"


def _bones_by_shape(rig: Rig) -> list[str] | None:
    """The humanoid bones of a rig whose names say nothing, from its tree: the hips are where the legs and
    the spine part, the chest where the arms and the neck do; left is +X (glTF's and Blender's
    convention alike). None where the tree is not so shaped."""
    children = rig.children()
    size = np.ones(len(rig.names), dtype=int)
    for b in range(len(rig.names) - 1, -1, -1):  # parents first, so children are summed before them
        if rig.parents[b] >= 0:
            size[rig.parents[b]] += size[b]
    reach = {b: max(abs(rig.positions[d, 0] - rig.positions[b, 0]) for d in _subtree(children, b))
             for b in range(len(rig.names))}

    def branches(b: int) -> list[int]:
        return sorted((c for c in children[b] if size[c] >= 2), key=lambda c: -size[c])

    def chain(b: int) -> list[int]:  # b and its only children, down to a leaf or a fork
        out = [b]
        while len(children[out[-1]]) == 1:
            out.append(children[out[-1]][0])
        return out

    tops = [b for b in range(len(rig.names)) if rig.parents[b] < 0]
    hips = chain(max(tops, key=lambda b: size[b]))[-1]
    if len(branches(hips)) < 3:
        return None
    spine_start, *legs = branches(hips)[:3]
    spine = chain(spine_start)
    chest = spine[-1]
    if len(branches(chest)) < 3:
        return None
    arms_and_neck = branches(chest)[:3]
    neck_start = min(arms_and_neck, key=lambda c: reach[c])
    arms = [c for c in arms_and_neck if c != neck_start]
    bones = [""] * len(rig.names)
    bones[hips] = "hips"
    bones[spine[0]] = "spine"
    if len(spine) >= 2:
        bones[spine[-1]] = "chest"
    neck = chain(neck_start)
    if len(neck) >= 3 and not children[neck[-1]]:
        neck = neck[:-1]  # an end bone (head top)
    bones[neck[-1]] = "head"
    if len(neck) >= 2:
        bones[neck[0]] = "neck"
    for limbs, parts in ((arms, ("Shoulder", "UpperArm", "LowerArm", "Hand")), (legs, ("UpperLeg", "LowerLeg", "Foot", "Toes"))):
        left, right = sorted(limbs, key=lambda c: -np.mean(rig.positions[list(_subtree(children, c)), 0]))
        for side, start in (("left", left), ("right", right)):
            joints = chain(start)
            if len(joints) < 3:
                return None
            # the upper arm (thigh) and forearm (shin) are the two longest bones in a row
            lengths = np.linalg.norm(np.diff(rig.positions[joints], axis=0), axis=-1)
            k = int(np.argmax(lengths[:-1] + lengths[1:]))
            first = 1 if parts[0] == "Shoulder" else 0  # legs have no bone before the thigh
            for offset, part in enumerate(parts[first:]):
                if k + offset < len(joints):
                    bones[joints[k + offset]] = f"{side}{part}"
            if first and k >= 1:
                bones[joints[k - 1]] = f"{side}Shoulder"
    return bones


def _subtree(children: list[list[int]], b: int) -> list[int]:
    out, stack = [], [b]
    while stack:
        out.append(stack.pop())
        stack.extend(children[out[-1]])
    return out


def _canonical_turn(rig: Rig, bones: tuple[str, ...]) -> np.ndarray:
    """The rotation [3, 3] taking the rig's world to the model's: its up (hips to head) to +Y, its left
    (right thigh to left, as NormalizedHumanoid's hips have it; without legs, right upper arm to left) to +X."""
    at = {b: rig.positions[j] for j, b in enumerate(bones) if b}
    up = at["head"] - at["hips"]
    up /= np.linalg.norm(up)
    side = "UpperLeg" if "leftUpperLeg" in at and "rightUpperLeg" in at else "UpperArm"
    left = at[f"left{side}"] - at[f"right{side}"]
    left = left - np.dot(left, up) * up
    left /= np.linalg.norm(left)
    return np.stack([left, up, np.cross(left, up)])  # rows: the rig's axes onto the model's X, Y, Z


class Retargeter:
    """The model's motion on a rig. `model`: the model's skeleton and its NormalizedHumanoid."""

    def __init__(self, model_skeleton: Skeleton, model_humanoid: NormalizedHumanoid, rig: Rig,
                 bones: tuple[str, ...]) -> None:
        self.model_skeleton, self.model = model_skeleton, model_humanoid
        self.rig, self.bones = rig, bones
        turn = _canonical_turn(rig, bones)
        world = rig.world_rotations()
        # the rig as a Skeleton under a virtual root that turns it to the model's frame
        parents = np.concatenate([[-1], np.where(rig.parents >= 0, rig.parents + 1, 0)])
        offsets = np.zeros((len(parents), 3))
        for b, p in enumerate(rig.parents.tolist()):
            frame, origin = (world[p], rig.positions[p]) if p >= 0 else (np.eye(3), np.zeros(3))
            offsets[b + 1] = frame.T @ (rig.positions[b] - origin)
        self.skeleton = Skeleton((_ROOT, *rig.names), parents, offsets, [()] * len(parents))
        reference = np.concatenate([turn[None], np.where(rig.parents[:, None, None] >= 0, rig.rest,
                                                         rig.above @ rig.rest)])
        self.turn = turn
        self.humanoid = NormalizedHumanoid.build(self.skeleton, ("", *bones), reference, required=AVATAR_BONES)
        self._plan()

    def _plan(self) -> None:
        """Which model bone (or blend of bones) drives each rig joint: `source[j]` the model bone, or -1;
        the spine and neck chains as (joint, lower model bone, upper model bone, weight)."""
        j_of = {b: j for j, b in enumerate(self.bones) if b}
        m_of = {b: k for k, b in enumerate(self.model.bones)}
        self.source = np.array([m_of.get(b, -1) if b else -1 for b in self.bones])
        self.blends: list[tuple[int, int, int, float]] = []
        neck = "neck" if "neck" in j_of else "head"
        model_top = "neck" if "neck" in m_of else "head"
        model_spine = [m_of["hips"], *self._model_path("hips", model_top)[:-1]]
        self._blend(self._rig_path("hips", neck)[:-1], model_spine)
        if neck == "neck":  # the model's neck (or, without one, its top spine bone) over the rig's neck chain
            model_neck = [model_spine[-1], *([m_of["neck"]] if model_top == "neck" else [])]
            self._blend([j_of["neck"], *self._rig_path("neck", "head")[:-1]], model_neck)
        self.curl = self._finger_curls()
        # the joints that keep their T-pose relative to their parent (fingers curled), by depth
        driven = set(np.flatnonzero(self.source >= 0).tolist()) | {j for j, *_ in self.blends}
        self._kept_local = self.humanoid.tpose_local[1:].copy()
        for j, curl in self.curl.items():
            self._kept_local[j] = curl @ self._kept_local[j]
        depth = np.zeros(len(self.bones), dtype=int)
        for j, p in enumerate(self.rig.parents.tolist()):
            depth[j] = depth[p] + 1 if p >= 0 else 0
        kept = [j for j in range(len(self.bones)) if j not in driven]
        self._kept = [(np.array(level), self.rig.parents[np.array(level)])
                      for d in sorted({depth[j] for j in kept}) for level in [[j for j in kept if depth[j] == d]]]

    def _rig_path(self, top: str, bone: str) -> list[int]:
        return _path(self.rig, self.bones.index(top), self.bones.index(bone))

    def _model_path(self, top: str, bone: str) -> list[int]:
        """Model bones from `top` (excluded) to `bone` (included), as NormalizedHumanoid indices."""
        k, path, top_k = self.model.bones.index(bone), [], self.model.bones.index(top)
        while k >= 0 and k != top_k:
            path.append(k)
            k = int(self.model.parents[k])
        return path[::-1]

    def _blend(self, joints: list[int], chain: list[int]) -> None:
        """Spread the model's chain (its base bone first) over the rig's joints: joint a of k takes the
        rotation at fraction (a + 1) / k along the chain's m bones, blended between its neighbours."""
        m = len(chain) - 1
        for a, j in enumerate(joints):
            u = (a + 1) * m / len(joints)
            lower = min(int(np.floor(u)), m)
            self.source[j] = -1
            self.blends.append((j, chain[lower], chain[min(lower + 1, m)], u - lower))

    def _finger_curls(self) -> dict[int, np.ndarray]:
        """The relaxed hand: each finger joint bent towards the palm (about the model frame's Z in the
        T-pose, where the palms face down), expressed in its parent's T-pose frame."""
        hands = {self.bones.index(f"{side}Hand"): sign for side, sign in (("left", -1.0), ("right", 1.0))}
        curls = {}
        for j, name in enumerate(self.rig.names):
            lower = name.lower()
            if not any(w in lower for w in _FINGER_WORDS) or self.source[j] >= 0:
                continue
            ancestor = int(self.rig.parents[j])
            while ancestor >= 0 and ancestor not in hands:
                ancestor = int(self.rig.parents[ancestor])
            if ancestor < 0:
                continue
            degrees = FINGER_CURL_DEGREES / (2 if "thumb" in lower else 1)
            bend = axis_rotation(np.radians(degrees) * hands[ancestor], 2)
            parent = self.humanoid.tpose_world[int(self.skeleton.parents[j + 1])]
            curls[j] = parent.T @ bend @ parent
        return curls

    def __call__(self, rotations: np.ndarray) -> np.ndarray:
        """The model's local rotations [..., J, 3, 3] -> the rig's node rotations [..., B, 3, 3] (the
        value to set on each node, rest included)."""
        normalized = self.model.world_rotations(self.model_skeleton, rotations)  # [..., K, 3, 3]
        tpose_world = self.humanoid.tpose_world[1:]
        world = np.empty((*normalized.shape[:-3], len(self.bones), 3, 3))
        mapped = np.flatnonzero(self.source >= 0)
        world[..., mapped, :, :] = normalized[..., self.source[mapped], :, :] @ tpose_world[mapped]
        if self.blends:
            joints, lower, upper, weights = (np.array(c) for c in zip(*self.blends))
            chain = np.unique(np.concatenate([lower, upper]))  # the model bones blended, as quaternions
            q = matrix_to_quaternion(normalized[..., chain, :, :])
            lower, upper = np.searchsorted(chain, lower), np.searchsorted(chain, upper)
            world[..., joints, :, :] = quaternion_to_matrix(slerp(q[..., lower, :], q[..., upper, :], weights)) \
                @ tpose_world[joints]
        for joints, parents in self._kept:  # a level of the tree at a time, parents first
            parent = np.where((parents < 0)[:, None, None], self.turn, world[..., np.maximum(parents, 0), :, :])
            world[..., joints, :, :] = parent @ self._kept_local[joints]
        # back to node values: under a parent joint its local rotation, at a top the rig's own world
        local = np.empty_like(world)
        top = self.rig.parents < 0
        local[..., top, :, :] = np.swapaxes(self.rig.above[top], -1, -2) @ self.turn.T @ world[..., top, :, :]
        child = ~top
        local[..., child, :, :] = np.swapaxes(world[..., self.rig.parents[child], :, :], -1, -2) @ world[..., child, :, :]
        return local
