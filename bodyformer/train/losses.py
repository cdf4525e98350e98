"""Loss terms (sec. 3.3) and the schedules that weigh them (sec. 3.4-3.5)."""
from __future__ import annotations

import math

import torch


def masked_mse(pred: torch.Tensor, target: torch.Tensor, frames: torch.Tensor,
               columns: torch.Tensor | None = None) -> torch.Tensor:
    """Mean squared error over the selected frames [B,T] (bool) and, optionally, columns [C]."""
    err = (pred - target) ** 2  # [B,T,C]
    if columns is not None:
        err = err * columns
    width = columns.sum() if columns is not None else pred.shape[-1]
    frames = frames.to(err.dtype)
    return (err.sum(-1) * frames).sum() / (frames.sum() * width).clamp(min=1.0)


def weighted_mse(pred: torch.Tensor, target: torch.Tensor, joint_weights: torch.Tensor | None = None,
                 frame_weights: torch.Tensor | None = None) -> torch.Tensor:
    """Mean squared error over [B,T,6J]; with joint_weights [J] (mean 1) each joint's 6 channels
    count by its weight, with frame_weights [B,T] (mean 1) each frame by its own."""
    err = (pred - target) ** 2
    if joint_weights is not None:
        err = err * joint_weights.repeat_interleave(6)
    if frame_weights is not None:
        err = err * frame_weights.unsqueeze(-1)
    return err.mean()


def magnitude_loss(pred: torch.Tensor, target: torch.Tensor, joint_weights: torch.Tensor | None = None,
                   frame_weights: torch.Tensor | None = None) -> torch.Tensor:
    """L_m: squared difference of each joint's velocity norm ||z_t - z_{t-1}|| (6D per joint),
    predicted against ground truth, averaged over frames and joints (weighted by joint_weights [J]
    and by the later frame's frame_weights [B,T], each mean 1, when given). pred/target [B,T,6J]."""
    vel_pred, vel_true = joint_speeds(pred), joint_speeds(target)  # [B,T-1,J]
    err = (vel_pred - vel_true) ** 2
    if joint_weights is not None:
        err = err * joint_weights
    if frame_weights is not None:
        err = err * frame_weights[:, 1:].unsqueeze(-1)
    return err.mean()


def joint_speeds(motion: torch.Tensor) -> torch.Tensor:
    """Each joint's velocity norm ||z_t - z_{t-1}|| over its 6D channels: [B,T,6J] -> [B,T-1,J]."""
    B, T, P = motion.shape
    return (motion[:, 1:] - motion[:, :-1]).view(B, T - 1, P // 6, 6).norm(dim=-1)


def joint_variance_weights(motion_std: torch.Tensor) -> torch.Tensor:
    """[J] weights, mean 1, proportional to each joint's motion variance (its 6 channels' mean of
    std^2 from the normalisation statistics [6J]): z-scored channels weigh alike, this restores
    that the arms move and the legs barely do."""
    variance = (motion_std.float() ** 2).view(-1, 6).mean(-1)
    return variance / variance.mean()


def gesture_frame_weights(gesture: torch.Tensor, weight: float) -> torch.Tensor:
    """[B,T] weights, mean 1 over the batch: a frame inside a labelled gesture [B,T] (bool) weighs
    `weight` times one outside, so the loss budget goes where the words predict the motion."""
    weights = 1.0 + (weight - 1.0) * gesture.float()
    return weights / weights.mean()


def kl_term(kl_per_window: torch.Tensor, units: str, latent_dim: int, elements: int, free_bits: float) -> torch.Tensor:
    """The KL as the loss weighs it: the batch mean of KL(q || p) per window [B] (nats), held at
    `free_bits` at least (no gradient below it), divided by the latent size or by the window's
    number of target elements (ELBO units; TrainConfig.kl_units)."""
    divisor = {"latent": latent_dim, "elements": elements}[units]
    return torch.clamp(kl_per_window.mean(), min=free_bits) / divisor


def gaussian_kl(mu_q: torch.Tensor, logvar_q: torch.Tensor, mu_p: torch.Tensor, logvar_p: torch.Tensor) -> torch.Tensor:
    """KL(q || p) between diagonal Gaussians, summed over the last dimension: [B,d] -> [B]."""
    return 0.5 * (logvar_p - logvar_q + (logvar_q.exp() + (mu_q - mu_p) ** 2) / logvar_p.exp() - 1.0).sum(-1)


def scheduled_sampling_share(step: int, anneal_steps: int, share: float) -> float:
    """Share of pose inputs taken from the model's own output: 0 rising linearly to `share` over
    the dropout's annealing steps (while the dropout is near 1 there is little to replace)."""
    if anneal_steps <= 0:
        return share
    return share * min(step / anneal_steps, 1.0)


def kl_weight(epoch: float, low: float, high: float, cycle_epochs: int) -> float:
    """Cyclical annealing: lambda3 rises uniformly from low to high over cycle_epochs, then resets."""
    return low + (high - low) * ((epoch % cycle_epochs) / cycle_epochs)


def motion_dropout(step: int, anneal_steps: int, start: float, end: float) -> float:
    """Drop probability of decoder pose inputs: annealed linearly from start to end over anneal_steps."""
    if anneal_steps <= 0:
        return end
    return start + (end - start) * min(step / anneal_steps, 1.0)


def warmup_cosine(step: int, warmup_steps: int, total_steps: int, min_fraction: float) -> float:
    """Learning-rate multiplier: linear warmup, then cosine decay to min_fraction."""
    if step < warmup_steps:
        return (step + 1) / warmup_steps
    progress = min((step - warmup_steps) / max(total_steps - warmup_steps, 1), 1.0)
    return min_fraction + (1.0 - min_fraction) * 0.5 * (1.0 + math.cos(math.pi * progress))
