"""prior.npz: the Gaussian every version had, the mixture of training posteriors (since 2026-12-17),
their full-covariance Gaussian and the mixture over training recordings (since 2026-12-18)."""
import numpy as np
import pytest

from bodyformer.runtime.prior import (Prior, PriorFileError, full_gaussian_prior, load_prior, mixture_prior,
                                     recording_mixture_prior)

D = 8


def _mixture(k: int = 5, spread: float = 1e-4) -> Prior:
    rng = np.random.default_rng(0)
    return mixture_prior(rng.normal(0, 2, (k, D)).astype(np.float32), np.full((k, D), 2 * np.log(spread), np.float32))


def test_a_gaussian_samples_as_every_version_before_did():
    rng = np.random.default_rng(1)
    prior = Prior(rng.standard_normal(D).astype(np.float32), rng.uniform(0.5, 2, D).astype(np.float32))
    expected = np.stack([prior.mu + np.float32(0.7) * prior.std * np.random.default_rng(5 + i).standard_normal(D)
                         for i in range(3)]).astype(np.float32)
    assert np.array_equal(prior.sample(3, seed=5, temperature=0.7), expected)


def test_mixture_samples_land_on_the_posteriors():
    prior = _mixture()
    eta = prior.sample(40, seed=0, temperature=1.0)
    distance = np.abs(eta[:, None] - prior.component_mu[None]).max(-1).min(-1)  # to the nearest component
    assert distance.max() < 1e-2  # each sample is one window's posterior, not a point between them
    assert len({int(np.argmin(np.abs(e - prior.component_mu).max(-1))) for e in eta}) == 5  # all are used
    # temperature 0 is the mixture's mean; the moment-matched Gaussian has its mean and variance
    assert np.allclose(prior.sample(2, seed=0, temperature=0.0), prior.component_mu.mean(0), atol=1e-6)
    assert np.allclose(prior.std ** 2, prior.component_mu.var(0) + 1e-8, rtol=1e-4)


def _on_a_plane(k: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """Posterior means [k,D] spread along 2 directions of D, each posterior narrow about its mean."""
    rng = np.random.default_rng(2)
    plane = np.linalg.qr(rng.standard_normal((D, 2)))[0]  # [D,2] orthonormal
    means = 1.0 + rng.normal(0, 3, (k, 2)) @ plane.T
    return means.astype(np.float32), np.full((k, D), 2 * np.log(0.05), np.float32)


def test_a_full_covariance_gaussian_samples_where_the_posteriors_lie():
    """Its draws stay near the plane the posterior means span; the diagonal Gaussian of the same
    variances puts much of each draw off it."""
    means, logvar = _on_a_plane()
    plane = np.linalg.svd(means - means.mean(0), full_matrices=False)[2][:2]  # [2,D]

    def off_plane(eta: np.ndarray) -> float:
        centred = eta - means.mean(0)
        return float(np.linalg.norm(centred - centred @ plane.T @ plane, axis=1).mean())

    full, diagonal = full_gaussian_prior(means, logvar), mixture_prior(means, logvar)
    assert full.kind == "full"
    assert np.allclose(full.std, diagonal.std, rtol=1e-4)  # the same variance per dimension
    eta_full, eta_diagonal = full.sample(400, seed=0, temperature=1.0), Prior(diagonal.mu, diagonal.std).sample(
        400, seed=0, temperature=1.0)
    assert off_plane(eta_full) < 0.2 < 2.0 < off_plane(eta_diagonal)
    assert np.allclose(np.cov(eta_full, rowvar=False), np.cov(means, rowvar=False), atol=1.5)


def test_a_recording_mixture_draws_a_recordings_style():
    """Three recordings, far apart, of four windows each: a component per recording at its windows'
    mean, with the windows' spread about it (the same for every component) plus their own."""
    rng = np.random.default_rng(3)
    styles = rng.normal(0, 10, (3, D))
    recordings = np.repeat(["a", "b", "c"], 4)
    means = styles[[0] * 4 + [1] * 4 + [2] * 4] + rng.normal(0, 0.5, (12, D))
    logvar = np.full((12, D), 2 * np.log(0.1))
    prior = recording_mixture_prior(means, logvar, recordings)
    assert prior.kind == "mixture" and prior.component_mu.shape == (3, D)
    assert np.allclose(prior.component_mu, [means[recordings == r].mean(0) for r in "abc"], atol=1e-5)
    within = np.mean([(means[recordings == r] - means[recordings == r].mean(0)) ** 2 for r in "abc"], axis=(0, 1))
    assert np.allclose(prior.component_std ** 2, within + 0.01, rtol=1e-4)
    eta = prior.sample(30, seed=0, temperature=1.0)
    nearest = np.linalg.norm(eta[:, None] - styles[None], axis=-1).min(-1)
    assert nearest.max() < 4.0 < np.linalg.norm(styles[0] - styles[1])  # every draw is one recording's style


@pytest.mark.parametrize("prior", [Prior(np.ones(D, np.float32), np.full(D, 2.0, np.float32)), _mixture(),
                                   full_gaussian_prior(*_on_a_plane())], ids=["gaussian", "mixture", "full"])
def test_export_scale_and_temperature_mean_the_same(prior, tmp_path):
    """A prior narrowed to 0.35 by `export --prior-scale` samples what temperature 0.35 did, and
    survives its file."""
    prior.scaled(0.35).save(tmp_path / "prior.npz")
    loaded = load_prior(tmp_path / "prior.npz", D)
    assert loaded.kind == prior.kind
    assert np.allclose(loaded.sample(6, seed=3, temperature=1.0), prior.sample(6, seed=3, temperature=0.35), atol=1e-5)


@pytest.mark.parametrize("prior", [Prior(np.ones(D, np.float32), np.full(D, 2.0, np.float32)), _mixture(),
                                   full_gaussian_prior(*_on_a_plane())], ids=["gaussian", "mixture", "full"])
def test_a_spread_per_dimension_scales_each_dimension_of_every_draw(prior):
    """`export --style-prior-scale`: the first half narrowed to 0.3, the second (a style half) kept
    whole; each draw's offset from the mean is the unscaled draw's, dimension by dimension."""
    spread = np.r_[np.full(D // 2, 0.3), np.ones(D // 2)].astype(np.float32)
    scaled, whole = prior.scaled(spread).sample(6, seed=3, temperature=1.0), prior.sample(6, seed=3, temperature=1.0)
    assert np.allclose(scaled - prior.mu, spread * (whole - prior.mu), atol=1e-5)
    assert not np.allclose(scaled[:, :D // 2], whole[:, :D // 2], atol=1e-3)  # the first half did narrow


@pytest.mark.parametrize("arrays, message", [
    ({"mu": np.zeros(D)}, "lacks logvar"),
    ({"mu": np.zeros(D + 1), "logvar": np.zeros(D + 1)}, "not the latent size"),
    ({"mu": np.zeros(D), "logvar": np.zeros(D), "component_mu": np.zeros((3, D))}, "needs both"),
    ({"mu": np.zeros(D), "logvar": np.zeros(D), "component_mu": np.zeros((3, D)), "component_logvar": np.zeros((2, D))},
     "must both be"),
    ({"mu": np.zeros(D), "logvar": np.zeros(D), "scale_tril": np.eye(D + 1)}, "scale_tril has shape"),
    ({"mu": np.zeros(D), "logvar": np.array([object()] * D)}, "unreadable"),  # pickled arrays are refused
])
def test_a_bad_prior_file_is_refused_with_its_reason(tmp_path, arrays, message):
    np.savez(tmp_path / "prior.npz", **arrays)
    with pytest.raises(PriorFileError, match=message):
        load_prior(tmp_path / "prior.npz", D)
