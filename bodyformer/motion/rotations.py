"""Rotation conversions, vectorised over any leading dimensions.

Conventions: column vectors (v' = R @ v); angles in radians; Euler angles are intrinsic in the
order written, as in BVH channel order, so order "ZXY" means R = Rz(a0) @ Rx(a1) @ Ry(a2);
quaternions are (w, x, y, z); 6D is the first two matrix columns (Zhou et al. 2019).
"""

import numpy as np

_AXES = {"X": 0, "Y": 1, "Z": 2}
_EPS = 1e-8


def _parse_order(order: str, lengths: tuple[int, ...]) -> list[int]:
    axes = [_AXES.get(a) for a in order.upper()]
    if None in axes or len(axes) not in lengths:
        raise ValueError(f"rotation order {order!r} must be {lengths} letters out of X, Y, Z")
    return axes


def axis_rotation(angles: np.ndarray, axis: int) -> np.ndarray:
    """Rotation matrices [..., 3, 3] about one coordinate axis (0, 1, 2 for X, Y, Z)."""
    angles = np.asarray(angles, dtype=np.float64)
    c, s = np.cos(angles), np.sin(angles)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    out = np.zeros(angles.shape + (3, 3))
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def euler_to_matrix(angles: np.ndarray, order: str = "ZXY") -> np.ndarray:
    """Intrinsic Euler angles [..., k] -> matrices [..., 3, 3]; order has k letters (1 to 3).

    Fewer than three letters covers BVH joints that rotate about only some axes.
    """
    angles = np.asarray(angles, dtype=np.float64)
    axes = _parse_order(order, (1, 2, 3))
    if angles.shape[-1] != len(axes):
        raise ValueError(f"order {order!r} needs {len(axes)} angles, got shape {angles.shape}")
    out = axis_rotation(angles[..., 0], axes[0])
    for k in range(1, len(axes)):
        out = out @ axis_rotation(angles[..., k], axes[k])
    return out


def matrix_to_euler(matrices: np.ndarray, order: str = "ZXY") -> np.ndarray:
    """Matrices [..., 3, 3] -> intrinsic Euler angles [..., 3] for a Tait-Bryan order.

    The middle angle lies in [-pi/2, pi/2]; at gimbal lock the last angle is set to 0.
    """
    m = np.asarray(matrices, dtype=np.float64)
    i, j, k = _parse_order(order, (3,))
    if len({i, j, k}) != 3:
        raise ValueError(f"order {order!r} must name three different axes")
    # sign of the permutation (i, j, k) of (0, 1, 2): the formulas below hold for both parities
    s = 1.0 if (j - i) % 3 == 1 else -1.0
    sin_b = np.clip(s * m[..., i, k], -1.0, 1.0)
    b = np.arcsin(sin_b)
    cos_b = np.sqrt(m[..., i, i] ** 2 + m[..., i, j] ** 2)
    locked = cos_b < 1e-6
    a = np.where(locked,
                 np.arctan2(s * m[..., k, j], m[..., j, j]),
                 np.arctan2(-s * m[..., j, k], m[..., k, k]))
    c = np.where(locked, 0.0, np.arctan2(-s * m[..., i, j], m[..., i, i]))
    return np.stack([a, b, c], axis=-1)


def matrix_to_quaternion(matrices: np.ndarray) -> np.ndarray:
    """Matrices [..., 3, 3] -> unit quaternions [..., 4] (w, x, y, z) with w >= 0."""
    m = np.asarray(matrices, dtype=np.float64)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    # four algebraically equal solutions; each row is 4 * (one component) * q, and the
    # one built on the largest component is the numerically stable one (Shepperd)
    candidates = np.stack([
        np.stack([1 + m00 + m11 + m22, m[..., 2, 1] - m[..., 1, 2],
                  m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1),
        np.stack([m[..., 2, 1] - m[..., 1, 2], 1 + m00 - m11 - m22,
                  m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0]], -1),
        np.stack([m[..., 0, 2] - m[..., 2, 0], m[..., 0, 1] + m[..., 1, 0],
                  1 - m00 + m11 - m22, m[..., 1, 2] + m[..., 2, 1]], -1),
        np.stack([m[..., 1, 0] - m[..., 0, 1], m[..., 0, 2] + m[..., 2, 0],
                  m[..., 1, 2] + m[..., 2, 1], 1 - m00 - m11 + m22], -1),
    ], axis=-2)  # [..., 4, 4]
    best = np.argmax(np.stack([m00 + m11 + m22, m00, m11, m22], -1), axis=-1)
    q = np.take_along_axis(candidates, best[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0, -q, q)


def quaternion_to_matrix(quaternions: np.ndarray) -> np.ndarray:
    """Quaternions [..., 4] (w, x, y, z), normalised first -> matrices [..., 3, 3]."""
    q = np.asarray(quaternions, dtype=np.float64)
    w, x, y, z = np.moveaxis(q / np.linalg.norm(q, axis=-1, keepdims=True), -1, 0)
    rows = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def matrix_to_sixd(matrices: np.ndarray) -> np.ndarray:
    """Matrices [..., 3, 3] -> 6D [..., 6]: first column, then second column."""
    m = np.asarray(matrices, dtype=np.float64)
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def sixd_to_matrix(sixd: np.ndarray) -> np.ndarray:
    """6D [..., 6] -> rotation matrices [..., 3, 3] by Gram-Schmidt (any input, e.g. a network's)."""
    sixd = np.asarray(sixd, dtype=np.float64)
    a1, a2 = sixd[..., :3], sixd[..., 3:]
    b1 = a1 / np.maximum(np.linalg.norm(a1, axis=-1, keepdims=True), _EPS)
    a2 = a2 - np.sum(b1 * a2, axis=-1, keepdims=True) * b1
    b2 = a2 / np.maximum(np.linalg.norm(a2, axis=-1, keepdims=True), _EPS)
    return np.stack([b1, b2, np.cross(b1, b2)], axis=-1)


def slerp(q0: np.ndarray, q1: np.ndarray, t: np.ndarray | float) -> np.ndarray:
    """Spherical interpolation of unit quaternions [..., 4] along the shorter arc; t broadcasts
    against the leading dimensions (t=0 gives q0, t=1 gives q1 up to sign)."""
    q0 = np.asarray(q0, dtype=np.float64)
    q1 = np.asarray(q1, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64)[..., None]
    dot = np.sum(q0 * q1, axis=-1, keepdims=True)
    q1 = np.where(dot < 0, -q1, q1)  # q and -q are the same rotation: take the short way
    dot = np.abs(dot)
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    sin_theta = np.sin(theta)
    near = sin_theta < 1e-6  # nearly equal: the slerp weights are 0/0, linear is exact enough
    safe = np.where(near, 1.0, sin_theta)
    w0 = np.where(near, 1 - t, np.sin((1 - t) * theta) / safe)
    w1 = np.where(near, t, np.sin(t * theta) / safe)
    q = w0 * q0 + w1 * q1
    return q / np.linalg.norm(q, axis=-1, keepdims=True)
