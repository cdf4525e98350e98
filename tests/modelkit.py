"""Random-weights models for tests: a loadable version directory made in seconds (needs torch to
make; loads without it). On sys.path through tests/conftest.py: `from modelkit import ...`."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from bodyformer.constants import SPEECH_DIM, WORD_DIM
from bodyformer.export.version_dir import ModelFacts, write_version_dir
from bodyformer.motion.bvh import read_bvh
from bodyformer.motion.rotations import matrix_to_sixd
from bodyformer.nn.config import TINY, BodyFormerConfig
from bodyformer.nn.model import BodyFormer
from bodyformer.runtime.manifest import ModelManifest
from bodyformer.runtime.prior import Prior
from bodyformer.speech.pca import WordPCA

# the skeleton export_random_model uses unless given one (Bandai Namco, CC BY-NC 4.0)
FIXTURE_SKELETON = Path(__file__).parent / "fixtures" / "bvh" / "dataset-1_byebye_angry_001.bvh"


def random_model(config: BodyFormerConfig = TINY, skeleton: str | Path | None = None, seed: int = 0) -> BodyFormer:
    """The random-weights BodyFormer export_random_model writes (same arguments, same weights)."""
    torch.manual_seed(seed)
    joints = read_bvh(skeleton or FIXTURE_SKELETON).skeleton.num_joints
    return BodyFormer(config.with_(pose_dim=6 * joints)).eval()


def export_random_model(directory: str | Path, config: BodyFormerConfig = TINY, skeleton: str | Path | None = None,
                        name: str = "random", seed: int = 0, speech_front_end: str = "log-mel",
                        prior: Prior | None = None, styles: tuple[dict, ...] = (), style_dims: int = 0) -> ModelManifest:
    """A loadable version directory (`directory` = <store>/<name>/<version>) with random weights: the
    joints of a real BVH (`skeleton`, default a Bandai Namco fixture) with pose_dim set from them, a
    random word PCA and unit-scale normalisation; `prior` (default the model's Gaussian) with the
    manifest's named `styles` and `style_dims` where given."""
    model = random_model(config, skeleton, seed)
    source = read_bvh(skeleton or FIXTURE_SKELETON)
    joint_names = source.skeleton.names
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    pca_path = directory.parent / f".{name}-word_pca.npz"
    WordPCA.fit(np.random.default_rng(seed).standard_normal((4 * WORD_DIM, 384)), WORD_DIM).save(pca_path)
    # the clip's first pose as the mean, so a random model's skeleton stands instead of lying flat
    rest_sixd = matrix_to_sixd(source.rotations()[0]).reshape(-1)
    facts = ModelFacts(
        name=name, word_pca=pca_path, skeleton=source, joint_names=joint_names,
        normalisation={"speech_mean": np.zeros(SPEECH_DIM), "speech_std": np.ones(SPEECH_DIM),
                       "motion_mean": rest_sixd, "motion_std": np.full(6 * len(joint_names), 0.2)},
        training_data="none: random weights for tests", licence="test model, not for use",
        seed_frames=max(2, config.window // 4), speech_front_end=speech_front_end, styles=styles,
        style_dims=style_dims)
    try:
        return write_version_dir(model, facts, directory, prior=prior)
    finally:
        pca_path.unlink()
