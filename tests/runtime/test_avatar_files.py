"""Avatar files read within limits (runtime.avatar) and the bounded cache of parsed avatars."""
from __future__ import annotations

import pytest

from bodyformer.runtime.avatar import AvatarCache, AvatarError, AvatarLimits, AvatarTooLarge, read_avatar


@pytest.fixture
def glbs(model, features):
    """Three different avatars: the model's GLB answer for three clips."""
    rotations = [model.generate(features(30, seed), 1, seed).rotations for seed in range(3)]
    return [model.glb(r, [0], {}) for r in rotations]


def test_the_cache_keeps_the_most_recent_avatars_by_content(glbs):
    cache = AvatarCache(capacity=2)
    first = cache.get(glbs[0], AvatarLimits())
    assert cache.get(bytes(glbs[0]), AvatarLimits()) is first  # the same content, parsed once
    cache.get(glbs[1], AvatarLimits())
    cache.get(glbs[2], AvatarLimits())
    assert len(cache) == 2 and cache.get(glbs[0], AvatarLimits()) is not first  # the oldest went
    by_size = AvatarCache(capacity=10, max_bytes=len(glbs[0]) + len(glbs[1]))
    for glb in glbs:
        by_size.get(glb, AvatarLimits())
    assert len(by_size) == 2  # the files' bytes bound it too


def test_limits_and_faults(glbs):
    avatar = read_avatar(glbs[0])
    assert avatar.kind == "glb" and "Hips" in avatar.rig.names
    with pytest.raises(AvatarTooLarge, match="the limit is 1 MiB"):
        read_avatar(glbs[0] + b"\0" * 2**20, AvatarLimits(max_bytes=2**20))
    with pytest.raises(AvatarTooLarge, match="nodes; the limit is 3"):
        read_avatar(glbs[0], AvatarLimits(max_nodes=3))
    with pytest.raises(AvatarTooLarge, match="joints; the limit is 2"):
        read_avatar(b"HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT b\n{\n"
                    b"OFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT c\n{\nOFFSET 0 1 0\n"
                    b"CHANNELS 3 Zrotation Xrotation Yrotation\n}\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.05\n",
                    AvatarLimits(max_bvh_joints=2))
    with pytest.raises(AvatarError, match="truncated"):
        read_avatar(glbs[0][:-1])
