"""Run by tests/runtime/test_gltf.py with Blender's Python (bpy from PyPI, in .venv-blender/):
import a GLB with Blender's own glTF importer and print what Blender made of it as one JSON line.

    python blender_import.py FILE.glb FPS BONE [BONE ...]

The scene's frame rate is set to FPS first, so a keyframe at t seconds lands on frame t * FPS.
Positions are Blender's world coordinates (Z up) of each named bone's head, for every frame of
every action, in metres.
"""
import json
import sys

import bpy


def main() -> None:
    path, fps, bones = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = fps, 1.0
    bpy.ops.import_scene.gltf(filepath=path)
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    result = {"armatures": len(armatures), "fps": scene.render.fps / scene.render.fps_base, "actions": {},
              "meshes": sorted(o.name for o in scene.objects if o.type == "MESH")}
    if armatures:
        armature = armatures[0]
        result["bones"] = [b.name for b in armature.data.bones]
        for action in bpy.data.actions:
            armature.animation_data.action = action
            if hasattr(armature.animation_data, "action_slot") and action.slots:  # Blender 4.4+: layered actions
                armature.animation_data.action_slot = action.slots[0]
            start, end = (int(round(f)) for f in action.frame_range)
            positions = []
            for frame in range(start, end + 1):
                scene.frame_set(frame)
                positions.append([list(armature.matrix_world @ armature.pose.bones[b].head) for b in bones])
            result["actions"][action.name] = {"frame_range": [start, end], "positions": positions}
    print("BLENDER_RESULT " + json.dumps(result))


main()
