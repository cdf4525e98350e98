"""The exported graphs reproduce torch's kv-cache sampling over a whole 300-frame window."""
import numpy as np
import pytest
import torch

from bodyformer.nn.config import TINY
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.output import sixd_to_rotations
from bodyformer.speech.features import SpeechFeatures
from modelkit import export_random_model, random_model


@pytest.mark.parametrize("alignment_bias", [True, False], ids=["alignment-bias", "paper-cross-attention"])
def test_300_steps_agree_with_torch(tmp_path, alignment_bias):
    config = TINY.with_(window=300, alignment_bias=alignment_bias)
    directory = tmp_path / "random" / "1"
    export_random_model(directory, config, seed=3)
    torch_model = random_model(config, seed=3)
    runtime = GestureModel(directory)
    runtime.load()
    T, N = 300, 2
    rng = np.random.default_rng(0)
    features = SpeechFeatures(rng.standard_normal((T, 59)).astype(np.float32), rng.integers(0, 3, T).astype(np.int8),
                              rng.uniform(0, 50, T).astype(np.float32), 20, False, ())
    eta = runtime.sample_eta(N, seed=11, temperature=1.0)
    torch_model.prior.sample = lambda n, temperature, generator: torch.from_numpy(eta)  # the same noise
    norm = np.load(directory / "normalisation.npz")
    speech = (features.features - norm["speech_mean"]) / norm["speech_std"]
    expected = torch_model.sample(torch.from_numpy(speech.astype(np.float32)), torch.from_numpy(features.mode.astype(np.int64)),
                                  torch.from_numpy(features.mode_time), N).numpy()  # [N,T,6J] normalised
    expected = sixd_to_rotations(expected * norm["motion_std"] + norm["motion_mean"])
    got = runtime.generate(features, N, seed=11).rotations
    assert np.abs(got - expected).max() < 1e-4
