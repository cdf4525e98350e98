"""The two training phases as modules: each forward takes a batch and returns its loss terms.
DistributedDataParallel wraps these, so every parameter a phase trains lives inside one forward."""
from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

from bodyformer.constants import FPS, N_MELS
from bodyformer.nn import BodyFormer
from bodyformer.train.config import TrainConfig
from bodyformer.train.data import (corrupt_frames, drop_words, frame_dropout, shorten_windows, spec_augment, tag_words,
                                   vary_recording)
from bodyformer.train.losses import gaussian_kl, gesture_frame_weights, kl_term, magnitude_loss, masked_mse, weighted_mse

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
    decoder's pose inputs. With scheduled sampling, part of those inputs are the model's own
    earlier output, and the magnitude loss sees what the model makes from them."""

    def __init__(self, model: BodyFormer, config: TrainConfig, joint_weights: torch.Tensor | None = None,
                 no_words: torch.Tensor | None = None, mel_stats: tuple[torch.Tensor, torch.Tensor] | None = None,
                 tag_vectors: torch.Tensor | None = None):
        super().__init__()
        if config.posture_in_style and not config.style_dims:
            raise ValueError("posture_in_style=true needs a style half to carry the posture: set style_dims too")
        if config.rollout_windows and config.right_context_cut:
            raise ValueError("rollout_windows: a free-running rollout hears the whole window, so it cannot "
                             "train with right_context_cut; set one of them to 0")
        self.model = model
        self.config = config
        self.register_buffer("joint_weights", joint_weights, persistent=False)
        self.register_buffer("no_words", no_words, persistent=False)  # [32], see train.data.drop_words
        # [27] each: the log-mel columns' normalisation, to vary recordings in log-power units
        self.register_buffer("mel_mean", None if mel_stats is None else mel_stats[0], persistent=False)
        self.register_buffer("mel_std", None if mel_stats is None else mel_stats[1], persistent=False)
        if config.tagged_words > 0 and tag_vectors is None:
            raise ValueError("tagged_words needs the corpus's gesture tag vectors (data.gesture_directions)")
        # [len(GESTURE_CLASSES), 32] normalised, see train.data.tag_words
        self.register_buffer("tag_vectors", tag_vectors, persistent=False)

    def forward(self, batch: Batch, kl_weight: float, motion_dropout: float,
                sampled_share: float = 0.0) -> dict[str, torch.Tensor]:
        c, m = self.config, self.model
        if c.short_windows > 0 and torch.rand(()).item() < c.short_windows:
            T = batch["motion"].shape[1]
            batch = shorten_windows(batch, int(torch.randint(min(c.short_window_frames, T), T + 1, ()).item()))
        speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
        if c.vary_recording > 0:
            mel = vary_recording(speech[..., :N_MELS] * self.mel_std + self.mel_mean, c.vary_recording)
            speech = torch.cat([(mel - self.mel_mean) / self.mel_std, speech[..., N_MELS:]], dim=-1)
        if c.tagged_words > 0:  # before the words are dropped: a tag is said with its word
            speech = tag_words(speech, batch["tag_class"], c.tagged_words, self.tag_vectors)
        if c.word_dropout > 0:
            speech = drop_words(speech, c.word_dropout, self.no_words)
        speech = spec_augment(speech, c.spec_augment_max)
        mu, logvar = m.posterior_params(own_motion(motion, c.posture_in_style), mode, mode_time)  # [B,d] each
        if c.style_dims:
            partner = m.posterior_params(batch["partner_motion"], batch["partner_mode"], batch["partner_mode_time"])
            mu, logvar = (with_partner_style(own, theirs, c.style_dims) for own, theirs in zip((mu, logvar), partner))
        eta = mu + torch.exp(0.5 * logvar) * torch.randn_like(mu)  # reparameterised draw from q
        if c.latent_swap > 0:
            eta = swap_latents(eta, c.latent_swap)
        prev = m.shift(motion)
        right_context = live_right_context(motion.shape[0], c.right_context_cut, m.config.n_encoder_layers + 1,
                                           motion.device) if c.right_context_cut else None
        if sampled_share > 0:
            prev = self._own_inputs(speech, mode, mode_time, prev, eta.detach(), motion_dropout, sampled_share,
                                    right_context)
        pred = m(speech, mode, mode_time, frame_dropout(prev, motion_dropout), eta,
                 right_context=right_context)  # [B,T,6J]
        frames = gesture_frame_weights(batch["gesture"], c.gesture_weight) if c.gesture_weight != 1.0 else None
        mse = weighted_mse(pred, motion, self.joint_weights, frames)
        magnitude = magnitude_loss(pred, motion, self.joint_weights, frames)
        kl_window = gaussian_kl(mu, logvar, m.prior.mu, m.prior.logvar)  # [B] nats
        kl = kl_term(kl_window, c.kl_units, mu.shape[-1], motion.shape[1] * motion.shape[2], c.free_bits)
        loss = mse + c.magnitude_weight * magnitude + kl_weight * kl
        terms = {"mse": mse, "magnitude": magnitude, "kl": kl, "kl_window": kl_window.mean().detach()}
        return {"loss": loss, **terms}

    @torch.no_grad()
    def _own_inputs(self, speech, mode, mode_time, shifted_truth, eta, motion_dropout, share, right_context):
        """Shifted pose inputs [B,T,6J] with `share` of the frames replaced by the model's own output:
        for the first `rollout_windows` windows a free-running rollout's, for the rest the output after
        `scheduled_sampling_passes` no-grad passes, each fed the previous pass's mix."""
        m = self.model
        use_own = torch.rand(shifted_truth.shape[:2] + (1,), device=shifted_truth.device) < share  # [B,T,1]
        k = min(self.config.rollout_windows, shifted_truth.shape[0])
        rolled = {"speech": speech[:k], "mode": mode[:k], "mode_time": mode_time[:k]}
        own = [m.shift(self._rollout(rolled, eta[:k]))] if k else []
        if k < shifted_truth.shape[0]:
            prev = shifted_truth[k:]
            cut = None if right_context is None else right_context[k:]
            for _ in range(self.config.scheduled_sampling_passes):
                passed = m.shift(m(speech[k:], mode[k:], mode_time[k:], frame_dropout(prev, motion_dropout), eta[k:],
                                   right_context=cut))
                prev = torch.where(use_own[k:], passed, shifted_truth[k:])
            own.append(prev)
        return torch.where(use_own, torch.cat(own), shifted_truth)

    def _rollout(self, batch: Batch, eta: torch.Tensor) -> torch.Tensor:
        """`free_running` poses [K,T,6J] in eval mode, as a served sample is made."""
        self.model.eval()
        try:
            return free_running(self.model, batch, eta)
        finally:
            self.model.train()


def own_motion(motion: torch.Tensor, posture_in_style: bool) -> torch.Tensor:
    """What a window's own posterior sees of its motion [B,T,6J]: all of it, or with
    TrainConfig.posture_in_style its motion about the window's mean pose (its velocity is the same)."""
    return motion - motion.mean(dim=1, keepdim=True) if posture_in_style else motion


def with_partner_style(own: torch.Tensor, partner: torch.Tensor, style_dims: int) -> torch.Tensor:
    """own [B,d] with its last `style_dims` columns taken from partner [B,d] (TrainConfig.style_dims)."""
    if not 0 < style_dims < own.shape[-1]:
        raise ValueError(f"style_dims {style_dims}: must be between 1 and the latent size less one ({own.shape[-1] - 1})")
    return torch.cat([own[:, :-style_dims], partner[:, -style_dims:]], dim=-1)


def swap_latents(eta: torch.Tensor, share: float) -> torch.Tensor:
    """eta [B,d] with `share` of the rows replaced by the next row's draw, detached: a draw from the
    aggregate posterior that knows nothing of the window it decodes. No gradient reaches the posterior
    through a swapped row, which would teach it to describe another window."""
    swapped = torch.rand(eta.shape[0], 1, device=eta.device) < share  # [B,1]
    return torch.where(swapped, eta.detach().roll(1, dims=0), eta)


def live_right_context(batch: int, share: float, hops: int, device: torch.device) -> torch.Tensor:
    """[B] frames each attention hop may hear past its frame (nn.heard_frames): for `share` of the
    windows a lookahead from 0.25 to 1 s, as live streams use, split over the `hops` attention layers
    between the speech and a pose (the encoder's and the cross-attention), so that no pose hears
    further than its lookahead; for the rest the whole window (offline requests)."""
    per_hop = torch.randint(FPS // 4, FPS + 1, (batch,), device=device).div(hops, rounding_mode="floor").clamp(min=1)
    return torch.where(torch.rand(batch, device=device) < share, per_hop, torch.full_like(per_hop, 1 << 20))


@torch.no_grad()
def window_posteriors(model: BodyFormer, batches: list[Batch], config: TrainConfig
                      ) -> tuple[torch.Tensor, torch.Tensor]:
    """(mu, logvar) [K,d]: the posterior q(eta | y) of each of the K windows in `batches`, the
    window its own style partner. Their equal-weight mixture is the aggregate posterior, the
    distribution served samples should follow."""
    mus, logvars = [], []
    for batch in batches:
        motion, mode, mode_time = batch["motion"], batch["mode"], batch["mode_time"]
        mu, logvar = model.posterior_params(own_motion(motion, config.posture_in_style), mode, mode_time)
        if config.posture_in_style:
            whole = model.posterior_params(motion, mode, mode_time)
            mu, logvar = (with_partner_style(own, style, config.style_dims) for own, style in zip((mu, logvar), whole))
        mus.append(mu)
        logvars.append(logvar)
    return torch.cat(mus), torch.cat(logvars)


@torch.no_grad()
def free_running(model: BodyFormer, batch: Batch, eta: torch.Tensor) -> torch.Tensor:
    """Poses [B,T,6J] generated on the model's own outputs, as served: the encoder once, then the
    decoder one step at a time from the start pose with its key/value cache; eta [B,d]."""
    memory = model.encode(batch["speech"], batch["mode"], batch["mode_time"])
    return model.decode_free_running(memory, batch["mode"], batch["mode_time"], eta)


def arm_speed_by_mode(poses: torch.Tensor, mode: torch.Tensor, motion_std: torch.Tensor,
                      arm_joints: list[int]) -> torch.Tensor:
    """Mean 6D speed of the arm joints per speaking mode [3] (un-normalised units a frame);
    poses [B,T,6J] normalised, mode [B,T]."""
    B, T, P = poses.shape
    raw = poses * motion_std
    speed = (raw[:, 1:] - raw[:, :-1]).view(B, T - 1, P // 6, 6)[:, :, arm_joints].norm(dim=-1).mean(-1)  # [B,T-1]
    frame_mode = mode[:, 1:]
    return torch.stack([speed[frame_mode == k].mean() if (frame_mode == k).any() else speed.new_tensor(float("nan"))
                        for k in range(3)])


@torch.no_grad()
def free_running_terms(model: BodyFormer, batch: Batch, prior: tuple[torch.Tensor, torch.Tensor],
                       motion_std: torch.Tensor, arm_joints: list[int], seed: int) -> dict[str, float]:
    """Free-running validation: two samples per window with eta drawn from `prior` (mu, logvar).
    `free_speed_{NS,SS,LS}` is the arm joints' speed relative to the ground truth's in each mode;
    `free_diversity` the mean 6D distance between the two samples of a window relative to the
    ground truth's distance to its own mean pose; `free_speed_error` the mean |log speed ratio|
    over the modes (0: moves as fast as the capture in every mode)."""
    generator = torch.Generator(device=batch["speech"].device).manual_seed(seed)
    B = batch["speech"].shape[0]
    mu, logvar = prior
    eps = torch.randn(2 * B, mu.shape[0], generator=generator, device=mu.device)
    eta = mu + torch.exp(0.5 * logvar) * eps
    doubled = {k: torch.cat([v, v]) for k, v in batch.items()}
    poses = free_running(model, doubled, eta)  # [2B,T,6J]
    truth = batch["motion"]
    ratio = arm_speed_by_mode(poses, doubled["mode"], motion_std, arm_joints) / \
        arm_speed_by_mode(truth, batch["mode"], motion_std, arm_joints)
    mse = F.mse_loss(poses, doubled["motion"])
    spread = (truth - truth.mean(1, keepdim=True)).norm(dim=-1).mean()
    diversity = (poses[:B] - poses[B:]).norm(dim=-1).mean() / spread
    logs = ratio.log().abs()
    terms = {f"free_speed_{name}": float(r) for name, r in zip(("NS", "SS", "LS"), ratio)}
    return terms | {"free_mse": float(mse), "free_diversity": float(diversity),
                    "free_speed_error": float(logs[~logs.isnan()].mean())}


@torch.no_grad()
def validation_terms(model: BodyFormer, batch: Batch, config: TrainConfig,
                     joint_weights: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """The inference path, teacher-forced: eta at the prior mean, no augmentation, no input dropout.
    `metric` (MSE + magnitude_weight x L_m) picks the best checkpoint unless free-running validation
    runs; `kl` is the posterior's as the loss weighs it and `kl_window` in nats per window.
    `speech_only_mse` drops every pose input: near the variance (1) it says the decoder leans on
    its previous poses and will stand still when it runs on its own outputs."""
    speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
    B = speech.shape[0]
    eta = model.prior.mu.expand(B, -1)
    pred = model(speech, mode, mode_time, model.shift(motion), eta)
    mse = weighted_mse(pred, motion, joint_weights)
    magnitude = magnitude_loss(pred, motion, joint_weights)
    mu, logvar = model.posterior_params(motion, mode, mode_time)
    kl_window = gaussian_kl(mu, logvar, model.prior.mu, model.prior.logvar)
    kl = kl_term(kl_window, config.kl_units, mu.shape[-1], motion.shape[1] * motion.shape[2], 0.0)
    speech_only = model(speech, mode, mode_time, torch.zeros_like(motion), eta)
    return {"metric": mse + config.magnitude_weight * magnitude, "mse": mse, "magnitude": magnitude, "kl": kl,
            "kl_window": kl_window.mean(), "speech_only_mse": F.mse_loss(speech_only, motion)}
