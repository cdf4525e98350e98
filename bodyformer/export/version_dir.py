"""Write a complete model version directory (docs/contracts.md) from a BodyFormer and its data facts."""
from __future__ import annotations

import datetime as dt
import json
import os
import shutil
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch

from bodyformer.constants import AUDIO_RATE, DEFAULT_FRONT_END, FPS, N_MELS, SPEECH_DIM
from bodyformer.export.onnx_export import export_graphs
from bodyformer.motion.bvh import BVH, write_bvh
from bodyformer.nn.config import BodyFormerConfig
from bodyformer.nn.model import BodyFormer
from bodyformer.runtime.manifest import STATED_ELSEWHERE, ModelManifest, Network
from bodyformer.runtime.prior import Prior
from bodyformer.runtime.store import DEFAULT_TEXT_ENCODER, store_path
from bodyformer.speech.gesture_tags import GESTURE_TAGS_FILE, GestureTags
from bodyformer.speech.modes import DEFAULT_PAUSE

DEMO_LICENCE = "CC BY-NC 4.0 (motion: Bandai Namco Research Motion Dataset)"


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
    encoder_context_frames: int | None = None  # live windows of this many frames (None: the whole window)
    text_encoder: str = DEFAULT_TEXT_ENCODER
    pause_seconds: float = DEFAULT_PAUSE
    speech_front_end: str = DEFAULT_FRONT_END  # what the model heard of the log-mel in training
    gesture_tags: GestureTags | None = None  # the training corpus's gesture directions (data.gesture_directions)
    style_dims: int = 0  # the latent's style half (TrainConfig.style_dims)
    styles: tuple[dict, ...] = ()  # the prior's named styles (export.styles), for a recording mixture


def checkpoint_facts(state: dict, name: str, word_pca: Path, skeleton: BVH, **provenance) -> ModelFacts:
    """The facts of a training checkpoint (its normalisation and joints), with those it does not hold
    (`provenance`: ModelFacts' other fields)."""
    front_end = state.get("train_config", {}).get("speech_front_end", DEFAULT_FRONT_END)
    return ModelFacts(name=name, normalisation={k: np.asarray(v) for k, v in state["normalisation"].items()},
                      word_pca=word_pca, skeleton=skeleton, joint_names=tuple(state["joint_names"]),
                      **({"speech_front_end": front_end} | provenance))


def reference_skeleton(source: BVH, joint_names: tuple[str, ...]) -> BVH:
    """One frame on the model's joints: the rest pose (no rotation) at the source's first root position."""
    skeleton = source.subset(list(joint_names))
    if skeleton.skeleton.names != tuple(joint_names):
        raise ValueError(f"the skeleton's joints {skeleton.skeleton.names} are not the model's {joint_names}")
    rest = np.tile(np.eye(3), (1, len(joint_names), 1, 1))  # [1,J,3,3]
    return BVH.from_rotations(skeleton.skeleton, rest, skeleton.root_positions()[:1], FPS)


def _prior_phrase(evaluation: dict) -> str:
    """What the samples are drawn from, as `bodyformer export` recorded it in the evaluation figures."""
    if evaluation.get("prior_form") == "mixture":
        form = "a mixture of the training windows' posteriors"
    elif evaluation.get("prior_form") == "styles":
        form = "a mixture over the training recordings, one style each"
    elif evaluation.get("prior_form") == "full":
        form = "a full-covariance Gaussian fitted to the aggregate posterior of the training windows"
    elif evaluation.get("prior") == "aggregate":
        form = "a Gaussian fitted to the aggregate posterior of the training windows"
    else:
        form = "a learned prior"
    scale, style_scale = evaluation.get("prior_scale"), evaluation.get("style_prior_scale")
    if style_scale is not None:
        return f"{form} (spread x {scale:g}, its style half x {style_scale:g})"
    return form if scale in (None, 1.0) else f"{form} (spread x {scale:g})"


def _model_card(manifest: ModelManifest, config: BodyFormerConfig, parameters: int) -> str:
    figures = "\n".join(f"| {k} | {v} |" for k, v in manifest.evaluation.items()) or "| (to fill) | |"
    return f"""# {manifest.name} v{manifest.version}

BodyFormer (Pang, Qin et al., ACM TOG 2023): speech (27 log-mel + 32 word-PCA numbers a frame at
{manifest.fps} fps) to local joint rotations of {manifest.num_joints} joints, sampled from {_prior_phrase(manifest.evaluation)}.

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


def share_text_encoder(store: Path, name: str, source_store: Path) -> None:
    """Make the text encoder `name` (relative to a store) reachable from `store`: a new store links
    to `source_store`'s with a relative link, so the link survives moving both together."""
    target, source = store / name, source_store / name
    if target.exists() or target.is_symlink():
        return
    if not (source / "model.onnx").is_file():
        raise FileNotFoundError(f"no text encoder at {source} to share with {store}: copy "
                                f"{name} into {store}, or pass a store that holds it")
    target.parent.mkdir(parents=True, exist_ok=True)
    target.symlink_to(os.path.relpath(source.resolve(), target.parent.resolve()), target_is_directory=True)


def model_prior(model: BodyFormer) -> Prior:
    """The Gaussian in the model's own prior parameters (for a checkpoint with prior_fit
    "aggregate", the one fitted to the aggregate posterior)."""
    with torch.no_grad():
        return Prior(model.prior.mu.numpy(), (0.5 * model.prior.logvar).exp().numpy())


def write_version_dir(model: BodyFormer, facts: ModelFacts, directory: str | Path,
                      text_encoders: Path | None = None, prior: Prior | None = None) -> ModelManifest:
    """Export `model` and its facts into `directory` (model_store/<name>/<version>, created). The
    text encoder the manifest names is linked from `text_encoders` (a store; default
    runtime.store.store_path()) when the directory's store lacks it. `prior`: what samples draw eta
    from (default: the model's own Gaussian)."""
    directory = Path(directory)
    if not directory.name.isdigit():
        raise ValueError(f"{directory}: a version directory's name is its integer version")
    directory.mkdir(parents=True, exist_ok=True)
    share_text_encoder(directory.parent.parent, facts.text_encoder, text_encoders or store_path())
    c = model.config
    model = model.eval()
    graphs = export_graphs(model, directory)
    (prior or model_prior(model)).save(directory / "prior.npz")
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
        network=Network(**{k: v for k, v in c.to_dict().items() if k not in STATED_ELSEWHERE}),
        training_data=facts.training_data, licence=facts.licence, evaluation=dict(facts.evaluation or {}),
        created=dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"), speech_front_end=facts.speech_front_end,
        style_dims=facts.style_dims, styles=facts.styles, encoder_context_frames=facts.encoder_context_frames)
    (directory / "MODEL_CARD.md").write_text(_model_card(manifest, c, model.num_parameters()))
    manifest.save(directory)
    if facts.gesture_tags is not None:
        return add_gesture_tags(directory, facts.gesture_tags)
    return ModelManifest.load(directory)  # checks what was written


def add_gesture_tags(directory: str | Path, tags: GestureTags) -> ModelManifest:
    """Write `tags` into a version directory as gesture_tags.npz and name it (and its classes) in the
    manifest; the manifest as read back."""
    directory = Path(directory)
    manifest = ModelManifest.load(directory)
    tags.save(directory / GESTURE_TAGS_FILE)
    replace(manifest, gesture_tags=GESTURE_TAGS_FILE, gestures=tags.classes).save(directory)
    return ModelManifest.load(directory)
