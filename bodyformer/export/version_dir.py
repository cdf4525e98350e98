"""Write a complete model version directory (docs/contracts.md) from a BodyFormer and its data facts."""
from __future__ import annotations

import datetime as dt
import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from bodyformer.constants import AUDIO_RATE, FPS, N_MELS, SPEECH_DIM, WORD_DIM
from bodyformer.export.onnx_export import export_graphs
from bodyformer.motion.bvh import BVH, read_bvh, write_bvh
from bodyformer.motion.rotations import matrix_to_sixd
from bodyformer.nn.config import TINY, BodyFormerConfig
from bodyformer.nn.model import BodyFormer
from bodyformer.runtime.manifest import ModelManifest
from bodyformer.speech.modes import DEFAULT_PAUSE
from bodyformer.speech.pca import WordPCA

DEFAULT_TEXT_ENCODER = "text-encoders/all-minilm-l6-v2"
DEMO_LICENCE = "CC BY-NC 4.0 (motion: Bandai Namco Research Motion Dataset)"
# the fixture skeleton export_random_model uses unless given one (Bandai Namco, CC BY-NC 4.0)
REPOSITORY = Path(__file__).resolve().parents[2]
FIXTURE_SKELETON = REPOSITORY / "tests" / "fixtures" / "bvh" / "dataset-1_byebye_angry_001.bvh"
SHARED_TEXT_ENCODERS = REPOSITORY / "model_store" / "text-encoders"  # committed once, shared by every model


@dataclass(frozen=True)
class ModelFacts:
    """What a version directory needs besides the network: data statistics and provenance."""

    name: str
    normalisation: dict[str, np.ndarray]  # speech_mean, speech_std, motion_mean, motion_std
    word_pca: Path  # a WordPCA .npz
    skeleton: BVH  # any BVH holding at least the model's joints; its first frame gives the root
    joint_names: tuple[str, ...]
    training_data: str = ""
    licence: str = DEMO_LICENCE
    evaluation: dict | None = None
    seed_frames: int | None = None  # default: a tenth of the window
    text_encoder: str = DEFAULT_TEXT_ENCODER
    pause_seconds: float = DEFAULT_PAUSE


def reference_skeleton(source: BVH, joint_names: tuple[str, ...]) -> BVH:
    """One frame on the model's joints: the rest pose (no rotation) at the source's first root position."""
    skeleton = source.subset(list(joint_names))
    if skeleton.skeleton.names != tuple(joint_names):
        raise ValueError(f"the skeleton's joints {skeleton.skeleton.names} are not the model's {joint_names}")
    rest = np.tile(np.eye(3), (1, len(joint_names), 1, 1))  # [1,J,3,3]
    return BVH.from_rotations(skeleton.skeleton, rest, skeleton.root_positions()[:1], FPS)


def _model_card(manifest: ModelManifest, config: BodyFormerConfig, parameters: int) -> str:
    figures = "\n".join(f"| {k} | {v} |" for k, v in manifest.evaluation.items()) or "| (to fill) | |"
    return f"""# {manifest.name} v{manifest.version}

BodyFormer (Pang, Qin et al., ACM TOG 2023): speech (27 log-mel + 32 word-PCA numbers a frame at
{manifest.fps} fps) to local joint rotations of {manifest.num_joints} joints, sampled from a learned prior.

## Data
{manifest.training_data or "(to fill: corpus, size, splits)"}

## Licence
{manifest.licence}. Models trained on the demo corpus inherit its motion licence: non-commercial use only.

## Config
```json
{json.dumps(config.to_dict(), indent=2)}
```
{parameters:,} parameters; window {manifest.window_frames} frames, {manifest.seed_frames} carried between windows.

## Evaluation
| figure | value |
| --- | --- |
{figures}

## Intended use and limits
(to fill: speakers and languages seen in training, failure cases.)
"""


def write_version_dir(model: BodyFormer, facts: ModelFacts, directory: str | Path) -> ModelManifest:
    """Export `model` and its facts into `directory` (model_store/<name>/<version>, created)."""
    directory = Path(directory)
    if not directory.name.isdigit():
        raise ValueError(f"{directory}: a version directory's name is its integer version")
    directory.mkdir(parents=True, exist_ok=True)
    shared = directory.parent.parent / "text-encoders"
    if not shared.exists():  # a store outside this repository's: link the shared text encoder in
        shared.symlink_to(SHARED_TEXT_ENCODERS, target_is_directory=True)
    c = model.config
    model = model.eval()
    graphs = export_graphs(model, directory)
    with torch.no_grad():
        np.savez(directory / "prior.npz", mu=model.prior.mu.numpy(), logvar=model.prior.logvar.numpy())
    np.savez(directory / "normalisation.npz",
             **{k: np.asarray(facts.normalisation[k], np.float32)
                for k in ("speech_mean", "speech_std", "motion_mean", "motion_std")})
    shutil.copyfile(facts.word_pca, directory / "word_pca.npz")
    reference = reference_skeleton(facts.skeleton, facts.joint_names)
    write_bvh(reference, directory / "skeleton.bvh")
    manifest = ModelManifest(
        name=facts.name, version=int(directory.name), fps=FPS, audio_rate=AUDIO_RATE,
        feature_layout={"mel": [0, N_MELS], "words": [N_MELS, SPEECH_DIM]},
        joint_names=tuple(facts.joint_names), parents=tuple(int(p) for p in reference.skeleton.parents),
        window_frames=c.window, seed_frames=facts.seed_frames if facts.seed_frames is not None else c.window // 10,
        latent_dim=c.d_model, text_encoder=facts.text_encoder, pause_seconds=facts.pause_seconds, graphs=graphs,
        decoder={"layers": c.n_decoder_layers, "heads": c.n_heads, "head_dim": c.d_model // c.n_heads,
                 "pose_dim": c.pose_dim},
        config=c.to_dict(),
        training_data=facts.training_data, licence=facts.licence, evaluation=dict(facts.evaluation or {}),
        created=dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"))
    (directory / "MODEL_CARD.md").write_text(_model_card(manifest, c, model.num_parameters()))
    manifest.save(directory)
    return ModelManifest.load(directory)  # checks what was written


def random_model(config: BodyFormerConfig = TINY, skeleton: str | Path | None = None, seed: int = 0) -> BodyFormer:
    """The random-weights BodyFormer export_random_model writes (same arguments, same weights)."""
    torch.manual_seed(seed)
    joints = read_bvh(skeleton or FIXTURE_SKELETON).skeleton.num_joints
    return BodyFormer(config.with_(pose_dim=6 * joints)).eval()


def export_random_model(directory: str | Path, config: BodyFormerConfig = TINY, skeleton: str | Path | None = None,
                        name: str = "random", seed: int = 0) -> ModelManifest:
    """A loadable version directory (`directory` = <store>/<name>/<version>) with random weights, for
    tests: the joints of a real BVH (`skeleton`, default a Bandai Namco fixture) with pose_dim set
    from them, a random word PCA and unit-scale normalisation. Needs torch to make; loads without it."""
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
        seed_frames=max(2, config.window // 4))
    try:
        return write_version_dir(model, facts, directory)
    finally:
        pca_path.unlink()
