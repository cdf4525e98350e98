"""Checkpoints: plain dicts of tensors, numbers, strings and lists, saved with torch.save and read back
with weights_only=True. Never a pickled module, so loading one runs no code."""
from __future__ import annotations

import os
from pathlib import Path

import torch

from bodyformer.nn import BodyFormer, BodyFormerConfig

FORMAT = "bodyformer-checkpoint/1"


def save_checkpoint(path: Path, state: dict) -> None:
    """Write atomically (temp file + rename), so an interrupted run never leaves half a checkpoint."""
    path = Path(path)
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save({"format": FORMAT, **state}, tmp)
    os.replace(tmp, path)


def load_checkpoint(path: Path, map_location: str | torch.device = "cpu") -> dict:
    state = torch.load(Path(path), map_location=map_location, weights_only=True)
    if state.get("format") != FORMAT:
        raise ValueError(f"{path}: not a {FORMAT} file (format {state.get('format')!r})")
    return state


def run_word_pca(checkpoint: Path, corpus: Path | None = None) -> Path | None:
    """The word PCA a checkpoint's features were made with: the run's own, which `bodyformer train`
    writes beside its checkpoints, else `<corpus>/word_pca.npz`; None where neither exists."""
    candidates = [Path(checkpoint).parent / "word_pca.npz", *([Path(corpus) / "word_pca.npz"] if corpus else [])]
    return next((path for path in candidates if path.is_file()), None)


def trained_weights(state: dict) -> dict[str, torch.Tensor]:
    """A checkpoint's weights as training left them: a servable checkpoint (prior_fit "aggregate")
    carries the aggregate posterior in place of the learned prior, which goes back in."""
    weights = dict(state["model"])
    if "learned_prior" in state:
        weights["prior.mu"], weights["prior.logvar"] = state["learned_prior"]["mu"], state["learned_prior"]["logvar"]
    return weights


def load_model(path: Path, map_location: str | torch.device = "cpu") -> tuple[BodyFormer, dict]:
    """The model of a checkpoint, in eval mode, and the checkpoint itself (stats, joints, fps...)."""
    state = load_checkpoint(path, map_location)
    return model_from_state(state, str(path)).to(map_location), state


def model_from_state(state: dict, source: str = "checkpoint") -> BodyFormer:
    """The model of a checkpoint's state (its "model_config" and "model"), in eval mode. Shapes are
    checked: a state dict that does not match its own config is an error naming `source`."""
    model = BodyFormer(BodyFormerConfig.from_dict(state["model_config"]))
    expected = model.state_dict()
    mismatched = [k for k, v in state["model"].items() if k in expected and expected[k].shape != v.shape]
    if mismatched:
        raise ValueError(f"{source}: parameter shapes do not match the config: {mismatched[:5]}")
    model.load_state_dict(state["model"], strict=True)
    return model.eval()
