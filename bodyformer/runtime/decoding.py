"""Windowed decoding, for whole clips and live streams alike.

Audio longer than the window is decoded in windows that overlap by `seed_frames`: each window
re-encodes its own speech, and the decoder is fed the previous window's poses over the start of the
overlap (teacher forcing), so it continues the motion instead of starting over. eta stays the same
across windows. The two modes differ in how the new window takes over:

- `ClipDecoder` (a whole clip, all its speech known): teacher-forced over the first half of the
  overlap; over the second half the output fades linearly from the previous window's poses to the
  new window's, so the small jump where the decoder takes over is spread out. A window's last
  `seed_frames // 2` frames wait for the next window's crossfade. After the overlap, the jump at its
  last teacher-forced frame fades out too, as a live take-over's does: clips have done both since
  live decoding came in (issue 15), and the shipped models' figures were measured so.
- `LiveDecoder` (a live stream, speech arriving): it cannot hold each window's last frames back for
  a crossfade (0.75 s of every 13.5 at 20 fps), so the next window is teacher-forced over the whole
  overlap, takes over where the previous one ends, and its jump there fades out over the next
  `seed_frames // 2` frames (an offset decaying over as many frames: inertialization). A frame is
  decoded once `lookahead` more have arrived, and the window is re-encoded over what has arrived
  whenever the frame about to be decoded would otherwise hear less than that; the decoder continues
  its cache across those re-encodings (Stepper.set_memory). A model trained for it (the manifest's
  `encoder_context_frames`, issue 43) decodes a live stream in windows that short, so a re-encoding
  costs the same at any point of a stream however long the model's own window is. A stream that has
  fallen behind skips to the present (`LiveDecoder.skip_to`): the frames up to it are neither decoded
  nor sent, and a window begins there as at any take-over, over the last pose sent held still.

A generation may start from a `Prefix` (runtime.direction's continuation: the last frames of an
earlier answer): the first window then begins that many frames before frame 0, over the prefix's
own speech inputs, teacher-forced over all of them as a live take-over is, and its jump faded out
the same way; the prefix's frames are never yielded.

Both decode through a runtime.stepping.Stepper and yield (first frame, normalised poses [N,t,6J]) for
frames that are final, at most `chunk_frames` at a time.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
import onnxruntime as ort

from bodyformer.runtime.stepping import Stepper

# (start, stop) -> the encoder's inputs for frames [start, stop): normalised speech [1,t,S],
# mode [1,t] int64, mode_time [1,t] float32
WindowInputs = Callable[[int, int], tuple[np.ndarray, np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class Prefix:
    """Frames decoded before frame 0 (a continuation's): their poses and the encoder's inputs for them."""

    poses: np.ndarray  # [N,K,P] normalised
    speech: np.ndarray  # [1,K,S] normalised
    mode: np.ndarray  # [1,K] int64
    mode_time: np.ndarray  # [1,K] float32

    @property
    def frames(self) -> int:
        return self.poses.shape[1]


def decoding_window_starts(num_frames: int, window: int, seed_frames: int) -> list[int]:
    """First frame of each decoding window: windows of `window` frames, each overlapping the one
    before by `seed_frames`, until one reaches the end; the last may be shorter (unlike
    data.windows.training_window_starts, whose windows are all full)."""
    starts, hop = [0], window - seed_frames
    while starts[-1] + window < num_frames:
        starts.append(starts[-1] + hop)
    return starts


class WindowedDecoder:
    """What both modes share: one generation's poses, windows and encodings, decoded through a Stepper."""

    def __init__(self, encoder: ort.InferenceSession, decoder: Stepper, eta: np.ndarray, inputs: WindowInputs,
                 window: int, seed_frames: int, chunk_frames: int, forced: int, prefix: Prefix | None = None) -> None:
        """`forced`: the frames at the start of the overlap fed as already sent; the rest crossfade.
        `prefix`: frames the generation continues from (see the module docstring)."""
        self._encoder, self._decoder, self._eta, self._inputs = encoder, decoder, eta, inputs
        self.window, self.seed_frames, self.chunk_frames = window, seed_frames, chunk_frames
        self._blend = seed_frames // 2  # frames of a fade
        self._forced = forced
        self._poses = np.zeros((len(eta), window, decoder.prev_pose.shape[1]), np.float32)  # [N,W,P]: this window's
        self._offset = np.zeros_like(self._poses[:, 0])  # sent minus the new window's own last forced pose
        self._prefix = prefix
        lead = 0 if prefix is None else prefix.frames
        if prefix is not None:
            if not 0 < lead < window:
                raise ValueError(f"a prefix of {lead} frames does not fit a window of {window}")
            self._poses[:, :lead] = prefix.poses
        self._lead = lead  # the first window starts this many frames before frame 0
        # the current window's frames fed as already sent, then crossfaded, then with the jump fading out
        self._force_end = self._cross_end = self._fade_end = 0
        self.start = -lead  # the current window's first frame
        self.frame = -lead  # the next frame to decode
        self.emitted = 0  # frames handed out so far
        self._encoded = 0  # the current encoding covers frames [start, _encoded)
        self._mode = self._mode_time = np.zeros((1, 0))

    def close(self) -> None:
        """The generation is over (finished or abandoned)."""
        self._decoder.release()

    def _begin_window(self, start: int, encodable: int, held: np.ndarray | None = None) -> None:
        """Move to the window from frame `start` (its overlap with the one before already decoded, or
        to be fed as the pose `held` [N,P] still) and encode its frames below `encodable`."""
        if start > -self._lead:
            hop = start - self.start
            self._poses[:, :self.seed_frames] = self._poses[:, hop:] if held is None else held[:, None]
            self._force_end, self._cross_end = self._forced, self.seed_frames
        else:  # the first window: only a prefix is carried into it
            self._force_end = self._cross_end = self._lead
        self._fade_end = self._cross_end + self._blend if self._cross_end else 0
        self.start = self.frame = start
        self._encode(encodable)
        self._decoder.start(self._cross, self._eta)

    def _encode(self, stop: int) -> None:
        speech, self._mode, self._mode_time = self._inputs(max(self.start, 0), stop)
        if self.start < 0:  # the first window of a generation with a prefix: its frames first
            lead = self._prefix
            speech, self._mode, self._mode_time = (np.concatenate([a[:, self.start + lead.frames:], b], axis=1)
                                                   for a, b in ((lead.speech, speech), (lead.mode, self._mode),
                                                                (lead.mode_time, self._mode_time)))
        self._cross = self._encoder.run(None, {"speech": speech, "mode": self._mode, "mode_time": self._mode_time})
        self._encoded = stop

    def _decode_run(self, stop: int) -> None:
        """Decode the frames up to `stop` as one run of the step decoder."""
        k = self.frame - self.start
        count = stop - self.frame
        self._decoder.run(self._mode[0, k:k + count], self._mode_time[0, k:k + count], self._after_step)

    def _after_step(self, pose: np.ndarray) -> None:
        """The decoder made the current frame's poses [N,6J]: keep them, or the pose already sent."""
        k = self.frame - self.start
        self.frame += 1
        if k < self._force_end:  # a seed frame: feed the pose already sent
            self._offset = self._poses[:, k] - pose
            self._decoder.force(self._poses[:, k])
        elif k < self._cross_end:  # (clips) fade from the previous window's frames
            a = (k - self._force_end + 1) / (self._blend + 1)
            self._poses[:, k] = (1 - a) * self._poses[:, k] + a * pose
        elif k < self._fade_end:  # fade the take-over's jump out
            a = (k - self._cross_end + 1) / (self._blend + 1)
            self._poses[:, k] = pose + (1 - a) * self._offset
        else:
            self._poses[:, k] = pose

    def _flush(self, stop: int) -> Iterator[tuple[int, np.ndarray]]:
        if stop > self.emitted:
            first = self.emitted
            self.emitted = stop
            yield first, self._poses[:, first - self.start:stop - self.start].copy()


class ClipDecoder(WindowedDecoder):
    """A whole clip, each window crossfading into the next (see the module docstring)."""

    def __init__(self, encoder: ort.InferenceSession, decoder: Stepper, eta: np.ndarray, inputs: WindowInputs,
                 window: int, seed_frames: int, chunk_frames: int, prefix: Prefix | None = None) -> None:
        super().__init__(encoder, decoder, eta, inputs, window, seed_frames, chunk_frames,
                         forced=seed_frames - seed_frames // 2, prefix=prefix)

    def decode(self, total: int) -> Iterator[tuple[int, np.ndarray]]:
        """Every frame of a clip of `total` frames, in chunks of at most `chunk_frames`."""
        for start in decoding_window_starts(total + self._lead, self.window, self.seed_frames):
            start -= self._lead
            end = min(start + self.window, total)
            self._begin_window(start, end)
            final = end if end == total else end - self._blend  # the rest waits for the next window's crossfade
            while self.frame < final:
                self._decode_run(min(final, self.emitted + self.chunk_frames))
                yield from self._flush(self.frame)
            if self.frame < end:
                self._decode_run(end)


class LiveDecoder(WindowedDecoder):
    """A live stream, decoded as its speech arrives (see the module docstring)."""

    def __init__(self, encoder: ort.InferenceSession, decoder: Stepper, eta: np.ndarray, inputs: WindowInputs,
                 window: int, seed_frames: int, chunk_frames: int, lookahead: int, prefix: Prefix | None = None,
                 context: int | None = None) -> None:
        """`context`: the frames of a window, if not `window` (the model's)."""
        super().__init__(encoder, decoder, eta, inputs, window if context is None else context, seed_frames,
                         chunk_frames, forced=seed_frames,
                         prefix=prefix)
        self.lookahead = lookahead

    def decode(self, ready: int, available: int, total: int | None) -> Iterator[tuple[int, np.ndarray]]:
        """Decode the frames below `ready`, where `available` frames have speech features and `total`
        is None until the stream has ended; yields the frames that became final."""
        if self._encoded == 0:  # the first window, once there is a frame to decode
            if ready == 0:
                return
            self._begin_window(-self._lead, min(self.window - self._lead, available))
        while True:
            stop = self.start + self.window
            last = total is not None and stop >= total
            end = min(stop, total) if last else stop
            if self.frame == end:
                if last or ready <= stop:  # the stream may yet end here, making this window the last
                    yield from self._flush(end)
                    return
                start = stop - self.seed_frames
                self._begin_window(start, min(start + self.window, available))
                continue
            if self.frame >= ready:
                yield from self._flush(self.frame)
                return
            encodable = min(stop, available)
            if self._encoded < min(encodable, self.frame + 1 + self.lookahead):  # the frame would hear too little
                self._encode(encodable)
                self._decoder.set_memory(self._cross)
            self._decode_run(self._run_end(end, ready, encodable))
            if self.frame - self.emitted == self.chunk_frames or self.frame == end:
                yield from self._flush(self.frame)

    def skip_to(self, frame: int, available: int) -> int:
        """Go on from `frame`, where `available` frames have speech features (a stream that fell behind
        catches up): the frames from the next one to send up to it are neither decoded nor sent, and a
        window begins `seed_frames` before it, teacher-forced over the last pose sent held still, its
        jump faded out as at any take-over. Returns the frames skipped: none before the first frame
        is sent, or where fewer than `seed_frames` would be (decoding them catches up as well)."""
        if self.emitted == 0 or frame - self.emitted < self.seed_frames:
            return 0
        held = self._poses[:, self.emitted - 1 - self.start].copy()  # [N,P]
        skipped, self.emitted = frame - self.emitted, frame
        start = frame - self.seed_frames
        self._begin_window(start, min(start + self.window, available), held)
        return skipped

    def _run_end(self, end: int, ready: int, encodable: int) -> int:
        """Where the run of steps from the current frame stops: at the window's end, the first frame
        not ready, the next chunk to send, or the first frame that would hear less than its lookahead
        from the current encoding when more speech could be encoded."""
        stop = min(end, ready, self.emitted + self.chunk_frames)
        if self._encoded < encodable:
            stop = min(stop, self._encoded - self.lookahead)
        return stop
