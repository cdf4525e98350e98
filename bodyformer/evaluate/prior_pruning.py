"""Dropping the mixture prior's components whose style holds a hand up where no gesture is called for.

Each component of a mixture prior (runtime.prior) is one training window's posterior, and some
windows were full of raise-up and wave gestures: served on other speech, their eta keeps a hand
above the shoulder for seconds outside any gesture (issue 13 found one component of demo v5's 512
behind most of the validation split's raised-hand holds, in every recording). Each component is
tried once, at its own mean, on a few training recordings, and dropped when its longest
raised-hand run outside the labelled gestures (evaluate.holds) exceeds a bound. The validation and
test splits are never looked at, so they still measure the holds honestly.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from tqdm import tqdm

from bodyformer.evaluate.ground_truth import EvaluationRecording
from bodyformer.evaluate.holds import gesture_free_frames, longest_holds
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.prior import Prior


@dataclass(frozen=True)
class Pruning:
    prior: Prior  # the components kept, with the moments of the whole mixture (temperature 0 unchanged)
    raised_s: np.ndarray  # [K] each component's longest raised-hand hold, seconds (max over recordings)
    dropped: tuple[int, ...]


def component_raised_holds(model: GestureModel, recordings: list[EvaluationRecording]) -> np.ndarray:
    """[K]: for each component of the model's mixture prior, the longest raised-hand hold outside the
    labelled gestures (max over `recordings`) of the motion generated with eta at its mean."""
    prior = model.prior
    if prior.component_mu is None:
        raise ValueError("the model's prior is a Gaussian, not a mixture: nothing to prune")
    features = [model.features(r.read_audio(model.manifest.audio_rate), r.words) for r in recordings]
    free = [gesture_free_frames(r.gesture_frames, r.num_frames) for r in recordings]
    raised = np.zeros(len(prior.component_mu))
    try:
        for k, eta in enumerate(tqdm(prior.component_mu, desc="prior components", unit="component")):
            model.prior = Prior(eta, np.zeros_like(eta))  # every draw is this component's mean
            for recording, f, allowed in zip(recordings, features, free):
                rotations = model.generate(f, 1, 0).rotations[0][:recording.num_frames]
                holds = longest_holds(recording.positions(rotations), recording.skeleton, allowed[:len(rotations)])
                raised[k] = max(raised[k], holds.raised_s)
    finally:
        model.prior = prior
    return raised


def prune_raised_components(model: GestureModel, recordings: list[EvaluationRecording],
                            max_raised_s: float) -> Pruning:
    """The model's mixture without the components whose raised-hand hold exceeds `max_raised_s`
    (at least one component is always kept: the one with the shortest hold)."""
    raised = component_raised_holds(model, recordings)
    keep = raised <= max_raised_s
    if not keep.any():
        keep[np.argmin(raised)] = True
    prior = model.prior
    kept = replace(prior, component_mu=prior.component_mu[keep], component_std=prior.component_std[keep])
    return Pruning(kept, raised, tuple(int(k) for k in np.flatnonzero(~keep)))
