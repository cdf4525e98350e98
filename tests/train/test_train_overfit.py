"""A tiny model must be able to memorise a tiny batch through the phase-2 objective."""
from __future__ import annotations


import torch

from bodyformer.nn import MODEL_CONFIGS, BodyFormer  # noqa: E402
from bodyformer.train.config import TRAIN_CONFIGS  # noqa: E402
from bodyformer.train.objectives import CrossModalObjective, PretrainObjective  # noqa: E402
from bodyformer.train.trainer import build_optimizer  # noqa: E402

torch.set_num_threads(1)


def _batch(B: int = 2, T: int = 16, J: int = 3) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    t = torch.arange(T).float()
    phase = torch.rand(B, 1, 6 * J, generator=g) * 6.28
    motion = torch.sin(0.3 * t[None, :, None] + phase)  # smooth, so velocities are meaningful
    return {"speech": torch.randn(B, T, 59, generator=g), "mode": torch.randint(0, 3, (B, T), generator=g),
            "mode_time": t.expand(B, T).clone(), "motion": motion}


def _fit(objective, steps: int, lr: float, **extra) -> tuple[float, float]:
    torch.manual_seed(0)
    optimizer = build_optimizer(objective, lr, TRAIN_CONFIGS["tiny"])
    batch = _batch()
    first = last = None
    for _ in range(steps):
        loss = objective(batch, **extra)["loss"]
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        first = first if first is not None else loss.item()
        last = loss.item()
    return first, last


def test_tiny_model_overfits_a_tiny_batch():
    torch.manual_seed(0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18))
    config = TRAIN_CONFIGS["tiny"].with_(spec_augment_max=0.0)
    first, last = _fit(CrossModalObjective(model, config), 300, 3e-3, kl_weight=0.01, motion_dropout=0.0)
    assert last < first / 10, (first, last)


def test_pretraining_loss_drops():
    torch.manual_seed(0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18))
    first, last = _fit(PretrainObjective(model, TRAIN_CONFIGS["tiny"]), 150, 3e-3)
    assert last < first / 2, (first, last)
