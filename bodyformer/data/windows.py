"""Training windows: speech features, modes and 6D motion of a corpus split, cut into overlapping
windows, with the normalisation statistics of the training split.

Speech features are cached beside each recording as `<id>.features.npz`, keyed on a hash of
the featurizer's settings (rate, fps, pause, front-end, text encoder, PCA basis); a changed setting
makes the cache stale and it is recomputed. The audio columns of its recording variants
(data.recording_variants) are cached alike, as `<id>.variants.npz`. All files are npz without pickles.
"""
from __future__ import annotations

import hashlib
import json
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from bodyformer.constants import DEFAULT_FRONT_END, N_MELS, SPEECH_DIM, WORD_DIM
from bodyformer.data.genea_reader import Recording, read_corpus
from bodyformer.data.lexicon import GESTURE_CLASSES
from bodyformer.data.recording_variants import recording_variant
from bodyformer.motion.bvh import BVH
from bodyformer.motion.rotations import matrix_to_sixd
from bodyformer.speech.features import SpeechFeaturizer
from bodyformer.speech.mel import frame_span
from bodyformer.speech.modes import DEFAULT_PAUSE, split_utterances
from bodyformer.speech.pca import WordPCA
from bodyformer.speech.text_encoder import TextEncoder
from bodyformer.speech.words import Word

DEFAULT_LENGTH = 300  # frames: 15 s at 20 fps
DEFAULT_HOP = 150


@dataclass(frozen=True)
class TrainingWindows:
    speech: np.ndarray  # [N, T, 59] float32
    mode: np.ndarray  # [N, T] int64
    mode_time: np.ndarray  # [N, T] float32
    motion: np.ndarray  # [N, T, J*6] float32, 6D local rotations of every joint
    joint_names: tuple[str, ...]
    parents: np.ndarray  # [J] int64
    fps: int
    recording_ids: tuple[str, ...]  # [N]
    starts: np.ndarray  # [N] int64, the window's first frame in its recording
    # [N, T] bool: the frame lies inside a labelled gesture clip (preparation to retraction); all
    # False where the corpus has no gesture labels (or in windows saved before the field existed)
    gesture: np.ndarray | None = None
    # [K, N, T, 27] float16: the audio columns of K variants of each window's recording
    # (data.recording_variants); None when the windows were made without variants
    audio_variants: np.ndarray | None = None
    # [N, T] int8: on the frames of each labelled trigger phrase's first word, the phrase's class as an
    # index of data.lexicon.GESTURE_CLASSES (where a gesture tag would mark it: speech.gesture_tags);
    # -1 elsewhere, and everywhere in windows saved before the field existed
    tag_class: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.gesture is None:
            object.__setattr__(self, "gesture", np.zeros(self.mode.shape, dtype=bool))
        if self.tag_class is None:
            object.__setattr__(self, "tag_class", np.full(self.mode.shape, -1, dtype=np.int8))

    def __len__(self) -> int:
        return len(self.speech)

    def save(self, path: str | Path) -> None:
        np.savez(path, speech=self.speech, mode=self.mode, mode_time=self.mode_time, motion=self.motion,
                 joint_names=np.array(self.joint_names), parents=self.parents, fps=np.int64(self.fps),
                 recording_ids=np.array(self.recording_ids), starts=self.starts, gesture=self.gesture,
                 tag_class=self.tag_class,
                 **({} if self.audio_variants is None else {"audio_variants": self.audio_variants}))

    @classmethod
    def load(cls, path: str | Path) -> TrainingWindows:
        with np.load(path, allow_pickle=False) as data:
            return cls(speech=data["speech"], mode=data["mode"], mode_time=data["mode_time"],
                       motion=data["motion"], joint_names=tuple(data["joint_names"].tolist()),
                       parents=data["parents"], fps=int(data["fps"]),
                       recording_ids=tuple(data["recording_ids"].tolist()), starts=data["starts"],
                       gesture=data["gesture"] if "gesture" in data else None,
                       tag_class=data["tag_class"] if "tag_class" in data else None,
                       audio_variants=data["audio_variants"] if "audio_variants" in data else None)


@dataclass(frozen=True)
class NormalisationStats:
    speech_mean: np.ndarray  # [59] float32
    speech_std: np.ndarray  # [59] float32, floored
    motion_mean: np.ndarray  # [J*6] float32
    motion_std: np.ndarray  # [J*6] float32, floored

    def save(self, path: str | Path) -> None:
        np.savez(path, speech_mean=self.speech_mean, speech_std=self.speech_std,
                 motion_mean=self.motion_mean, motion_std=self.motion_std)

    @classmethod
    def load(cls, path: str | Path) -> NormalisationStats:
        with np.load(path, allow_pickle=False) as data:
            return cls(**{key: data[key] for key in ("speech_mean", "speech_std", "motion_mean", "motion_std")})


def normalisation_stats(windows: TrainingWindows, std_floor: float = 1e-2) -> NormalisationStats:
    """Mean and std per channel over every frame of the (training) windows; std at least
    `std_floor`, so constant channels (a fixed joint, silent word columns) do not blow up."""
    speech = windows.speech.reshape(-1, windows.speech.shape[-1]).astype(np.float64)
    motion = windows.motion.reshape(-1, windows.motion.shape[-1]).astype(np.float64)
    return NormalisationStats(
        speech_mean=speech.mean(axis=0).astype(np.float32),
        speech_std=np.maximum(speech.std(axis=0), std_floor).astype(np.float32),
        motion_mean=motion.mean(axis=0).astype(np.float32),
        motion_std=np.maximum(motion.std(axis=0), std_floor).astype(np.float32),
    )


WORD_PCA_FITS = ("tokens", "types", "classes")  # TrainConfig.word_pca_fit
NO_GESTURE = "none"  # the class of words outside every trigger phrase


def fit_word_pca(corpus: str | Path, encoder: TextEncoder, dim: int = WORD_DIM,
                 pause: float = DEFAULT_PAUSE, fit_on: str = "tokens") -> WordPCA:
    """A WordPCA fitted on the word vectors of the corpus's TRAIN split, each utterance encoded
    alone as the featurizer does: on every token's vector ("tokens", the paper), on the mean
    vector of each word type ("types"), so that each word counts once however often it is said, or
    ("classes") the types' PCA behind the directions that best separate the gesture classes of the
    words inside labelled trigger phrases from each other and from the other words."""
    if fit_on not in WORD_PCA_FITS:
        raise ValueError(f"word_pca_fit {fit_on!r} is not one of {', '.join(WORD_PCA_FITS)}")
    utterances, labels = labelled_utterances(corpus, pause)
    vectors = np.concatenate(encoder.encode_utterances(utterances))
    if fit_on == "tokens":
        return WordPCA.fit(vectors, dim)
    types = np.array([word.lower() for utterance in utterances for word in utterance])
    type_vectors = np.stack([vectors[types == t].mean(axis=0) for t in np.unique(types)])
    if fit_on == "types":
        return WordPCA.fit(type_vectors, dim)
    if len(set(labels)) < 2:
        raise ValueError(f"word_pca_fit 'classes' needs gesture labels on trigger phrases; the train split of "
                         f"{corpus} has none (use 'types')")
    return WordPCA.fit_with_classes(vectors, np.array(labels), type_vectors, dim)


def labelled_utterances(corpus: str | Path, pause: float = DEFAULT_PAUSE,
                        split: str = "train") -> tuple[list[list[str]], list[str]]:
    """The words of a split's utterances (split as the featurizer splits them, each encoded alone), and
    each word's gesture class: the class of the trigger phrase it lies in, or NO_GESTURE."""
    utterances, labels = [], []
    for recording in read_corpus(corpus, split):
        words = recording.read_words() or []
        for utterance in split_utterances(words, pause):
            utterances.append([words[i].word for i in utterance])
            labels += [_word_class(recording, words[i].start, words[i].end) for i in utterance]
    if not utterances:
        raise ValueError(f"the {split} split of {corpus} has no transcribed words")
    return utterances, labels


def _word_class(recording: Recording, start: float, end: float) -> str:
    """The gesture class of the trigger phrase a word lies in (by its midpoint), or NO_GESTURE."""
    middle = (start + end) / 2
    for gesture in recording.gestures or ():
        if gesture.phrase_span[0] <= middle <= gesture.phrase_span[1]:
            return gesture.gesture
    return NO_GESTURE


def featurizer_key(featurizer: SpeechFeaturizer) -> str:
    """A hash of everything that changes the featurizer's output."""
    digest = hashlib.sha256()
    manifest = getattr(featurizer.text_encoder, "manifest", None)
    digest.update(json.dumps({"rate": featurizer.rate, "fps": featurizer.fps, "pause": featurizer.pause,
                              **({} if featurizer.front_end == DEFAULT_FRONT_END else {"front_end": featurizer.front_end}),
                              "encoder": manifest}, sort_keys=True, default=str).encode())
    if featurizer.pca is not None:
        for array in (featurizer.pca.mean, featurizer.pca.components):
            digest.update(np.ascontiguousarray(array, dtype=np.float64).tobytes())
    return digest.hexdigest()[:16]


def recording_features(recording: Recording, featurizer: SpeechFeaturizer,
                       key: str | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(features [T, 59] float32, mode [T] int64, mode_time [T] float32), from the cache when fresh."""
    key = key or featurizer_key(featurizer)
    cache = recording.audio_path.with_suffix(".features.npz")
    if cache.is_file():
        with np.load(cache, allow_pickle=False) as data:
            if str(data["key"]) == key:
                return data["features"], data["mode"], data["mode_time"]
    computed = featurizer.compute(recording.read_audio(featurizer.rate), recording.read_words())
    features = computed.features.astype(np.float32)
    mode = computed.mode.astype(np.int64)
    mode_time = computed.mode_time.astype(np.float32)
    np.savez(cache, key=np.array(key), features=features, mode=mode, mode_time=mode_time)
    return features, mode, mode_time


def recording_audio_variants(recording: Recording, featurizer: SpeechFeaturizer, count: int,
                             key: str | None = None) -> np.ndarray:
    """[count, T, 27] float16: the audio columns of `count` variants of the recording's speech, each
    drawn from a generator seeded by the recording's id and the variant's number; cached."""
    key = f"{key or featurizer_key(featurizer)}-variants"
    cache = recording.audio_path.with_suffix(".variants.npz")
    if cache.is_file():
        with np.load(cache, allow_pickle=False) as data:
            if str(data["key"]) == key and len(data["audio"]) >= count:
                return data["audio"][:count]
    audio = recording.read_audio(featurizer.rate)
    seed = zlib.crc32(recording.id.encode())
    columns = np.stack([featurizer.audio_columns(recording_variant(audio, featurizer.rate,
                                                                   np.random.default_rng([seed, k])))
                        for k in range(count)]).astype(np.float16)
    np.savez(cache, key=np.array(key), audio=columns)
    return columns


def motion_sixd(bvh: BVH) -> np.ndarray:
    """6D local rotations of every joint [F, J*6] float32 at the BVH's frame rate."""
    rotations = bvh.rotations()  # [F, J, 3, 3]
    return matrix_to_sixd(rotations).reshape(len(rotations), -1).astype(np.float32)


def gesture_mask(recording: Recording, num_frames: int, fps: int) -> np.ndarray:
    """[num_frames] bool: inside one of the recording's labelled gesture clips (its stroke where the
    clip is not labelled); all False without labels."""
    mask = np.zeros(num_frames, dtype=bool)
    for gesture in recording.gesture_frames(num_frames, fps) or ():
        first, stop = gesture.clip or gesture.stroke
        mask[first:stop] = True
    return mask


def tag_frames(recording: Recording, words: list[Word], num_frames: int, fps: int) -> np.ndarray:
    """[num_frames] int8: the frames of the first word of each labelled trigger phrase (by the word's
    midpoint) hold the phrase's class, an index of GESTURE_CLASSES; the others, and every frame of a
    phrase whose class is not one of them, hold -1."""
    tags = np.full(num_frames, -1, dtype=np.int8)
    for gesture in recording.gestures or ():
        if gesture.gesture not in GESTURE_CLASSES:
            continue
        inside = [w for w in words if gesture.phrase_span[0] <= (w.start + w.end) / 2 <= gesture.phrase_span[1]]
        if inside:
            first = min(inside, key=lambda w: w.start)
            start, stop = frame_span(first.start, first.end, fps, num_frames)
            tags[start:stop] = GESTURE_CLASSES.index(gesture.gesture)
    return tags


def training_window_starts(num_frames: int, length: int, hop: int) -> list[int]:
    """Starts of full training windows of `length` frames every `hop` frames, plus one flush with the
    end so the tail is not lost; none for a shorter recording. (Decoding windows, which overlap by a
    seed and may end short, are runtime.decoding.decoding_window_starts.)"""
    if num_frames < length:
        return []
    starts = list(range(0, num_frames - length + 1, hop))
    if starts[-1] != num_frames - length:
        starts.append(num_frames - length)
    return starts


def training_windows(corpus: str | Path, split: str, featurizer: SpeechFeaturizer,
                     length: int = DEFAULT_LENGTH, hop: int = DEFAULT_HOP,
                     progress: bool = True, audio_variants: int = 0) -> TrainingWindows:
    """Every window of a split, with `audio_variants` variants of its audio columns. A recording
    shorter than one window gives none."""
    key = featurizer_key(featurizer)
    recordings = read_corpus(corpus, split)
    if not recordings:
        raise FileNotFoundError(f"no recordings in the {split} split of {corpus}")
    speech, mode, mode_time, motion, gesture, tags, ids, starts, variants = [], [], [], [], [], [], [], [], []
    skeleton = None
    for recording in tqdm(recordings, desc=f"windows {split}", unit="rec", disable=not progress):
        features, modes, times = recording_features(recording, featurizer, key)
        varied = recording_audio_variants(recording, featurizer, audio_variants, key) if audio_variants else None
        bvh = recording.read_motion(featurizer.fps)
        if skeleton is None:
            skeleton = bvh.skeleton
        elif bvh.skeleton.names != skeleton.names:
            raise ValueError(f"{recording.motion_path}: its skeleton differs from the first recording's")
        sixd = motion_sixd(bvh)
        frames = min(len(features), len(sixd))  # a GENEA BVH may end a frame before its audio
        in_gesture = gesture_mask(recording, frames, featurizer.fps)
        tagged = tag_frames(recording, recording.read_words() or [], frames, featurizer.fps)
        for start in training_window_starts(frames, length, hop):
            stop = start + length
            speech.append(features[start:stop])
            mode.append(modes[start:stop])
            mode_time.append(times[start:stop])
            motion.append(sixd[start:stop])
            gesture.append(in_gesture[start:stop])
            tags.append(tagged[start:stop])
            if varied is not None:
                variants.append(varied[:, start:stop])
            ids.append(recording.id)
            starts.append(start)
    joints = skeleton.num_joints
    return TrainingWindows(
        speech=np.stack(speech) if speech else np.zeros((0, length, SPEECH_DIM), np.float32),
        mode=np.stack(mode) if mode else np.zeros((0, length), np.int64),
        mode_time=np.stack(mode_time) if mode_time else np.zeros((0, length), np.float32),
        motion=np.stack(motion) if motion else np.zeros((0, length, joints * 6), np.float32),
        joint_names=skeleton.names, parents=skeleton.parents.astype(np.int64), fps=featurizer.fps,
        recording_ids=tuple(ids), starts=np.array(starts, dtype=np.int64),
        gesture=np.stack(gesture) if gesture else np.zeros((0, length), bool),
        tag_class=np.stack(tags) if tags else np.zeros((0, length), np.int8),
        audio_variants=(np.stack(variants, axis=1) if variants else np.zeros((audio_variants, 0, length, N_MELS), np.float16))
        if audio_variants else None,
    )
