"""posterior.onnx: the posterior q(eta | y) as served for style references (issue 41, item 3).

Serving has no torch, so a version directory carries the posterior as a graph: normalised poses
[1,T,6J] with their speaking modes and mode times -> the mean and log-variance of eta [1,d]. The
runtime feeds it a reference clip's motion with the modes of continuous speech and takes the style
half of the mean (runtime.model.GestureModel.style_latent).
"""
from __future__ import annotations

from pathlib import Path

import torch

from bodyformer.nn.model import BodyFormer
from bodyformer.runtime.manifest import GraphSpec

POSTERIOR_FILE = "posterior.onnx"


class PosteriorGraph(torch.nn.Module):
    def __init__(self, model: BodyFormer) -> None:
        super().__init__()
        self.model = model

    def forward(self, motion: torch.Tensor, mode: torch.Tensor, mode_time: torch.Tensor
                ) -> tuple[torch.Tensor, torch.Tensor]:
        """motion [B,T,6J] normalised, mode [B,T] int64, mode_time [B,T] -> mu, logvar [B,d]."""
        return self.model.posterior_params(motion, mode, mode_time)


def export_posterior(model: BodyFormer, directory: Path) -> GraphSpec:
    """Write posterior.onnx into `directory`; its spec."""
    from bodyformer.export.onnx_export import _export

    c = model.config
    batch, frames = torch.export.Dim("batch"), torch.export.Dim("frames", max=c.window)
    B, T = 2, min(c.window, 7)  # distinct, so no axis is specialised
    per_frame = {0: batch, 1: frames}
    return _export(PosteriorGraph(model), (torch.zeros(B, T, c.pose_dim), torch.zeros(B, T, dtype=torch.int64),
                                           torch.zeros(B, T)),
                   directory / POSTERIOR_FILE, ["motion", "mode", "mode_time"], ["mu", "logvar"],
                   (per_frame, per_frame, per_frame))
