"""From a corpus directory (or windows saved by an earlier run) to `TrainingData`."""
from __future__ import annotations

import shutil
from pathlib import Path

from bodyformer.constants import DEFAULT_FRONT_END
from bodyformer.data.gesture_directions import gesture_directions
from bodyformer.data.genea_reader import read_corpus
from bodyformer.data.windows import TrainingWindows, fit_word_pca, training_windows
from bodyformer.motion.mirror import Mirror, fit_mirror
from bodyformer.motion.rotations import sixd_to_matrix
from bodyformer.speech.gesture_tags import GESTURE_TAGS_FILE, GestureTags
from bodyformer.train.data import TrainingData, training_data

TRAIN_FILE, VAL_FILE = "train.npz", "val.npz"
MIRROR_FILE = "mirror.npz"


def corpus_windows(corpus: Path, window: int, text_encoder: Path, word_pca: Path | None,
                   progress: bool = True, word_pca_fit: str = "tokens", front_end: str = DEFAULT_FRONT_END,
                   audio_variants: int = 0) -> tuple[TrainingWindows, TrainingWindows | None, Path, GestureTags | None]:
    """Train and val windows of a corpus (val None when it has none), the word PCA used, and the
    gesture tags' directions in its word space (None where the corpus labels no trigger phrase). The PCA
    is read from `word_pca` (default <corpus>/word_pca.npz, or word_pca-types.npz when fitted on word
    types) or fitted on the train split and saved there, where `bodyformer evaluate` looks for it."""
    from bodyformer.speech.features import SpeechFeaturizer
    from bodyformer.speech.pca import WordPCA
    from bodyformer.speech.text_encoder import TextEncoder

    encoder = TextEncoder.load(text_encoder)
    pca_path = word_pca or corpus / ("word_pca.npz" if word_pca_fit == "tokens" else f"word_pca-{word_pca_fit}.npz")
    if pca_path.exists():
        pca = WordPCA.load(pca_path)
    else:
        pca = fit_word_pca(corpus, encoder, fit_on=word_pca_fit)
        pca.save(pca_path)
    try:
        tags = gesture_directions(corpus, encoder, pca)
    except ValueError:  # no trigger phrases labelled: nothing to tag
        tags = None
    featurizer = SpeechFeaturizer(encoder, pca, front_end=front_end)
    train = training_windows(corpus, "train", featurizer, length=window, hop=window // 2, progress=progress,
                             audio_variants=audio_variants)
    try:
        val = training_windows(corpus, "val", featurizer, length=window, hop=window // 2, progress=progress)
    except FileNotFoundError:
        val = None
    return train, (val if val is not None and len(val) else None), pca_path, tags


def save_windows(directory: Path, train: TrainingWindows, val: TrainingWindows | None) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    train.save(directory / TRAIN_FILE)
    if val is not None:
        val.save(directory / VAL_FILE)


def load_windows(directory: Path) -> tuple[TrainingWindows, TrainingWindows | None]:
    """Windows saved by `save_windows` (TrainingWindows.save files: train.npz and optionally val.npz)."""
    train = TrainingWindows.load(directory / TRAIN_FILE)
    val = TrainingWindows.load(directory / VAL_FILE) if (directory / VAL_FILE).exists() else None
    return train, val


def prepare_run_data(run_dir: Path, window: int, corpus: Path | None, windows: Path | None,
                     text_encoder: Path, word_pca: Path | None, val_fraction: float, seed: int,
                     progress: bool = True, word_pca_fit: str = "tokens", front_end: str = DEFAULT_FRONT_END,
                     audio_variants: int = 0) -> TrainingData:
    """The windows a run trains on, kept in <run>/windows/ (so --resume and other ranks reuse them)
    with the word PCA beside them in <run>/word_pca.npz, where the corpus labels trigger phrases the
    gesture tags' directions in <run>/gesture_tags.npz, and where its skeleton is left-right symmetric
    its mirror in <run>/mirror.npz."""
    kept = run_dir / "windows"
    if windows is None and (kept / TRAIN_FILE).exists():
        windows = kept
    if windows is not None:
        train, val = load_windows(windows)
    else:
        train, val, pca_path, tags = corpus_windows(corpus, window, text_encoder, word_pca, progress, word_pca_fit,
                                                    front_end, audio_variants)
        save_windows(kept, train, val)
        run_dir.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(pca_path, run_dir / "word_pca.npz")
        if tags is not None:
            tags.save(run_dir / GESTURE_TAGS_FILE)
        mirror = skeleton_mirror(corpus, train)
        if mirror is not None:
            mirror.save(run_dir / MIRROR_FILE)
    mirror = Mirror.load(run_dir / MIRROR_FILE) if (run_dir / MIRROR_FILE).exists() else None
    return training_data(train, val, val_fraction, seed, mirror)


def skeleton_mirror(corpus: Path, train: TrainingWindows, frames: int = 20_000) -> Mirror | None:
    """The left-right mirror of the corpus's skeleton (motion.mirror), its open choices fitted on up to
    `frames` frames of the training windows; None where the skeleton is not left-right symmetric."""
    skeleton = read_corpus(corpus, "train")[0].read_motion(train.fps).skeleton
    sixd = train.motion.reshape(-1, len(train.joint_names), 6)
    try:
        return fit_mirror(skeleton, sixd_to_matrix(sixd[::max(len(sixd) // frames, 1)]))
    except ValueError:
        return None
