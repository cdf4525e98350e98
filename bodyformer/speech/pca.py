"""PCA of word vectors: 384-d MiniLM states down to WORD_DIM (32) numbers (paper sec. 3.1), or a
basis whose leading directions separate labelled word classes."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bodyformer.constants import WORD_DIM

_KEYS = ("mean", "components", "explained_variance", "total_variance")


@dataclass(frozen=True)
class WordPCA:
    """A fitted basis: `transform(x) = (x - mean) @ components.T`.

    mean [D], components [K, D] (unit rows: orthonormal, by decreasing variance, for a PCA; class
    directions first for `fit_with_classes`), explained_variance [K] (variance along each
    component), total_variance (of the fit data).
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

    @classmethod
    def fit_with_classes(cls, vectors: np.ndarray, labels: np.ndarray, type_vectors: np.ndarray,
                         dim: int = WORD_DIM, shrinkage: float = 0.3) -> WordPCA:
        """A basis whose first C - 1 rows are the discriminant directions (LDA) of the C classes
        `labels` [N] of the token vectors [N, D], and whose other rows are the leading PCA components
        of `type_vectors` [M, D]. The within-class scatter is shrunk toward its mean variance by
        `shrinkage`, since D = 384 is large beside the few phrasings a class has.

        On the demo lexicon's sentences, with z-scored columns as the model sees them, the nearest
        class mean of a held-out phrasing's words was right 66% of the time against 48% for the
        PCA of word types alone (trained phrasings 80% against 63%, neutral words 96% against 79%).
        """
        x = np.asarray(vectors, np.float64)
        labels = np.asarray(labels)
        classes = np.unique(labels)
        n_discriminant = len(classes) - 1
        if x.ndim != 2 or labels.shape != (len(x),):
            raise ValueError(f"class fit needs vectors [N, D] and labels [N], got {x.shape} and {labels.shape}")
        if not 1 <= n_discriminant < dim:
            raise ValueError(f"class fit needs 2 to {dim} word classes, got {len(classes)}")
        pca = cls.fit(type_vectors, dim - n_discriminant)
        mean = x.mean(axis=0)
        within = np.zeros((x.shape[1], x.shape[1]))
        between = np.zeros_like(within)
        for c in classes:
            members = x[labels == c]
            class_mean = members.mean(axis=0)
            within += (members - class_mean).T @ (members - class_mean)
            between += len(members) * np.outer(class_mean - mean, class_mean - mean)
        within = (1 - shrinkage) * within + shrinkage * np.trace(within) / len(within) * np.eye(len(within))
        # the generalised eigenproblem between v = w within v, as eigh of the whitened between-scatter
        w_vals, w_vecs = np.linalg.eigh(within)
        whiten = w_vecs / np.sqrt(w_vals)
        _, vecs = np.linalg.eigh(whiten.T @ between @ whiten)
        directions = (whiten @ vecs[:, ::-1][:, :n_discriminant]).T  # [C-1, D]
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        directions *= np.sign(directions[np.arange(n_discriminant), np.abs(directions).argmax(axis=1)])[:, None]
        variance = ((x - mean) @ directions.T).var(axis=0, ddof=1)
        return cls(
            mean=pca.mean,
            components=np.concatenate([directions.astype(np.float32), pca.components]),
            explained_variance=np.concatenate([variance.astype(np.float32), pca.explained_variance]),
            total_variance=pca.total_variance,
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
        data = read_arrays(path, _KEYS, "WordPCA")
        return cls(
            mean=data["mean"].astype(np.float32),
            components=data["components"].astype(np.float32),
            explained_variance=data["explained_variance"].astype(np.float32),
            total_variance=float(data["total_variance"]),
        )


def read_arrays(path: str | Path, keys: tuple[str, ...], kind: str) -> dict[str, np.ndarray]:
    """The arrays `keys` of a pickle-free .npz; ValueError naming the `kind` of file it is not."""
    with np.load(path, allow_pickle=False) as data:
        missing = [k for k in keys if k not in data.files]
        if missing:
            raise ValueError(f"{path} is not a {kind} file: missing {', '.join(missing)}")
        return {k: data[k] for k in keys}
