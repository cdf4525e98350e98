"""posterior.onnx (issue 41, item 3: style references) computes the torch posterior q(eta | y)."""
import numpy as np
import torch

from bodyformer.nn.config import TINY
from bodyformer.runtime.sessions import create_session
from modelkit import export_random_model, random_model


def test_the_posterior_graph_agrees_with_torch(tmp_path):
    directory = tmp_path / "random" / "1"
    manifest = export_random_model(directory, seed=3)
    spec = manifest.graphs["posterior"]
    assert [i.name for i in spec.inputs] == ["motion", "mode", "mode_time"] and spec.outputs[0].name == "mu"
    model = random_model(seed=3)
    rng = np.random.default_rng(0)
    T = TINY.window - 3  # any length up to the window
    motion = rng.standard_normal((1, T, manifest.pose_dim)).astype(np.float32)
    mode, mode_time = np.ones((1, T), np.int64), np.arange(T, dtype=np.float32)[None]
    mu, logvar = create_session(directory / spec.file).run(None, {"motion": motion, "mode": mode, "mode_time": mode_time})
    with torch.no_grad():
        expected = model.posterior_params(torch.from_numpy(motion), torch.from_numpy(mode), torch.from_numpy(mode_time))
    assert np.abs(mu - expected[0].numpy()).max() < 1e-4 and np.abs(logvar - expected[1].numpy()).max() < 1e-4
