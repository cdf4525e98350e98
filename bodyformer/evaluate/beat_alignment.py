"""Beat alignment, "BC" as BEAT (Liu et al., ECCV 2022) and EMAGE (CVPR 2024) compute it: do the
hands pause on the speech's onsets?

    BC = mean over audio onsets t_a of exp(-d(t_a)^2 / (2 sigma^2)),  sigma = 0.1 s,

with d(t_a) the time from the onset to the nearest kinematic beat, a local minimum of hand speed.
1 means a beat on every onset; motion without a single beat scores 0. Every choice is fixed here:

- Onsets: speech.onsets.audio_onsets, librosa's onset detector on the audio at 16 kHz (spectral
  flux of a 40-band mel spectrogram, 32 ms FFT, 10 ms hop; librosa's peak picking at that hop,
  with at least 0.1 s, one sigma, between onsets; its parameters are written out there).
- Hand speed: the speed (cm/s) of each hand (evaluate.holds.HAND_NAMES) between consecutive
  frames, sample t timed at (t + 0.5) / fps, the middle of the two frames.
- Beats: local minima of either hand's speed whose prominence (scipy.signal.find_peaks on the
  negated speed: how far the speed rises on both sides before it falls lower again), looked for
  within 0.5 s on each side, is at least 5 cm/s. BEAT keeps only minima where the joint moves
  faster than a threshold; a prominence says the same of the minimum's neighbourhood, so jitter
  in a held pose is no beat, and still hands score 0.
- The control: the same motion against another recording's onsets (a derangement: recording i
  takes recording i + 1's, the last the first's), that audio looped to the motion's length. BC
  rewards any motion with many minima (random beats at the capture's rate score about 0.5), so
  a score means something only above its control.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks

from bodyformer.constants import FPS
from bodyformer.evaluate.ground_truth import EvaluationRecording
from bodyformer.evaluate.holds import hand_speed

SIGMA_S = 0.1
BEAT_PROMINENCE_CM_PER_S = 5.0
BEAT_WINDOW_S = 0.5


@dataclass(frozen=True)
class BeatAlignment:
    score: float  # BC of the motion against its own audio
    control: float  # BC of the same motion against another recording's audio; nan with one recording


def motion_beats(speed: np.ndarray, fps: int = FPS) -> np.ndarray:
    """Sorted times (s) of the beats of hand speeds [T-1, H] (cm/s, from `hand_speed`): minima of
    any hand's speed with a prominence of BEAT_PROMINENCE_CM_PER_S within BEAT_WINDOW_S."""
    window = 2 * round(BEAT_WINDOW_S * fps) + 1
    minima = [find_peaks(-speed[:, hand], prominence=BEAT_PROMINENCE_CM_PER_S, wlen=window)[0]
              for hand in range(speed.shape[1])]
    return np.sort((np.concatenate(minima) + 0.5) / fps)


def beat_alignment(onsets: np.ndarray, beats: np.ndarray, sigma: float = SIGMA_S) -> float:
    """BC: the mean over `onsets` (s) of exp(-d^2 / 2 sigma^2), d the time to the nearest of `beats`
    (s); 0 without beats, nan without onsets (nothing to align to)."""
    onsets, beats = np.asarray(onsets, dtype=np.float64), np.asarray(beats, dtype=np.float64)
    if onsets.size == 0:
        return float("nan")
    if beats.size == 0:
        return 0.0
    distance = np.abs(onsets[:, None] - beats[None, :]).min(axis=1)  # [K]
    return float(np.exp(-distance ** 2 / (2 * sigma ** 2)).mean())


def looped(onsets: np.ndarray, period: float, duration: float) -> np.ndarray:
    """The onsets of audio `period` s long, repeated back to back over `duration` s (the control's
    other audio, made as long as the motion it is scored against)."""
    repeats = max(int(np.ceil(duration / period)), 1)
    times = (np.asarray(onsets, dtype=np.float64)[None] + period * np.arange(repeats)[:, None]).ravel()
    return times[times < duration]


def recording_beat_scores(beats: list[list[np.ndarray]], onsets: list[np.ndarray],
                          durations: list[float]) -> list[BeatAlignment]:
    """Per recording i: the BC of its motions (beats[i], the beats of each of its samples; none: nan)
    against its own onsets, and the control: against recording i + 1's onsets (the last recording
    takes the first's), looped to recording i's duration (s). Each is the mean over the recording's
    samples; the control is nan for a single recording."""
    n = len(beats)
    return [BeatAlignment(
        score=_mean([beat_alignment(onsets[i], b) for b in beats[i]]),
        control=_mean([beat_alignment(looped(onsets[(i + 1) % n], durations[(i + 1) % n], durations[i]), b)
                       for b in beats[i]]) if n > 1 else float("nan"))
        for i in range(n)]


def beat_scores(beats: list[list[np.ndarray]], onsets: list[np.ndarray], durations: list[float]) -> BeatAlignment:
    """`recording_beat_scores` averaged over recordings."""
    per_recording = recording_beat_scores(beats, onsets, durations)
    return BeatAlignment(score=_mean([r.score for r in per_recording]),
                         control=_mean([r.control for r in per_recording]))


def beat_figures(samples: dict[str, np.ndarray], recordings: list[EvaluationRecording]) -> BeatAlignment:
    """`beat_scores` of positions [N, T, J, 3] per recording id, against each recording's onsets."""
    beats = [[motion_beats(speed) for speed in hand_speed(samples[r.id], r.skeleton)] for r in recordings]
    return beat_scores(beats, [r.onsets for r in recordings], [r.num_frames / FPS for r in recordings])


def _mean(values: list[float]) -> float:
    finite = [v for v in values if not np.isnan(v)]
    return float(np.mean(finite)) if finite else float("nan")
