"""What the model hears of the log-mel: as computed ("log-mel"), or with the recording's level and
noise floor taken out as it goes ("level-normalised").

A real recording differs from the demo corpus's espeak-ng speech in ways the gestures should not
care about: it is louder or quieter, and its pauses hold a room, a microphone's hiss or a codec's
noise instead of digital silence. A model trained on raw log-mel took a noise floor for speech
that never pauses, and a loud voice for another kind of sound (issue 39's probes). The
"level-normalised" front-end removes both, causally, so a live stream computes each frame's value
once, as the frame completes, and gets what a whole clip gets:

- a noise floor per band: the minimum over the last `NOISE_WINDOW_FRAMES` of the band's power,
  smoothed over a few frames first (a 50 ms band power is a noisy estimate, and its minimum alone
  would sit far below the noise's mean), times `NOISE_OVERSUBTRACTION`, is subtracted from the power;
- a speech level: the frame energy of speech-like frames (well above the noise and above digital
  silence), followed fast upwards and slowly downwards, so it tracks the voice's louder syllables;
- every band is then expressed relative to that level, floored `FLOOR_BELOW_LEVEL` below it: a pause
  is the same floor whatever noise it held, and a voice the same values at any gain.

Before the first speech-like frame every band is at the floor.
"""
from __future__ import annotations

from math import log
from typing import Protocol

import numpy as np

from bodyformer.constants import FRONT_ENDS

NOISE_WINDOW_FRAMES = 50  # 2.5 s at 20 fps: longer than most runs of speech without a gap, shorter than a change of room
NOISE_SMOOTHING = 0.35  # the share of a new frame in the band power the noise floor is tracked on
NOISE_OVERSUBTRACTION = 2.5  # the floor's minimum lies below the noise's mean
SPEECH_ABOVE_NOISE = log(10.0)  # a frame 10 dB above the noise floor's energy may be speech
SILENCE_ENERGY = log(1e-4)  # frame energy below which a frame is digital silence (log-mel floors at 1e-6 a band)
LEVEL_ATTACK = 0.3  # share of a louder speech frame's energy taken into the level
LEVEL_RELEASE_SECONDS = 3.0  # time constant of the level falling to quieter speech
FLOOR_BELOW_LEVEL = log(1e-5)  # 50 dB below the speech level: the value of a pause
KEPT_OF_POWER = 1e-3  # subtraction keeps at least this share of a band's power


class FrontEnd(Protocol):
    """Per-frame state carried through one recording or stream, frame by frame in time order."""

    def push(self, log_mel: np.ndarray) -> np.ndarray: ...  # [t, n_mels] -> [t, n_mels], state moves on

    def peek(self, log_mel: np.ndarray) -> np.ndarray: ...  # the same, state unchanged (a partial last frame)


class LogMel:
    """The log-mel as computed: what every model before the level-normalised front-end heard."""

    def push(self, log_mel: np.ndarray) -> np.ndarray:
        return log_mel

    def peek(self, log_mel: np.ndarray) -> np.ndarray:
        return log_mel


class LevelNormalised:
    """The level-normalised front-end of one recording (see the module docstring)."""

    def __init__(self, n_mels: int, fps: int) -> None:
        self._history = np.full((NOISE_WINDOW_FRAMES, n_mels), np.inf)  # smoothed band powers, a ring
        self._count = 0  # frames pushed so far
        self._smoothed: np.ndarray | None = None  # [n_mels] band power, smoothed over frames
        self._level: float | None = None  # log energy of speech so far; None before any speech
        self._release = 1.0 / (LEVEL_RELEASE_SECONDS * fps)

    def push(self, log_mel: np.ndarray) -> np.ndarray:
        out = np.empty_like(log_mel)
        for i, row in enumerate(log_mel):
            out[i] = self._frame(row)
        return out

    def peek(self, log_mel: np.ndarray) -> np.ndarray:
        saved = self._history.copy(), self._count, self._smoothed, self._level
        try:
            return self.push(log_mel)
        finally:
            self._history, self._count, self._smoothed, self._level = saved

    def _frame(self, row: np.ndarray) -> np.ndarray:
        power = np.exp(row.astype(np.float64))  # [n_mels]
        self._smoothed = power if self._smoothed is None else self._smoothed + NOISE_SMOOTHING * (power - self._smoothed)
        self._history[self._count % NOISE_WINDOW_FRAMES] = self._smoothed
        self._count += 1
        noise = NOISE_OVERSUBTRACTION * self._history.min(axis=0)  # [n_mels]
        energy = log(power.sum())
        if energy > SILENCE_ENERGY and energy > log(noise.sum()) + SPEECH_ABOVE_NOISE:
            if self._level is None:
                self._level = energy
            else:
                rate = LEVEL_ATTACK if energy > self._level else self._release
                self._level += rate * (energy - self._level)
        if self._level is None:
            return np.full(row.shape, FLOOR_BELOW_LEVEL, dtype=row.dtype)
        clean = np.maximum(power - noise, KEPT_OF_POWER * power)
        relative = np.log(clean) - self._level
        return np.maximum(relative, FLOOR_BELOW_LEVEL).astype(row.dtype)


def open_front_end(name: str, n_mels: int, fps: int) -> FrontEnd:
    """A fresh state of the named front-end, for one recording or stream."""
    if name == "log-mel":
        return LogMel()
    if name == "level-normalised":
        return LevelNormalised(n_mels, fps)
    raise ValueError(f"unknown speech front-end {name!r}; known: {', '.join(FRONT_ENDS)}")
