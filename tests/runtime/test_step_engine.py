"""The step engine: every generation's decoder steps in one batch, with the motion each would make alone."""
import threading
import time

import numpy as np
import pytest

from bodyformer.runtime.model import GestureModel


@pytest.fixture(scope="module")
def unbatched(model_dir):
    model = GestureModel(model_dir, step_engine=False)
    model.load()
    return model


def test_a_generation_alone_makes_the_bytes_of_a_step_decoder_of_its_own(model, unbatched, features):
    features = features(3 * model.manifest.window_frames)  # several windows
    alone_before, steps_before = model._engine.alone_steps, model._engine.batches
    through_engine = model.generate(features, 3, seed=4).rotations
    own_decoder = unbatched.generate(features, 3, seed=4).rotations
    assert unbatched._engine is None
    alone_steps = model._engine.alone_steps - alone_before
    assert alone_steps == model._engine.batches - steps_before >= through_engine.shape[1]  # all decoder_step.onnx's
    assert through_engine.tobytes() == own_decoder.tobytes()


def test_a_request_makes_the_same_motion_with_or_without_neighbours(model, unbatched, features):
    clip = features(70)
    alone = model.generate(clip, 2, seed=9).rotations
    assert alone.tobytes() == unbatched.generate(clip, 2, seed=9).rotations.tobytes()
    assert model.generate(clip, 2, seed=9).rotations.tobytes() == alone.tobytes()
    results, batches_before, alone_before = {}, model._engine.batches, model._engine.alone_steps

    def run(i: int) -> None:
        time.sleep(0.002 * i)  # neighbours at other frames, with other lengths and sample counts
        results[i] = model.generate(clip if i == 0 else features(40 + 25 * i, seed=i), 2 if i == 0 else 1 + i % 3,
                                    9 if i == 0 else 100 + i).rotations

    threads = [threading.Thread(target=run, args=(i,)) for i in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    rows = model._engine.rows_served
    assert np.abs(results[0] - alone).max() < 1e-5  # the batched graph and its padding change rounding only
    steps = model._engine.batches - batches_before
    batched = steps - (model._engine.alone_steps - alone_before)
    assert steps < sum(r.shape[0] * r.shape[1] for r in results.values()) / 2, "the steps were not batched"
    assert batched > results[0].shape[1] / 2, "the request spent most of its steps alone, not among neighbours"
    assert rows > 0 and not model._engine._holders  # every generation gave its rows back
    assert model._engine.step_seconds > model._engine.graph_seconds > 0  # the runner's time, as the bench reads it


def test_every_generation_among_neighbours_makes_its_own_motion(model, features):
    # each writes its windows' memory into its rows between the others' steps, which remake the arrays as
    # memories and caches grow and shrink: a write lost or misplaced would change that generation's motion
    clips = [features(20 + 37 * i, seed=50 + i) for i in range(8)]
    alone = [model.generate(clip, 1 + i % 2, seed=i).rotations for i, clip in enumerate(clips)]
    results = {}

    def run(i: int) -> None:
        time.sleep(0.001 * (i % 3))
        for _ in range(2):
            results[i] = model.generate(clips[i], 1 + i % 2, seed=i).rotations

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(clips))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for i, expected in enumerate(alone):
        assert np.abs(results[i] - expected).max() < 1e-5, f"generation {i}"
    assert not model._engine._holders  # every generation gave its rows back


def test_an_abandoned_stream_gives_its_rows_back(model, features):
    stream = model.generate_stream(features(90), 2, seed=1, chunk_frames=5)
    next(stream)
    assert model._engine._holders
    stream.close()
    assert not model._engine._holders
