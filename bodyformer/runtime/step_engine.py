"""One decoder-step loop for every generation of a model version (continuous batching, as LLM servers do).

Each generation (every sample of every request and live stream) holds rows of one set of arrays:
its memory, its cache, its inputs. It hands the engine a run of steps (the frames it may decode
before it has something to send: the rest of a window, a stream's chunk) with a function to call
after each step. The first thread to ask while nobody runs the batches becomes the runner: per step
it runs decoder_batch.onnx (export.graphs.BatchDecoderStepGraph) once over every row in use, keeps
the outputs of the rows whose generation has a run, and calls their after-step functions itself, so
no generation's thread wakes between the steps of its run (waking every thread every step cost more
than the batch saved). A generation that asks meanwhile joins at the next step. When the runner's
own run is done it hands the role to a generation whose run is not, so there is no engine thread,
and a generation alone steps on its own thread with no hand-over. Between steps the runner lets in
any thread waiting to write its rows (a window's memory, a teacher-forced pose).

While one generation holds every row in use, its steps run decoder_step.onnx instead, on views of
the same rows: that graph reads the one memory its samples share where the batched graph reads a copy
per row, and masks nothing, so a request alone decodes as fast as without the engine (15 s of speech
at N=8 took 1.34x as long through the batched graph). A neighbour arriving or leaving switches graphs
between two steps; the rows carry everything either graph needs.

Rows whose generation has no run are computed too, on whatever their inputs hold, and their outputs
dropped: rows never move, so nothing is copied per step, and a row's arithmetic depends on nothing
but its own inputs (the graph has no reduction across rows). The memory axes are padded, and
masked per row, to the longest memory any row has, the cache axes to the furthest step any row has
made, both in blocks of CACHE_BLOCK (the arrays of an axis are remade when it changes: the cache's
every CACHE_BLOCK steps): attending over a whole window every step would cost 1.6x at 8 rows. The
padding is the one thing a neighbour changes, and only by float rounding (softmax sums over more
masked zeros); alone, a request gives the same bytes every time, those of a StepDecoder of its own.
Among neighbours, motion differs from that by float rounding only; bench/engine_bench.py measures
both.
"""
from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import onnxruntime as ort

from bodyformer.runtime.sessions import CACHE_BLOCK, bind_array, cache_names, grown_cache_length
from bodyformer.runtime.stepping import AfterStep

_GROWTH = 8  # rows added at a time when the arrays are full
_LET_IN_SECONDS = 0.002  # the longest the runner waits between two steps for threads writing their rows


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
                 pose_dim: int, latent_dim: int, alone_session: ort.InferenceSession | None = None) -> None:
        """`session` runs decoder_batch.onnx; `alone_session`, decoder_step.onnx with a growing cache,
        runs the steps of a generation alone (None: those go through the batch too)."""
        self._session = session
        self._alone_session = alone_session
        self._alone_binding: tuple[BatchedStepDecoder, ort.IOBinding] | None = None  # for the rows as they are
        self._alone_step = np.zeros(1, np.int64)
        self._shapes = _Shapes(layers, heads, head_dim, window, pose_dim, latent_dim)
        self._cross_names, self._cached_names, self._new_names = cache_names(layers)
        # the arrays and rows; re-entrant, since after-step functions run by the runner `force` poses
        self._lock = threading.Condition(threading.RLock())
        self._waiting = 0  # threads other than the runner waiting for the lock
        self._waiting_lock = threading.Lock()
        self._runner = threading.Lock()  # held by the thread running the batches
        self._asked: deque[BatchedStepDecoder] = deque()  # runs not yet in the batch
        self._active: list[BatchedStepDecoder] = []  # runs in the batch (the runner's)
        self._capacity = 0
        self._memory_length = self._cache_length = 0  # of the memory axes, and of the cache axes
        self._used = np.zeros(0, bool)  # per row: held by a generation
        self._rows_in_use = 0  # rows [0, this) hold every row in use
        self._holders: set[BatchedStepDecoder] = set()  # every generation holding rows
        self.batches = 0  # steps run, and rows they served: the mean batch is their ratio
        self.rows_served = 0
        self.alone_steps = 0  # of those steps, the ones run through decoder_step.onnx
        # where the runner's time goes: in the steps (graph and bookkeeping), and of that in the graph;
        # and between steps, waiting while threads write their rows
        self.step_seconds = self.graph_seconds = self.let_in_seconds = 0.0
        self._allocate(_GROWTH, CACHE_BLOCK, CACHE_BLOCK)

    @contextmanager
    def _arrays(self) -> Iterator[None]:
        """The arrays to write, from a generation's own thread: the runner lets it in between two steps."""
        with self._waiting_lock:
            self._waiting += 1
        with self._lock:
            with self._waiting_lock:
                self._waiting -= 1
            try:
                yield
            finally:
                self._lock.notify_all()

    # --- rows ------------------------------------------------------------------------------------
    def _allocate(self, capacity: int, memory_length: int, cache_length: int) -> None:
        """Arrays with `capacity` rows, memory axes `memory_length` and cache axes `cache_length` long;
        an array whose shape changes is remade, keeping what the old one holds."""
        s, R, T, C = self._shapes, capacity, memory_length, cache_length
        H, dh = s.heads, s.head_dim
        shapes = {"prev_pose": (R, s.pose_dim), "eta": (R, s.latent_dim), "mode_time": (R,), "pose": (R, s.pose_dim)}
        ints = {"step": (R,), "mode": (R,), "memory_frames": (R,)}
        for i in range(s.layers):
            for names, W in ((self._cross_names, T), (self._cached_names, C)):
                shapes[names[2 * i]], shapes[names[2 * i + 1]] = (R, H, dh, W), (R, H, W, dh)
            shapes[self._new_names[2 * i]], shapes[self._new_names[2 * i + 1]] = (R, H, dh, 1), (R, H, 1, dh)
        shapes.update(ints)
        old = getattr(self, "arrays", {})
        arrays = {}
        for name, shape in shapes.items():
            kept = old.get(name)
            if kept is not None and kept.shape == shape:
                arrays[name] = kept
                continue
            arrays[name] = np.zeros(shape, np.int64 if name in ints else np.float32)
            if kept is not None:  # the rows in use, as much of each axis as both arrays have
                overlap = (slice(0, self._rows_in_use), *(slice(0, n) for n in np.minimum(kept.shape, shape)[1:]))
                arrays[name][overlap] = kept[overlap]
        self.arrays = arrays  # whole: a generation reads its rows' prev_pose without the lock
        self._used = np.concatenate([self._used, np.zeros(R - len(self._used), bool)])
        self._capacity, self._memory_length, self._cache_length = R, T, C
        self._bound_rows = -1
        self._alone_binding = None

    def _fit_length(self) -> None:
        """Memory axes as long as the blocks the longest memory of any row takes, cache axes as the
        blocks the furthest step of any row takes (with its own slot), both at most the window: a
        step attends over about the frames made so far, as StepDecoder's growing cache does."""
        window = self._shapes.window
        longest_memory = max((d.memory_frames for d in self._holders), default=1)
        memory = grown_cache_length(max(longest_memory, 1) - 1, window)  # F frames fill the blocks F slots do
        cache = grown_cache_length(max((d.position for d in self._holders), default=0), window)
        if (memory, cache) != (self._memory_length, self._cache_length):
            self._allocate(self._capacity, memory, cache)

    def decoder(self, num_samples: int) -> BatchedStepDecoder:
        """A Stepper (runtime.stepping) whose steps this engine batches; `release()` it when done."""
        with self._arrays():
            while self._free_run(num_samples) is None:
                self._allocate(self._capacity + max(_GROWTH, num_samples), self._memory_length, self._cache_length)
            start = self._free_run(num_samples)
            self._used[start:start + num_samples] = True
            self._rows_in_use = max(self._rows_in_use, start + num_samples)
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
        with self._arrays():
            self._used[decoder.rows] = False
            self._rows_in_use = int(np.flatnonzero(self._used).max(initial=-1)) + 1
            self._holders.discard(decoder)
            self._alone_binding = None

    # --- steps -----------------------------------------------------------------------------------
    def _run_steps(self, decoder: BatchedStepDecoder) -> None:
        """`decoder`'s run through the batches: run them on this thread while nobody else does."""
        self._asked.append(decoder)
        while decoder.left:
            if self._runner.acquire(blocking=False):
                try:
                    self._run_batches_until(decoder)
                finally:
                    self._runner.release()
                    self._hand_over()
            else:
                decoder.woken.wait()
                decoder.woken.clear()

    def _hand_over(self) -> None:
        """Wake a generation whose run is not done, to run the batches (one that asked after this
        runner's last look at the queue tries the runner's lock itself)."""
        waiting = next((d for d in (*self._active, *self._asked) if d.left), None)
        if waiting is not None:
            waiting.woken.set()

    def _run_batches_until(self, decoder: BatchedStepDecoder) -> None:
        with self._lock:
            while decoder.left:
                while self._asked:
                    asked = self._asked.popleft()
                    if asked not in self._active:  # still there from a run that ended as this one began
                        self._active.append(asked)
                self._run(self._rows_in_use, self._active)
                for done in (d for d in self._active if not d.left and d is not decoder):
                    done.woken.set()
                self._active = [d for d in self._active if d.left]
                if self._waiting:  # let in a thread writing its rows; it notifies on leaving
                    started = time.perf_counter()
                    self._lock.wait(_LET_IN_SECONDS)
                    self.let_in_seconds += time.perf_counter() - started

    def _run(self, rows: int, active: list[BatchedStepDecoder]) -> None:
        """One step of every run in `active` through one batch over rows [0, rows); under the lock,
        so rows and arrays hold still."""
        started = time.perf_counter()
        self._fit_length()
        a = self.arrays
        for decoder in active:
            a["step"][decoder.rows] = decoder.position
            a["mode"][decoder.rows] = decoder.modes[decoder.done_steps]
            a["mode_time"][decoder.rows] = decoder.mode_times[decoder.done_steps]
        graph_started = time.perf_counter()
        if self._alone_session is not None and len(self._holders) == 1:  # `active` is that one generation
            self._run_alone(active[0])
        else:
            if rows != self._bound_rows:
                self._binding = self._session.io_binding()
                for name, array in a.items():
                    bind_array(self._binding, name, array[:rows], output=name == "pose" or name in self._new_names)
                self._bound_rows = rows
            self._session.run_with_iobinding(self._binding)
        self.graph_seconds += time.perf_counter() - graph_started
        self.batches += 1
        for decoder in active:
            r, t = decoder.rows, decoder.position
            for i in range(0, len(self._cached_names), 2):
                a[self._cached_names[i]][r, ..., t] = a[self._new_names[i]][r, ..., 0]  # keys [R,H,dh,W]
                a[self._cached_names[i + 1]][r, ..., t, :] = a[self._new_names[i + 1]][r, ..., 0, :]  # values
            a["prev_pose"][r] = a["pose"][r]
            decoder.pose[...] = a["pose"][r]
            self.rows_served += r.stop - r.start
            decoder.finish_step()
        self.step_seconds += time.perf_counter() - started

    def _run_alone(self, decoder: BatchedStepDecoder) -> None:
        """The step of the one generation holding rows, through decoder_step.onnx on views of its rows
        (a slice of the first axis is contiguous, so the views share the arrays' memory)."""
        if self._alone_binding is None or self._alone_binding[0] is not decoder:
            binding, r, a = self._alone_session.io_binding(), decoder.rows, self.arrays
            for name in ("prev_pose", "mode", "mode_time", "eta", *self._cached_names):
                bind_array(binding, name, a[name][r])
            for name, array in zip(self._cross_names, decoder.memory):
                bind_array(binding, name, array)
            for name in ("pose", *self._new_names):
                bind_array(binding, name, a[name][r], output=True)
            bind_array(binding, "step", self._alone_step)
            self._alone_binding = decoder, binding
        self._alone_step[0] = decoder.position
        self._alone_session.run_with_iobinding(self._alone_binding[1])
        self.alone_steps += 1


class BatchedStepDecoder:
    """A runtime.stepping.Stepper over rows of a StepEngine; `release()` gives the rows back."""

    def __init__(self, engine: StepEngine, rows: slice) -> None:
        self._engine, self.rows = engine, rows
        s = engine._shapes
        N = rows.stop - rows.start
        self.window = s.window
        self.position = 0
        self.memory_frames = 0  # of the current window's memory
        self.memory: list[np.ndarray] = []  # that memory as given (the engine's rows hold it padded)
        self.pose = np.zeros((N, s.pose_dim), np.float32)
        self.released = False
        # the run in progress: its inputs, the steps done and left, the function called after each
        self.modes: np.ndarray = np.zeros(0, np.int64)
        self.mode_times: np.ndarray = np.zeros(0, np.float32)
        self.done_steps = self.left = 0
        self._after_step: AfterStep | None = None
        self._error: BaseException | None = None
        self.woken = threading.Event()  # the run is done, or the runner handed this thread its role

    @property
    def prev_pose(self) -> np.ndarray:
        return self._engine.arrays["prev_pose"][self.rows]

    def start(self, cross: list[np.ndarray], eta: np.ndarray) -> None:
        """Begin a window (see Stepper.start)."""
        with self._engine._arrays():
            self._engine.arrays["eta"][self.rows] = eta
        self.set_memory(cross)
        self.position = 0

    def set_memory(self, cross: list[np.ndarray]) -> None:
        """New encoder outputs for this window (per layer keys [1,H,dh,T], values [1,H,T,dh])."""
        e = self._engine
        T = cross[1].shape[2]
        with e._arrays():  # the arrays may be remade meanwhile, and the rows are read by every batch
            self.memory_frames = T
            self.memory = [np.ascontiguousarray(a, dtype=np.float32) for a in cross]
            e._alone_binding = None
            e._fit_length()
            for i, name in enumerate(e._cross_names):
                if i % 2 == 0:
                    e.arrays[name][self.rows, ..., :T] = cross[i]
                else:
                    e.arrays[name][self.rows, :, :T] = cross[i]
            e.arrays["memory_frames"][self.rows] = T

    def run(self, modes: np.ndarray, mode_times: np.ndarray, after_step: AfterStep) -> None:
        """Decode len(modes) frames (see Stepper.run); `after_step` may run on another generation's
        thread, the one running the batches, while this one waits."""
        if self.position + len(modes) > self.window:
            raise ValueError(f"window of {self.window} frames is full")
        if len(modes) == 0:
            return
        # under the lock: a runner may still hold this generation among its runs (its thread can be woken
        # before the runner drops a finished run), and must never read one run's modes with another's step
        with self._engine._arrays():
            self.modes, self.mode_times, self._after_step = modes, mode_times, after_step
            self.done_steps, self.left, self._error = 0, len(modes), None
        self._engine._run_steps(self)
        if self._error is not None:
            raise self._error

    def finish_step(self) -> None:
        """The batch has made this run's next step (in `pose`): advance and call its after-step function.
        An error there ends the run and is raised on this generation's own thread."""
        self.position += 1
        self.done_steps += 1
        self.left -= 1
        try:
            self._after_step(self.pose)
        except BaseException as error:  # noqa: BLE001 - handed to the generation's thread, which raises it
            self._error, self.left = error, 0

    def force(self, pose: np.ndarray) -> None:
        with self._engine._arrays():
            self._engine.arrays["prev_pose"][self.rows] = pose

    def release(self) -> None:
        """Give the rows back (once: they may be another generation's afterwards)."""
        if not self.released:
            self.released = True
            self._engine._release(self)
