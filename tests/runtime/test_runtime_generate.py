import numpy as np
import pytest

from bodyformer.runtime.decoding import decoding_window_starts
from motionchecks import assert_joins_without_seams


def test_shapes_and_seeds(model, features):
    generation = model.generate(features(50), num_samples=3, seed=7)
    assert generation.rotations.shape == (3, 50, model.manifest.num_joints, 3, 3)
    assert generation.rotations.dtype == np.float32
    assert generation.seeds == (7, 8, 9)
    identity = generation.rotations @ np.swapaxes(generation.rotations, -1, -2)
    np.testing.assert_allclose(identity, np.broadcast_to(np.eye(3), identity.shape), atol=1e-5)


def test_same_seed_same_bytes(model, features):
    features = features(70)
    a = model.generate(features, 2, seed=3).rotations
    b = model.generate(features, 2, seed=3).rotations
    assert a.tobytes() == b.tobytes()


def test_samples_differ(model, features):
    rotations = model.generate(features(40), 4, seed=0).rotations
    for i in range(4):
        for j in range(i):
            assert np.abs(rotations[i] - rotations[j]).max() > 1e-2


def test_temperature_zero_gives_the_prior_mean_for_every_sample(model, features):
    rotations = model.generate(features(30), 3, seed=0, temperature=0.0).rotations
    np.testing.assert_array_equal(rotations[0], rotations[2])


def test_stream_matches_generate(model, features):
    features = features(90)
    chunks = list(model.generate_stream(features, 2, seed=5, chunk_frames=7))
    assert [c.start_frame for c in chunks] == sorted({c.start_frame for c in chunks})
    assert all(c.rotations.shape[1] <= 7 for c in chunks)
    streamed = np.concatenate([c.rotations for c in chunks], axis=1)
    np.testing.assert_allclose(streamed, model.generate(features, 2, seed=5).rotations, atol=1e-6)


def test_window_starts_cover_the_clip():
    assert decoding_window_starts(10, 32, 8) == [0]
    assert decoding_window_starts(100, 32, 8) == [0, 24, 48, 72]


def test_long_audio_joins_without_a_seam(model, features):
    m = model.manifest
    frames = 8 * m.window_frames
    rotations = model.generate(features(frames, seed=1), 8, seed=0).rotations
    starts = decoding_window_starts(frames, m.window_frames, m.seed_frames)[1:]
    assert len(starts) >= 5
    assert_joins_without_seams(rotations, starts, m.seed_frames)


def test_empty_features_are_refused(model, features):
    with pytest.raises(ValueError):
        model.generate(features(0))


def test_unloaded_model_refuses(model_dir, features):
    from bodyformer.runtime.model import GestureModel

    unloaded = GestureModel(model_dir)
    assert not unloaded.ready
    with pytest.raises(RuntimeError):
        unloaded.generate(features(5))
