"""The BodyFormer network (torch). `BodyFormerConfig` sizes it; `BodyFormer` is the model.

The config table imports without torch, so the CLI can offer its names in `--help` at once; the
torch modules load on first use (PEP 562).
"""
from bodyformer.nn.config import MODEL_CONFIGS, NUM_MODES, BodyFormerConfig

_MODULES = ("MAB", "AlignmentBias", "BodyFormer", "EmbeddingLayer", "GlobalPositionalEmbedding", "LearnablePrior",
            "ModePositionalEmbedding", "MultiHeadAttention", "ProjectionNet", "SetTransformerPosterior")

__all__ = ["MODEL_CONFIGS", "NUM_MODES", "BodyFormerConfig", *_MODULES]


def __getattr__(name: str):
    if name in _MODULES:
        from bodyformer.nn import model

        return getattr(model, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
