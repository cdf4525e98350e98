"""Training windows as a torch Dataset, and the input corruptions used in training."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import torch
from torch.utils.data import Dataset

from bodyformer.constants import N_MELS
from bodyformer.motion.mirror import Mirror
from bodyformer.speech.mel import MEL_POWER_FLOOR
from bodyformer.data.windows import NormalisationStats, TrainingWindows, normalisation_stats


def stats_to_tensors(stats: NormalisationStats) -> dict[str, torch.Tensor]:
    """The normalisation statistics as a checkpoint stores them."""
    return {name: torch.as_tensor(np.asarray(getattr(stats, name), dtype=np.float32))
            for name in ("speech_mean", "speech_std", "motion_mean", "motion_std")}


class WindowDataset(Dataset):
    """Normalised windows: speech [N,T,59], mode [N,T] int, mode_time [N,T], motion [N,T,6J], and
    gesture [N,T] bool (inside a labelled gesture clip). With `draw_partners` set (TrainConfig.style_dims),
    each item also carries a partner window of the same recording, drawn afresh each time
    (`partner_motion`, `partner_mode`, `partner_mode_time`): what the recording keeps throughout (its
    style, its posture) but not what this window does. Off, no draw touches torch's random stream, so
    a recipe without a style latent trains as it did before partners existed. With `varied_audio` > 0
    (TrainConfig.varied_audio) and `audio_variants` [K,N,T,27] given, that share of items hears its
    audio columns through one of the K recording variants (data.recording_variants), drawn afresh."""

    def __init__(self, speech: np.ndarray, mode: np.ndarray, mode_time: np.ndarray, motion: np.ndarray,
                 gesture: np.ndarray, stats: NormalisationStats, partners: list[np.ndarray] | None = None,
                 audio_variants: np.ndarray | None = None, tag_class: np.ndarray | None = None,
                 mirror: Mirror | None = None):
        self.speech = torch.as_tensor((speech - stats.speech_mean) / stats.speech_std, dtype=torch.float32)
        self.audio_variants = None if audio_variants is None else torch.as_tensor(
            (audio_variants.astype(np.float32) - stats.speech_mean[:N_MELS]) / stats.speech_std[:N_MELS])
        self.mode = torch.as_tensor(mode, dtype=torch.long)
        self.mode_time = torch.as_tensor(mode_time, dtype=torch.float32)
        self.motion = torch.as_tensor((motion - stats.motion_mean) / stats.motion_std, dtype=torch.float32)
        self.gesture = torch.as_tensor(gesture, dtype=torch.bool)
        self.tag_class = torch.as_tensor(np.full(mode.shape, -1, np.int8) if tag_class is None else tag_class,
                                         dtype=torch.long)  # [N,T], see data.windows.TrainingWindows
        self.partners = partners  # [N] arrays of window indices (recording_partners); needed to draw
        self.draw_partners = False
        self.varied_audio = 0.0
        self.mirrored = 0.0  # TrainConfig.mirrored: needs `mirror`
        if mirror is not None:  # the mirror in normalised 6D: x' = (signs * (x std + mean)[source] - mean) / std
            source, signs = mirror.sixd()
            self.mirror_source = torch.as_tensor(source)
            self.mirror_signs = torch.as_tensor(signs.reshape(-1), dtype=torch.float32)
            self.motion_mean = torch.as_tensor(stats.motion_mean, dtype=torch.float32)
            self.motion_std = torch.as_tensor(stats.motion_std, dtype=torch.float32)
        self.mirror = mirror

    def __len__(self) -> int:
        return self.speech.shape[0]

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        item = {"speech": self.speech[i], "mode": self.mode[i], "mode_time": self.mode_time[i],
                "motion": self.motion[i], "gesture": self.gesture[i], "tag_class": self.tag_class[i]}
        if self.varied_audio > 0 and torch.rand(()).item() < self.varied_audio:
            k = int(torch.randint(len(self.audio_variants), ()).item())
            item["speech"] = torch.cat([self.audio_variants[k, i], self.speech[i, :, N_MELS:]], dim=-1)
        mirrored = self.mirrored > 0 and torch.rand(()).item() < self.mirrored
        if mirrored:
            item["motion"] = self.mirrored_motion(item["motion"])
        if not self.draw_partners:
            return item
        choices = self.partners[i]
        j = int(choices[torch.randint(len(choices), ()).item()])
        # a mirrored window's partner is mirrored too: which hand a speaker favours is part of the manner
        partner = self.mirrored_motion(self.motion[j]) if mirrored else self.motion[j]
        return item | {"partner_motion": partner, "partner_mode": self.mode[j], "partner_mode_time": self.mode_time[j]}

    def mirrored_motion(self, motion: torch.Tensor) -> torch.Tensor:
        """Normalised motion [..., T, 6J] mirrored left for right (motion.mirror)."""
        raw = (motion * self.motion_std + self.motion_mean).unflatten(-1, (-1, 6))  # [..., T, J, 6]
        mirrored = raw[..., self.mirror_source, :].flatten(-2) * self.mirror_signs
        return (mirrored - self.motion_mean) / self.motion_std


def recording_partners(recording_ids: tuple[str, ...], starts: np.ndarray, length: int) -> list[np.ndarray]:
    """For each window, the other windows of its recording that do not overlap it; where every other
    window overlaps it, those; in a recording of one window, the window itself."""
    ids, starts = np.asarray(recording_ids), np.asarray(starts)
    partners = []
    for i in range(len(ids)):
        others = np.flatnonzero((ids == ids[i]) & (np.arange(len(ids)) != i))
        clear = others[np.abs(starts[others] - starts[i]) >= length]
        partners.append(clear if len(clear) else others if len(others) else np.array([i]))
    return partners


def corrupt_frames(x: torch.Tensor, ratio: float, noise_ratio: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Masked modelling input (sec. 3.4): `ratio` of the frames of x [B,T,C] are changed, `noise_ratio`
    of those to N(0,1) noise and the rest to zero. Returns (changed x, changed frames [B,T] bool)."""
    B, T, _ = x.shape
    changed = torch.rand(B, T, device=x.device) < ratio
    noisy = changed & (torch.rand(B, T, device=x.device) < noise_ratio)
    x = torch.where(changed.unsqueeze(-1), torch.zeros_like(x), x)
    x = torch.where(noisy.unsqueeze(-1), torch.randn_like(x), x)
    return x, changed


def _random_spans(B: int, T: int, max_fraction: float, device: torch.device) -> torch.Tensor:
    """A run of 0..max_fraction*T consecutive frames per row, at a random start: [B,T] bool."""
    length = (torch.rand(B, device=device) * max_fraction * T).long()  # [B]
    start = (torch.rand(B, device=device) * (T - length + 1)).long()  # [B]
    t = torch.arange(T, device=device)
    return (t >= start[:, None]) & (t < (start + length)[:, None])  # [B,T]


def spec_augment(speech: torch.Tensor, max_fraction: float) -> torch.Tensor:
    """Zero a random run of consecutive frames of the audio columns and, independently, of the word
    columns (sec. 3.5). speech [B,T,59] -> [B,T,59]."""
    B, T, C = speech.shape
    audio = _random_spans(B, T, max_fraction, speech.device).unsqueeze(-1)  # [B,T,1]
    words = _random_spans(B, T, max_fraction, speech.device).unsqueeze(-1)
    column_is_audio = torch.arange(C, device=speech.device) < N_MELS  # [C]
    drop = torch.where(column_is_audio, audio, words)  # [B,T,C]
    return speech.masked_fill(drop, 0.0)


def drop_words(speech: torch.Tensor, p: float, no_words: torch.Tensor) -> torch.Tensor:
    """Whole windows of speech [B,T,59] with probability p lose their word columns: they become
    `no_words` [32], the normalised value of the zero vector a request without word timings gets,
    so the model learns to gesture from the voice alone."""
    dropped = torch.rand(speech.shape[0], 1, 1, device=speech.device) < p  # [B,1,1]
    words = torch.where(dropped, no_words.expand_as(speech[..., N_MELS:]), speech[..., N_MELS:])
    return torch.cat([speech[..., :N_MELS], words], dim=-1)


def vary_recording(mel: torch.Tensor, p: float) -> torch.Tensor:
    """Whole windows of log-mel power mel [B,T,27] (natural log, not normalised) with probability p
    sound as if recorded elsewhere: a gain of -4 to +2 nats (about -17 to +9 dB), a spectral tilt of
    up to +-1 nat across the bands, for half of them a telephone band limit (the bands above a random
    cutoff at the power floor), and for half a noise floor under everything (a room rather than
    digital silence). The demo corpus's espeak-ng speech is loud, clean and full band; real voices
    arriving without words are often none of these (a telephone recording: 3 nats quieter, nothing
    above band 20), and the model then took them for silence."""
    B, T, C = mel.shape
    chosen = (torch.rand(B, 1, 1, device=mel.device) < p).to(mel.dtype)  # [B,1,1]
    bands = torch.linspace(-1.0, 1.0, C, device=mel.device)  # [C]
    gain = torch.empty(B, 1, 1, device=mel.device).uniform_(-4.0, 2.0)
    tilt = torch.empty(B, 1, 1, device=mel.device).uniform_(-1.0, 1.0) * bands
    varied = mel + gain + tilt
    cutoff = torch.randint(14, C, (B, 1, 1), device=mel.device)
    limited = (torch.rand(B, 1, 1, device=mel.device) < 0.5) & (torch.arange(C, device=mel.device) >= cutoff)
    varied = torch.where(limited, torch.full_like(varied, math.log(MEL_POWER_FLOOR)), varied)
    noise = torch.empty(B, 1, 1, device=mel.device).uniform_(-12.0, -8.0) + 0.5 * torch.randn(B, T, C, device=mel.device)
    noisy = torch.rand(B, 1, 1, device=mel.device) < 0.5
    varied = torch.where(noisy, torch.logaddexp(varied, noise), varied)
    varied = varied.clamp(min=math.log(MEL_POWER_FLOOR))
    return chosen * varied + (1 - chosen) * mel


def shorten_windows(batch: dict[str, torch.Tensor], frames: int) -> dict[str, torch.Tensor]:
    """The batch with every per-frame tensor [B,T,...] cut to `frames` consecutive frames, each window
    at its own random offset; the style partners' tensors (`partner_*`) stay whole, as they describe
    the recording's manner, not the frames decoded."""
    B, T = batch["motion"].shape[:2]
    if not 0 < frames <= T:
        raise ValueError(f"a window of {frames} frames cannot be cut from windows of {T}")
    offsets = torch.randint(0, T - frames + 1, (B, 1), device=batch["motion"].device)
    index = offsets + torch.arange(frames, device=offsets.device)  # [B,frames]

    def cut(x: torch.Tensor) -> torch.Tensor:
        return x.gather(1, index.view(B, frames, *([1] * (x.dim() - 2))).expand(B, frames, *x.shape[2:]))

    return {k: v if k.startswith("partner_") else cut(v) for k, v in batch.items()}


def tag_words(speech: torch.Tensor, tag_class: torch.Tensor, p: float, tag_vectors: torch.Tensor) -> torch.Tensor:
    """speech [B,T,59] with, in `p` of the windows, the word columns of every tagged frame (tag_class
    [B,T] >= 0) replaced by its class's tag vector (`tag_vectors` [C,32], normalised): the gesture tags
    of speech.gesture_tags, dropped in and out, so the model learns the class's direction as a cue and
    still hears the phrase's own words in the other windows."""
    tagged = (tag_class >= 0) & (torch.rand(tag_class.shape[0], 1, device=speech.device) < p)  # [B,T]
    words = torch.where(tagged.unsqueeze(-1), tag_vectors[tag_class.clamp(min=0)], speech[..., N_MELS:])
    return torch.cat([speech[..., :N_MELS], words], dim=-1)


def frame_dropout(poses: torch.Tensor, p: float) -> torch.Tensor:
    """Zero whole frames of the decoder's pose inputs [B,T,6J] with probability p (no rescaling:
    a zero frame is the mean pose, a missing-input signal rather than a scaled one)."""
    B, T, _ = poses.shape
    keep = torch.rand(B, T, 1, device=poses.device) >= p
    return poses * keep


@dataclass
class TrainingData:
    train: WindowDataset
    val: WindowDataset
    stats: NormalisationStats  # of the training windows
    joint_names: list[str]
    parents: list[int]
    fps: int


def _select(windows: TrainingWindows, keep: np.ndarray) -> TrainingWindows:
    return replace(windows, speech=windows.speech[keep], mode=windows.mode[keep], mode_time=windows.mode_time[keep],
                   motion=windows.motion[keep], gesture=windows.gesture[keep],
                   tag_class=windows.tag_class[keep], recording_ids=tuple(np.asarray(windows.recording_ids)[keep]),
                   starts=windows.starts[keep],
                   audio_variants=None if windows.audio_variants is None else windows.audio_variants[:, keep])


def _dataset(windows: TrainingWindows, stats: NormalisationStats, mirror: Mirror | None) -> WindowDataset:
    partners = recording_partners(windows.recording_ids, windows.starts, windows.motion.shape[1])
    return WindowDataset(windows.speech, windows.mode, windows.mode_time, windows.motion, windows.gesture, stats,
                         partners, windows.audio_variants, windows.tag_class, mirror)


def training_data(train: TrainingWindows, val: TrainingWindows | None = None, val_fraction: float = 0.1,
                  seed: int = 0, mirror: Mirror | None = None) -> TrainingData:
    """Normalised datasets from the data layer's windows, with statistics of the training windows.
    Without a validation split, whole recordings are held out, so none is on both sides. `mirror`: the
    skeleton's, for TrainConfig.mirrored."""
    if val is None:
        ids = np.asarray(train.recording_ids)
        names = np.unique(ids)
        held = np.random.default_rng(seed).permutation(names)[:int(round(val_fraction * len(names)))]
        if len(names) > 1 and len(held) == 0:
            held = names[:1]
        is_val = np.isin(ids, held)
        train, val = _select(train, ~is_val), _select(train, is_val)
    if tuple(val.joint_names) != tuple(train.joint_names):
        raise ValueError("the validation windows have another skeleton than the training windows")
    stats = normalisation_stats(train)
    return TrainingData(train=_dataset(train, stats, mirror), val=_dataset(val, stats, mirror), stats=stats,
                        joint_names=list(train.joint_names), parents=[int(p) for p in train.parents],
                        fps=int(train.fps))
