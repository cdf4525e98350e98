"""One decoder-step loop for every generation of a model version (continuous batching, as LLM servers do).

Each generation (every sample of every request and live stream) holds rows of one set of arrays:
its memory, its cache, its inputs. A generation's `step` adds its rows to the next batch; the first
thread to ask while no batch is running runs it (there is no engine thread, so a generation alone
steps on its own thread, with no hand-over): decoder_batch.onnx (export.graphs.BatchDecoderStepGraph)
once over every row in use, keeping the outputs of the rows that asked. It runs as soon as every
generation that is decoding has asked, or `gather_seconds` after it began to wait, so a generation
busy elsewhere (encoding, waiting for audio) never holds the others up.

Rows whose generation did not ask this time are computed too, on whatever their inputs hold, and
their outputs dropped: rows never move, so nothing is copied per step, and a row's arithmetic
depends on nothing but its own inputs (the graph has no reduction across rows). The cache and the
memory axes are padded, and masked per row, to the longest any row needs, in blocks of CACHE_BLOCK
(the arrays are remade when that changes, which is rare): attending over a whole window every step
would cost 1.6x at 8 rows. The padding is the one thing a neighbour changes, and only by float
rounding (softmax sums over more masked zeros); alone, a request gives the same bytes every time.
Against the per-generation StepDecoder (decoder_step.onnx) motion differs by float rounding only;
bench/engine_bench.py measures both.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np
import onnxruntime as ort

from bodyformer.runtime.sessions import CACHE_BLOCK, cache_names

_GROWTH = 8  # rows added at a time when the arrays are full


@dataclass
class _Shapes:
    layers: int
    heads: int
    head_dim: int
    window: int
    pose_dim: int
    latent_dim: int


class StepEngine:
    def __init__(self, session: ort.InferenceSession, layers: int, heads: int, head_dim: int, window: int,
                 pose_dim: int, latent_dim: int, gather_seconds: float = 0.002) -> None:
        self._session = session
        self._shapes = _Shapes(layers, heads, head_dim, window, pose_dim, latent_dim)
        self._cross_names, self._cached_names, self._new_names = cache_names(layers)
        self.gather_seconds = gather_seconds
        self._lock = threading.Condition()
        self._capacity = 0
        self._length = 0  # of the memory and cache axes
        self._used = np.zeros(0, bool)  # per row: held by a generation
        self._asked: list[BatchedStepDecoder] = []
        self._decoding: set[BatchedStepDecoder] = set()  # generations in a run of steps
        self._holders: set[BatchedStepDecoder] = set()  # every generation holding rows
        self._running = False  # a thread is gathering or running a batch
        self.batches = 0  # steps run, and rows they served: the mean batch is their ratio
        self.rows_served = 0
        self._allocate(_GROWTH, CACHE_BLOCK)

    # --- rows ------------------------------------------------------------------------------------
    def _allocate(self, capacity: int, length: int) -> None:
        """(Re)make every array with `capacity` rows and memory and cache axes `length` long, keeping
        what the old ones hold."""
        s, R, W = self._shapes, capacity, length
        H, dh = s.heads, s.head_dim
        shapes = {"prev_pose": (R, s.pose_dim), "eta": (R, s.latent_dim), "mode_time": (R,), "pose": (R, s.pose_dim)}
        ints = {"step": (R,), "mode": (R,), "memory_frames": (R,)}
        for i in range(s.layers):
            for names in (self._cross_names, self._cached_names):
                shapes[names[2 * i]], shapes[names[2 * i + 1]] = (R, H, dh, W), (R, H, W, dh)
            shapes[self._new_names[2 * i]], shapes[self._new_names[2 * i + 1]] = (R, H, dh, 1), (R, H, 1, dh)
        old = getattr(self, "arrays", {})
        self.arrays = {name: np.zeros(shape, np.float32) for name, shape in shapes.items()}
        self.arrays.update({name: np.zeros(shape, np.int64) for name, shape in ints.items()})
        for name, array in old.items():
            kept = tuple(slice(0, n) for n in np.minimum(array.shape, self.arrays[name].shape))
            self.arrays[name][kept] = array[kept]
        self._used = np.concatenate([self._used, np.zeros(R - len(self._used), bool)])
        self._capacity, self._length = R, W
        self._bound_rows = -1

    def _fit_length(self) -> None:
        """Memory and cache axes as long as the blocks the longest need of any row takes (at most the
        window): its memory, or its cache with the slot of its next step."""
        needed = max((max(d.position + 1, d.memory_frames) for d in self._holders), default=1)
        length = min(-(-needed // CACHE_BLOCK) * CACHE_BLOCK, self._shapes.window)
        if length != self._length:
            self._allocate(self._capacity, length)

    def decoder(self, num_samples: int) -> BatchedStepDecoder:
        """A StepDecoder-like stepper whose steps this engine batches; `release()` it when done."""
        with self._lock:
            while self._free_run(num_samples) is None:
                self._allocate(self._capacity + max(_GROWTH, num_samples), self._length)
            start = self._free_run(num_samples)
            self._used[start:start + num_samples] = True
            decoder = BatchedStepDecoder(self, slice(start, start + num_samples))
            self._holders.add(decoder)
        return decoder

    def _free_run(self, n: int) -> int | None:
        free = np.concatenate([[False], ~self._used, [False]]).astype(np.int8)
        edges = np.diff(free)
        for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            if b - a >= n:
                return int(a)
        return None

    def _release(self, decoder: BatchedStepDecoder) -> None:
        with self._lock:
            self._used[decoder.rows] = False
            self._decoding.discard(decoder)
            self._holders.discard(decoder)
            self._lock.notify_all()

    # --- steps -----------------------------------------------------------------------------------
    def _step(self, decoder: BatchedStepDecoder) -> None:
        """`decoder`'s rows through the next batch: run it here if no other thread is running one."""
        with self._lock:
            decoder.stepped = False
            self._asked.append(decoder)
            self._decoding.add(decoder)
            self._lock.notify_all()
            while not decoder.stepped:
                if self._running:
                    self._lock.wait()
                    continue
                self._running = True
                try:  # wait for the other decoding generations' steps, a little
                    self._lock.wait_for(lambda: len(self._asked) >= len(self._decoding), self.gather_seconds)
                    asked, self._asked = self._asked, []
                    self._run(int(np.flatnonzero(self._used).max()) + 1, asked)
                    for other in asked:
                        other.stepped = True
                finally:
                    self._running = False
                    self._lock.notify_all()

    def _pause(self, decoder: BatchedStepDecoder) -> None:
        with self._lock:
            self._decoding.discard(decoder)
            self._lock.notify_all()

    def _run(self, rows: int, asked: list[BatchedStepDecoder]) -> None:
        """One batch over rows [0, rows); under the lock, so rows and arrays hold still."""
        self._fit_length()
        a = self.arrays
        for decoder in asked:
            a["step"][decoder.rows] = decoder.position
            a["mode"][decoder.rows] = decoder.next_mode
            a["mode_time"][decoder.rows] = decoder.next_mode_time
        if rows != self._bound_rows:
            self._binding = self._session.io_binding()
            outputs = ("pose", *self._new_names)
            for name, array in a.items():
                value = ort.OrtValue.ortvalue_from_numpy(array[:rows])  # a view: no copy on CPU
                (self._binding.bind_ortvalue_output if name in outputs else
                 self._binding.bind_ortvalue_input)(name, value)
            self._bound_rows = rows
        self._session.run_with_iobinding(self._binding)
        self.batches += 1
        for decoder in asked:
            r, t = decoder.rows, decoder.position
            for i in range(0, len(self._cached_names), 2):
                a[self._cached_names[i]][r, ..., t] = a[self._new_names[i]][r, ..., 0]  # keys [R,H,dh,W]
                a[self._cached_names[i + 1]][r, ..., t, :] = a[self._new_names[i + 1]][r, ..., 0, :]  # values
            a["prev_pose"][r] = a["pose"][r]
            decoder.pose[...] = a["pose"][r]
            self.rows_served += r.stop - r.start


class BatchedStepDecoder:
    """StepDecoder's interface (runtime.sessions) over rows of a StepEngine: `start`, `set_memory`, `step`,
    `force`, `prev_pose`; `pause()` when a run of steps ends (a live stream waiting for audio), `release()`
    when the generation is done."""

    def __init__(self, engine: StepEngine, rows: slice) -> None:
        self._engine, self.rows = engine, rows
        s = engine._shapes
        N = rows.stop - rows.start
        self.window = s.window
        self.position = 0
        self.next_mode = 0
        self.next_mode_time = 0.0
        self.memory_frames = 0  # of the current window's memory
        self.pose = np.zeros((N, s.pose_dim), np.float32)
        self.stepped = False  # this step's batch has run
        self.released = False

    @property
    def prev_pose(self) -> np.ndarray:
        return self._engine.arrays["prev_pose"][self.rows]

    def start(self, cross: list[np.ndarray], eta: np.ndarray) -> None:
        """Begin a window (see StepDecoder.start)."""
        with self._engine._lock:
            self._engine.arrays["eta"][self.rows] = eta
        self.set_memory(cross)
        self.position = 0

    def set_memory(self, cross: list[np.ndarray]) -> None:
        """New encoder outputs for this window (per layer keys [1,H,dh,T], values [1,H,T,dh])."""
        e = self._engine
        T = cross[1].shape[2]
        with e._lock:  # the arrays may be remade meanwhile, and the rows are read by every batch
            self.memory_frames = T
            e._fit_length()
            for i, name in enumerate(e._cross_names):
                if i % 2 == 0:
                    e.arrays[name][self.rows, ..., :T] = cross[i]
                else:
                    e.arrays[name][self.rows, :, :T] = cross[i]
            e.arrays["memory_frames"][self.rows] = T

    def step(self, mode: int, mode_time: float) -> np.ndarray:
        """Decode the frame at the current position (see StepDecoder.step)."""
        if self.position >= self.window:
            raise ValueError(f"window of {self.window} frames is full")
        self.next_mode, self.next_mode_time = mode, mode_time
        self._engine._step(self)
        self.position += 1
        return self.pose

    def force(self, pose: np.ndarray) -> None:
        with self._engine._lock:
            self._engine.arrays["prev_pose"][self.rows] = pose

    def pause(self) -> None:
        self._engine._pause(self)

    def release(self) -> None:
        """Give the rows back (once: they may be another generation's afterwards)."""
        if not self.released:
            self.released = True
            self._engine._release(self)
