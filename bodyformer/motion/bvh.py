"""BVH files: read and write any hierarchy and channel order, and convert to rotations.

Channel values are kept raw (degrees, file units, file order) in `BVH.values`; the methods
turn them into rotation matrices and translations. Rotation channels in the order
Zrotation Xrotation Yrotation mean R = Rz @ Rx @ Ry, and a joint's local transform is its
translation (position channels if it has them, else OFFSET) followed by R.
"""

import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.motion.kinematics import forward_kinematics
from bodyformer.motion.rotations import euler_to_matrix, matrix_to_euler
from bodyformer.motion.skeleton import CHANNEL_NAMES, Skeleton, select_joints, sub_skeleton

__all__ = ["BVH", "BVHError", "Skeleton", "read_bvh", "write_bvh"]

_CANONICAL = {c.lower(): c for c in CHANNEL_NAMES}
_NUMBER = "%.9g"  # enough digits that read -> write -> read returns the same float32-level value


class BVHError(ValueError):
    """A malformed BVH file: `line` (1-based) and what was wrong there."""

    def __init__(self, line: int, message: str, path: str | os.PathLike | None = None) -> None:
        self.line, self.message, self.path = line, message, path
        where = f"{path}: line {line}" if path is not None else f"line {line}"
        super().__init__(f"{where}: {message}")


@dataclass(eq=False)
class BVH:
    skeleton: Skeleton
    frame_time: float  # seconds
    values: np.ndarray  # [F, C] raw channel values in file order

    def __post_init__(self) -> None:
        self.values = np.asarray(self.values, dtype=np.float64)
        expected = self.skeleton.num_channels
        if self.values.ndim != 2 or self.values.shape[1] != expected:
            raise ValueError(f"values must be [frames, {expected}], got {self.values.shape}")

    @property
    def num_frames(self) -> int:
        return len(self.values)

    @property
    def fps(self) -> float:
        """Frames per second. Files store Frame Time with about 6 digits (0.0333333), so a rate
        within 1e-4 (relative) of a whole number is taken to be that whole number."""
        fps = 1.0 / self.frame_time
        return float(round(fps)) if abs(fps - round(fps)) < 1e-4 * fps else fps

    def rotations(self) -> np.ndarray:
        """Local rotation matrices [F, J, 3, 3]; identity for joints without rotation channels."""
        out = np.tile(np.eye(3), (self.num_frames, self.skeleton.num_joints, 1, 1))
        for order, (joints, cols) in self.skeleton.rotation_groups().items():
            out[:, joints] = euler_to_matrix(np.radians(self.values[:, cols]), order)
        return out

    def translations(self) -> np.ndarray:
        """Local translations [F, J, 3]: position channels where a joint has them, else OFFSET."""
        out = np.tile(self.skeleton.offsets, (self.num_frames, 1, 1))
        joints, axes, cols = self.skeleton.position_columns()
        out[:, joints, axes] = self.values[:, cols]
        return out

    def root_positions(self) -> np.ndarray:
        """Root translation [F, 3]."""
        return self.translations()[:, 0]

    def positions(self) -> np.ndarray:
        """Global joint positions [F, J, 3], using every joint's position channels."""
        translations = self.translations()
        return forward_kinematics(self.skeleton, self.rotations(), translations[:, 0], translations)

    def subset(self, names: list[str] | tuple[str, ...]) -> "BVH":
        """The named joints only (see `sub_skeleton`), with their channel values unchanged."""
        kept = np.unique(select_joints(self.skeleton, names))
        starts = self.skeleton.channel_starts()
        cols = [starts[j] + k for j in kept for k in range(len(self.skeleton.channels[j]))]
        return BVH(sub_skeleton(self.skeleton, names), self.frame_time, self.values[:, cols])

    @classmethod
    def from_rotations(cls, skeleton: Skeleton, rotations: np.ndarray, root_positions: np.ndarray,
                       fps: float, translations: np.ndarray | None = None) -> "BVH":
        """Channel values from local rotations [F, J, 3, 3] and root positions [F, 3], each joint's
        Euler angles in its own channel order. Position channels of other joints take
        `translations` [F, J, 3] when given, else the rest offset."""
        rotations = np.asarray(rotations, dtype=np.float64)
        num_frames = len(rotations)
        if translations is None:
            translations = np.tile(skeleton.offsets, (num_frames, 1, 1))
        translations = np.array(translations, dtype=np.float64)  # a copy: the root row is replaced
        translations[:, 0] = root_positions
        values = np.empty((num_frames, skeleton.num_channels))
        joints, axes, cols = skeleton.position_columns()
        values[:, cols] = translations[:, joints, axes]
        for order, (joints, cols) in skeleton.rotation_groups().items():
            if len(order) != 3:
                names = [skeleton.names[j] for j in joints]
                raise ValueError(f"joints {names} rotate about {order} only: "
                                 "a general rotation cannot be written to them")
            values[:, cols] = np.degrees(matrix_to_euler(rotations[:, joints], order))
        return cls(skeleton, 1.0 / fps, values)


def read_bvh(source: str | os.PathLike) -> BVH:
    """Parse a BVH file from a path, or from its text (a string with a newline in it)."""
    if isinstance(source, str) and "\n" in source:
        return _Parser(source, None).parse()
    return _Parser(Path(source).read_text(encoding="utf-8", errors="replace"), source).parse()


def write_bvh(bvh: BVH, path: str | os.PathLike | None = None) -> str:
    """The BVH text (tab-indented); also written to `path` when given."""
    skeleton = bvh.skeleton
    lines = ["HIERARCHY"]

    def joint(j: int, depth: int) -> None:
        tab = "\t" * depth
        lines.append(f"{tab}{'ROOT' if j == 0 else 'JOINT'} {skeleton.names[j]}")
        lines.append(tab + "{")
        lines.append(f"{tab}\tOFFSET {_numbers(skeleton.offsets[j])}")
        if skeleton.channels[j]:
            channels = skeleton.channels[j]
            lines.append(f"{tab}\tCHANNELS {len(channels)} {' '.join(channels)}")
        for child in skeleton.children(j):
            joint(child, depth + 1)
        if j in skeleton.end_sites:
            lines.extend([f"{tab}\tEnd Site", f"{tab}\t{{",
                           f"{tab}\t\tOFFSET {_numbers(skeleton.end_sites[j])}", f"{tab}\t}}"])
        lines.append(tab + "}")

    joint(0, 0)
    lines += ["MOTION", f"Frames: {bvh.num_frames}", f"Frame Time: {_NUMBER % bvh.frame_time}"]
    row = " ".join([_NUMBER] * skeleton.num_channels)
    lines += [row % tuple(frame) for frame in bvh.values.tolist()]
    text = "\n".join(lines) + "\n"
    if path is not None:
        Path(path).write_text(text, encoding="utf-8")
    return text


def _numbers(values: np.ndarray) -> str:
    return " ".join(_NUMBER % v for v in values.tolist())


class _Parser:
    """One pass over the lines; every error names the line it found."""

    def __init__(self, text: str, path: str | os.PathLike | None) -> None:
        self.lines = text.lstrip("\ufeff").splitlines()
        self.path = path
        self.pos = 0  # index of the next line to read

    def fail(self, line: int, message: str) -> BVHError:
        return BVHError(line, message, self.path)

    def next_line(self, expecting: str) -> tuple[int, list[str]]:
        """(1-based line number, tokens) of the next non-blank line."""
        while self.pos < len(self.lines):
            self.pos += 1
            tokens = self.lines[self.pos - 1].split()
            if tokens:
                return self.pos, tokens
        raise self.fail(len(self.lines) + 1, f"the file ends where {expecting} was expected")

    def parse(self) -> BVH:
        line, tokens = self.next_line("HIERARCHY")
        if tokens != ["HIERARCHY"]:
            raise self.fail(line, f"expected 'HIERARCHY', found {' '.join(tokens)!r}")
        skeleton = self.hierarchy()
        line, tokens = self.next_line("MOTION")
        if tokens != ["MOTION"]:
            found = " ".join(tokens)
            hint = "; only one ROOT per file is supported" if tokens[0] == "ROOT" else ""
            raise self.fail(line, f"expected 'MOTION' after the hierarchy, found {found!r}{hint}")
        frames_line, num_frames = self.header("Frames", int)
        if num_frames < 0:
            raise self.fail(frames_line, f"Frames must be 0 or more, not {num_frames}")
        time_line, frame_time = self.header("Frame Time", float)
        if not (np.isfinite(frame_time) and frame_time > 0):
            raise self.fail(time_line, f"Frame Time must be a positive number of seconds, "
                                       f"not {frame_time}")
        values = self.frames(skeleton, num_frames, frames_line)
        return BVH(skeleton, frame_time, values)

    def hierarchy(self) -> Skeleton:
        names: list[str] = []
        parents: list[int] = []
        offsets: list[list[float] | None] = []
        channels: list[tuple[str, ...]] = []
        declared_at: list[int] = []
        end_sites: dict[int, list[float]] = {}
        stack: list[int | str] = []  # open blocks: a joint index, or "end" for an End Site

        def open_block(line: int, tokens: list[str]) -> None:
            if tokens[-1] == "{":  # "JOINT Hips {" on one line
                return
            line2, tokens2 = self.next_line("'{'")
            if tokens2 != ["{"]:
                raise self.fail(line2, f"expected '{{' after {' '.join(tokens)!r} (line {line})")

        while True:
            line, tokens = self.next_line("the rest of the hierarchy")
            keyword = tokens[0]
            current = stack[-1] if stack else None
            if keyword in ("ROOT", "JOINT"):
                if (keyword == "ROOT") != (current is None) or current == "end":
                    place = "inside an End Site" if current == "end" else (
                        "outside ROOT" if current is None else "inside another joint; use JOINT")
                    raise self.fail(line, f"{keyword} {place}")
                name = " ".join(t for t in tokens[1:] if t != "{")
                if not name:
                    raise self.fail(line, f"{keyword} has no name")
                if name in names:
                    raise self.fail(line, f"joint name {name!r} is used twice (first at line "
                                          f"{declared_at[names.index(name)]})")
                open_block(line, tokens)
                names.append(name)
                parents.append(-1 if current is None else current)
                offsets.append(None)
                channels.append(())
                declared_at.append(line)
                stack.append(len(names) - 1)
            elif tokens[:2] == ["End", "Site"]:
                if not isinstance(current, int):
                    raise self.fail(line, "End Site outside a joint")
                if current in end_sites:
                    raise self.fail(line, f"joint {names[current]!r} has a second End Site")
                open_block(line, tokens)
                end_sites[current] = []
                stack.append("end")
            elif keyword == "OFFSET":
                if current is None:
                    raise self.fail(line, "OFFSET outside a joint")
                offset = self.numbers(line, tokens[1:], "OFFSET")
                if current == "end":
                    end_sites[stack[-2]] = offset
                elif offsets[current] is not None:
                    raise self.fail(line, f"joint {names[current]!r} has a second OFFSET")
                else:
                    offsets[current] = offset
            elif keyword == "CHANNELS":
                if not isinstance(current, int):
                    raise self.fail(line, "CHANNELS outside a joint")
                if channels[current]:
                    raise self.fail(line, f"joint {names[current]!r} has a second CHANNELS line")
                channels[current] = self.channels(line, tokens)
            elif keyword == "}":
                if current is None:
                    raise self.fail(line, "'}' without a matching '{'")
                stack.pop()
                if current == "end":
                    if not end_sites[stack[-1]]:
                        raise self.fail(line, f"the End Site of {names[stack[-1]]!r} has no OFFSET")
                elif offsets[current] is None:
                    raise self.fail(declared_at[current], f"joint {names[current]!r} has no OFFSET")
                if not stack:
                    return Skeleton(names, parents, offsets, channels, end_sites)
            elif keyword == "MOTION":
                raise self.fail(line, f"MOTION inside the hierarchy: {len(stack)} block(s) "
                                      "still open")
            else:
                raise self.fail(line, f"unexpected {' '.join(tokens)!r} in the hierarchy")

    def numbers(self, line: int, tokens: list[str], what: str) -> list[float]:
        try:
            values = [float(t) for t in tokens]
        except ValueError:
            values = []
        if len(values) != 3 or not np.all(np.isfinite(values)):
            raise self.fail(line, f"{what} needs three finite numbers, found {' '.join(tokens)!r}")
        return values

    def channels(self, line: int, tokens: list[str]) -> tuple[str, ...]:
        if len(tokens) < 2 or not tokens[1].isdigit():
            raise self.fail(line, "CHANNELS needs a count, then the channel names")
        count, given = int(tokens[1]), tokens[2:]
        if count != len(given):
            raise self.fail(line, f"CHANNELS declares {count} channels but names {len(given)}")
        unknown = [c for c in given if c.lower() not in _CANONICAL]
        if unknown:
            raise self.fail(line, f"unknown channel name {unknown[0]!r}; "
                                  f"channels are {', '.join(CHANNEL_NAMES)}")
        names = tuple(_CANONICAL[c.lower()] for c in given)
        if len(set(names)) != len(names):
            raise self.fail(line, f"a channel is named twice in {' '.join(given)!r}")
        return names

    def header(self, key: str, kind: type) -> tuple[int, float]:
        line, tokens = self.next_line(f"'{key}:'")
        found, _, value = " ".join(tokens).partition(":")
        try:
            if found.strip() != key:
                raise ValueError
            return line, kind(value.strip())
        except ValueError:
            raise self.fail(line, f"expected '{key}: <{kind.__name__}>', "
                                  f"found {' '.join(tokens)!r}") from None

    def frames(self, skeleton: Skeleton, num_frames: int, frames_line: int) -> np.ndarray:
        rest = self.lines[self.pos:]
        if num_frames > 0:
            # fast path: numpy's C parser; anything odd falls through to the line-by-line check
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                try:
                    values = np.loadtxt(rest, ndmin=2, comments=None)
                except ValueError:
                    values = None
            if values is not None and values.shape == (num_frames, skeleton.num_channels) \
                    and np.isfinite(values).all():
                return values
        return self.frames_checked(skeleton, num_frames, frames_line)

    def frames_checked(self, skeleton: Skeleton, num_frames: int, frames_line: int) -> np.ndarray:
        """Line-by-line parse that names the first problem."""
        num_channels = skeleton.num_channels
        labels = [f"{name} {c}"
                  for name, chans in zip(skeleton.names, skeleton.channels) for c in chans]
        rows: list[list[float]] = []
        last = self.pos  # line of the last frame read (or of the header)
        for line, text in enumerate(self.lines[self.pos:], self.pos + 1):
            tokens = text.split()
            if not tokens:
                continue
            frame = len(rows) + 1
            if frame > num_frames:
                raise self.fail(line, f"frame {frame} found, but 'Frames: {num_frames}' "
                                      f"(line {frames_line}) declares {num_frames}")
            if len(tokens) != num_channels:
                raise self.fail(line, f"frame {frame} has {len(tokens)} values, "
                                      f"the hierarchy declares {num_channels} channels")
            row = []
            for label, token in zip(labels, tokens):
                try:
                    value = float(token)
                except ValueError:
                    raise self.fail(line, f"frame {frame}: {label} is {token!r}, "
                                          "not a number") from None
                if not np.isfinite(value):
                    raise self.fail(line, f"frame {frame}: {label} is {token}; values must be finite")
                row.append(value)
            rows.append(row)
            last = line
        if len(rows) < num_frames:
            raise self.fail(last + 1, f"the motion block ends after {len(rows)} frames, "
                                      f"'Frames: {num_frames}' (line {frames_line}) "
                                      f"declares {num_frames}")
        return np.array(rows, dtype=np.float64).reshape(num_frames, num_channels)
