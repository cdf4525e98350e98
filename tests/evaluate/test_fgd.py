import numpy as np
import pytest

from bodyformer.evaluate.fgd import FGD, FGDConfig, frechet_distance


def test_frechet_distance_of_a_set_with_itself_is_zero_and_grows_with_a_shift(rng):
    a = rng.normal(size=(500, 4))
    assert frechet_distance(a, a) == pytest.approx(0.0, abs=1e-6)
    assert frechet_distance(a, a + 2.0) == pytest.approx(16.0, rel=1e-6)


@pytest.fixture(scope="module")
def trained(swing):
    rng = np.random.default_rng(1)
    train = [swing(rng, 200) for _ in range(8)]
    config = FGDConfig(num_joints=6, window=16, stride=4, hidden=16, latent=8)
    return FGD.train(train, config, epochs=5), rng


def test_fgd_real_vs_real_is_near_zero_and_real_vs_noise_large(trained, swing):
    fgd, rng = trained
    real_a = [swing(rng, 200) for _ in range(8)]
    real_b = [swing(rng, 200) for _ in range(8)]
    noise = [m + rng.normal(scale=5.0, size=m.shape) for m in real_b]
    same, noisy = fgd.distance(real_a, real_b), fgd.distance(real_a, noise)
    assert same < 0.05 * noisy, (same, noisy)


def test_fgd_save_and_load_give_the_same_features(trained, swing, tmp_path):
    fgd, rng = trained
    motion = [swing(rng, 64)]
    fgd.save(tmp_path / "ae")
    loaded = FGD.load(tmp_path / "ae")
    np.testing.assert_allclose(loaded.features(motion), fgd.features(motion), rtol=1e-5, atol=1e-6)
