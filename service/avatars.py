"""Users' avatars on the service: an upload (`avatar`) or one baked into the store
(`model_store/avatars/NAME.glb`, `avatar_name`), with an optional `bone_map`, turned into the model's
motion on that avatar (runtime.avatar's AvatarAnimation) for every transport.

Parsed avatars are cached by content hash (AvatarCache), and each one's retargeting onto a model
version by (hash, bone_map, model version), both bounded, so an agent sending the same avatar with
every sentence pays for it once and many different avatars keep memory bounded. Every fault is a
ServiceError naming the field: the file's (`avatar`), the name's (`avatar_name`), the map's (`bone_map`).
"""
from __future__ import annotations

import json
import threading
from collections import OrderedDict
from pathlib import Path

from bodyformer.motion.retarget import MissingBones
from bodyformer.runtime.avatar import AvatarAnimation, AvatarCache, AvatarError, AvatarLimits, AvatarTooLarge
from bodyformer.runtime.store import AVATARS_DIR
from service.errors import InvalidInput, PayloadTooLarge
from service.header import MotionHeader, on_avatar
from service.registry import ServedModel

AVATAR_SUFFIXES = (".glb", ".vrm", ".bvh")


def parse_bone_map(value: str | dict | None) -> dict[str, str] | None:
    """A bone_map field (JSON text or an object): VRM humanoid bone name -> the rig's node name."""
    if value is None or value == "" or value == {}:
        return None
    if isinstance(value, str):
        try:
            value = json.loads(value)
        except ValueError as error:
            raise InvalidInput(f"bone_map is not JSON: {error}", "bone_map") from None
    if not isinstance(value, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in value.items()):
        raise InvalidInput('bone_map must be a JSON object of names, e.g. {"leftHand": "hand_l"}', "bone_map")
    return dict(value)


def avatar_header(header: MotionHeader, animation: AvatarAnimation | None) -> MotionHeader:
    """The header of motion on `animation`'s avatar (its joints, parents and humanoid bones); as is without one."""
    if animation is None:
        return header
    return on_avatar(header, animation.joints, animation.parents, animation.bones)


class Avatars:
    """The store's named avatars and the caches. Thread-safe: inference threads share it."""

    def __init__(self, store: Path, limits: AvatarLimits, cache_size: int, cache_bytes: int = 256 * 1024 * 1024) -> None:
        self.directory = store / AVATARS_DIR
        self.limits = limits
        self._files = AvatarCache(cache_size, cache_bytes)
        self._animations: OrderedDict[tuple, AvatarAnimation] = OrderedDict()
        self._capacity = cache_size
        self._lock = threading.Lock()

    def names(self) -> list[str]:
        """The baked avatars' names (their file names less the suffix)."""
        if not self.directory.is_dir():
            return []
        return sorted(p.stem for p in self.directory.iterdir() if p.is_file() and p.suffix.lower() in AVATAR_SUFFIXES)

    def _named(self, name: str) -> bytes:
        found = [p for p in (self.directory / f"{name}{s}" for s in AVATAR_SUFFIXES) if p.is_file()] \
            if name in self.names() else []
        if not found:
            raise InvalidInput(f"no avatar named {name!r} in the store; GET /v1/avatars lists {self.names()}",
                               "avatar_name")
        return found[0].read_bytes()

    def animation(self, model: ServedModel, avatar: bytes | None, avatar_name: str | None,
                  bone_map: dict[str, str] | None) -> AvatarAnimation | None:
        """The model's motion on the request's avatar; None for a request without one."""
        if avatar and avatar_name:
            raise InvalidInput("send either avatar (a file) or avatar_name, not both", "avatar")
        if not avatar and not avatar_name:
            if bone_map:
                raise InvalidInput("bone_map needs an avatar or avatar_name", "bone_map")
            return None
        field = "avatar" if avatar else "avatar_name"
        data = avatar if avatar else self._named(avatar_name)
        try:
            parsed = self._files.get(data, self.limits)
        except AvatarTooLarge as error:
            raise PayloadTooLarge(str(error), field) from None
        except AvatarError as error:
            raise InvalidInput(str(error), field) from None
        manifest = model.manifest
        key = (parsed.digest, json.dumps(bone_map, sort_keys=True), manifest.name, manifest.version)
        with self._lock:
            if key in self._animations:
                self._animations.move_to_end(key)
                return self._animations[key]
        files = model.animation_files
        if files.humanoid is None:
            raise InvalidInput(f"this model cannot be retargeted onto an avatar: {files.not_humanoid}", field)
        try:
            animation = AvatarAnimation(files.skeleton, files.humanoid, parsed, bone_map, manifest.fps)
        except MissingBones as error:
            raise InvalidInput(str(error), field) from None
        except ValueError as error:  # a bone_map naming what is not there
            raise InvalidInput(str(error), "bone_map") from None
        with self._lock:
            self._animations[key] = animation
            # an avatar the file cache let go of goes here too: it holds the file's bytes
            for stale in [k for k in self._animations if k[0] not in self._files and k != key]:
                del self._animations[stale]
            while len(self._animations) > self._capacity:
                self._animations.popitem(last=False)
        return animation


def avatar_fields(avatar: bytes | None, avatar_name: str | None, bone_map: str | dict | None) -> dict:
    """A GenerateRequest's or LiveStart's avatar fields from a transport's (empty is absent)."""
    if avatar_name is not None and not isinstance(avatar_name, str):
        raise InvalidInput(f"avatar_name must be a name; got {avatar_name!r}", "avatar_name")
    return {"avatar": avatar or None, "avatar_name": avatar_name or None, "bone_map": parse_bone_map(bone_map)}
