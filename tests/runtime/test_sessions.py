"""The decoder stepper's growing self-attention cache decodes what a whole-window cache decodes, and the
process's BLAS pools once capped."""
import numpy as np
import pytest
from threadpoolctl import threadpool_info

from bodyformer.nn.config import TINY
from bodyformer.runtime.manifest import ModelManifest
from bodyformer.runtime.sessions import CACHE_BLOCK, StepDecoder, create_session, limit_blas_threads, mean_cache_length
from modelkit import export_random_model

WINDOW = 3 * CACHE_BLOCK + 5  # the cache grows three times, the last time to less than a block


@pytest.fixture(scope="module")
def graphs(tmp_path_factory):
    directory = tmp_path_factory.mktemp("store") / "random" / "1"
    export_random_model(directory, TINY.with_(window=WINDOW))
    manifest = ModelManifest.load(directory)
    return (manifest, create_session(directory / manifest.graphs["encoder"].file),
            create_session(directory / manifest.graphs["decoder_step"].file))


def decode_window(graphs, growing_cache: bool, windows: int = 2) -> tuple[np.ndarray, list[int]]:
    """Poses [windows, WINDOW, N, 6J] from random speech, and the cache length at every step."""
    manifest, encoder, session = graphs
    m, N = manifest, 3
    rng = np.random.default_rng(0)
    speech = rng.standard_normal((1, WINDOW, m.speech_dim)).astype(np.float32)
    mode = rng.integers(0, 3, (1, WINDOW)).astype(np.int64)
    mode_time = rng.uniform(0, 5, (1, WINDOW)).astype(np.float32)
    cross = encoder.run(None, {"speech": speech, "mode": mode, "mode_time": mode_time})
    eta = rng.standard_normal((N, manifest.latent_dim)).astype(np.float32)
    decoder = StepDecoder(session, N, m.network.n_decoder_layers, m.network.n_heads, m.head_dim, WINDOW, m.pose_dim,
                          m.latent_dim, growing_cache)
    poses, lengths = [], []
    for _ in range(windows):  # the second window starts from a grown cache
        decoder.start(cross, eta)
        for t in range(WINDOW):
            poses.append(decoder.step(int(mode[0, t]), float(mode_time[0, t])).copy())
            lengths.append(decoder.cache_length)
    return np.stack(poses).reshape(windows, WINDOW, N, -1), lengths


def test_growing_cache_decodes_what_the_whole_window_cache_decodes(graphs):
    grown, lengths = decode_window(graphs, growing_cache=True)
    whole, whole_lengths = decode_window(graphs, growing_cache=False)
    assert np.abs(grown - whole).max() < 1e-5
    assert np.abs(grown[0] - grown[1]).max() < 1e-5  # a new window forgets the old one's frames
    assert set(whole_lengths) == {WINDOW}
    first_window = lengths[:WINDOW]
    assert sorted(set(first_window)) == [CACHE_BLOCK, 2 * CACHE_BLOCK, 3 * CACHE_BLOCK, WINDOW]
    assert all(t < length for t, length in enumerate(first_window))  # the step's own slot is always there
    assert lengths[WINDOW] == CACHE_BLOCK  # shrunk back at the window's start
    assert np.mean(first_window) == mean_cache_length(WINDOW, True) < WINDOW


def test_blas_pools_run_on_the_calling_thread_once_capped():
    """numpy's and scipy's OpenBLAS each get one thread, as `bodyformer serve` sets them, and the math is
    the same."""
    import scipy.linalg  # noqa: F401  (scipy's own OpenBLAS, loaded as the service loads it)

    rng = np.random.default_rng(0)
    a, b = rng.standard_normal((400, 257)), rng.standard_normal((257, 300))
    before = a @ b
    limiter = limit_blas_threads(1)
    try:
        pools = [pool for pool in threadpool_info() if pool["user_api"] == "blas"]
        assert len(pools) >= 2 and all(pool["num_threads"] == 1 for pool in pools)
        # the same up to the order of summation (threads split the sums): an absolute floor for the entries
        # that cancel to near 0, where a relative bound alone fails (numpy 2.4: 4e-15 off at 1e-4)
        np.testing.assert_allclose(a @ b, before, rtol=1e-12, atol=1e-12)
    finally:
        limiter.restore_original_limits()
