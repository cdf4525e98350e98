"""Mean absolute joint error (MAJE) between generated and ground-truth joint positions."""
from __future__ import annotations

import numpy as np

# The Bandai Namco skeleton (and so the demo corpus) is in centimetres: the Hips sit at
# about Y = 94 above the root, a standing adult's hip height. The paper reports millimetres.
CM_TO_MM = 10.0


def maje(predicted: np.ndarray, target: np.ndarray, to_mm: float = CM_TO_MM) -> float:
    """Mean over frames and joints of the Euclidean joint-position error, in millimetres.

    predicted, target: positions [..., T, J, 3] in the skeleton's unit (cm for the demo
    corpus); `predicted` may carry extra leading sample axes, which are averaged too.
    The Euclidean distance per joint is used (not per coordinate as in GENEA's script), so a
    rigid shift by a vector v gives exactly |v|.
    """
    predicted = np.asarray(predicted, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64)
    if predicted.shape[-3:] != target.shape[-3:]:
        raise ValueError(f"shapes differ: {predicted.shape} vs {target.shape}")
    return float(np.linalg.norm(predicted - target, axis=-1).mean() * to_mm)
