"""WordPCA: variance recovery on low-rank data, save/load round trip, shapes and errors."""

import numpy as np
import pytest

from bodyformer.speech.pca import WordPCA


def low_rank(n: int = 500, d: int = 384, rank: int = 5, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    scales = np.array([10.0, 6.0, 4.0, 2.0, 1.0])[:rank]
    latent = rng.standard_normal((n, rank)) * scales  # [N, rank]
    basis, _ = np.linalg.qr(rng.standard_normal((d, rank)))  # [D, rank] orthonormal columns
    return (latent @ basis.T + 3.0 + 1e-3 * rng.standard_normal((n, d))).astype(np.float32)


def test_fit_recovers_variance_of_low_rank_data():
    x = low_rank()
    pca = WordPCA.fit(x, dim=5)
    assert pca.explained_variance_ratio.sum() > 0.999
    assert np.all(np.diff(pca.explained_variance) <= 0)
    # the variance along each component is the variance of that projected column
    z = pca.transform(x)
    np.testing.assert_allclose(z.var(axis=0, ddof=1), pca.explained_variance, rtol=1e-3)
    np.testing.assert_allclose(pca.components @ pca.components.T, np.eye(5), atol=1e-5)


def test_fit_is_deterministic_and_sign_fixed():
    x = low_rank()
    a, b = WordPCA.fit(x, dim=4), WordPCA.fit(x.copy(), dim=4)
    np.testing.assert_array_equal(a.components, b.components)
    assert np.all(a.components[np.arange(4), np.abs(a.components).argmax(axis=1)] > 0)


def test_save_load_round_trip(tmp_path):
    x = low_rank()
    pca = WordPCA.fit(x, dim=32)
    path = tmp_path / "word_pca.npz"
    pca.save(path)
    loaded = WordPCA.load(path)
    for name in ("mean", "components", "explained_variance"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(pca, name))
    assert loaded.total_variance == pca.total_variance
    np.testing.assert_array_equal(loaded.transform(x), pca.transform(x))
    with np.load(path, allow_pickle=False) as data:
        assert sorted(data.files) == ["components", "explained_variance", "mean", "total_variance"]


def test_transform_shapes():
    pca = WordPCA.fit(low_rank(), dim=32)
    assert (pca.dim, pca.input_dim) == (32, 384)
    out = pca.transform(np.zeros((7, 384), np.float32))
    assert out.shape == (7, 32) and out.dtype == np.float32
    assert pca.transform(np.zeros((0, 384))).shape == (0, 32)


def test_shape_errors(tmp_path):
    pca = WordPCA.fit(low_rank(), dim=8)
    with pytest.raises(ValueError, match=r"\[N, 384\]"):
        pca.transform(np.zeros((3, 100)))
    with pytest.raises(ValueError, match=r"\[N, 384\]"):
        pca.transform(np.zeros(384))
    with pytest.raises(ValueError, match="dim"):
        WordPCA.fit(low_rank(n=10), dim=32)
    with pytest.raises(ValueError, match=r"\[N, D\]"):
        WordPCA.fit(np.zeros(384))
    bad = tmp_path / "bad.npz"
    np.savez(bad, mean=np.zeros(3))
    with pytest.raises(ValueError, match="missing"):
        WordPCA.load(bad)
    np.savez(bad, mean=np.zeros(3), components=np.zeros((2, 4)), explained_variance=np.zeros(2),
             total_variance=1.0)
    with pytest.raises(ValueError, match="inconsistent"):
        WordPCA.load(bad)


def test_class_directions_find_what_separates_the_labelled_words():
    # three word classes apart along one direction of small variance, which the types' PCA (fitted
    # on data of large variance elsewhere) does not reach
    rng = np.random.default_rng(0)
    types = low_rank(n=300)
    hidden = np.linalg.qr(rng.standard_normal((384, 1)))[0][:, 0]
    labels = np.repeat(np.array(["none", "wave", "bow"]), 100)
    offsets = {"none": 0.0, "wave": 1.0, "bow": -1.0}
    tokens = low_rank(n=300, seed=1) + np.array([offsets[c] for c in labels])[:, None] * hidden
    basis = WordPCA.fit_with_classes(tokens, labels, types, dim=6)
    assert basis.components.shape == (6, 384) and basis.dim == 6
    np.testing.assert_allclose(np.linalg.norm(basis.components, axis=1), 1.0, atol=1e-5)
    # three classes: two discriminant rows, then the types' 4 leading components
    np.testing.assert_allclose(basis.components[2:], WordPCA.fit(types, dim=4).components, atol=1e-6)
    assert abs(basis.components[0] @ hidden) > 0.9
    first = basis.transform(tokens)[:, 0]
    means = {c: first[labels == c].mean() for c in offsets}
    assert abs(means["wave"] - means["bow"]) > 6 * first[labels == "none"].std()
    np.testing.assert_allclose(basis.explained_variance[0], first.var(ddof=1), rtol=1e-3)
    assert abs(WordPCA.fit(types, dim=6).components @ hidden).max() < 0.3


def test_class_fit_needs_two_classes():
    x = low_rank(n=50)
    with pytest.raises(ValueError, match="word classes"):
        WordPCA.fit_with_classes(x, np.array(["none"] * 50), x, dim=4)
