"""The exported graphs reproduce the torch reference step (BodyFormer.decode_step, which `sample`
runs) over a whole 300-frame window: end to end through the runtime, and each served stepper on its
own (docs/architecture.md, the decoder step)."""
import numpy as np
import pytest
import torch

from bodyformer.nn.config import TINY
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.output import sixd_to_rotations
from bodyformer.runtime.sessions import StepDecoder, create_session
from bodyformer.runtime.step_engine import StepEngine
from bodyformer.runtime.stepping import Stepper
from bodyformer.speech.features import SpeechFeatures
from modelkit import export_random_model, random_model

T, N = 300, 2


@pytest.mark.parametrize("alignment_bias", [True, False], ids=["alignment-bias", "paper-cross-attention"])
def test_300_steps_agree_with_torch(tmp_path, alignment_bias):
    config = TINY.with_(window=300, alignment_bias=alignment_bias)
    directory = tmp_path / "random" / "1"
    export_random_model(directory, config, seed=3)
    torch_model = random_model(config, seed=3)
    runtime = GestureModel(directory)
    runtime.load()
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


@pytest.fixture(scope="module")
def window_model(tmp_path_factory):
    directory = tmp_path_factory.mktemp("store") / "random" / "1"
    return export_random_model(directory, TINY.with_(window=T), seed=5), directory


def steppers(manifest, directory):
    """Each served stepper, by the graph its steps run: decoder_step.onnx with buffers of its own, and
    decoder_batch.onnx through a step engine told to batch even a generation alone."""
    m, n = manifest, manifest.network
    shape = (n.n_decoder_layers, n.n_heads, m.head_dim, m.window_frames, m.pose_dim, m.latent_dim)
    yield "decoder_step", StepDecoder(create_session(directory / m.graphs["decoder_step"].file), N, *shape,
                                      growing_cache=True)
    engine = StepEngine(create_session(directory / m.graphs["decoder_batch"].file), *shape, alone_session=None)
    yield "decoder_batch", engine.decoder(N)


def test_each_served_stepper_decodes_what_the_torch_reference_step_decodes(window_model):
    manifest, directory = window_model
    torch_model = random_model(TINY.with_(window=T), seed=5)
    rng = np.random.default_rng(1)
    speech = rng.standard_normal((1, T, manifest.speech_dim)).astype(np.float32)
    mode = rng.integers(0, 3, (1, T)).astype(np.int64)
    mode_time = rng.uniform(0, 50, (1, T)).astype(np.float32)
    eta = rng.standard_normal((N, manifest.latent_dim)).astype(np.float32)
    with torch.no_grad():
        memory = torch_model.encode(torch.from_numpy(speech), torch.from_numpy(mode), torch.from_numpy(mode_time))
        expected = torch_model.decode_free_running(memory.expand(N, -1, -1), torch.from_numpy(mode).expand(N, -1),
                                                   torch.from_numpy(mode_time).expand(N, -1),
                                                   torch.from_numpy(eta)).numpy()  # [N,T,6J]
    encoder = create_session(directory / manifest.graphs["encoder"].file)
    cross = encoder.run(None, {"speech": speech, "mode": mode, "mode_time": mode_time})
    for graph, stepper in steppers(manifest, directory):
        assert isinstance(stepper, Stepper)
        poses: list[np.ndarray] = []
        stepper.start(cross, eta)
        stepper.run(mode[0, :T // 2], mode_time[0, :T // 2], lambda pose: poses.append(pose.copy()))
        stepper.set_memory(cross)  # a re-encoding between two runs keeps the position and the cache
        stepper.run(mode[0, T // 2:], mode_time[0, T // 2:], lambda pose: poses.append(pose.copy()))
        stepper.release()
        assert np.abs(np.stack(poses, axis=1) - expected).max() < 1e-4, graph
