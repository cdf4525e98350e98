"""Frechet gesture distance (FGD, Yoon et al. 2020) with a small motion autoencoder.

The autoencoder is trained once on the corpus's joint positions; its encoder maps each window
of motion to a feature vector, and FGD is the Frechet distance between the Gaussians fitted
to the features of real and of generated windows. Weights are kept as a state dict of plain
tensors (`<stem>.pt`, loaded with weights_only) beside a JSON of the config and the
normalisation statistics (`<stem>.json`).
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import scipy.linalg
import torch
from torch import nn

DEFAULT_STEM = Path(__file__).with_name("fgd_autoencoder")


@dataclass(frozen=True)
class FGDConfig:
    num_joints: int = 21
    window: int = 40  # 2 s at 20 fps; Yoon et al. used 34 frames at 15 fps
    stride: int = 10  # between windows cut from one sequence
    hidden: int = 64
    latent: int = 32  # the feature size FGD compares

    @property
    def channels(self) -> int:
        return self.num_joints * 3


class MotionAutoencoder(nn.Module):
    """1D-conv encoder to a `latent` vector per window, and a mirror decoder."""

    def __init__(self, config: FGDConfig) -> None:
        super().__init__()
        if config.window % 4:
            raise ValueError("window must be divisible by 4 (two stride-2 convolutions)")
        self.config = config
        h, reduced = config.hidden, config.window // 4
        self.encoder = nn.Sequential(
            nn.Conv1d(config.channels, h, 5, padding=2), nn.LeakyReLU(0.2),
            nn.Conv1d(h, h, 4, stride=2, padding=1), nn.LeakyReLU(0.2),
            nn.Conv1d(h, h, 4, stride=2, padding=1), nn.LeakyReLU(0.2),
            nn.Flatten(), nn.Linear(h * reduced, config.latent),
        )
        self.decoder_in = nn.Linear(config.latent, h * reduced)
        self.decoder = nn.Sequential(
            nn.LeakyReLU(0.2),
            nn.ConvTranspose1d(h, h, 4, stride=2, padding=1), nn.LeakyReLU(0.2),
            nn.ConvTranspose1d(h, h, 4, stride=2, padding=1), nn.LeakyReLU(0.2),
            nn.Conv1d(h, config.channels, 5, padding=2),
        )

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        return self.encoder(x.transpose(1, 2))  # [B, W, C] -> [B, C, W] -> [B, latent]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        B, W, C = x.shape
        h = self.decoder_in(self.encode(x)).view(B, self.config.hidden, W // 4)  # [B, h, W/4]
        return self.decoder(h).transpose(1, 2)  # [B, C, W] -> [B, W, C]


def motion_windows(positions: list[np.ndarray], window: int, stride: int) -> np.ndarray:
    """Cut [T, J, 3] sequences into flat windows [M, window, J*3]; shorter ones are skipped."""
    cuts = []
    for sequence in positions:
        flat = np.asarray(sequence, dtype=np.float32).reshape(sequence.shape[0], -1)  # [T, J*3]
        for start in range(0, flat.shape[0] - window + 1, stride):
            cuts.append(flat[start:start + window])
    if not cuts:
        raise ValueError(f"no sequence has {window} frames")
    return np.stack(cuts)


def frechet_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Frechet distance between Gaussians fitted to feature sets a [M, D] and b [K, D]."""
    mu_a, mu_b = a.mean(axis=0), b.mean(axis=0)
    cov_a, cov_b = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
    # tr sqrt(A B) = tr sqrt(A^1/2 B A^1/2), whose argument is symmetric PSD: eigenvalues are
    # stable even for the singular covariances of a still pose, where sqrtm(A B) is not
    w, v = scipy.linalg.eigh(cov_a)
    root_a = (v * np.sqrt(np.clip(w, 0.0, None))) @ v.T
    trace_root = np.sqrt(np.clip(scipy.linalg.eigvalsh(root_a @ cov_b @ root_a), 0.0, None)).sum()
    distance = ((mu_a - mu_b) ** 2).sum() + np.trace(cov_a) + np.trace(cov_b) - 2.0 * trace_root
    return float(max(distance, 0.0))  # rounding can take identical sets a hair below zero


class FGD:
    """A trained motion encoder with its normalisation; `distance(real, generated)` is FGD."""

    def __init__(self, model: MotionAutoencoder, mean: np.ndarray, std: np.ndarray) -> None:
        self.model = model.eval()
        self.mean = np.asarray(mean, dtype=np.float32)  # [J*3] per channel
        self.std = np.asarray(std, dtype=np.float32)

    @property
    def config(self) -> FGDConfig:
        return self.model.config

    @torch.no_grad()
    def features(self, positions: list[np.ndarray]) -> np.ndarray:
        """Encoder features [M, latent] of every window of the given [T, J, 3] sequences."""
        windows = motion_windows(positions, self.config.window, self.config.stride)
        x = torch.from_numpy((windows - self.mean) / self.std)
        return torch.cat([self.model.encode(batch) for batch in x.split(512)]).numpy()

    def distance(self, real: list[np.ndarray], generated: list[np.ndarray]) -> float:
        return frechet_distance(self.features(real).astype(np.float64),
                                self.features(generated).astype(np.float64))

    @classmethod
    def train(cls, positions: list[np.ndarray], config: FGDConfig, epochs: int = 30,
              batch_size: int = 64, lr: float = 1e-3, seed: int = 0) -> "FGD":
        """Fit the autoencoder to reconstruct windows of real motion (MSE, Adam)."""
        generator = torch.Generator().manual_seed(seed)
        torch.manual_seed(seed)
        windows = motion_windows(positions, config.window, config.stride)
        mean = windows.reshape(-1, config.channels).mean(axis=0)
        std = windows.reshape(-1, config.channels).std(axis=0) + 1e-3  # still joints: no 0/0
        data = torch.from_numpy((windows - mean) / std)
        model = MotionAutoencoder(config)
        optimiser = torch.optim.Adam(model.parameters(), lr=lr)
        for _ in range(epochs):
            for index in torch.randperm(len(data), generator=generator).split(batch_size):
                loss = nn.functional.mse_loss(model(data[index]), data[index])
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
        return cls(model, mean, std)

    def save(self, stem: Path = DEFAULT_STEM, extra: dict | None = None) -> None:
        """Write `<stem>.pt` (weights as plain tensors) and `<stem>.json` (config, stats)."""
        stem = Path(stem)
        torch.save(self.model.state_dict(), stem.with_suffix(".pt"))
        meta = {"config": asdict(self.config), "mean": self.mean.tolist(),
                "std": self.std.tolist(), **(extra or {})}
        stem.with_suffix(".json").write_text(json.dumps(meta, indent=1))

    @classmethod
    def load(cls, stem: Path = DEFAULT_STEM) -> "FGD":
        stem = Path(stem)
        meta = json.loads(stem.with_suffix(".json").read_text())
        model = MotionAutoencoder(FGDConfig(**meta["config"]))
        model.load_state_dict(torch.load(stem.with_suffix(".pt"), weights_only=True))
        return cls(model, np.array(meta["mean"]), np.array(meta["std"]))
