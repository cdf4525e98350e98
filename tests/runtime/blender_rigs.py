"""Run by tests/runtime/test_avatar_retarget.py with Blender's Python (bpy from PyPI, in .venv-blender/):
build the test avatars, each an armature with a mesh skinned to it, and export each as a GLB with
Blender's own glTF exporter.

    python blender_rigs.py OUT_DIR

- mixamo.glb: Mixamo's names (`mixamorig:` prefix), a T-pose, three spine bones, fingers.
- unreal.glb: Unreal Mannequin names, an A-pose (arms 45 degrees down), five spine bones, two neck
  bones, a twist bone, every bone at a random roll.
- rigify.glb: Rigify's DEF- names, a 30-degree A-pose, twist bones in the arm chains, an extra pelvis
  bone, built in centimetres and exported Z up.
- shape.glb: names that say nothing (b00, b01, ...), a T-pose: only the tree's shape maps it.

Blender's frame: Z up, the character facing -Y, its left along +X.
"""
import math
import random
import sys
from pathlib import Path

import bpy
from mathutils import Vector

HIPS, NECK, HEAD, TOP = 1.0, 1.45, 1.55, 1.75
SHOULDER_Z = 1.40


def body(arm_down_degrees: float) -> dict[str, tuple[float, float, float]]:
    """Joint positions of one body (metres), the arms `arm_down_degrees` below horizontal."""
    a = math.radians(arm_down_degrees)
    points = {"hips": (0, 0, HIPS), "neck": (0, 0, NECK), "head": (0, 0, HEAD), "top": (0, 0, TOP)}
    for side, s in (("L", 1), ("R", -1)):
        def arm(r: float) -> tuple[float, float, float]:  # r metres out from the shoulder joint
            return (s * (0.17 + r * math.cos(a)), 0, SHOULDER_Z - r * math.sin(a))
        points.update({f"clav{side}": (s * 0.03, 0, SHOULDER_Z), f"shoulder{side}": arm(0), f"elbow{side}": arm(0.28),
                       f"wrist{side}": arm(0.53), f"knuckle{side}": arm(0.62), f"tip{side}": arm(0.70),
                       f"thumb{side}": (arm(0.56)[0], -0.04, arm(0.56)[2]), f"thumbtip{side}": (arm(0.61)[0], -0.07, arm(0.61)[2]),
                       f"hip{side}": (s * 0.1, 0, 0.95), f"knee{side}": (s * 0.1, 0, 0.5),
                       f"ankle{side}": (s * 0.1, 0, 0.08), f"toe{side}": (s * 0.1, -0.15, 0.02),
                       f"toetip{side}": (s * 0.1, -0.22, 0.02)})
    return points


def spine(n: int) -> list[tuple[float, float, float]]:
    """n + 1 points from the top of the hips bone to the neck."""
    start = HIPS + 0.08
    return [(0, 0, start + (NECK - start) * k / n) for k in range(n + 1)]


def mid(a, b, t=0.5):
    return tuple(x + (y - x) * t for x, y in zip(a, b))


def bones_of(family: str) -> tuple[list[tuple[str, str | None, tuple, tuple]], float]:
    """(bones as (name, parent, head, tail), arm angle)."""
    arm_down = {"mixamo": 0.0, "unreal": 45.0, "rigify": 30.0, "shape": 0.0}[family]
    p = body(arm_down)
    out: list[tuple[str, str | None, tuple, tuple]] = []
    if family == "mixamo":
        n = lambda s: f"mixamorig:{s}"  # noqa: E731
        chain = spine(3)
        out.append((n("Hips"), None, p["hips"], chain[0]))
        names = [n("Spine"), n("Spine1"), n("Spine2")]
        for k, name in enumerate(names):
            out.append((name, out[-1][0], chain[k], chain[k + 1]))
        out += [(n("Neck"), names[-1], p["neck"], p["head"]), (n("Head"), n("Neck"), p["head"], p["top"]),
                (n("HeadTop_End"), n("Head"), p["top"], (0, 0, TOP + 0.05))]
        for side, word in (("L", "Left"), ("R", "Right")):
            s = lambda x: n(f"{word}{x}")  # noqa: E731
            out += [(s("Shoulder"), names[-1], p[f"clav{side}"], p[f"shoulder{side}"]),
                    (s("Arm"), s("Shoulder"), p[f"shoulder{side}"], p[f"elbow{side}"]),
                    (s("ForeArm"), s("Arm"), p[f"elbow{side}"], p[f"wrist{side}"]),
                    (s("Hand"), s("ForeArm"), p[f"wrist{side}"], p[f"knuckle{side}"]),
                    (s("HandIndex1"), s("Hand"), p[f"knuckle{side}"], mid(p[f"knuckle{side}"], p[f"tip{side}"])),
                    (s("HandIndex2"), s("HandIndex1"), mid(p[f"knuckle{side}"], p[f"tip{side}"]), p[f"tip{side}"]),
                    (s("HandThumb1"), s("Hand"), p[f"thumb{side}"], p[f"thumbtip{side}"]),
                    (s("UpLeg"), n("Hips"), p[f"hip{side}"], p[f"knee{side}"]),
                    (s("Leg"), s("UpLeg"), p[f"knee{side}"], p[f"ankle{side}"]),
                    (s("Foot"), s("Leg"), p[f"ankle{side}"], p[f"toe{side}"]),
                    (s("ToeBase"), s("Foot"), p[f"toe{side}"], p[f"toetip{side}"])]
    elif family == "unreal":
        chain = spine(5)
        out.append(("pelvis", None, p["hips"], chain[0]))
        names = [f"spine_0{k}" for k in range(1, 6)]
        for k, name in enumerate(names):
            out.append((name, out[-1][0], chain[k], chain[k + 1]))
        neck_mid = mid(p["neck"], p["head"])
        out += [("neck_01", "spine_05", p["neck"], neck_mid), ("neck_02", "neck_01", neck_mid, p["head"]),
                ("head", "neck_02", p["head"], p["top"])]
        for side in ("L", "R"):
            s = lambda x: f"{x}_{side.lower()}"  # noqa: E731
            out += [(s("clavicle"), "spine_05", p[f"clav{side}"], p[f"shoulder{side}"]),
                    (s("upperarm"), s("clavicle"), p[f"shoulder{side}"], p[f"elbow{side}"]),
                    (s("upperarm_twist_01"), s("upperarm"), mid(p[f"shoulder{side}"], p[f"elbow{side}"]), p[f"elbow{side}"]),
                    (s("lowerarm"), s("upperarm"), p[f"elbow{side}"], p[f"wrist{side}"]),
                    (s("hand"), s("lowerarm"), p[f"wrist{side}"], p[f"knuckle{side}"]),
                    (s("index_01"), s("hand"), p[f"knuckle{side}"], mid(p[f"knuckle{side}"], p[f"tip{side}"])),
                    (s("index_02"), s("index_01"), mid(p[f"knuckle{side}"], p[f"tip{side}"]), p[f"tip{side}"]),
                    (s("thumb_01"), s("hand"), p[f"thumb{side}"], p[f"thumbtip{side}"]),
                    (s("thigh"), "pelvis", p[f"hip{side}"], p[f"knee{side}"]),
                    (s("calf"), s("thigh"), p[f"knee{side}"], p[f"ankle{side}"]),
                    (s("foot"), s("calf"), p[f"ankle{side}"], p[f"toe{side}"]),
                    (s("ball"), s("foot"), p[f"toe{side}"], p[f"toetip{side}"])]
    elif family == "rigify":
        chain = spine(3)
        neck_mid = mid(p["neck"], p["head"])
        out.append(("DEF-spine", None, p["hips"], chain[0]))
        names = ["DEF-spine.001", "DEF-spine.002", "DEF-spine.003"]
        for k, name in enumerate(names):
            out.append((name, out[-1][0], chain[k], chain[k + 1]))
        out += [("DEF-spine.004", names[-1], p["neck"], neck_mid), ("DEF-spine.005", "DEF-spine.004", neck_mid, p["head"]),
                ("DEF-spine.006", "DEF-spine.005", p["head"], p["top"])]
        for side in ("L", "R"):
            s = lambda x: f"DEF-{x}.{side}"  # noqa: E731
            elbow_mid = mid(p[f"shoulder{side}"], p[f"elbow{side}"])
            wrist_mid = mid(p[f"elbow{side}"], p[f"wrist{side}"])
            out += [(s("shoulder"), names[-1], p[f"clav{side}"], p[f"shoulder{side}"]),
                    (s("upper_arm"), s("shoulder"), p[f"shoulder{side}"], elbow_mid),
                    (s("upper_arm") + ".001", s("upper_arm"), elbow_mid, p[f"elbow{side}"]),
                    (s("forearm"), s("upper_arm") + ".001", p[f"elbow{side}"], wrist_mid),
                    (s("forearm") + ".001", s("forearm"), wrist_mid, p[f"wrist{side}"]),
                    (s("hand"), s("forearm") + ".001", p[f"wrist{side}"], p[f"knuckle{side}"]),
                    (f"DEF-f_index.01.{side}", s("hand"), p[f"knuckle{side}"], mid(p[f"knuckle{side}"], p[f"tip{side}"])),
                    (f"DEF-f_index.02.{side}", f"DEF-f_index.01.{side}", mid(p[f"knuckle{side}"], p[f"tip{side}"]), p[f"tip{side}"]),
                    (f"DEF-thumb.01.{side}", s("hand"), p[f"thumb{side}"], p[f"thumbtip{side}"]),
                    (s("pelvis"), "DEF-spine", p["hips"], p[f"hip{side}"]),
                    (s("thigh"), "DEF-spine", p[f"hip{side}"], p[f"knee{side}"]),
                    (s("shin"), s("thigh"), p[f"knee{side}"], p[f"ankle{side}"]),
                    (s("foot"), s("shin"), p[f"ankle{side}"], p[f"toe{side}"]),
                    (s("toe"), s("foot"), p[f"toe{side}"], p[f"toetip{side}"])]
    else:  # shape: the Mixamo tree, named by number
        bones, _ = bones_of("mixamo")
        names = {b[0]: f"b{k:02d}" for k, b in enumerate(bones)}
        out = [(names[b], names.get(parent), head, tail) for b, parent, head, tail in bones]
    return out, arm_down


def build(family: str, path: Path) -> None:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bones, _ = bones_of(family)
    scale = 100.0 if family == "rigify" else 1.0  # Rigify's is built in centimetres
    rng = random.Random(40)
    data = bpy.data.armatures.new(f"{family}_armature")
    armature = bpy.data.objects.new(f"{family}_rig", data)
    bpy.context.scene.collection.objects.link(armature)
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.mode_set(mode="EDIT")
    for name, parent, head, tail in bones:
        bone = data.edit_bones.new(name)
        bone.head, bone.tail = Vector(head) * scale, Vector(tail) * scale
        bone.roll = rng.uniform(-math.pi, math.pi) if family == "unreal" else 0.0
        if parent:
            bone.parent = data.edit_bones[parent]
    bpy.ops.object.mode_set(mode="OBJECT")
    # a mesh skinned to the rig: a box around every bone, weighted to it alone
    vertices, faces = [], []
    for name, _, head, tail in bones:
        h, t = Vector(head) * scale, Vector(tail) * scale
        r = 0.02 * scale
        base = len(vertices)
        for end in (h, t):
            for dx, dy in ((-r, -r), (r, -r), (r, r), (-r, r)):
                vertices.append(end + Vector((dx, dy, 0)))
        faces += [(base + a, base + b, base + c, base + d) for a, b, c, d in
                  ((0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0))]
    mesh = bpy.data.meshes.new(f"{family}_body")
    mesh.from_pydata([tuple(v) for v in vertices], [], faces)
    body_object = bpy.data.objects.new(f"{family}_body", mesh)
    bpy.context.scene.collection.objects.link(body_object)
    for k, (name, *_) in enumerate(bones):
        group = body_object.vertex_groups.new(name=name)
        group.add(list(range(8 * k, 8 * k + 8)), 1.0, "REPLACE")
    body_object.parent = armature
    body_object.modifiers.new("rig", "ARMATURE").object = armature
    bpy.ops.export_scene.gltf(filepath=str(path), export_format="GLB", export_yup=family != "rigify",
                              export_animations=False, export_skins=True)


def main() -> None:
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for family in ("mixamo", "unreal", "rigify", "shape"):
        build(family, out / f"{family}.glb")
    print("BLENDER_RIGS_DONE")


main()
