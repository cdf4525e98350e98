"""A joint hierarchy with BVH channel layout, and joint subsets by name."""

from dataclasses import dataclass, field

import numpy as np

POSITION_CHANNELS = ("Xposition", "Yposition", "Zposition")
ROTATION_CHANNELS = ("Xrotation", "Yrotation", "Zrotation")
CHANNEL_NAMES = POSITION_CHANNELS + ROTATION_CHANNELS


@dataclass(frozen=True, eq=False)
class Skeleton:
    """Joints in file order: a parent always comes before its children, joint 0 is the root."""

    names: tuple[str, ...]
    parents: np.ndarray  # [J] int, -1 for the root
    offsets: np.ndarray  # [J, 3] rest translation from the parent joint
    channels: tuple[tuple[str, ...], ...]  # per joint, in file order, e.g. ("Zrotation", ...)
    end_sites: dict[int, np.ndarray] = field(default_factory=dict)  # joint -> End Site offset [3]

    def __post_init__(self) -> None:
        # accept lists from callers; store the canonical immutable / array forms
        object.__setattr__(self, "names", tuple(self.names))
        object.__setattr__(self, "parents", np.asarray(self.parents, dtype=np.int64))
        object.__setattr__(self, "offsets", np.asarray(self.offsets, dtype=np.float64))
        object.__setattr__(self, "channels", tuple(tuple(c) for c in self.channels))
        object.__setattr__(self, "end_sites",
                           {int(j): np.asarray(o, dtype=np.float64)
                            for j, o in self.end_sites.items()})
        n = len(self.names)
        if self.parents.shape != (n,) or self.offsets.shape != (n, 3) or len(self.channels) != n:
            raise ValueError(f"{n} names need parents [{n}], offsets [{n}, 3] and {n} channel tuples")
        if n == 0 or self.parents[0] != -1:
            raise ValueError("joint 0 must be the root (parent -1)")
        if any(not 0 <= p < j for j, p in enumerate(self.parents[1:].tolist(), 1)):
            raise ValueError("every joint but the root needs a parent listed before it")
        if len(set(self.names)) != n:
            raise ValueError("joint names must be unique")
        for name, chans in zip(self.names, self.channels):
            unknown = [c for c in chans if c not in CHANNEL_NAMES]
            if unknown or len(set(chans)) != len(chans):
                raise ValueError(f"joint {name!r}: channels {chans} must be distinct names "
                                 f"from {CHANNEL_NAMES}")

    @property
    def num_joints(self) -> int:
        return len(self.names)

    @property
    def num_channels(self) -> int:
        return sum(len(c) for c in self.channels)

    def channel_starts(self) -> np.ndarray:
        """[J] column of each joint's first channel in a frame line."""
        return np.cumsum([0] + [len(c) for c in self.channels[:-1]])

    def children(self, joint: int) -> list[int]:
        return [j for j, p in enumerate(self.parents.tolist()) if p == joint]

    def rotation_groups(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Joints grouped by rotation order, e.g. "ZXY" -> (joints [n], columns [n, 3])."""
        groups: dict[str, tuple[list[int], list[list[int]]]] = {}
        for j, (start, chans) in enumerate(zip(self.channel_starts(), self.channels)):
            cols = [start + k for k, c in enumerate(chans) if c in ROTATION_CHANNELS]
            if cols:
                order = "".join(chans[k - start][0] for k in cols)
                joints, columns = groups.setdefault(order, ([], []))
                joints.append(j)
                columns.append(cols)
        return {order: (np.array(j), np.array(c)) for order, (j, c) in groups.items()}

    def position_columns(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every position channel as index arrays (joint, axis 0-2, column)."""
        found = [(j, POSITION_CHANNELS.index(c), start + k)
                 for j, (start, chans) in enumerate(zip(self.channel_starts(), self.channels))
                 for k, c in enumerate(chans) if c in POSITION_CHANNELS]
        table = np.array(found, dtype=np.int64).reshape(-1, 3)
        return table[:, 0], table[:, 1], table[:, 2]


def select_joints(skeleton: Skeleton, names: list[str] | tuple[str, ...]) -> np.ndarray:
    """Indices of the named joints, in the order given; ValueError names every unknown one."""
    index = {name: j for j, name in enumerate(skeleton.names)}
    unknown = [n for n in names if n not in index]
    if unknown:
        raise ValueError(f"unknown joint names {unknown}; the skeleton has {list(skeleton.names)}")
    return np.array([index[n] for n in names], dtype=np.int64)


def sub_skeleton(skeleton: Skeleton, names: list[str] | tuple[str, ...]) -> Skeleton:
    """The skeleton of the named joints, kept in the original order (np.sort(select_joints(...))).

    The joints must form one connected tree: exactly one of them (the new root) may have its
    parent left out, since a dropped joint in the middle would lose its rotation.
    """
    kept = np.unique(select_joints(skeleton, names))
    new_index = {int(j): k for k, j in enumerate(kept)}
    roots = [skeleton.names[j] for j in kept if int(skeleton.parents[j]) not in new_index]
    if len(roots) != 1:
        raise ValueError(f"the selected joints must form one connected tree, but {roots} each "
                         "lack their parent; add the joints that connect them")
    return Skeleton(
        names=[skeleton.names[j] for j in kept],
        parents=[new_index.get(int(skeleton.parents[j]), -1) for j in kept],
        offsets=skeleton.offsets[kept],
        channels=[skeleton.channels[j] for j in kept],
        end_sites={new_index[j]: o for j, o in skeleton.end_sites.items() if j in new_index},
    )
