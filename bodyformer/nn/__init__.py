"""The BodyFormer network (torch). `BodyFormerConfig` sizes it; `BodyFormer` is the model."""
from bodyformer.nn.config import MODEL_CONFIGS, NUM_MODES, BodyFormerConfig
from bodyformer.nn.model import (
    MAB,
    BodyFormer,
    EmbeddingLayer,
    GlobalPositionalEmbedding,
    LearnablePrior,
    ModePositionalEmbedding,
    MultiHeadAttention,
    ProjectionNet,
    SetTransformerPosterior,
)

__all__ = [
    "MODEL_CONFIGS", "NUM_MODES", "BodyFormerConfig", "BodyFormer", "MAB", "EmbeddingLayer",
    "GlobalPositionalEmbedding", "LearnablePrior", "ModePositionalEmbedding", "MultiHeadAttention",
    "ProjectionNet", "SetTransformerPosterior",
]
