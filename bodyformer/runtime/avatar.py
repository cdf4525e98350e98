"""Users' avatars: a GLB (VRM 0.x and 1.0 included) or a BVH read into a motion.retarget.Rig, within
limits, and the answers on it: the user's own GLB with one animation a sample added (every other
byte of its JSON and binary chunk kept, meshes compressed by EXT_meshopt_compression or
KHR_draco_mesh_compression included), a BVH of its hierarchy, its joints' local rotations.

Only the file's structure is read (nodes, skins, the VRM humanoid, the sizes of buffers, views and
accessors); no mesh is decoded. Every fault is an AvatarError saying what is wrong, and an
AvatarTooLarge for what is over a limit. Parsed avatars are kept in an AvatarCache by content hash.
"""
from __future__ import annotations

import hashlib
import json
import re
import struct
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from bodyformer.motion.bvh import BVH, read_bvh, write_bvh
from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.retarget import Retargeter, Rig, map_bones
from bodyformer.motion.rotations import quaternion_to_matrix
from bodyformer.motion.skeleton import ROTATION_CHANNELS, POSITION_CHANNELS, Skeleton
from bodyformer.runtime.gltf import Clip, gltf_quaternions, to_glb

_MAGIC, _JSON, _BIN = b"glTF", 0x4E4F534A, 0x004E4942
_COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
_TYPE_COUNT = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
# VRM 0.x's thumb bones, by VRM 1.0's names
_VRM0_THUMBS = {f"{side}Thumb{old}": f"{side}Thumb{new}" for side in ("left", "right")
                for old, new in (("Proximal", "Metacarpal"), ("Intermediate", "Proximal"), ("Distal", "Distal"))}
CM_PER_METRE = 100.0  # BVH answers on a glTF avatar are in centimetres, as the service's BVH answers are


class AvatarError(ValueError):
    """An avatar file that cannot be used, and why."""


class AvatarTooLarge(AvatarError):
    """An avatar over a size or count limit."""


@dataclass(frozen=True)
class AvatarLimits:
    max_bytes: int = 64 * 1024 * 1024
    max_nodes: int = 5000  # admits a MetaHuman with its face
    max_bvh_joints: int = 1000


@dataclass(frozen=True, eq=False)
class Avatar:
    """One parsed avatar file: its rig, and what writing answers on it needs."""

    kind: str  # "glb", "vrm" (a GLB with a VRM humanoid) or "bvh"
    rig: Rig
    digest: str  # sha256 of the file
    document: dict | None = None  # a GLB's JSON
    binary: bytes = b""  # a GLB's BIN chunk
    nodes: tuple[int, ...] = ()  # a GLB's node of each rig joint
    bvh: BVH | None = None


def read_avatar(data: bytes, limits: AvatarLimits = AvatarLimits(), digest: str | None = None) -> Avatar:
    """A GLB or BVH avatar (`digest`: its sha256 where known); AvatarError for anything it cannot use."""
    if len(data) > limits.max_bytes:
        raise AvatarTooLarge(f"the avatar is {len(data) / 2**20:.1f} MiB; the limit is {limits.max_bytes / 2**20:.0f} MiB")
    digest = digest or hashlib.sha256(data).hexdigest()
    if data[:4] == _MAGIC:
        return _read_glb(data, limits, digest)
    if data.lstrip()[:9] == b"HIERARCHY":
        return _read_bvh(data, limits, digest)
    raise AvatarError("the avatar must be a glTF binary (.glb or .vrm, starting 'glTF') or a BVH file; "
                      "a .gltf with separate files is not taken: export it as .glb")


def _read_bvh(data: bytes, limits: AvatarLimits, digest: str) -> Avatar:
    text = data.decode("utf-8", errors="replace")
    joints = len(re.findall(r"^\s*(?:ROOT|JOINT)\s", text, re.MULTILINE))
    if joints > limits.max_bvh_joints:
        raise AvatarTooLarge(f"the BVH avatar has {joints} joints; the limit is {limits.max_bvh_joints}")
    try:
        bvh = read_bvh(text if "\n" in text else text + "\n")
    except ValueError as error:
        raise AvatarError(f"the BVH avatar cannot be read: {error}") from None
    skeleton = bvh.skeleton
    n = skeleton.num_joints
    identity = np.tile(np.eye(3), (n, 1, 1))
    positions = forward_kinematics(skeleton, identity, np.zeros(3))
    return Avatar("bvh", Rig(skeleton.names, skeleton.parents, identity, identity.copy(), positions), digest, bvh=bvh)


def _chunks(data: bytes) -> tuple[bytes, bytes]:
    if len(data) < 20:
        raise AvatarError(f"the GLB is truncated: {len(data)} bytes, less than its headers")
    _, version, length = struct.unpack_from("<4sII", data)
    if version != 2:
        raise AvatarError(f"the GLB is glTF version {version}; version 2 is needed")
    if length != len(data):
        raise AvatarError(f"the GLB says it is {length} bytes long but is {len(data)}: truncated or padded")
    chunks, at = [], 12
    while at < length:
        if at + 8 > length:
            raise AvatarError(f"the GLB is truncated inside a chunk header at byte {at}")
        size, kind = struct.unpack_from("<II", data, at)
        if at + 8 + size > length:
            raise AvatarError(f"the GLB's chunk at byte {at} says it is {size} bytes long, past the file's end")
        chunks.append((kind, data[at + 8:at + 8 + size]))
        at += 8 + size
    if not chunks or chunks[0][0] != _JSON:
        raise AvatarError("the GLB's first chunk is not its JSON")
    binary = next((c for k, c in chunks[1:] if k == _BIN), b"")
    return chunks[0][1], binary


def _read_glb(data: bytes, limits: AvatarLimits, digest: str) -> Avatar:
    text, binary = _chunks(data)
    try:
        document = json.loads(text)
    except (ValueError, RecursionError) as error:
        raise AvatarError(f"the GLB's JSON chunk is not valid JSON: {error}") from None
    if not isinstance(document, dict):
        raise AvatarError("the GLB's JSON chunk is not an object")
    nodes = _list(document, "nodes")
    if len(nodes) > limits.max_nodes:
        raise AvatarTooLarge(f"the GLB has {len(nodes)} nodes; the limit is {limits.max_nodes}")
    _check_buffers(document, len(binary))
    parents = _node_parents(nodes)
    joints = sorted({j for skin in _list(document, "skins") for j in _indices(skin, "joints", len(nodes), "skins")})
    if not joints:
        raise AvatarError("the GLB has no skin (no skinned mesh, no bones to move): an avatar needs a rigged character")
    # the rig: the skins' joints and the nodes between them, parents first
    chosen = set(joints)
    for j in joints:
        path, p = [], parents[j]
        while p >= 0 and p not in chosen:
            path.append(p)
            p = parents[p]
        if p >= 0:
            chosen.update(path)
    local = [_node_matrix(n, i) for i, n in enumerate(nodes)]
    world: dict[int, np.ndarray] = {}

    def world_of(i: int) -> np.ndarray:
        if i not in world:
            world[i] = local[i] if parents[i] < 0 else world_of(parents[i]) @ local[i]
        return world[i]

    order = _preorder(nodes, parents, chosen)
    index = {node: b for b, node in enumerate(order)}
    rig_parents = np.array([index.get(parents[n], -1) for n in order])
    rest = np.stack([_rotation(local[n][:3, :3]) for n in order])
    above = np.stack([_rotation(world_of(parents[n])[:3, :3]) if parents[n] >= 0 and rig_parents[b] < 0 else np.eye(3)
                      for b, n in enumerate(order)])
    positions = np.stack([world_of(n)[:3, 3] for n in order])
    names = _unique_names([nodes[n].get("name") or f"node{n}" for n in order])
    humanoid = _vrm_humanoid(document, index)
    rig = Rig(tuple(names), rig_parents, rest, above, positions, humanoid)
    return Avatar("vrm" if humanoid else "glb", rig, digest, document, binary, tuple(order))


def _list(document: dict, key: str) -> list:
    value = document.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise AvatarError(f"the GLB's {key!r} is not a list of objects")
    return value


def _indices(item: dict, key: str, count: int, where: str) -> list[int]:
    value = item.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, int) and 0 <= v < count for v in value):
        raise AvatarError(f"the GLB's {where} {key!r} are not indices of its {count} nodes")
    return value


def _int(item: dict, key: str, default: int, where: str) -> int:
    value = item.get(key, default)
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise AvatarError(f"the GLB's {where} has {key}={value!r}, not a count")
    return value


def _check_buffers(document: dict, binary_length: int) -> None:
    """Every buffer, view and accessor within what holds it (only sizes: nothing is decoded)."""
    buffers = _list(document, "buffers")
    for b, buffer in enumerate(buffers):
        # EXT_meshopt_compression's fallback buffer holds no data (its views' compressed bytes do)
        fallback = (buffer.get("extensions") or {}).get("EXT_meshopt_compression", {}).get("fallback", False)
        if "uri" in buffer and b == 0 or "uri" not in buffer and b > 0 and not fallback:
            raise AvatarError("the GLB refers to files beside it; pack everything into the .glb")
        length = _int(buffer, "byteLength", 0, f"buffer {b}")
        if b == 0 and length > binary_length:
            raise AvatarError(f"the GLB's buffer 0 is {length} bytes but its binary chunk holds {binary_length}")
    views = _list(document, "bufferViews")
    for v, view in enumerate(views):
        buffer = _int(view, "buffer", -1, f"bufferView {v}")
        if buffer >= len(buffers):
            raise AvatarError(f"the GLB's bufferView {v} refers to buffer {buffer}, which is not there")
        end = _int(view, "byteOffset", 0, f"bufferView {v}") + _int(view, "byteLength", 0, f"bufferView {v}")
        if end > buffers[buffer].get("byteLength", 0):
            raise AvatarError(f"the GLB's bufferView {v} ends at byte {end}, past its buffer's end")
    for a, accessor in enumerate(_list(document, "accessors")):
        if "bufferView" not in accessor:
            continue
        view = _int(accessor, "bufferView", -1, f"accessor {a}")
        if view >= len(views):
            raise AvatarError(f"the GLB's accessor {a} refers to bufferView {view}, which is not there")
        size = _COMPONENT_BYTES.get(accessor.get("componentType"), 0) * _TYPE_COUNT.get(accessor.get("type"), 0)
        if not size:
            raise AvatarError(f"the GLB's accessor {a} has an unknown componentType or type")
        count = _int(accessor, "count", 0, f"accessor {a}")
        stride = views[view].get("byteStride") or size
        end = _int(accessor, "byteOffset", 0, f"accessor {a}") + (stride * (count - 1) + size if count else 0)
        if end > views[view].get("byteLength", 0):
            raise AvatarError(f"the GLB's accessor {a} reads {end} bytes, past the end of its bufferView {view}")


def _node_parents(nodes: list[dict]) -> list[int]:
    """Each node's parent (-1 for none); AvatarError for a node with two parents or in a cycle."""
    parents = [-1] * len(nodes)
    for p, node in enumerate(nodes):
        for child in _indices(node, "children", len(nodes), f"node {p}'s"):
            if parents[child] >= 0 or child == p:
                raise AvatarError(f"the GLB's node {child} has two parents or is its own child: the nodes must form trees")
            parents[child] = p
    for start in range(len(nodes)):
        seen, n = 0, start
        while n >= 0:
            n, seen = parents[n], seen + 1
            if seen > len(nodes):
                raise AvatarError(f"the GLB's nodes form a cycle (through node {start})")
    return parents


def _preorder(nodes: list[dict], parents: list[int], chosen: set[int]) -> list[int]:
    order, stack = [], [n for n in range(len(nodes)) if parents[n] < 0][::-1]
    while stack:
        n = stack.pop()
        if n in chosen:
            order.append(n)
        stack.extend(nodes[n].get("children", [])[::-1])
    return order


def _numbers(node: dict, key: str, count: int, default: list[float], where: int) -> np.ndarray:
    value = node.get(key, default)
    if not isinstance(value, list) or len(value) != count or not all(isinstance(v, (int, float)) for v in value):
        raise AvatarError(f"the GLB's node {where} has a {key} that is not {count} numbers")
    array = np.asarray(value, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        raise AvatarError(f"the GLB's node {where} has a {key} that is not finite")
    return array


def _node_matrix(node: dict, where: int) -> np.ndarray:
    """A node's local transform [4, 4] (its matrix, or T * R * S)."""
    if "matrix" in node:
        return _numbers(node, "matrix", 16, [], where).reshape(4, 4).T  # column-major
    t = _numbers(node, "translation", 3, [0.0, 0.0, 0.0], where)
    x, y, z, w = _numbers(node, "rotation", 4, [0.0, 0.0, 0.0, 1.0], where)
    s = _numbers(node, "scale", 3, [1.0, 1.0, 1.0], where)
    m = np.eye(4)
    m[:3, :3] = quaternion_to_matrix(np.array([w, x, y, z]) if (w, x, y, z) != (0, 0, 0, 0) else np.array([1.0, 0, 0, 0])) * s
    m[:3, 3] = t
    return m


def _rotation(m: np.ndarray) -> np.ndarray:
    """The rotation of a transform's upper 3x3 (its scale divided out)."""
    u, _, vt = np.linalg.svd(m)
    r = u @ vt
    if np.linalg.det(r) < 0:
        raise AvatarError("the GLB mirrors a bone (a negative scale); mirrored rigs are not supported")
    return r


def _unique_names(names: list[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for name in names:
        seen[name] = seen.get(name, 0) + 1
        out.append(name if seen[name] == 1 else f"{name}.{seen[name] - 1}")
    return out


def _vrm_humanoid(document: dict, index: dict[int, int]) -> dict[str, int] | None:
    """VRMC_vrm 1.0's or VRM 0.x's humanoid bones, as rig joints (bones on nodes outside the rig dropped)."""
    extensions = document.get("extensions") or {}
    found: dict[str, object] = {}
    if isinstance(extensions.get("VRMC_vrm"), dict):
        bones = (extensions["VRMC_vrm"].get("humanoid") or {}).get("humanBones") or {}
        if isinstance(bones, dict):
            found = {bone: entry.get("node") for bone, entry in bones.items() if isinstance(entry, dict)}
    elif isinstance(extensions.get("VRM"), dict):
        bones = (extensions["VRM"].get("humanoid") or {}).get("humanBones") or []
        if isinstance(bones, list):
            found = {_VRM0_THUMBS.get(b.get("bone"), b.get("bone")): b.get("node") for b in bones if isinstance(b, dict)}
    humanoid = {bone: index[node] for bone, node in found.items() if isinstance(bone, str) and node in index}
    return humanoid or None


class AvatarCache:
    """Parsed avatars by content hash, the `capacity` most recently used and at most `max_bytes` of files
    among them (a GLB answer writes the user's file back, so its bytes are kept); thread-safe."""

    def __init__(self, capacity: int, max_bytes: int = 256 * 1024 * 1024) -> None:
        self.capacity, self.max_bytes = capacity, max_bytes
        self._items: OrderedDict[str, tuple[Avatar, int]] = OrderedDict()
        self._lock = threading.Lock()

    def get(self, data: bytes, limits: AvatarLimits) -> Avatar:
        if len(data) > limits.max_bytes:  # before hashing megabytes it will refuse
            return read_avatar(data, limits)
        key = hashlib.sha256(data).hexdigest()
        with self._lock:
            if key in self._items:
                self._items.move_to_end(key)
                return self._items[key][0]
        avatar = read_avatar(data, limits, key)
        with self._lock:
            self._items[key] = (avatar, len(data))
            while len(self._items) > 1 and (len(self._items) > self.capacity
                                            or sum(size for _, size in self._items.values()) > self.max_bytes):
                self._items.popitem(last=False)
        return avatar

    def __contains__(self, digest: str) -> bool:
        return digest in self._items

    def __len__(self) -> int:
        return len(self._items)


class AvatarAnimation:
    """A model's motion on one avatar: the model's skeleton and NormalizedHumanoid (runtime.output's
    AnimationFiles) retargeted onto the avatar's rig. ValueError (motion.retarget.MissingBones among
    them) for a rig it cannot map."""

    def __init__(self, model_skeleton: Skeleton, model_humanoid, avatar: Avatar, bone_map: dict[str, str] | None,
                 fps: float) -> None:
        self.avatar, self.fps = avatar, fps
        bones, self.mapped_by = map_bones(avatar.rig, bone_map)
        self.retargeter = Retargeter(model_skeleton, model_humanoid, avatar.rig, bones)
        self.bones = bones

    @property
    def joints(self) -> list[str]:
        return list(self.avatar.rig.names)

    @property
    def parents(self) -> list[int]:
        return self.avatar.rig.parents.tolist()

    def rotations(self, rotations: np.ndarray) -> np.ndarray:
        """The model's local rotations [..., J, 3, 3] as the avatar's node rotations [..., B, 3, 3]."""
        return self.retargeter(rotations)

    def bvh(self, rotations: np.ndarray) -> str:
        """One sample's avatar rotations [T, B, 3, 3] as BVH on the avatar's hierarchy (a glTF avatar's in
        centimetres, under a root joint `Scene` where it has several tops)."""
        rig, T = self.avatar.rig, len(rotations)
        if self.avatar.bvh is not None:
            source = self.avatar.bvh
            root = np.repeat(source.root_positions()[:1], T, axis=0)
            return write_bvh(BVH.from_rotations(source.skeleton, rotations, root, self.fps))
        skeleton = self.retargeter.skeleton  # the virtual root first; offsets in the file's units
        tops = rig.parents < 0
        world_top = rig.above[tops] @ rotations[:, tops]  # the tops' rotations in the file's world
        rotations = rotations.copy()
        rotations[:, tops] = world_top
        offsets = skeleton.offsets * CM_PER_METRE
        names = tuple(re.sub(r"\s", "_", n) for n in skeleton.names)
        if tops.sum() == 1:
            top = int(np.flatnonzero(tops)[0])
            bvh_skeleton = Skeleton(names[1:], rig.parents, offsets[1:],
                                    [POSITION_CHANNELS + ROTATION_CHANNELS[::-1] if b == top else ROTATION_CHANNELS[::-1]
                                     for b in range(len(rig.names))])
            root = np.repeat(offsets[1 + top][None], T, axis=0)
        else:
            bvh_skeleton = Skeleton(("Scene", *names[1:]), skeleton.parents, offsets,
                                    [POSITION_CHANNELS + ROTATION_CHANNELS[::-1]]
                                    + [ROTATION_CHANNELS[::-1]] * len(rig.names))
            rotations = np.concatenate([np.tile(np.eye(3), (T, 1, 1, 1)), rotations], axis=1)
            root = np.zeros((T, 3))
        return write_bvh(BVH.from_rotations(bvh_skeleton, rotations, root, self.fps))

    def glb(self, rotations: np.ndarray, names: list[str], extras: list[dict]) -> bytes:
        """Samples' avatar rotations [N, T, B, 3, 3] as the user's own GLB with one animation each
        (`names`, `extras`) added; a BVH avatar's as a GLB of its skeleton."""
        if self.avatar.bvh is not None:
            source = self.avatar.bvh
            rest = np.tile(np.eye(3), (source.skeleton.num_joints, 1, 1))
            clips = [Clip(name, r, e) for r, name, e in zip(rotations, names, extras)]
            return to_glb(source.skeleton, source.root_positions()[0], rest, clips, self.fps, {})
        return _added_animations(self.avatar, rotations, names, extras, self.fps)


def _added_animations(avatar: Avatar, rotations: np.ndarray, names: list[str], extras: list[dict],
                      fps: float) -> bytes:
    """The avatar's GLB with the animations appended: new views at the end of its binary chunk, new
    accessors and animations after its own; joints given as a matrix get it as T, R, S (glTF
    animates only those)."""
    document = json.loads(json.dumps(avatar.document))  # a copy: the cached avatar stays as read
    blob = bytearray(avatar.binary)
    document.setdefault("buffers", [])
    if not document["buffers"]:
        document["buffers"].append({"byteLength": 0})
    views, accessors = document.setdefault("bufferViews", []), document.setdefault("accessors", [])

    def add(values: np.ndarray, kind: str, bounds: bool = False) -> int:
        blob.extend(b"\0" * (-len(blob) % 4))
        data = np.ascontiguousarray(values, dtype="<f4")
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": data.nbytes})
        blob.extend(data.tobytes())
        accessor = {"bufferView": len(views) - 1, "componentType": 5126, "count": len(data), "type": kind}
        if bounds:
            flat = data.reshape(len(data), -1)
            accessor.update(min=flat.min(axis=0).tolist(), max=flat.max(axis=0).tolist())
        accessors.append(accessor)
        return len(accessors) - 1

    for node in avatar.nodes:  # the spec: an animated node has no matrix
        entry = document["nodes"][node]
        if "matrix" in entry:
            m = _node_matrix(entry, node)
            scale = np.linalg.norm(m[:3, :3], axis=0)
            entry.pop("matrix")
            entry.update(translation=m[:3, 3].tolist(), scale=scale.tolist(),
                         rotation=gltf_quaternions(_rotation(m[:3, :3])[None])[0].tolist())
    times = add(np.arange(rotations.shape[1]) / fps, "SCALAR", bounds=True)
    animations = document.setdefault("animations", [])
    for sample, name, extra in zip(rotations, names, extras):
        quaternions = gltf_quaternions(sample)  # [T, B, 4]
        samplers = [{"input": times, "output": add(quaternions[:, b], "VEC4"), "interpolation": "LINEAR"}
                    for b in range(len(avatar.nodes))]
        channels = [{"sampler": b, "target": {"node": node, "path": "rotation"}} for b, node in enumerate(avatar.nodes)]
        animations.append({"name": name, "samplers": samplers, "channels": channels, "extras": extra})
    blob.extend(b"\0" * (-len(blob) % 4))
    document["buffers"][0]["byteLength"] = len(blob)
    text = json.dumps(document, separators=(",", ":"), ensure_ascii=False).encode()
    text += b" " * (-len(text) % 4)
    length = 12 + 8 + len(text) + 8 + len(blob)
    return b"".join([struct.pack("<4sII", _MAGIC, 2, length), struct.pack("<II", len(text), _JSON), text,
                     struct.pack("<II", len(blob), _BIN), bytes(blob)])
