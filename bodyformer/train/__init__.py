"""Training: intra-modal pre-training, then cross-modal learning (`bodyformer train`)."""
from bodyformer.train.checkpoint import load_checkpoint, load_model, save_checkpoint
from bodyformer.train.config import TRAIN_CONFIGS, TrainConfig
from bodyformer.train.data import TrainingData, WindowDataset, training_data
from bodyformer.train.trainer import Trainer, setup_distributed, teardown_distributed

__all__ = ["TRAIN_CONFIGS", "TrainConfig", "TrainingData", "Trainer", "WindowDataset", "load_checkpoint",
           "load_model", "save_checkpoint", "setup_distributed", "teardown_distributed", "training_data"]
