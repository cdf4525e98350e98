"""Loss terms, schedules and input corruptions."""
from __future__ import annotations

import math

import pytest

import torch

from torch.distributions import Normal, kl_divergence  # noqa: E402

from bodyformer.train.data import corrupt_frames, frame_dropout, spec_augment  # noqa: E402
from bodyformer.train.losses import (  # noqa: E402
    gaussian_kl,
    kl_weight,
    magnitude_loss,
    masked_mse,
    motion_dropout,
    warmup_cosine,
)

torch.set_num_threads(1)


def test_kl_matches_torch_distributions():
    g = torch.Generator().manual_seed(0)
    mu_q, lv_q = torch.randn(4, 8, generator=g), torch.randn(4, 8, generator=g)
    mu_p, lv_p = torch.randn(8, generator=g), torch.randn(8, generator=g)
    expected = kl_divergence(Normal(mu_q, (0.5 * lv_q).exp()), Normal(mu_p, (0.5 * lv_p).exp())).sum(-1)
    assert torch.allclose(gaussian_kl(mu_q, lv_q, mu_p, lv_p), expected, atol=1e-5)


def test_kl_by_hand():
    # q = N(1, 1), p = N(0, e^2): KL = log(e) + (1 + 1) / (2 e^2) - 1/2
    value = gaussian_kl(torch.tensor([[1.0]]), torch.tensor([[0.0]]), torch.tensor([0.0]), torch.tensor([2.0]))
    assert value.item() == pytest.approx(1.0 + 1.0 / math.e ** 2 - 0.5, rel=1e-5)
    same = gaussian_kl(torch.zeros(2, 3), torch.zeros(2, 3), torch.zeros(3), torch.zeros(3))
    assert torch.allclose(same, torch.zeros(2))


def test_magnitude_loss_by_hand():
    target = torch.zeros(1, 3, 12)
    pred = torch.zeros(1, 3, 12)
    pred[0, 1, :6] = torch.tensor([3.0, 4.0, 0, 0, 0, 0])  # joint 0 moves by 5 and back
    # velocity norms: joint 0: [5, 5], joint 1: [0, 0]; the target's are all 0
    assert magnitude_loss(pred, target).item() == pytest.approx((25 + 25) / 4)
    assert magnitude_loss(target + 1.0, target).item() == 0.0  # a constant offset has no velocity


def test_masked_mse_only_counts_selected_frames():
    pred, target = torch.zeros(1, 4, 2), torch.zeros(1, 4, 2)
    pred[0, 0] = 10.0
    pred[0, 2] = 1.0
    frames = torch.tensor([[False, False, True, False]])
    assert masked_mse(pred, target, frames).item() == pytest.approx(1.0)


def test_schedules():
    assert kl_weight(0.0, 0.2, 3.0, 10) == pytest.approx(0.2)
    assert kl_weight(5.0, 0.2, 3.0, 10) == pytest.approx(1.6)
    assert kl_weight(10.0, 0.2, 3.0, 10) == pytest.approx(0.2)  # reset after a cycle
    assert motion_dropout(0, 100, 1.0, 0.6) == 1.0
    assert motion_dropout(50, 100, 1.0, 0.6) == pytest.approx(0.8)
    assert motion_dropout(500, 100, 1.0, 0.6) == pytest.approx(0.6)
    assert warmup_cosine(0, 10, 100, 0.1) == pytest.approx(0.1)
    assert warmup_cosine(9, 10, 100, 0.1) == pytest.approx(1.0)
    assert warmup_cosine(100, 10, 100, 0.1) == pytest.approx(0.1)


def test_corrupt_frames_changes_a_fifth_mostly_to_zero():
    torch.manual_seed(0)
    x = torch.ones(64, 100, 5)
    out, changed = corrupt_frames(x, 0.2, 0.1)
    assert changed.float().mean().item() == pytest.approx(0.2, abs=0.02)
    assert torch.equal(out[~changed], x[~changed])
    zero = (out[changed] == 0).all(-1).float().mean().item()
    assert zero == pytest.approx(0.9, abs=0.03)


def test_spec_augment_zeroes_one_run_per_group():
    torch.manual_seed(0)
    x = torch.ones(32, 50, 59)
    out = spec_augment(x, 0.2)
    audio_zero = (out[..., :27] == 0).all(-1)  # [B,T]
    words_zero = (out[..., 27:] == 0).all(-1)
    for zero in (audio_zero, words_zero):
        assert zero.sum(1).max().item() <= 10  # at most 20% of 50 frames
        for row in zero:  # consecutive
            idx = row.nonzero().flatten()
            if len(idx):
                assert (idx[-1] - idx[0] + 1).item() == len(idx)
    assert ((out == 0) | (out == 1)).all()


def test_frame_dropout_drops_whole_frames():
    torch.manual_seed(0)
    out = frame_dropout(torch.ones(16, 40, 6), 0.6)
    per_frame = out.sum(-1)
    assert ((per_frame == 0) | (per_frame == 6)).all()
    assert (per_frame == 0).float().mean().item() == pytest.approx(0.6, abs=0.05)
    assert frame_dropout(torch.ones(2, 3, 6), 1.0).abs().sum() == 0
