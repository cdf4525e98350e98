"""The one interface the runtime decodes through: a served step decoder (`Stepper`).

The decoder makes a window's frames one step at a time. The step is written once in torch, as the
reference (`nn.model.BodyFormer.decode_step`, which `BodyFormer.sample` runs), and exported as two
ONNX graphs, second implementations of it that tests hold to it (tests/export/test_parity.py):
`export.graphs.DecoderStepGraph` (decoder_step.onnx: one generation's N samples, one memory) and
`export.graphs.BatchDecoderStepGraph` (decoder_batch.onnx: rows of many generations). Two steppers
serve them, both `Stepper`s:

- `runtime.sessions.StepDecoder`: one generation on decoder_step.onnx, with buffers of its own;
- `runtime.step_engine.BatchedStepDecoder`: one generation's rows of the model's step engine, which
  runs every generation's steps through decoder_batch.onnx (decoder_step.onnx while one is alone).

Windowed decoding (runtime.decoding) takes either; docs/architecture.md has the whole picture.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, runtime_checkable

import numpy as np

# called after each step of a run with the poses it made [N,6J] (a buffer the next step overwrites),
# on whichever thread ran the step
AfterStep = Callable[[np.ndarray], None]


@runtime_checkable
class Stepper(Protocol):
    """A generation's N samples decoded a step at a time over windows of at most the model's window.

    Per window: `start`, then `run`s of steps, with `set_memory` between two runs where the window's
    encoding changes (a live stream's, as audio arrives); an after-step function may `force` the pose
    the next step is fed (teacher forcing of the frames two windows overlap). `release` once at the end."""

    @property
    def prev_pose(self) -> np.ndarray:
        """[N,6J] normalised: the pose the next step is fed."""

    def start(self, cross: list[np.ndarray], eta: np.ndarray) -> None:
        """Begin a window at its first frame: the encoder's outputs (per decoder layer cross-attention keys
        [1,H,dh,T] and values [1,H,T,dh]) and each sample's noise eta [N,d]."""

    def set_memory(self, cross: list[np.ndarray]) -> None:
        """Attend from the next step on to new encoder outputs for the same window; the position and the
        self-attention cache stay."""

    def run(self, modes: np.ndarray, mode_times: np.ndarray, after_step: AfterStep) -> None:
        """Decode len(modes) frames from the current position, frame i with modes[i] and mode_times[i],
        calling after_step(poses [N,6J]) after each."""

    def force(self, pose: np.ndarray) -> None:
        """Feed `pose` [N,6J] or [6J] to the next step instead of the one just decoded."""

    def release(self) -> None:
        """The generation is done (finished or abandoned): give back what the stepper holds."""
