"""Speaking modes per frame (paper, appendix A) and each frame's time since its mode segment began.

An utterance is a run of words whose gaps are shorter than `pause`; it is long-speaking (LS)
when it lasts more than LONG_SPEAKING_SECONDS, else short-speaking (SS). Frames outside every
utterance are not-speaking (NS). An utterance owns the frames whose centres lie in it
(`frame_span`), the same rule that places word vectors on frames.
"""
from __future__ import annotations

import numpy as np

from bodyformer.constants import FPS, LONG_SPEAKING_SECONDS, MODE_LS, MODE_NS, MODE_SS
from bodyformer.speech.mel import frame_span, split_frames
from bodyformer.speech.words import Word

DEFAULT_PAUSE = 0.5  # seconds of silence that end an utterance

# Voice activity: frames loud enough relative to the clip's loudest speech. A run of frames above
# the offset level is speech if it reaches the onset level somewhere (hysteresis), so quiet word
# endings stay attached and isolated low noise does not start speech.
_PEAK_PERCENTILE = 99.5  # the clip's speech level, robust to a few clicks
_FLOOR_PERCENTILE = 10.0  # the clip's background level
_FLOOR_MARGIN_DB = 6.0  # speech must stand this far above the background
_SILENCE_DBFS = -60.0  # frames quieter than this are never speech


def split_utterances(words: list[Word], pause: float = DEFAULT_PAUSE) -> list[list[int]]:
    """Group word indices into utterances: a gap of `pause` seconds or more starts a new one."""
    utterances: list[list[int]] = []
    end = -np.inf
    for index, word in enumerate(words):
        if word.start - end >= pause:
            utterances.append([])
        utterances[-1].append(index)
        end = max(end, word.end)  # an overlapping word may end before the one before it
    return utterances


def speaking_modes(words: list[Word], num_frames: int, fps: int = FPS,
                   pause: float = DEFAULT_PAUSE) -> tuple[np.ndarray, np.ndarray]:
    """Mode [T] int8 and mode_time [T] float32 from word timings (sorted, as validate_words checks)."""
    segments = []
    for utterance in split_utterances(words, pause):
        start, end = words[utterance[0]].start, max(words[index].end for index in utterance)
        segments.append((*frame_span(start, end, fps, num_frames), end - start))
    return _label(segments, num_frames)


def voice_activity_modes(audio: np.ndarray, rate: int, num_frames: int, fps: int = FPS,
                         pause: float = DEFAULT_PAUSE, onset_db: float = 20.0,
                         offset_db: float = 30.0) -> tuple[np.ndarray, np.ndarray]:
    """Mode [T] int8 and mode_time [T] float32 for audio without word timings (energy VAD).

    A frame is voiced when its level is within `offset_db` of the clip's speech level, inside a
    run that comes within `onset_db` of it somewhere; voiced runs less than `pause` apart merge.
    """
    framed = split_frames(audio, rate, fps)[:num_frames]  # [T, hop]
    level = 10 * np.log10(np.mean(framed.astype(np.float64) ** 2, axis=1) + 1e-12)  # [T] dBFS
    segments = []
    if len(level) and np.percentile(level, _PEAK_PERCENTILE) > _SILENCE_DBFS:
        peak, floor = np.percentile(level, [_PEAK_PERCENTILE, _FLOOR_PERCENTILE])
        low = max(peak - offset_db, floor + _FLOOR_MARGIN_DB, _SILENCE_DBFS)
        high = max(peak - onset_db, low)
        voiced = [(a, b) for a, b in _runs(level > low) if (level[a:b] > high).any()]
        merged: list[tuple[int, int]] = []
        for a, b in voiced:
            if merged and (a - merged[-1][1]) / fps < pause:
                merged[-1] = (merged[-1][0], b)
            else:
                merged.append((a, b))
        segments = [(a, b, (b - a) / fps) for a, b in merged]
    return _label(segments, num_frames)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """The [start, stop) index ranges where a boolean mask is True."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist()))


def _label(segments: list[tuple[int, int, float]], num_frames: int) -> tuple[np.ndarray, np.ndarray]:
    """Mode and mode_time from speech segments (first frame, stop frame, seconds), in time order."""
    mode = np.full(num_frames, MODE_NS, dtype=np.int8)
    begins = np.zeros(num_frames, dtype=bool)  # frames that open a mode segment
    begins[:1] = True
    for first, stop, seconds in segments:
        if first >= stop:
            continue  # an utterance clipped away at the end of the audio
        mode[first:stop] = MODE_LS if seconds > LONG_SPEAKING_SECONDS else MODE_SS
        begins[first] = True
        begins[stop:stop + 1] = True  # the silence after it, if any
    frame = np.arange(num_frames)
    segment_start = np.maximum.accumulate(np.where(begins, frame, 0))
    return mode, (frame - segment_start).astype(np.float32)
