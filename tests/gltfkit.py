"""Reading the service's glTF answers back in tests, independently of how they were written:
accessors as arrays, and world positions of every node over an animation by glTF's own rules
(a node's local transform is T * R, a child's world transform its parent's times its own).
On sys.path through tests/conftest.py: `from gltfkit import ...`."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pygltflib as gl

from bodyformer.motion.rotations import quaternion_to_matrix

ROOT = Path(__file__).resolve().parents[1]
_COMPONENTS = {gl.SCALAR: 1, gl.VEC3: 3, gl.VEC4: 4, gl.MAT4: 16}


def load(data: bytes) -> gl.GLTF2:
    return gl.GLTF2.load_from_bytes(data)


def accessor(gltf: gl.GLTF2, index: int) -> np.ndarray:
    """A float accessor's values [count, components] (tightly packed, as the service writes them)."""
    a = gltf.accessors[index]
    view = gltf.bufferViews[a.bufferView]
    assert a.componentType == gl.FLOAT and view.byteStride in (None, 0)
    start = (view.byteOffset or 0) + (a.byteOffset or 0)
    n = _COMPONENTS[a.type]
    return np.frombuffer(gltf.binary_blob(), np.float32, a.count * n, start).reshape(a.count, n)


def rest_matrices(gltf: gl.GLTF2) -> tuple[np.ndarray, np.ndarray]:
    """Every node's rest (translation [B, 3], rotation [B, 3, 3])."""
    translations = np.array([n.translation or [0.0, 0.0, 0.0] for n in gltf.nodes])
    quaternions = np.array([n.rotation or [0.0, 0.0, 0.0, 1.0] for n in gltf.nodes])  # x, y, z, w
    return translations, quaternion_to_matrix(quaternions[:, [3, 0, 1, 2]])


def parents(gltf: gl.GLTF2) -> np.ndarray:
    """[B] each node's parent (-1 for scene roots); asserts every node has at most one parent."""
    found = np.full(len(gltf.nodes), -1)
    for p, node in enumerate(gltf.nodes):
        for child in node.children:
            assert found[child] == -1, f"node {child} has two parents"
            found[child] = p
    return found


def animated_positions(gltf: gl.GLTF2, animation: int) -> tuple[np.ndarray, np.ndarray]:
    """(times [T], world positions [T, B, 3]) of every node over one animation."""
    translations, rotations = rest_matrices(gltf)
    anim = gltf.animations[animation]
    frames_t = frames_r = None
    for channel in anim.channels:
        sampler = anim.samplers[channel.sampler]
        times = accessor(gltf, sampler.input)[:, 0]
        values = accessor(gltf, sampler.output)
        if frames_t is None:
            frames_t = np.repeat(translations[None], len(times), 0)
            frames_r = np.repeat(rotations[None], len(times), 0)
        node = channel.target.node
        if channel.target.path == gl.ROTATION:
            frames_r[:, node] = quaternion_to_matrix(values[:, [3, 0, 1, 2]].astype(np.float64))
        else:
            frames_t[:, node] = values
    order = _topological(gltf)
    up = parents(gltf)
    world_r = np.empty_like(frames_r)
    positions = np.empty_like(frames_t)
    for b in order:
        p = up[b]
        if p < 0:
            world_r[:, b], positions[:, b] = frames_r[:, b], frames_t[:, b]
        else:
            world_r[:, b] = world_r[:, p] @ frames_r[:, b]
            positions[:, b] = positions[:, p] + np.einsum("tab,tb->ta", world_r[:, p], frames_t[:, b])
    return times, positions


def _topological(gltf: gl.GLTF2) -> list[int]:
    order, stack = [], list(gltf.scenes[gltf.scene].nodes)
    while stack:
        b = stack.pop()
        order.append(b)
        stack.extend(gltf.nodes[b].children)
    assert sorted(order) == list(range(len(gltf.nodes))), "every node is reached once from the scene"
    return order


def y_up(blender_positions: np.ndarray) -> np.ndarray:
    """Blender's Z-up world coordinates (its glTF importer's) back to glTF's Y up."""
    x, y, z = np.moveaxis(np.asarray(blender_positions), -1, 0)
    return np.stack([x, z, -y], axis=-1)


def validate(path: Path) -> dict:
    """The Khronos glTF validator's report (the npm package gltf-validator, installed in web/)."""
    script = ("const v = require('gltf-validator'); const fs = require('fs');"
              "v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[1])))"
              ".then(r => console.log(JSON.stringify(r.issues)));")
    out = subprocess.run(["node", "-e", script, str(path)], cwd=ROOT / "web", capture_output=True, text=True,
                         check=True, env={**os.environ, "NODE_PATH": str(ROOT / "web" / "node_modules")})
    return json.loads(out.stdout)
