"""The BodyFormer network (torch). `BodyFormerConfig` sizes it; `BodyFormer` is the model."""
from bodyformer.nn.config import MODEL_CONFIGS, NUM_MODES, BodyFormerConfig
from bodyformer.nn.model import (
    MAB,
    AlignmentBias,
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
    "MODEL_CONFIGS", "NUM_MODES", "BodyFormerConfig", "BodyFormer", "MAB", "AlignmentBias", "EmbeddingLayer",
    "GlobalPositionalEmbedding", "LearnablePrior", "ModePositionalEmbedding", "MultiHeadAttention",
    "ProjectionNet", "SetTransformerPosterior",
]
