"""Mirror a motion left for right: the same gesture made with the other hand.

A skeleton whose joints carry their own orientations (the Bandai Namco capture's do: its spine is
offset along the hips' x, its right arm along the shoulder's -x) has no one reflection that mirrors
every local rotation. Each joint j has its own: a reflection S_j of its frame that takes the offsets
of its children to those of its partner's children (`Shoulder_L` -> `Shoulder_R`; a centre joint is
its own partner). The mirrored pose gives joint m(j) the local rotation S_p L_j S_j (p the parent of
j), and the root M L_root S_root, M a reflection of the world, as the global rotations M G_j S_j
mirror every bone. Where the offsets leave S_j open (a bone along one axis, an end joint),
`fit_mirror` takes the reflection under which the mirrored mean pose lies nearest the mean pose of
the motion it is given: people are not one-sided on average.

A reflection that is diagonal flips the sign of whole rotation columns, so in the 6D representation
(motion.rotations.matrix_to_sixd) a mirror is a joint permutation and a sign a number: `sixd_mirror`.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.motion.skeleton import Skeleton

# a side is a name's suffix (Hand_L, upper_arm.L, hand_l) or a word in it (LeftHand, mixamorig:RightArm)
_SIDES = tuple((re.compile(pattern), other) for pattern, other in (
    (r"_L$", "_R"), (r"_R$", "_L"), (r"\.L$", ".R"), (r"\.R$", ".L"), (r"_l$", "_r"), (r"_r$", "_l"),
    ("Left", "Right"), ("Right", "Left"), ("left", "right"), ("right", "left")))
# the diagonal reflections (determinant -1), as their diagonals
_REFLECTIONS = tuple(np.array(signs, dtype=np.float64)
                     for signs in itertools.product((1.0, -1.0), repeat=3) if np.prod(signs) < 0)


@dataclass(frozen=True)
class Mirror:
    """Joint j's rotation moves to joint `partner[j]` as diag(outer[j]) L_j diag(inner[j]): `inner` [J,3]
    is the diagonal of S_j, `outer` [J,3] that of the parent's S_p (of the world's M for the root)."""

    partner: np.ndarray
    outer: np.ndarray
    inner: np.ndarray

    def save(self, path: str | Path) -> None:
        with open(path, "wb") as f:  # a file object: np.savez would append ".npz" to a bare name
            np.savez(f, partner=self.partner, outer=self.outer, inner=self.inner)

    @classmethod
    def load(cls, path: str | Path) -> Mirror:
        with np.load(path, allow_pickle=False) as data:
            return cls(data["partner"].astype(np.int64), data["outer"].astype(np.float64),
                       data["inner"].astype(np.float64))

    def rotations(self, local: np.ndarray) -> np.ndarray:
        """Local rotations [..., J, 3, 3] mirrored left for right."""
        mirrored = self.outer[..., :, None] * local * self.inner[..., None, :]
        return mirrored[..., self.partner, :, :]  # partner is its own inverse

    def sixd(self) -> tuple[np.ndarray, np.ndarray]:
        """(source [J], signs [J,6]): mirrored 6D joint d is signs[d] * sixd[source[d]]."""
        signs = np.concatenate([self.outer * self.inner[:, :1], self.outer * self.inner[:, 1:2]], axis=1)
        return self.partner.copy(), signs[self.partner]


def mirror_partners(names: list[str] | tuple[str, ...]) -> np.ndarray:
    """[J] int: each joint's left-right partner by name (itself for a centre joint); ValueError for a
    side joint whose partner is missing."""
    index = {name: i for i, name in enumerate(names)}
    partner = np.arange(len(names))
    for i, name in enumerate(names):
        side = next(((pattern, other) for pattern, other in _SIDES if pattern.search(name)), None)
        if side is not None:
            twin = side[0].sub(side[1], name)
            if twin not in index:
                raise ValueError(f"joint {name!r} has no mirror partner {twin!r}")
            partner[i] = index[twin]
    return partner


def fit_mirror(skeleton: Skeleton, rotations: np.ndarray, tolerance: float = 0.05) -> Mirror:
    """The mirror of `skeleton`, from its offsets and the local rotations [F,J,3,3] of motion on it.
    ValueError where the skeleton is not left-right symmetric."""
    partner = mirror_partners(skeleton.names)
    parents = np.asarray(skeleton.parents)
    offsets = np.asarray(skeleton.offsets, dtype=np.float64)
    mean = _mean_rotation(np.asarray(rotations, dtype=np.float64))  # [J,3,3]
    inner, outer = np.ones((len(partner), 3)), np.ones((len(partner), 3))
    for j in range(len(partner)):  # parents come before their children
        children = np.flatnonzero(parents == j)
        bones = [(offsets[c], offsets[partner[c]]) for c in children]
        if j in skeleton.end_sites and partner[j] in skeleton.end_sites:
            bones.append((skeleton.end_sites[j], skeleton.end_sites[partner[j]]))
        fitting = [s for s in _REFLECTIONS if all(
            np.linalg.norm(s * own - twin) <= tolerance * max(np.linalg.norm(own), 1.0) for own, twin in bones)]
        if partner[j] < j:  # mirroring twice must give the pose back: a pair shares its reflection
            fitting = [s for s in fitting if np.array_equal(s, inner[partner[j]])]
        if not fitting:
            raise ValueError(f"joint {skeleton.names[j]!r}: no reflection takes its children's offsets to those of "
                             f"{skeleton.names[partner[j]]!r}; the skeleton is not left-right symmetric")
        around = _REFLECTIONS if parents[j] < 0 else (inner[parents[j]],)
        outer[j], inner[j] = min(((o, s) for o in around for s in fitting), key=lambda pair: np.linalg.norm(
            pair[0][:, None] * mean[j] * pair[1][None, :] - mean[partner[j]]))
    return Mirror(partner, outer, inner)


def _mean_rotation(rotations: np.ndarray) -> np.ndarray:
    """[J,3,3]: the rotation nearest the mean matrix of each joint over frames [F,J,3,3]."""
    u, _, vt = np.linalg.svd(rotations.mean(axis=0))
    d = np.sign(np.linalg.det(u @ vt))
    return u @ (np.eye(3) * np.stack([np.ones_like(d), np.ones_like(d), d], -1)[:, None, :]) @ vt
