"""The two training phases as modules: each forward takes a batch and returns its loss terms.
DistributedDataParallel wraps these, so every parameter a phase trains lives inside one forward."""
from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

from bodyformer.nn import BodyFormer
from bodyformer.train.config import TrainConfig
from bodyformer.train.data import corrupt_frames, frame_dropout, spec_augment
from bodyformer.train.losses import gaussian_kl, magnitude_loss, masked_mse

Batch = dict[str, torch.Tensor]


class PretrainObjective(nn.Module):
    """Phase 1, intra-modal pre-training (sec. 3.4): masked speech modelling through the encoder and a
    linear reconstruction head, and masked motion modelling through the decoder with its
    cross-attention bypassed. The two graphs share no parameters, so summing their losses trains
    encoder and decoder separately. No posterior, no prior."""

    def __init__(self, model: BodyFormer, config: TrainConfig):
        super().__init__()
        self.model = model
        self.config = config
        self.speech_head = nn.Linear(model.config.d_model, model.config.speech_dim)

    def forward(self, batch: Batch) -> dict[str, torch.Tensor]:
        c, m = self.config, self.model
        speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
        speech_in, speech_changed = corrupt_frames(speech, c.mask_ratio, c.mask_noise_ratio)
        speech_pred = self.speech_head(m.encode(speech_in, mode, mode_time))  # [B,T,59]
        # columns an ablation zeroes at the input are not reconstructed
        msm = masked_mse(speech_pred, speech, speech_changed, m.speech_mask)
        terms = {"msm": msm}
        loss = msm
        if c.pretrain_decoder:
            # no shift: position t holds (possibly changed) pose t, and the causal decoder must
            # recover a changed pose from the poses before it
            motion_in, motion_changed = corrupt_frames(motion, c.mask_ratio, c.mask_noise_ratio)
            motion_pred = m(speech, mode, mode_time, motion_in, eta=None, cross_attention=False)
            terms["mmm"] = masked_mse(motion_pred, motion, motion_changed)
            loss = loss + terms["mmm"]
        terms["loss"] = loss
        return terms


class CrossModalObjective(nn.Module):
    """Phase 2 (sec. 3.3-3.5): every parameter; MSE + magnitude_weight L_m (paper: 0.3)
    + lambda3 KL(q(eta|y) || p(eta)), with spec augmentation of the speech and frame dropout of the
    decoder's pose inputs."""

    def __init__(self, model: BodyFormer, config: TrainConfig):
        super().__init__()
        self.model = model
        self.config = config

    def forward(self, batch: Batch, kl_weight: float, motion_dropout: float) -> dict[str, torch.Tensor]:
        c, m = self.config, self.model
        speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
        speech = spec_augment(speech, c.spec_augment_max)
        mu, logvar = m.posterior_params(motion, mode, mode_time)  # [B,d] each
        eta = mu + torch.exp(0.5 * logvar) * torch.randn_like(mu)  # reparameterised draw from q
        prev = frame_dropout(m.shift(motion), motion_dropout)
        pred = m(speech, mode, mode_time, prev, eta)  # [B,T,6J]
        mse = F.mse_loss(pred, motion)
        magnitude = magnitude_loss(pred, motion)
        # per latent dimension, so that lambda3 in 0.2..3 weighs it like the per-element MSE
        kl = gaussian_kl(mu, logvar, m.prior.mu, m.prior.logvar).mean() / mu.shape[-1]
        loss = mse + c.magnitude_weight * magnitude + kl_weight * kl
        return {"loss": loss, "mse": mse, "magnitude": magnitude, "kl": kl}


@torch.no_grad()
def validation_terms(model: BodyFormer, batch: Batch, config: TrainConfig) -> dict[str, torch.Tensor]:
    """The inference path, teacher-forced: eta at the prior mean, no augmentation, no input dropout.
    `metric` (MSE + magnitude_weight x L_m) picks the best checkpoint; `kl` is the posterior's, for the log.
    `speech_only_mse` drops every pose input: near the variance (1) it says the decoder leans on
    its previous poses and will stand still when it runs on its own outputs."""
    speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
    B = speech.shape[0]
    eta = model.prior.mu.expand(B, -1)
    pred = model(speech, mode, mode_time, model.shift(motion), eta)
    mse = F.mse_loss(pred, motion)
    magnitude = magnitude_loss(pred, motion)
    mu, logvar = model.posterior_params(motion, mode, mode_time)
    kl = gaussian_kl(mu, logvar, model.prior.mu, model.prior.logvar).mean() / mu.shape[-1]
    speech_only = model(speech, mode, mode_time, torch.zeros_like(motion), eta)
    return {"metric": mse + config.magnitude_weight * magnitude, "mse": mse, "magnitude": magnitude, "kl": kl,
            "speech_only_mse": F.mse_loss(speech_only, motion)}
