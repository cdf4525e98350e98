"""onnxruntime plumbing: session options and threads, and a decoder stepper whose buffers are bound once.

A decoder step is small (a few hundred microseconds of arithmetic), so what surrounds it dominates:
creating OrtValues, allocating outputs, copying the cache. `StepDecoder` allocates every input and
output as a numpy array, binds each once (on CPU an OrtValue made from a numpy array shares its
memory), and per step only writes a few numbers in place and stores the new keys/values in the
preallocated cache at the step's index.

The self-attention cache holds one slot per frame of the window. Where the graph's cache axis is
dynamic (models exported since the cache could grow), it starts at `CACHE_BLOCK` slots and grows by
as many when full, so a step attends over about the frames made so far rather than the whole
window. The cache is read per sample, so the saving grows with N. Older graphs with a fixed axis
get the whole window from the start.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import onnxruntime as ort
from threadpoolctl import threadpool_limits

from bodyformer.runtime.stepping import AfterStep

CACHE_BLOCK = 32  # slots: a step reads fewer than this many empty ones; a 300-frame window regrows 9 times


def grown_cache_length(step: int, window: int) -> int:
    """Slots a growing cache holds while decoding frame `step` of a window."""
    return min((step // CACHE_BLOCK + 1) * CACHE_BLOCK, window)


def mean_cache_length(window: int, growing_cache: bool) -> float:
    """Slots a step attends over, averaged over the steps of a full window."""
    if not growing_cache:
        return float(window)
    return float(np.mean([grown_cache_length(t, window) for t in range(window)]))


def create_session(path: str | Path, threads: int = 1, profile_prefix: str | None = None) -> ort.InferenceSession:
    """A CPU session with every graph optimisation on, `threads` intra-op threads and no inter-op pool
    (the graphs are chains: parallel branches would only add scheduling)."""
    options = ort.SessionOptions()
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    if profile_prefix is not None:
        options.enable_profiling = True
        options.profile_file_prefix = profile_prefix
    return ort.InferenceSession(str(path), sess_options=options, providers=["CPUExecutionProvider"])


def limit_blas_threads(threads: int) -> threadpool_limits:
    """Cap the BLAS pools of numpy and scipy (OpenBLAS) at `threads` each, for the whole process.

    A server runs one thread per generation, and each does its own numpy math (log-mel, the word PCA,
    rotations), as each onnxruntime session runs on its caller's thread. OpenBLAS would instead spread
    each product over every core and then busy-wait for the next one: with one client at a time the
    service used both cores of this machine for the work of one (81 ms of CPU a request against 41 ms
    with the pools capped at 1). Call it once the libraries are loaded, since it caps those it finds;
    the returned limiter's `restore_original_limits()` undoes it."""
    return threadpool_limits(limits=threads, user_api="blas")


def bind_array(binding: ort.IOBinding, name: str, array: np.ndarray, output: bool = False) -> None:
    value = ort.OrtValue.ortvalue_from_numpy(array)
    (binding.bind_ortvalue_output if output else binding.bind_ortvalue_input)(name, value)


def cache_names(layers: int) -> tuple[list[str], list[str], list[str]]:
    """The step graph's per-layer tensor names (as export.graphs writes them): cross keys/values,
    cached self keys/values, the new frame's self keys/values. Keys are stored transposed."""
    cross = [f"cross_{kv}.{i}" for i in range(layers) for kv in "kv"]
    cached = [f"self_{kv}.{i}" for i in range(layers) for kv in "kv"]
    new = [f"new_{kv}.{i}" for i in range(layers) for kv in "kv"]
    return cross, cached, new


class StepDecoder:
    """decoder_step.onnx run frame by frame for one batch of N samples over windows of at most W frames:
    a runtime.stepping.Stepper, with `step(mode, mode_time)` besides, to decode one frame and get its
    poses back. `growing_cache` says the graph's cache axis is dynamic (see the module docstring)."""

    def __init__(self, session: ort.InferenceSession, num_samples: int, layers: int, heads: int,
                 head_dim: int, window: int, pose_dim: int, latent_dim: int, growing_cache: bool = False) -> None:
        N = num_samples
        self._session = session
        self.window = window
        self._first_length = grown_cache_length(0, window) if growing_cache else window
        self._cross_names, self._cached_names, new_names = cache_names(layers)
        self.prev_pose = np.zeros((N, pose_dim), np.float32)
        self._step = np.zeros(1, np.int64)
        self._mode = np.zeros(N, np.int64)
        self._mode_time = np.zeros(N, np.float32)
        self._eta = np.zeros((N, latent_dim), np.float32)
        self._cache_shape = (N, heads, head_dim)
        self._cache: list[np.ndarray] = []
        self._new = [np.zeros((N, heads, head_dim, 1) if i % 2 == 0 else (N, heads, 1, head_dim), np.float32)
                     for i in range(2 * layers)]
        self._pose = np.zeros((N, pose_dim), np.float32)
        self._cross: list[np.ndarray] = []  # kept alive: the binding reads their memory
        self._binding = session.io_binding()
        for name, array in (("prev_pose", self.prev_pose), ("step", self._step), ("mode", self._mode),
                            ("mode_time", self._mode_time), ("eta", self._eta)):
            bind_array(self._binding, name, array)
        for name, array in (("pose", self._pose), *zip(new_names, self._new)):
            bind_array(self._binding, name, array, output=True)
        self._resize_cache(self._first_length)
        self.position = 0

    def _resize_cache(self, length: int) -> None:
        """Per layer: keys [N,H,dh,length] (transposed), values [N,H,length,dh]; what the old cache
        holds is kept, up to the new length."""
        N, H, dh = self._cache_shape
        old, self._cache = self._cache, [np.zeros((N, H, dh, length) if i % 2 == 0 else (N, H, length, dh), np.float32)
                                         for i in range(len(self._cached_names))]
        for new, previous in zip(self._cache, old):
            kept = tuple(slice(0, n) for n in np.minimum(new.shape, previous.shape))
            new[kept] = previous[kept]
        for name, array in zip(self._cached_names, self._cache):
            bind_array(self._binding, name, array)

    @property
    def cache_length(self) -> int:
        return self._cache[1].shape[2]

    def start(self, cross: list[np.ndarray], eta: np.ndarray) -> None:
        """Begin a window: the encoder's outputs (per layer cross keys [1,H,dh,T], values [1,H,T,dh])
        and eta [N,d]. The old cache is masked, so nothing is cleared; a grown one shrinks back."""
        self.set_memory(cross)
        self._eta[...] = eta
        if self.cache_length != self._first_length:
            self._resize_cache(self._first_length)
        self.position = 0

    def set_memory(self, cross: list[np.ndarray]) -> None:
        """Attend from the next step on to new encoder outputs for the same window (a live stream's
        window re-encoded with the audio that arrived since); the cache and position stay."""
        self._cross = [np.ascontiguousarray(a, dtype=np.float32) for a in cross]
        for name, array in zip(self._cross_names, self._cross):
            bind_array(self._binding, name, array)

    def step(self, mode: int, mode_time: float) -> np.ndarray:
        """Decode the frame at the current position (with that frame's mode and mode time); returns
        its normalised poses [N,6J] (a buffer the next step overwrites) and feeds them to the next step."""
        t = self.position
        if t >= self.window:
            raise ValueError(f"window of {self.window} frames is full")
        if t == self.cache_length:
            self._resize_cache(grown_cache_length(t, self.window))
        self._step[0] = t
        self._mode[:] = mode
        self._mode_time[:] = mode_time
        self._session.run_with_iobinding(self._binding)
        for i in range(0, len(self._cache), 2):
            self._cache[i][..., t] = self._new[i][..., 0]  # keys [N,H,dh,C]
            self._cache[i + 1][..., t, :] = self._new[i + 1][..., 0, :]  # values [N,H,C,dh]
        self.prev_pose[...] = self._pose
        self.position = t + 1
        return self._pose

    def run(self, modes: np.ndarray, mode_times: np.ndarray, after_step: AfterStep) -> None:
        """Decode len(modes) frames from the current position, frame i with modes[i] and mode_times[i],
        calling after_step(poses [N,6J]) after each (it may `force` the next step's input)."""
        for mode, mode_time in zip(modes.tolist(), mode_times.tolist()):
            after_step(self.step(mode, mode_time))

    def force(self, pose: np.ndarray) -> None:
        """Feed `pose` [N,6J] or [6J] to the next step instead of the one just decoded."""
        self.prev_pose[...] = pose

    def release(self) -> None:
        """The generation is done; its buffers go with the object (runtime.step_engine's rows are freed)."""
