"""The two inference graphs as torch modules that export cleanly to ONNX.

`EncoderGraph` runs the speech encoder once per window and returns every decoder layer's
cross-attention keys and values, so the per-step graph never projects the memory again.

`DecoderStepGraph` is one decoder step against a preallocated self-attention cache. It reads the
cache but does not write it: it returns only the new frame's keys and values, and the runtime stores
them at index `step` in place. That keeps each step free of the whole-cache copies a concatenated (or
scattered) cache costs in ONNX, where a graph cannot update its input. Slots at or after `step` are
masked out, so what they hold does not matter. The cache's length is a dynamic axis of at most the
window: the runtime grows it in blocks as the window fills, so a step attends over about the frames
made so far rather than the whole window.

This is a second implementation of the decoder step beside BodyFormer.decode_step (the torch
reference, which `BodyFormer.sample` runs), not a trace of it: the same math over the same weights,
rearranged for ONNX (the cache read, not written; q/k/v fused; the start pose inside the graph). The
export's parity test runs both over a whole window and holds them together.
"""
from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

from bodyformer.nn.model import BodyFormer, DecoderLayer


class EncoderGraph(nn.Module):
    def __init__(self, model: BodyFormer):
        super().__init__()
        self.model = model

    def forward(self, speech: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """speech [B,T,59] (normalised), mode [B,T] int64, mode_time [B,T] -> per decoder layer
        cross keys [B,H,dh,T] and values [B,H,T,dh]: one tensor each, so a step reads them uncopied."""
        memory = self.model.encode(speech, mode, mode_time)  # [B,T,d]
        out = []
        for layer in self.model.decoder:
            k, v = layer.cross_attn.project_kv(memory)  # [B,H,T,dh] each
            out += [k.transpose(-1, -2).contiguous(), v]
        return tuple(out)


class _StepLayer(nn.Module):
    """A DecoderLayer's step (DecoderLayer.step, rewritten for ONNX) with its q/k/v projections fused
    into one matmul."""

    def __init__(self, layer: DecoderLayer, n_heads: int):
        super().__init__()
        attn = layer.self_attn
        self.n_heads = n_heads
        self.ln_self, self.ln_cross, self.ln_ff, self.ff = layer.ln_self, layer.ln_cross, layer.ln_ff, layer.ff
        self.qkv = nn.Linear(attn.q.in_features, 3 * attn.q.out_features)
        with torch.no_grad():
            self.qkv.weight.copy_(torch.cat([attn.q.weight, attn.k.weight, attn.v.weight]))
            self.qkv.bias.copy_(torch.cat([attn.q.bias, attn.k.bias, attn.v.bias]))
        self.self_out = attn.out
        self.cross_q, self.cross_out = layer.cross_attn.q, layer.cross_attn.out
        self.cross_bias = layer.cross_bias

    def forward(self, x: torch.Tensor, position: torch.Tensor, cache_kt: torch.Tensor, cache_v: torch.Tensor,
                cache_bias: torch.Tensor, cross_kt: torch.Tensor, cross_v: torch.Tensor,
                cross_mask: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """position [1] (every row at one frame) or [N]; cache_bias [C] or [N,1,1,C]; cross_mask None or
        [N,1,1,T] (0 for the memory a row has, -inf for padding)."""
        N, D = x.shape
        H = self.n_heads
        scale = 1.0 / math.sqrt(D // H)
        q, k, v = self.qkv(self.ln_self(x)).view(N, 3, H, 1, D // H).unbind(1)  # each [N,H,1,dh]
        # scores against the cache and against the new frame itself, softmaxed together
        cached = (q @ cache_kt) * scale + cache_bias  # [N,H,1,dh] @ [N,H,dh,C] -> [N,H,1,C]
        own = (q * k).sum(-1, keepdim=True) * scale  # [N,H,1,1]
        p = F.softmax(torch.cat([cached, own], dim=-1), dim=-1)  # [N,H,1,C+1]
        y = p[..., :-1] @ cache_v + p[..., -1:] * v  # [N,H,1,dh]
        x = x + self.self_out(y.reshape(N, D))
        qc = self.cross_q(self.ln_cross(x)).view(N, H, 1, D // H)  # [N,H,1,dh]
        # cross keys/values have batch 1 (one utterance shared by all samples): matmul broadcasts. The
        # samples are not folded into one matmul's rows: onnxruntime sums a 1-row product in another
        # order, and a sample's motion must not depend on how many were asked for
        scores = (qc @ cross_kt) * scale  # [N,H,1,T]
        alignment = self.cross_bias(position, cross_kt.shape[-1])  # [H,1 or N,T] or None
        if alignment is not None:
            scores = scores + alignment.transpose(0, 1).unsqueeze(2)  # [1 or N,H,1,T]
        if cross_mask is not None:
            scores = scores + cross_mask
        pc = F.softmax(scores, dim=-1)
        x = x + self.cross_out((pc @ cross_v).reshape(N, D))
        x = x + self.ff(self.ln_ff(x))
        return x, k.transpose(-1, -2), v  # [N,d], [N,H,dh,1], [N,H,1,dh]


class DecoderStepGraph(nn.Module):
    def __init__(self, model: BodyFormer):
        super().__init__()
        self.model = model
        self.layers = nn.ModuleList([_StepLayer(layer, model.config.n_heads) for layer in model.decoder])

    def forward(self, prev_pose: torch.Tensor, step: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
                eta: torch.Tensor, *caches: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """prev_pose [N,6J] (normalised; ignored at step 0, which uses the start pose), step [1] int64
        (frame index in the window), mode [N] int64 and mode_time [N] of that frame, eta [N,d], then
        per layer (see runtime.sessions.cache_names) cross keys [1,H,dh,T] and values [1,H,T,dh], then per layer
        cached self keys [N,H,dh,C] and values [N,H,C,dh], C <= window (slots < step filled)
        -> pose [N,6J], then per layer the new frame's keys [N,H,dh,1] and values [N,H,1,dh]."""
        N, _ = prev_pose.shape
        L = len(self.layers)
        cross, cached = caches[:2 * L], caches[2 * L:]
        slots = torch.arange(cached[1].shape[2], device=step.device)  # [C]
        cache_bias = torch.where(slots < step, 0.0, float("-inf")).to(prev_pose.dtype)  # [C]: hide unwritten slots
        return self.decode(prev_pose, step.expand(N), mode, mode_time, eta, cross, cached, cache_bias, step[:1])

    def decode(self, prev_pose: torch.Tensor, step: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
               eta: torch.Tensor, cross: tuple[torch.Tensor, ...], cached: tuple[torch.Tensor, ...],
               cache_bias: torch.Tensor, alignment_step: torch.Tensor,
               cross_mask: torch.Tensor | None = None) -> tuple[torch.Tensor, ...]:
        """The step for rows at frames `step` [N]; `alignment_step` is [1] where every row is at one frame."""
        m = self.model
        position = step.to(torch.float32)  # [N]
        # the learned start pose lives in the graph, so callers need not know it
        prev_pose = torch.where((step == 0).unsqueeze(1), m.start_pose, prev_pose)  # [N,6J]
        x = m.motion_embed(m.motion_proj(prev_pose.unsqueeze(1)), position.unsqueeze(1), mode.unsqueeze(1),
                           mode_time.unsqueeze(1))  # [N,1,d]
        x = (x + eta.unsqueeze(1)).squeeze(1)  # [N,d]
        alignment_position = alignment_step.to(torch.float32)
        new = []
        for i, layer in enumerate(self.layers):
            x, k, v = layer(x, alignment_position, cached[2 * i], cached[2 * i + 1], cache_bias, cross[2 * i],
                            cross[2 * i + 1], cross_mask)
            new += [k, v]
        return (m.pose_out(m.ln_decoder(x)), *new)


class BatchDecoderStepGraph(nn.Module):
    """DecoderStepGraph for rows that need not share anything: each row has its own frame index, eta and
    memory, so the decoder steps of different requests and streams run as one batch (runtime.step_engine).
    Memories are padded to one length T and caches to C; `memory_frames` says how much of its memory a
    row has, and the cache is masked per row at its own step."""

    def __init__(self, model: BodyFormer):
        super().__init__()
        self.step_graph = DecoderStepGraph(model)

    def forward(self, prev_pose: torch.Tensor, step: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor,
                eta: torch.Tensor, memory_frames: torch.Tensor, *caches: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """prev_pose [R,6J], step [R] int64, mode [R] int64, mode_time [R], eta [R,d], memory_frames [R] int64,
        then per layer cross keys [R,H,dh,T] and values [R,H,T,dh], then per layer cached self keys
        [R,H,dh,C] and values [R,H,C,dh] -> pose [R,6J], then per layer the new keys [R,H,dh,1] and
        values [R,H,1,dh]."""
        L = len(self.step_graph.layers)
        cross, cached = caches[:2 * L], caches[2 * L:]
        C, T = cached[1].shape[2], cross[1].shape[2]
        slots = torch.arange(C, device=step.device)  # [C]
        cache_bias = torch.where(slots < step.unsqueeze(1), 0.0, float("-inf")).to(prev_pose.dtype)  # [R,C]
        frames = torch.arange(T, device=step.device)  # [T]
        cross_mask = torch.where(frames < memory_frames.unsqueeze(1), 0.0, float("-inf")).to(prev_pose.dtype)  # [R,T]
        return self.step_graph.decode(prev_pose, step, mode, mode_time, eta, cross, cached, cache_bias[:, None, None],
                                      step, cross_mask[:, None, None])
