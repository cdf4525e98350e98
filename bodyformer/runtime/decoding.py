"""Windowed decoding, for whole clips and live streams alike.

Audio longer than the window is decoded in windows that overlap by `seed_frames`: each window
re-encodes its own speech; the first half of the overlap is fed to the decoder as the previous
window's poses (teacher forcing), so it continues the motion instead of starting over, and over
the second half the output fades linearly from the previous window's poses to the new window's,
so the small jump where the decoder takes over is spread out. eta stays the same across windows.

`WindowedDecoder.decode(ready, available, total)` decodes every frame below `ready` and yields
the frames that are final. A whole clip calls it once with all three equal to its length. A live
stream calls it as audio arrives: `available` frames have speech features, a frame may be decoded
once `lookahead` more have arrived (`ready`), and `total` is known only at the end. The window
is re-encoded over what has arrived whenever the frame about to be decoded would otherwise hear
less than its lookahead, and the decoder continues its cache across those re-encodings
(StepDecoder.set_memory). A clip's window crossfades into the next over the second half of their
overlap; a live stream's does not (it would hold each window's last 0.75 s back): the next window is
teacher-forced over the whole overlap, takes over where the previous one ends, and its jump there
fades out over the next `seed_frames // 2` frames.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator

import numpy as np
import onnxruntime as ort

from bodyformer.runtime.sessions import StepDecoder
from bodyformer.runtime.step_engine import BatchedStepDecoder

# (start, stop) -> the encoder's inputs for frames [start, stop): normalised speech [1,t,S],
# mode [1,t] int64, mode_time [1,t] float32
WindowInputs = Callable[[int, int], tuple[np.ndarray, np.ndarray, np.ndarray]]


def decoding_window_starts(num_frames: int, window: int, seed_frames: int) -> list[int]:
    """First frame of each decoding window: windows of `window` frames, each overlapping the one
    before by `seed_frames`, until one reaches the end; the last may be shorter (unlike
    data.windows.training_window_starts, whose windows are all full)."""
    starts, hop = [0], window - seed_frames
    while starts[-1] + window < num_frames:
        starts.append(starts[-1] + hop)
    return starts


class WindowedDecoder:
    """One generation's decoding state across windows; see the module docstring."""

    def __init__(self, encoder: ort.InferenceSession, decoder: StepDecoder | BatchedStepDecoder, eta: np.ndarray,
                 inputs: WindowInputs, window: int, seed_frames: int, chunk_frames: int,
                 lookahead: int | None = None) -> None:
        self._encoder, self._decoder, self._eta, self._inputs = encoder, decoder, eta, inputs
        self.window, self.seed_frames, self.chunk_frames, self.lookahead = window, seed_frames, chunk_frames, lookahead
        # a live stream cannot hold a window's last frames back for the next window's crossfade (0.75 s of
        # every 13.5 at 20 fps): its overlap is all teacher-forced and the jump where the new window takes
        # over fades out after it instead (an offset decaying over as many frames: inertialization)
        self._crossfade = lookahead is None
        self._blend = seed_frames // 2
        self._forced = seed_frames - self._blend if self._crossfade else seed_frames
        self._poses = np.zeros((len(eta), window, decoder.prev_pose.shape[1]), np.float32)  # [N,W,P]: this window's
        self._offset = np.zeros_like(self._poses[:, 0])  # sent minus the new window's own last overlap pose
        self.start = 0  # the current window's first frame
        self.frame = 0  # the next frame to decode
        self.emitted = 0  # frames handed out so far
        self._encoded = 0  # the current encoding covers frames [start, _encoded)
        self._mode = self._mode_time = np.zeros((1, 0))

    def decode(self, ready: int, available: int, total: int | None) -> Iterator[tuple[int, np.ndarray]]:
        """Decode frames below `ready`; yields (first frame, normalised poses [N,t,6J]) for frames that
        are final, at most `chunk_frames` at a time."""
        while True:
            stop = self.start + self.window
            last = total is not None and stop >= total
            end = min(stop, total) if last else stop
            final = end if last or not self._crossfade else stop - self._blend  # the rest waits for the crossfade
            if self.frame == 0 and self._encoded == 0:
                if ready == 0:
                    return
                self._encode(min(stop, available))
                self._decoder.start(self._cross, self._eta)
            if self.frame == end:
                if last:
                    yield from self._flush(end)
                    return
                if ready <= stop:  # the stream may yet end here, making this window the last
                    yield from self._flush(final)
                    return
                self._next_window(available)
                continue
            if self.frame >= ready:
                yield from self._flush(min(self.frame, final))
                return
            if self.lookahead is not None and self._encoded < min(stop, self.frame + 1 + self.lookahead, available):
                self._encode(min(stop, available))
                self._decoder.set_memory(self._cross)
            self._decode_run(self._run_end(end, final, ready, min(stop, available)))
            if self.frame - self.emitted == self.chunk_frames and self.frame <= final or self.frame == final:
                yield from self._flush(self.frame)

    def close(self) -> None:
        """The generation is over (finished or abandoned)."""
        self._decoder.release()

    def _run_end(self, end: int, final: int, ready: int, encodable: int) -> int:
        """Where the run of steps from the current frame stops: at the window's end, the first frame
        not ready, the next chunk to send, or (live) the first frame that would hear less than its
        lookahead from the current encoding when more audio could be encoded."""
        stop = min(end, ready)
        if self.frame < final:
            stop = min(stop, final, self.emitted + self.chunk_frames)
        if self.lookahead is not None and self._encoded < encodable:
            stop = min(stop, self._encoded - self.lookahead)
        return stop

    def _encode(self, stop: int) -> None:
        speech, self._mode, self._mode_time = self._inputs(self.start, stop)
        self._cross = self._encoder.run(None, {"speech": speech, "mode": self._mode, "mode_time": self._mode_time})
        self._encoded = stop

    def _next_window(self, available: int) -> None:
        hop = self.window - self.seed_frames
        self._poses[:, :self.seed_frames] = self._poses[:, hop:]  # the overlap, already decoded
        self.start += hop
        self.frame = self.start
        self._encode(min(self.start + self.window, available))
        self._decoder.start(self._cross, self._eta)

    def _decode_run(self, stop: int) -> None:
        """Decode the frames up to `stop` as one run of the step decoder."""
        k = self.frame - self.start
        count = stop - self.frame
        self._decoder.run(self._mode[0, k:k + count], self._mode_time[0, k:k + count], self._after_step)

    def _after_step(self, pose: np.ndarray) -> None:
        """The decoder made the current frame's poses [N,6J]: keep them, or the pose already sent."""
        k = self.frame - self.start
        self.frame += 1
        if self.start > 0 and k < self._forced:  # a seed frame: feed the pose already sent
            self._offset = self._poses[:, k] - pose
            self._decoder.force(self._poses[:, k])
        elif self.start > 0 and self._crossfade and k < self.seed_frames:  # fade from the previous window's frames
            a = (k - self._forced + 1) / (self._blend + 1)
            self._poses[:, k] = (1 - a) * self._poses[:, k] + a * pose
        elif self.start > 0 and k < self.seed_frames + self._blend:  # live: fade the take-over's jump out
            a = (k - self.seed_frames + 1) / (self._blend + 1)
            self._poses[:, k] = pose + (1 - a) * self._offset
        else:
            self._poses[:, k] = pose

    def _flush(self, stop: int) -> Iterator[tuple[int, np.ndarray]]:
        if stop > self.emitted:
            first = self.emitted
            self.emitted = stop
            yield first, self._poses[:, first - self.start:stop - self.start].copy()
