"""BodyFormer (Pang, Qin et al., TOG 2023, sec. 3.2): speech encoder, autoregressive motion decoder,
set-transformer posterior and learnable prior over the per-sequence noise eta.

Modules are ordered leaves first. Attention is written here (not nn.MultiheadAttention) so the decoder
can also run one step against cached self-attention keys/values and precomputed cross-attention
keys/values (`BodyFormer.decode_step`, which `sample` runs). That is the torch reference step. The
served step is a second implementation in `export.graphs.DecoderStepGraph`, not a trace of this one:
the same math with a preallocated cache and fused projections, which ONNX needs. The export's parity
test checks the two against each other.

Layers are pre-LayerNorm with a final LayerNorm per stack: the paper says "vanilla transformer", but
pre-LN trains without the long warmup post-LN needs, which matters for the short CPU schedules here.

`AlignmentBias` (config.alignment_bias, off in the paper config) is not in the paper: within the short
CPU schedules, plain cross-attention never learned to find the speech frame of the pose it predicts,
and the decoder ignored speech (MODEL_CARD.md of demo v1). The bias starts each head near its own
frame; its length scales are learned.
"""
from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

from bodyformer.constants import N_MELS
from bodyformer.nn.config import NUM_MODES, BodyFormerConfig


def heard_frames(frames: int, right_context: torch.Tensor) -> torch.Tensor:
    """[B,1,T,T] bool: frame t may attend to speech frame s when s <= t + right_context[b]. Each
    attention layer between the speech and a pose looks that far ahead again, so a pose hears at most
    (layers x right_context) frames past its own, as a live stream's lookahead bounds (runtime.decoding)."""
    t = torch.arange(frames, device=right_context.device)
    return (t[None, :] <= t[:, None] + right_context[:, None, None])[:, None]  # [B,1,T,S]


class MultiHeadAttention(nn.Module):
    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        d = config.d_model
        self.n_heads = config.n_heads
        self.dropout = config.dropout
        self.q = nn.Linear(d, d)
        self.k = nn.Linear(d, d)
        self.v = nn.Linear(d, d)
        self.out = nn.Linear(d, d)

    def _heads(self, x: torch.Tensor) -> torch.Tensor:
        B, S, D = x.shape
        return x.view(B, S, self.n_heads, D // self.n_heads).transpose(1, 2)  # [B,H,S,dh]

    def project_kv(self, source: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Keys and values of `source` [B,S,d], each [B,H,S,dh]: computed once and cached."""
        return self._heads(self.k(source)), self._heads(self.v(source))

    def attend(self, query: torch.Tensor, k: torch.Tensor, v: torch.Tensor, causal: bool = False,
               bias: torch.Tensor | None = None) -> torch.Tensor:
        """bias [H,T,S], added to the attention scores, or None."""
        B, T, D = query.shape
        q = self._heads(self.q(query))  # [B,H,T,dh]
        y = F.scaled_dot_product_attention(q, k, v, attn_mask=bias, dropout_p=self.dropout if self.training else 0.0,
                                           is_causal=causal)  # [B,H,T,dh]
        y = y.transpose(1, 2).reshape(B, T, D)  # [B,T,d]
        return self.out(y)

    def forward(self, query: torch.Tensor, source: torch.Tensor, causal: bool = False,
                bias: torch.Tensor | None = None) -> torch.Tensor:
        k, v = self.project_kv(source)
        return self.attend(query, k, v, causal, bias)


class FeedForward(nn.Module):
    def __init__(self, config: BodyFormerConfig, hidden: int):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(config.d_model, hidden), nn.GELU(), nn.Linear(hidden, config.d_model),
                                 nn.Dropout(config.dropout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x)


class ProjectionNet(nn.Module):
    """Frame-wise projection of speech or pose features to d_model: 2 FC layers with GELU (sec. 3.2)."""

    def __init__(self, config: BodyFormerConfig, in_dim: int):
        super().__init__()
        d = config.d_model
        self.net = nn.Sequential(nn.Linear(in_dim, d), nn.GELU(), nn.Linear(d, d))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x)  # [B,T,in] -> [B,T,d]


def _transformer_frequencies(d_model: int) -> torch.Tensor:
    half = d_model // 2
    return 1.0 / (10000.0 ** (torch.arange(half, dtype=torch.float32) / half))  # [d/2], vanilla init


class GlobalPositionalEmbedding(nn.Module):
    """GPE(t) = [sin(w t), cos(w t)] with learnable frequencies w (sec. 3.2)."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.frequency = nn.Parameter(_transformer_frequencies(config.d_model))  # [d/2]

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        angle = t.unsqueeze(-1) * self.frequency  # [B,T,1] * [d/2] -> [B,T,d/2]
        return torch.cat([angle.sin(), angle.cos()], dim=-1)  # [B,T,d]


class ModePositionalEmbedding(nn.Module):
    """MPE(m, t') = [sin(w_m t'), cos(w_m t')]: one learnable frequency set per speaking mode,
    evaluated at the time t' since the mode segment began (sec. 3.2)."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.frequency = nn.Parameter(_transformer_frequencies(config.d_model).repeat(NUM_MODES, 1))  # [3,d/2]

    def forward(self, mode: torch.Tensor, mode_time: torch.Tensor) -> torch.Tensor:
        angle = mode_time.unsqueeze(-1) * self.frequency[mode]  # [B,T,1] * [B,T,d/2] -> [B,T,d/2]
        return torch.cat([angle.sin(), angle.cos()], dim=-1)  # [B,T,d]


class EmbeddingLayer(nn.Module):
    """Embed(x, t, t', m) = LayerNorm(c (x + GPE(t)) + MPE(m, t')), c = sqrt(d/3) (sec. 3.2)."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.scale = math.sqrt(config.d_model / 3)
        self.gpe = GlobalPositionalEmbedding(config)
        self.mpe = ModePositionalEmbedding(config) if config.use_mpe else None
        self.norm = nn.LayerNorm(config.d_model)

    def forward(self, x: torch.Tensor, t: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor) -> torch.Tensor:
        h = self.scale * (x + self.gpe(t))  # [B,T,d]
        if self.mpe is not None:  # fixed by the config, not by the data
            h = h + self.mpe(mode, mode_time)
        return self.norm(h)


class AlignmentBias(nn.Module):
    """Cross-attention score bias -|t - s| / tau_h between decoder frame t and speech frame s, one
    learnable length scale tau_h per head, initialised from 4 to 32 frames (0.2 to 1.6 s)."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.log_tau = nn.Parameter(torch.linspace(math.log(4.0), math.log(32.0), config.n_heads))  # [H]

    def forward(self, query_time: torch.Tensor, memory_frames: int) -> torch.Tensor:
        """query_time [T] float (frame indices in the window), memory_frames S -> bias [H,T,S]."""
        source_time = torch.arange(memory_frames, device=query_time.device, dtype=query_time.dtype)  # [S]
        distance = (query_time.unsqueeze(-1) - source_time).abs()  # [T,S]
        return -distance / self.log_tau.exp()[:, None, None]  # [H,T,S]


class EncoderLayer(nn.Module):
    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.ln_attn = nn.LayerNorm(config.d_model)
        self.attn = MultiHeadAttention(config)
        self.ln_ff = nn.LayerNorm(config.d_model)
        self.ff = FeedForward(config, config.d_ff)
        self.drop = nn.Dropout(config.dropout)

    def forward(self, x: torch.Tensor, heard: torch.Tensor | None = None) -> torch.Tensor:
        """heard [B,1,T,T] bool (see `heard_frames`), or None: the encoder sees the whole window."""
        h = self.ln_attn(x)
        x = x + self.drop(self.attn(h, h, bias=heard))
        return x + self.ff(self.ln_ff(x))


class DecoderLayer(nn.Module):
    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.ln_self = nn.LayerNorm(config.d_model)
        self.self_attn = MultiHeadAttention(config)
        self.ln_cross = nn.LayerNorm(config.d_model)
        self.cross_attn = MultiHeadAttention(config)
        self.alignment = AlignmentBias(config) if config.alignment_bias else None
        self.ln_ff = nn.LayerNorm(config.d_model)
        self.ff = FeedForward(config, config.d_ff)
        self.drop = nn.Dropout(config.dropout)

    def cross_bias(self, query_time: torch.Tensor, memory_frames: int) -> torch.Tensor | None:
        """The cross-attention score bias [H,T,S] for frames `query_time` [T], or None without one."""
        return None if self.alignment is None else self.alignment(query_time, memory_frames)

    def forward(self, x: torch.Tensor, memory: torch.Tensor | None, cross_attention: bool = True,
                heard: torch.Tensor | None = None) -> torch.Tensor:
        """heard [B,1,T,S] bool: the speech frames each frame may attend to (None: all of them)."""
        h = self.ln_self(x)
        x = x + self.drop(self.self_attn(h, h, causal=True))  # frame t sees inputs <= t only
        if cross_attention:  # off during intra-modal pre-training: the data flow bypasses the block
            query_time = torch.arange(x.shape[1], device=x.device, dtype=x.dtype)  # [T]
            bias = self.cross_bias(query_time, memory.shape[1])
            if heard is not None:
                bias = heard if bias is None else bias.masked_fill(~heard, float("-inf"))  # [B,H,T,S]
            x = x + self.drop(self.cross_attn(self.ln_cross(x), memory, bias=bias))
        return x + self.ff(self.ln_ff(x))

    def step(self, x: torch.Tensor, position: torch.Tensor, self_k: torch.Tensor, self_v: torch.Tensor,
             cross_k: torch.Tensor, cross_v: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """One new frame x [B,1,d] at frame index `position` [1] (float), given the cached
        self-attention keys/values [B,H,t,dh] of the frames before it and the cross-attention
        keys/values [B,H,T,dh]; returns the layer output and the keys/values extended to [B,H,t+1,dh]."""
        h = self.ln_self(x)
        k_new, v_new = self.self_attn.project_kv(h)  # [B,H,1,dh]
        self_k = torch.cat([self_k, k_new], dim=2)  # [B,H,t+1,dh]
        self_v = torch.cat([self_v, v_new], dim=2)
        x = x + self.self_attn.attend(h, self_k, self_v)  # the newest frame may see every cached one
        bias = self.cross_bias(position, cross_k.shape[2])  # [H,1,T] or None
        x = x + self.cross_attn.attend(self.ln_cross(x), cross_k, cross_v, bias=bias)
        return x + self.ff(self.ln_ff(x)), self_k, self_v


class MAB(nn.Module):
    """Multihead attention block (Lee et al. 2019): LN(H + FF(H)), H = LN(Q + Multihead(Q, K, K))."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.attn = MultiHeadAttention(config)
        self.ln_h = nn.LayerNorm(config.d_model)
        self.ff = FeedForward(config, config.posterior_ff)
        self.ln_out = nn.LayerNorm(config.d_model)

    def forward(self, q: torch.Tensor, kv: torch.Tensor) -> torch.Tensor:
        h = self.ln_h(q + self.attn(q, kv))  # [B,Q,d]
        return self.ln_out(h + self.ff(h))


class SetTransformerPosterior(nn.Module):
    """The sequence embedding transformer phi: 2 MABs over the embedded frames, then PMA with one
    seed vector; returns the mean and log-variance of the diagonal Gaussian q(eta | phi(y))."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        d = config.d_model
        self.mab1 = MAB(config)
        self.mab2 = MAB(config)
        self.pool_ff = FeedForward(config, config.posterior_ff)  # the FF inside PMA(H) = MAB(S, FF(H))
        self.seed = nn.Parameter(torch.randn(1, 1, d) * 0.02)  # [1,k=1,d]
        self.pma = MAB(config)
        self.head = nn.Linear(d, 2 * d)

    def forward(self, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        B, T, D = h.shape
        h = self.mab1(h, h)
        h = self.mab2(h, h)  # [B,T,d]
        pooled = self.pma(self.seed.expand(B, 1, D), self.pool_ff(h))  # [B,1,d]
        mu, logvar = self.head(pooled.squeeze(1)).chunk(2, dim=-1)  # [B,d] each
        return mu, logvar


class LearnablePrior(nn.Module):
    """p(eta) = N(mu, diag(exp(logvar))), both learned (sec. 3.2)."""

    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.mu = nn.Parameter(torch.zeros(config.d_model))
        self.logvar = nn.Parameter(torch.zeros(config.d_model))

    def sample(self, n: int, temperature: float = 1.0, generator: torch.Generator | None = None) -> torch.Tensor:
        """n draws [n,d]; temperature scales the standard deviation (0 gives the prior mean)."""
        device = generator.device if generator is not None else self.mu.device
        eps = torch.randn(n, self.mu.shape[0], generator=generator, device=device).to(self.mu.device)
        return self.mu + temperature * torch.exp(0.5 * self.logvar) * eps


class BodyFormer(nn.Module):
    def __init__(self, config: BodyFormerConfig):
        super().__init__()
        self.config = config
        self.speech_proj = ProjectionNet(config, config.speech_dim)
        self.speech_embed = EmbeddingLayer(config)
        self.encoder = nn.ModuleList([EncoderLayer(config) for _ in range(config.n_encoder_layers)])
        self.ln_encoder = nn.LayerNorm(config.d_model)
        self.start_pose = nn.Parameter(torch.zeros(config.pose_dim))  # decoder input at t = 0 (normalised)
        self.motion_proj = ProjectionNet(config, config.pose_dim)
        self.motion_embed = EmbeddingLayer(config)
        self.decoder = nn.ModuleList([DecoderLayer(config) for _ in range(config.n_decoder_layers)])
        self.ln_decoder = nn.LayerNorm(config.d_model)
        self.pose_out = nn.Linear(config.d_model, config.pose_dim)  # the output projection layer
        self.posterior = SetTransformerPosterior(config)
        self.prior = LearnablePrior(config)
        # ablations drop a feature group at the input, so training and inference see the same thing
        mask = torch.ones(config.speech_dim)
        mask[:N_MELS] = float(config.use_audio)
        mask[N_MELS:] = float(config.use_words)
        self.register_buffer("speech_mask", mask, persistent=False)

    def num_parameters(self) -> int:
        return sum(p.numel() for p in self.parameters())

    @staticmethod
    def _positions(like: torch.Tensor) -> torch.Tensor:
        B, T = like.shape[:2]
        return torch.arange(T, device=like.device, dtype=torch.float32).expand(B, T)  # [B,T]

    def encode(self, speech: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
               right_context: torch.Tensor | None = None) -> torch.Tensor:
        """Speech [B,T,59] (normalised), mode [B,T] int, mode_time [B,T] -> memory [B,T,d];
        right_context [B] (see `heard_frames`) limits what each frame hears past itself."""
        x = self.speech_proj(speech * self.speech_mask)  # [B,T,d]
        x = self.speech_embed(x, self._positions(speech), mode, mode_time)
        heard = None if right_context is None else heard_frames(speech.shape[1], right_context)
        for layer in self.encoder:
            x = layer(x, heard)
        return self.ln_encoder(x)

    def embed_motion(self, poses: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor) -> torch.Tensor:
        """Poses [B,T,6J] at decoder positions 0..T-1 -> [B,T,d]; position t uses frame t's mode."""
        return self.motion_embed(self.motion_proj(poses), self._positions(poses), mode, mode_time)

    def shift(self, motion: torch.Tensor) -> torch.Tensor:
        """Teacher forcing, shifted by 1: the decoder input at t is pose t-1, the start pose at t=0."""
        B, T, P = motion.shape
        return torch.cat([self.start_pose.expand(B, 1, P), motion[:, :-1]], dim=1)  # [B,T,6J]

    def posterior_params(self, motion: torch.Tensor, mode: torch.Tensor,
                         mode_time: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """q(eta | y): mean and log-variance [B,d] from the embedded target motion [B,T,6J]."""
        return self.posterior(self.embed_motion(motion, mode, mode_time))

    def decode(self, prev_motion: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
               eta: torch.Tensor | None, memory: torch.Tensor | None,
               right_context: torch.Tensor | None = None) -> torch.Tensor:
        """Decoder inputs [B,T,6J] (already shifted), noise eta [B,d] or None, memory [B,T,d] or None
        (None bypasses cross-attention), right_context [B] or None (see `heard_frames`) -> poses [B,T,6J]."""
        x = self.embed_motion(prev_motion, mode, mode_time)  # [B,T,d]
        if eta is not None:
            x = x + eta.unsqueeze(1)  # the noise is added to the encoded previous motion
        heard = None if right_context is None or memory is None else heard_frames(memory.shape[1], right_context)
        for layer in self.decoder:
            x = layer(x, memory, cross_attention=memory is not None, heard=heard)
        return self.pose_out(self.ln_decoder(x))

    def forward(self, speech: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor, prev_motion: torch.Tensor,
                eta: torch.Tensor | None = None, cross_attention: bool = True,
                right_context: torch.Tensor | None = None) -> torch.Tensor:
        """Teacher-forced pass: speech [B,T,59], mode [B,T], mode_time [B,T], decoder inputs
        prev_motion [B,T,6J] (see `shift`), eta [B,d] -> poses [B,T,6J]. With cross_attention=False
        (intra-modal pre-training) the speech is not used and eta is usually None. right_context [B]:
        each frame hears that many speech frames past its own, as a live stream's lookahead allows."""
        memory = self.encode(speech, mode, mode_time, right_context) if cross_attention else None
        return self.decode(prev_motion, mode, mode_time, eta, memory, right_context)

    # --- incremental decoding in torch: the reference step (export.graphs has the ONNX one) -------------

    def cross_kv(self, memory: torch.Tensor) -> torch.Tensor:
        """Cross-attention keys/values of every decoder layer: memory [B,T,d] -> [L,2,B,H,T,dh]."""
        return torch.stack([torch.stack(layer.cross_attn.project_kv(memory)) for layer in self.decoder])

    def empty_self_kv(self, batch: int) -> torch.Tensor:
        """The self-attention cache before the first frame: [L,2,B,H,0,dh]."""
        c = self.config
        return self.start_pose.new_zeros(c.n_decoder_layers, 2, batch, c.n_heads, 0, c.d_model // c.n_heads)

    def decode_step(self, prev_pose: torch.Tensor, position: torch.Tensor, mode: torch.Tensor,
                    mode_time: torch.Tensor, eta: torch.Tensor, cross_kv: torch.Tensor,
                    self_kv: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """One decoder step, the torch reference: the cache grows by concatenation (the exported
        export.graphs.DecoderStepGraph computes the same step its own way). prev_pose [B,6J] (the start
        pose at position 0), position [B] float (the frame index t in the window, the same in every row),
        mode [B] int and mode_time [B] of frame t, eta [B,d], cross_kv [L,2,B,H,T,dh],
        self_kv [L,2,B,H,t,dh] -> pose t [B,6J], self_kv [L,2,B,H,t+1,dh]."""
        x = self.motion_embed(self.motion_proj(prev_pose.unsqueeze(1)), position.unsqueeze(1),
                              mode.unsqueeze(1), mode_time.unsqueeze(1))  # [B,1,d]
        x = x + eta.unsqueeze(1)
        caches = []
        for i, layer in enumerate(self.decoder):
            x, k, v = layer.step(x, position[:1], self_kv[i, 0], self_kv[i, 1], cross_kv[i, 0], cross_kv[i, 1])
            caches.append(torch.stack([k, v]))  # [2,B,H,t+1,dh]
        pose = self.pose_out(self.ln_decoder(x)).squeeze(1)  # [B,6J]
        return pose, torch.stack(caches)  # [L,2,B,H,t+1,dh]

    def _sampling_inputs(self, speech, mode, mode_time, num_samples, temperature, generator):
        memory = self.encode(speech.unsqueeze(0), mode.unsqueeze(0), mode_time.unsqueeze(0))  # [1,T,d]
        eta = self.prior.sample(num_samples, temperature, generator)  # [N,d]
        return memory.expand(num_samples, -1, -1), eta  # [N,T,d], [N,d]

    @torch.no_grad()
    def sample(self, speech: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor, num_samples: int = 1,
               temperature: float = 1.0, generator: torch.Generator | None = None,
               seed_motion: torch.Tensor | None = None) -> torch.Tensor:
        """Generate `num_samples` gesture sequences for one window, autoregressively with a
        key/value cache. Call model.eval() first.

        speech [T,59] (normalised), mode [T] int, mode_time [T]; one eta per sample is drawn from the
        learned prior with its spread scaled by `temperature`, using `generator` for reproducibility.
        seed_motion [S,6J] (normalised), e.g. the previous window's last frames, fixes the first S output
        frames so the decoder continues from them. Returns normalised poses [N,T,6J]."""
        memory, eta = self._sampling_inputs(speech, mode, mode_time, num_samples, temperature, generator)
        return self.decode_free_running(memory, mode.expand(num_samples, -1), mode_time.expand(num_samples, -1),
                                        eta, seed_motion)

    @torch.no_grad()
    def decode_free_running(self, memory: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
                            eta: torch.Tensor, seed_motion: torch.Tensor | None = None) -> torch.Tensor:
        """The decoder on its own outputs, one step at a time with a key/value cache, from the start
        pose: memory [B,T,d] (encoded speech), mode [B,T] int, mode_time [B,T], eta [B,d]; seed_motion
        [S,6J] fixes the first S outputs. Returns normalised poses [B,T,6J]. `sample` for one window,
        and free-running validation for a batch of them."""
        B, T = mode.shape
        cross_kv = self.cross_kv(memory)  # [L,2,B,H,T,dh]
        self_kv = self.empty_self_kv(B)
        prev = self.start_pose.expand(B, -1)  # [B,6J]
        poses = []
        for t in range(T):
            position = torch.full((B,), float(t), device=memory.device)
            pose, self_kv = self.decode_step(prev, position, mode[:, t], mode_time[:, t], eta, cross_kv, self_kv)
            if seed_motion is not None and t < seed_motion.shape[0]:
                pose = seed_motion[t].expand(B, -1)
            poses.append(pose)
            prev = pose
        return torch.stack(poses, dim=1)  # [B,T,6J]

    @torch.no_grad()
    def sample_without_cache(self, speech: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
                             num_samples: int = 1, temperature: float = 1.0, generator: torch.Generator | None = None,
                             seed_motion: torch.Tensor | None = None) -> torch.Tensor:
        """`sample` the slow way, re-running the decoder over the whole prefix at every step: the
        baseline that benchmarks and the cache-parity test compare against. Same arguments and result."""
        T = speech.shape[0]
        memory, eta = self._sampling_inputs(speech, mode, mode_time, num_samples, temperature, generator)
        modes = mode.unsqueeze(0).expand(num_samples, -1)  # [N,T]
        times = mode_time.unsqueeze(0).expand(num_samples, -1)
        inputs = self.start_pose.expand(num_samples, 1, -1)  # [N,1,6J]
        poses = []
        for t in range(T):
            pose = self.decode(inputs, modes[:, :t + 1], times[:, :t + 1], eta, memory)[:, -1]  # [N,6J]
            if seed_motion is not None and t < seed_motion.shape[0]:
                pose = seed_motion[t].expand(num_samples, -1)
            poses.append(pose)
            inputs = torch.cat([inputs, pose.unsqueeze(1)], dim=1)  # [N,t+2,6J]
        return torch.stack(poses, dim=1)  # [N,T,6J]
