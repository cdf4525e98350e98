"""The BodyFormer architecture's one config, and the shipped sizes."""
from __future__ import annotations

from dataclasses import dataclass

from bodyformer.dictconfig import DictConfig

from bodyformer.constants import FPS, SPEECH_DIM

NUM_MODES = 3  # NS, SS, LS (constants.MODE_*)


@dataclass(frozen=True)
class BodyFormerConfig(DictConfig):
    speech_dim: int = SPEECH_DIM  # 27 log-mel + 32 word-PCA columns a frame
    pose_dim: int = 6 * 15  # 6J: the 6D local rotation of every joint; set from the data
    d_model: int = 256  # also the size of the latent eta, which is added to embedded poses
    n_heads: int = 4
    n_encoder_layers: int = 3
    n_decoder_layers: int = 3
    d_ff: int = 1024
    posterior_ff: int = 512  # feed-forward size inside the set transformer's MAB/PMA blocks
    dropout: float = 0.1
    window: int = 15 * FPS  # training window in frames (paper: 15 s); GPE itself has no limit
    use_mpe: bool = True  # ablation "w/o M": GPE only
    use_audio: bool = True  # ablation "w/o Audio": log-mel columns 0:27 zeroed at the input
    use_words: bool = True  # ablation "w/o Word": word columns 27:59 zeroed at the input
    # not in the paper: a learned locality bias on cross-attention (model.AlignmentBias), without
    # which the short CPU schedules never learned to use the speech
    alignment_bias: bool = False
    # the v6 trial's posterior blind to time (posterior_positions=False) lost (docs/lab/model-cards/demo-v4.md)
    RETIRED = {"posterior_positions": True}

    def __post_init__(self) -> None:
        if self.d_model % self.n_heads:
            raise ValueError(f"d_model {self.d_model} is not divisible by n_heads {self.n_heads}")
        if self.d_model % 2:
            raise ValueError("d_model must be even: positional embeddings are [sin, cos] pairs")
        if self.pose_dim % 6:
            raise ValueError(f"pose_dim {self.pose_dim} is not 6 x joints")

    @property
    def num_joints(self) -> int:
        return self.pose_dim // 6


# paper: d = 512 (sec. 3.2); the paper gives no depth, 5 + 5 layers of 8 heads is our choice.
PAPER = BodyFormerConfig(d_model=512, n_heads=8, n_encoder_layers=5, n_decoder_layers=5,
                         d_ff=2048, posterior_ff=1024, dropout=0.1)
# medium: d = 256, 3 + 3 layers; about 2,000 frames/s of training on 2 quiet CPU cores,
# too slow for an hour's training on this project's shared 2-core machine.
MEDIUM = BodyFormerConfig(d_model=256, n_heads=4, n_encoder_layers=3, n_decoder_layers=3,
                          d_ff=1024, posterior_ff=512, dropout=0.1, alignment_bias=True)
# small: the default model; sized to train on a 2-core CPU in about an hour on the demo corpus.
SMALL = BodyFormerConfig(d_model=128, n_heads=4, n_encoder_layers=2, n_decoder_layers=2,
                         d_ff=512, posterior_ff=256, dropout=0.1, alignment_bias=True)
# tiny: for tests only.
TINY = BodyFormerConfig(d_model=32, n_heads=2, n_encoder_layers=1, n_decoder_layers=1,
                        d_ff=64, posterior_ff=64, dropout=0.0, window=32, alignment_bias=True)

# "small-v4" and "small-v5" are the small network under demo v4's and v5's training schedules
# (train.config.TRAIN_CONFIGS); "medium-v4" the medium network under small-v4's schedule (scripts/train_gpu.py)
MODEL_CONFIGS = {"paper": PAPER, "medium": MEDIUM, "medium-v4": MEDIUM, "small": SMALL, "small-v4": SMALL,
                 "small-v5": SMALL, "tiny": TINY}
