"""The prior served samples draw their noise eta from: `prior.npz` in a version directory.

Three forms, told apart by the arrays the file holds (plain arrays, loaded without pickle):
- a diagonal Gaussian: `mu`, `logvar` [d] (demo v7 and every version before it);
- a full-covariance Gaussian: `scale_tril` [d,d] besides `mu`, `logvar` (its diagonal), the
  covariance's Cholesky factor. The training windows' posterior means lie near a subspace (95% of
  their variance in 15 of demo v7's 128 dimensions); a diagonal Gaussian spreads the same variance
  along the axes, so most of a draw lands off it, where the decoder never saw an eta (on demo v7
  the full form lowered FGD with words, but a third of its draws left real speech without words
  still: docs/lab/training-trials.md);
- an equal-weight mixture of Gaussians: `component_mu`, `component_logvar` [K,d] besides `mu`,
  `logvar` (the mixture's moment-matched Gaussian, kept so that a reader of the Gaussian form
  still finds one). A moment-matched Gaussian puts much of its mass between the posteriors, where
  the decoder never saw an eta; a mixture samples only where it did. Its components are either the
  training windows' posteriors q(eta | y), or one per training recording (`export --prior
  styles`): 81% of the variance of demo v7's posterior means lies between recordings, each of
  which keeps one style and posture, so a draw from a recording's component takes a style the
  capture has (demo v8).

Temperature t scales the spread about `mu` alike in all three: eta = mu + t (x - mu), x a draw from
the prior; 0 gives `mu`, 1 the prior itself. `export --prior-scale` narrows the file the same way
(`--style-prior-scale` the style half of a run trained with `style_dims`, by its own factor).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np


class PriorFileError(ValueError):
    """prior.npz is unreadable or its arrays do not fit together."""


@dataclass(frozen=True)
class Prior:
    mu: np.ndarray  # [d]
    std: np.ndarray  # [d]
    component_mu: np.ndarray | None = None  # [K,d]
    component_std: np.ndarray | None = None  # [K,d]
    scale_tril: np.ndarray | None = None  # [d,d], lower triangular: the covariance is L L^T

    @property
    def kind(self) -> str:
        if self.scale_tril is not None:
            return "full"
        return "gaussian" if self.component_mu is None else "mixture"

    def sample(self, num_samples: int, seed: int, temperature: float) -> np.ndarray:
        """[N,d] float32: sample i from its own generator seeded seed + i."""
        return self.draw(num_samples, seed, temperature)[0]

    def draw(self, num_samples: int, seed: int, temperature: float, style: np.ndarray | None = None,
             strength: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
        """(eta [N,d] float32, the mixture component each sample drew [N], -1 for a Gaussian). `style`: a
        mixture's components of one style (issue 41's style=NAME); each sample then also draws one of
        them after its noise, and its draw moves from the whole mixture's component towards that one
        by `strength` (the means interpolated, the noise the same), so 0 is the whole prior and 1 the
        style's part alone. Without `style`, the same numbers `sample` always drew."""
        t = np.float32(temperature)
        rows, drawn = [], []
        for i in range(num_samples):
            rng = np.random.default_rng(seed + i)
            if self.scale_tril is not None:
                rows.append(self.mu + t * (self.scale_tril @ rng.standard_normal(len(self.mu))))
                drawn.append(-1)
            elif self.component_mu is None:
                rows.append(self.mu + t * self.std * rng.standard_normal(len(self.mu)))
                drawn.append(-1)
            else:
                k = int(rng.integers(len(self.component_mu)))
                noise = rng.standard_normal(len(self.mu))
                mu, std = self.component_mu[k], self.component_std[k]
                if style is not None:
                    chosen = int(style[rng.integers(len(style))])
                    mu = mu + strength * (self.component_mu[chosen] - mu)
                    std = std + strength * (self.component_std[chosen] - std)
                    k = chosen if strength >= 0.5 else k
                rows.append(self.mu + t * (mu + std * noise - self.mu))
                drawn.append(k)
        return np.stack(rows).astype(np.float32), np.asarray(drawn)

    def scaled(self, scale: float | np.ndarray) -> "Prior":
        """The prior with its spread about mu multiplied by `scale` (what temperature `scale` samples):
        one factor, or one per dimension [d] (`export --style-prior-scale` spreads the style half apart)."""
        scale = np.asarray(scale, np.float32)
        if self.scale_tril is not None:
            return Prior(self.mu, self.std * scale, scale_tril=self.scale_tril * scale.reshape(-1, 1))
        if self.component_mu is None:
            return Prior(self.mu, self.std * scale)
        return Prior(self.mu, self.std * scale, self.mu + scale * (self.component_mu - self.mu),
                     self.component_std * scale)

    def save(self, path: Path) -> None:
        arrays = {"mu": self.mu, "logvar": 2 * np.log(self.std)}
        if self.scale_tril is not None:
            arrays["scale_tril"] = self.scale_tril
        if self.component_mu is not None:
            arrays |= {"component_mu": self.component_mu, "component_logvar": 2 * np.log(self.component_std)}
        np.savez(path, **{k: np.asarray(v, np.float32) for k, v in arrays.items()})


def mixture_prior(component_mu: np.ndarray, component_logvar: np.ndarray) -> Prior:
    """The equal-weight mixture of the Gaussians (component_mu, component_logvar) [K,d], with its
    moment-matched Gaussian as mu and std."""
    variance = np.exp(component_logvar)
    mu = component_mu.mean(0)
    total = np.maximum(variance.mean(0) + component_mu.var(0), 1e-8)
    return Prior(mu.astype(np.float32), np.sqrt(total).astype(np.float32), component_mu.astype(np.float32),
                 np.sqrt(variance).astype(np.float32))


def full_gaussian_prior(component_mu: np.ndarray, component_logvar: np.ndarray) -> Prior:
    """The full-covariance Gaussian moment-matched to the equal-weight mixture of the Gaussians
    (component_mu, component_logvar) [K,d]: the posterior means' covariance plus their mean variance."""
    moments = mixture_prior(component_mu, component_logvar)  # the mean and the variance per dimension
    mean_variance = np.maximum(np.exp(component_logvar).mean(0), 1e-8)
    covariance = np.cov(component_mu, rowvar=False, bias=True) + np.diag(mean_variance)
    return Prior(moments.mu, moments.std, scale_tril=np.linalg.cholesky(covariance).astype(np.float32))


def recording_mixture_prior(component_mu: np.ndarray, component_logvar: np.ndarray,
                            recordings: np.ndarray) -> Prior:
    """The equal-weight mixture over training recordings (`export --prior styles`): each component
    the mean of a recording's window posteriors (what the recording keeps throughout: its style, its
    posture), every one with the same spread, the windows' variance about their recording's mean plus
    their mean posterior variance. component_mu, component_logvar [K,d] of K windows, recordings [K]
    the recording of each."""
    _, index = np.unique(np.asarray(recordings), return_inverse=True)
    centroids = np.stack([component_mu[index == k].mean(0) for k in range(index.max() + 1)])  # [R,d]
    within = ((component_mu - centroids[index]) ** 2).mean(0) + np.exp(component_logvar).mean(0)  # [d]
    return mixture_prior(centroids, np.tile(np.log(np.maximum(within, 1e-8)), (len(centroids), 1)))


def load_prior(path: Path, latent_dim: int) -> Prior:
    """Read prior.npz, checking every array against the latent size `latent_dim`."""
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key].astype(np.float32) for key in data.files}
    except (OSError, ValueError) as error:
        raise PriorFileError(f"unreadable: {error}") from None
    missing = [key for key in ("mu", "logvar") if key not in arrays]
    if missing:
        raise PriorFileError(f"lacks {', '.join(missing)}")
    for key in ("mu", "logvar"):
        if arrays[key].shape != (latent_dim,):
            raise PriorFileError(f"{key} has shape {arrays[key].shape}, not the latent size ({latent_dim},)")
    if "scale_tril" in arrays:
        if arrays["scale_tril"].shape != (latent_dim, latent_dim):
            raise PriorFileError(f"scale_tril has shape {arrays['scale_tril'].shape}, not ({latent_dim}, {latent_dim})")
        return Prior(arrays["mu"], np.exp(0.5 * arrays["logvar"]), scale_tril=np.tril(arrays["scale_tril"]))
    if ("component_mu" in arrays) != ("component_logvar" in arrays):
        raise PriorFileError("a mixture needs both component_mu and component_logvar")
    if "component_mu" not in arrays:
        return Prior(arrays["mu"], np.exp(0.5 * arrays["logvar"]))
    shape = arrays["component_mu"].shape
    if len(shape) != 2 or shape[0] == 0 or shape[1] != latent_dim or arrays["component_logvar"].shape != shape:
        raise PriorFileError(f"component_mu {shape} and component_logvar {arrays['component_logvar'].shape} "
                             f"must both be [K, {latent_dim}] with K >= 1")
    return Prior(arrays["mu"], np.exp(0.5 * arrays["logvar"]), arrays["component_mu"],
                 np.exp(0.5 * arrays["component_logvar"]))
