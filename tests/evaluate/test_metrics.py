import numpy as np
import pytest

from bodyformer.constants import MODE_LS, MODE_NS, MODE_SS
from bodyformer.evaluate.diversity import diversity
from bodyformer.evaluate.maje import maje
from bodyformer.evaluate.velocity import (mean_difference_norm, summed_difference_norm, summed_velocity_norm,
                                          velocity_per_mode)


def test_maje_of_identical_motion_is_zero(rng, swing):
    motion = swing(rng, 50)
    assert maje(motion, motion) == 0.0


def test_maje_of_a_rigid_offset_is_the_offset_in_mm(rng, swing):
    motion = swing(rng, 50)
    shift = np.array([3.0, 0.0, 4.0])  # 5 cm
    assert maje(motion + shift, motion) == pytest.approx(50.0)
    samples = np.stack([motion + shift, motion - shift])  # leading sample axis averages too
    assert maje(samples, motion) == pytest.approx(50.0)


def test_velocity_per_mode_on_a_known_timeline():
    # one joint moving 1 unit a frame in NS, 2 in SS, still in LS; a second joint still
    steps = np.array([1.0] * 4 + [2.0] * 3 + [0.0] * 3)
    x = np.concatenate([[0.0], np.cumsum(steps)])  # 11 frames
    positions = np.zeros((11, 2, 3))
    positions[:, 0, 0] = x
    mode = np.array([MODE_NS] * 5 + [MODE_SS] * 3 + [MODE_LS] * 3)
    velocity = summed_velocity_norm(positions)
    np.testing.assert_allclose(velocity, steps)
    result = velocity_per_mode([velocity], [mode])
    assert result.mean == pytest.approx((1.0, 2.0, 0.0))
    assert result.std == pytest.approx((0.0, 0.0, 0.0))
    assert result.frames == (4, 3, 3)


def test_difference_norms_of_a_parabola_and_of_jitter(rng, swing):
    # x = t^2: velocity 2t + 1, acceleration 2, jerk 0
    positions = np.zeros((10, 1, 3))
    positions[:, 0, 0] = np.arange(10.0) ** 2
    np.testing.assert_allclose(summed_difference_norm(positions, 2), np.full(8, 2.0))
    np.testing.assert_allclose(summed_difference_norm(positions, 3), np.zeros(7))
    # 1 mm of frame-to-frame noise barely changes the velocity of a swing but multiplies its jerk
    motion = swing(rng, 200)
    jittered = motion + rng.normal(scale=0.1, size=motion.shape)
    velocity, jittered_velocity = (mean_difference_norm([m], 1) for m in (motion, jittered))
    jerk, jittered_jerk = (mean_difference_norm([m], 3) for m in (motion, jittered))
    assert jittered_velocity < 1.5 * velocity
    assert jittered_jerk > 3 * jerk


def test_velocity_per_mode_pools_samples_and_leaves_missing_modes_nan():
    velocity = np.array([[1.0, 3.0], [1.0, 3.0]])  # 2 samples of a 3-frame sequence
    result = velocity_per_mode([velocity], [np.array([MODE_SS, MODE_SS, MODE_SS])])
    assert result.mean[MODE_SS] == pytest.approx(2.0) and result.std[MODE_SS] == pytest.approx(1.0)
    assert np.isnan(result.mean[MODE_NS]) and result.frames[MODE_NS] == 0


def test_diversity_of_identical_samples_is_zero_and_of_shifted_ones_the_shift(rng, swing):
    motion = swing(rng, 30)
    assert diversity(np.stack([motion] * 4)) == 0.0
    shift = np.array([0.0, 1.0, 0.0])
    # pairwise distances 1, 2, 1 cm -> mean 4/3 cm
    samples = np.stack([motion, motion + shift, motion + 2 * shift])
    assert diversity(samples) == pytest.approx(40.0 / 3.0)
