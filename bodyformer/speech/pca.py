"""PCA of word vectors: 384-d MiniLM states down to WORD_DIM (32) numbers (paper sec. 3.1)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import WORD_DIM

_KEYS = ("mean", "components", "explained_variance", "total_variance")


@dataclass(frozen=True)
class WordPCA:
    """A fitted basis: `transform(x) = (x - mean) @ components.T`.

    mean [D], components [K, D] (orthonormal rows, by decreasing variance),
    explained_variance [K] (variance along each component), total_variance (of the fit data).
    """

    mean: np.ndarray
    components: np.ndarray
    explained_variance: np.ndarray
    total_variance: float

    def __post_init__(self) -> None:
        if self.components.ndim != 2 or self.components.shape[0] < 1:
            raise ValueError(f"PCA components must be [K, D], K >= 1, got {self.components.shape}")
        K, D = self.components.shape
        if self.mean.shape != (D,) or self.explained_variance.shape != (K,):
            raise ValueError(
                f"inconsistent PCA arrays: components {self.components.shape}, "
                f"mean {self.mean.shape}, explained_variance {self.explained_variance.shape}"
            )

    @property
    def input_dim(self) -> int:
        return self.components.shape[1]

    @property
    def dim(self) -> int:
        return self.components.shape[0]

    @property
    def explained_variance_ratio(self) -> np.ndarray:
        """Share of the fit data's variance along each component: [K]."""
        return self.explained_variance / self.total_variance

    @classmethod
    def fit(cls, vectors: np.ndarray, dim: int = WORD_DIM) -> WordPCA:
        """Centre the vectors [N, D] and keep the `dim` leading right singular vectors."""
        x = np.asarray(vectors, np.float64)
        if x.ndim != 2:
            raise ValueError(f"PCA fit needs vectors [N, D], got shape {x.shape}")
        N, D = x.shape
        if not 1 <= dim <= min(N - 1, D):
            raise ValueError(
                f"PCA dim must be in 1..{min(N - 1, D)} for {N} vectors of size {D}, got {dim}"
            )
        if not np.isfinite(x).all():
            raise ValueError("PCA fit vectors contain NaN or infinity")
        mean = x.mean(axis=0)
        _, s, vt = np.linalg.svd(x - mean, full_matrices=False)  # s: [min(N,D)], vt: [min(N,D), D]
        components = vt[:dim]
        # fix each component's sign (largest entry positive) so refits give the same basis
        signs = np.sign(components[np.arange(dim), np.abs(components).argmax(axis=1)])
        components = components * signs[:, None]
        variance = s**2 / (N - 1)
        return cls(
            mean=mean.astype(np.float32),
            components=components.astype(np.float32),
            explained_variance=variance[:dim].astype(np.float32),
            total_variance=float(variance.sum()),
        )

    def transform(self, vectors: np.ndarray) -> np.ndarray:
        """Project vectors [N, D] to float32 [N, K]."""
        x = np.asarray(vectors, np.float32)
        if x.ndim != 2 or x.shape[1] != self.input_dim:
            raise ValueError(f"PCA transform needs vectors [N, {self.input_dim}], got {x.shape}")
        return (x - self.mean) @ self.components.T

    def save(self, path: str | Path) -> None:
        """Write the basis as a pickle-free .npz."""
        with open(path, "wb") as f:  # a file object: np.savez would append ".npz" to a bare name
            np.savez(
                f,
                mean=self.mean,
                components=self.components,
                explained_variance=self.explained_variance,
                total_variance=np.float64(self.total_variance),
            )

    @classmethod
    def load(cls, path: str | Path) -> WordPCA:
        """Read a basis written by `save`, checking its keys and shapes."""
        with np.load(path, allow_pickle=False) as data:
            missing = [k for k in _KEYS if k not in data.files]
            if missing:
                raise ValueError(f"{path} is not a WordPCA file: missing {', '.join(missing)}")
            return cls(
                mean=data["mean"].astype(np.float32),
                components=data["components"].astype(np.float32),
                explained_variance=data["explained_variance"].astype(np.float32),
                total_variance=float(data["total_variance"]),
            )
