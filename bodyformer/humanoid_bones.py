"""VRM 1.0 humanoid bone names: every bone and its VRM parent, and which joint of a rig is which
bone by its name. Plain data, no numpy: the manifest checks these names on every CLI command.
(The motion re-expressed on the normalized humanoid is motion.humanoid's.) It sits beside constants.py,
outside motion/, whose package imports numpy."""
from __future__ import annotations

_SIDES = ("left", "right")
_LIMBS = {"Shoulder": "UpperChest", "UpperArm": "Shoulder", "LowerArm": "UpperArm", "Hand": "LowerArm",
          "UpperLeg": "Hips", "LowerLeg": "UpperLeg", "Foot": "LowerLeg", "Toes": "Foot"}
_FINGERS = {"ThumbMetacarpal": "Hand", "ThumbProximal": "ThumbMetacarpal", "ThumbDistal": "ThumbProximal",
            **{f"{finger}{part}": f"{finger}{parent}" if parent != "Hand" else "Hand"
               for finger in ("Index", "Middle", "Ring", "Little")
               for part, parent in (("Proximal", "Hand"), ("Intermediate", "Proximal"), ("Distal", "Intermediate"))}}


def _side_bone(side: str, part: str) -> str:
    return part[0].lower() + part[1:] if part in ("Hips", "UpperChest") else f"{side}{part}"


# Every VRM 1.0 humanoid bone and its parent in the VRM hierarchy (VRMC_vrm-1.0/humanoid.md).
VRM_PARENTS: dict[str, str | None] = {
    "hips": None, "spine": "hips", "chest": "spine", "upperChest": "chest", "neck": "upperChest", "head": "neck",
    "leftEye": "head", "rightEye": "head", "jaw": "head",
    **{f"{side}{part}": _side_bone(side, parent) for side in _SIDES for part, parent in {**_LIMBS, **_FINGERS}.items()},
}
REQUIRED_BONES = ("hips", "spine", "head", *(f"{side}{part}" for side in _SIDES for part in
                                             ("UpperArm", "LowerArm", "Hand", "UpperLeg", "LowerLeg", "Foot")))

# Joint names as rigs spell them (lower case, without separators, a "namespace:" prefix and the
# family prefixes of _PREFIXES): the Bandai Namco rig ("UpperArm_L"), Mixamo and GENEA ("mixamorig:LeftForeArm",
# "LeftUpLeg", "Spine1"), Unreal's Mannequin and MetaHuman ("pelvis", "clavicle_l", "lowerarm_l", "calf_l",
# "ball_l", "neck_01"; spine_01..05 are the chain from the hips to the neck), Character Creator
# ("CC_Base_L_Upperarm", "CC_Base_Waist", "CC_Base_NeckTwist01") and Blender's ("upper_arm.L", "shin.L").
_PREFIXES = ("def-", "cc_base_")  # Rigify's deforming bones, Character Creator's
_LIMB_ALIASES = {"Shoulder": ("shoulder", "clavicle"), "UpperArm": ("upperarm", "arm"),
                 "LowerArm": ("lowerarm", "forearm"), "Hand": ("hand",), "UpperLeg": ("upperleg", "upleg", "thigh"),
                 "LowerLeg": ("lowerleg", "leg", "shin", "calf"), "Foot": ("foot",),
                 "Toes": ("toes", "toebase", "toe", "ball")}
_ALIASES = {
    "hips": "hips", "hip": "hips", "pelvis": "hips", "spine": "spine", "waist": "spine", "chest": "chest",
    "spine1": "chest", "upperchest": "upperChest", "spine2": "upperChest", "neck": "neck", "neck01": "neck",
    "necktwist01": "neck", "head": "head", "jaw": "jaw",
    **{key: f"{side}{part}" for side in _SIDES for part, names in _LIMB_ALIASES.items() for name in names
       for key in (f"{side}{name}", f"{name}{side[0]}", f"{side[0]}{name}")},
}


# Blender's human metarig and Rigify number the spine from the hips up: spine is the hips bone,
# spine.004 and .005 the neck, spine.006 the head. Read so when a rig has spine.001 and no hips by name.
_NUMBERED_SPINE = {"spine": "hips", "spine001": "spine", "spine002": "chest", "spine003": "upperChest",
                   "spine004": "neck", "spine006": "head"}


def _name_key(name: str) -> str:
    key = name.rsplit(":", 1)[-1].lower()
    key = next((key[len(p):] for p in _PREFIXES if key.startswith(p)), key)
    return "".join(c for c in key if c.isalnum())


def humanoid_bones_from_names(joint_names: tuple[str, ...] | list[str]) -> tuple[str, ...]:
    """Each joint's VRM humanoid bone name by its name, "" where none fits; a bone claimed by two
    joints goes to the first (the one nearer the root, since parents come first)."""
    keys = [_name_key(name) for name in joint_names]
    aliases = _ALIASES
    if "spine001" in keys and not any(_ALIASES.get(k) == "hips" for k in keys):
        aliases = {**_ALIASES, **_NUMBERED_SPINE}
    taken: set[str] = set()
    bones = []
    for key in keys:
        bone = aliases.get(key, "")
        bones.append("" if bone in taken else bone)
        taken.add(bone)
    return tuple(bones)


def check_humanoid_bones(joint_names: tuple[str, ...], bones: tuple[str, ...]) -> None:
    """ValueError naming what is wrong: one name per joint, each a VRM bone or "", none twice."""
    if len(bones) != len(joint_names):
        raise ValueError(f"{len(bones)} humanoid bone names for {len(joint_names)} joints")
    unknown = sorted({b for b in bones if b and b not in VRM_PARENTS})
    if unknown:
        raise ValueError(f"{unknown} are not VRM 1.0 humanoid bones")
    named = [b for b in bones if b]
    twice = sorted({b for b in named if named.count(b) > 1})
    if twice:
        raise ValueError(f"humanoid bones {twice} are given to more than one joint")
