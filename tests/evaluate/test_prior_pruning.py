"""Pruning the mixture prior's hand-raising components: real generation on a real clip."""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from bodyformer.cli import main
from bodyformer.evaluate.ground_truth import load_split
from bodyformer.evaluate.prior_pruning import component_raised_holds, prune_raised_components
from bodyformer.nn.config import TINY
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.prior import mixture_prior
from modelkit import FIXTURE_SKELETON, export_random_model

SPEECH = Path(__file__).parents[1] / "fixtures" / "speech"


@pytest.fixture(scope="module")
def clip_corpus(tmp_path_factory) -> Path:
    """One training recording: a Bandai Namco clip with espeak-ng speech and its word timings."""
    root = tmp_path_factory.mktemp("clip-corpus")
    (root / "train").mkdir()
    shutil.copy(FIXTURE_SKELETON, root / "train" / "clip.bvh")
    shutil.copy(SPEECH / "speech_16k.wav", root / "train" / "clip.wav")
    shutil.copy(SPEECH / "words.tsv", root / "train" / "clip.tsv")
    return root


@pytest.fixture(scope="module")
def mixture_model(tmp_path_factory) -> GestureModel:
    """A random model whose prior is a mixture of 6 far-apart components, so they move differently."""
    directory = tmp_path_factory.mktemp("store") / "random" / "1"
    manifest = export_random_model(directory, TINY.with_(window=64))
    rng = np.random.default_rng(0)
    mixture_prior(rng.normal(0, 3, (6, manifest.latent_dim)).astype(np.float32),
                  np.full((6, manifest.latent_dim), -6.0, np.float32)).save(directory / "prior.npz")
    model = GestureModel(directory)
    model.load()
    return model


def test_the_components_whose_motion_holds_a_hand_up_are_dropped(mixture_model, clip_corpus):
    recordings = load_split(clip_corpus, "train")
    raised = component_raised_holds(mixture_model, recordings)
    assert raised.shape == (6,) and mixture_model.prior.kind == "mixture"  # the model's own prior is back
    # the bound between the holds: exactly the components above it go; a bound below every hold keeps one
    bound = float(np.sort(raised)[2]) if len(set(raised)) > 1 else float(raised[0])
    pruning = prune_raised_components(mixture_model, recordings, bound)
    assert set(pruning.dropped) == {k for k in range(6) if raised[k] > bound}
    kept = [k for k in range(6) if k not in pruning.dropped]
    assert np.array_equal(pruning.prior.component_mu, mixture_model.prior.component_mu[kept])
    assert np.array_equal(pruning.prior.mu, mixture_model.prior.mu)  # temperature 0 is unchanged
    lowest = prune_raised_components(mixture_model, recordings, -1.0)
    assert len(lowest.prior.component_mu) == 1 and lowest.raised_s[np.argmin(raised)] == raised.min()


def test_export_refuses_pruning_a_gaussian(tmp_path, capsys):
    assert main(["export", "--checkpoint", str(tmp_path / "best.pt"), "--out", str(tmp_path / "demo" / "1"),
                 "--prune-raised", "3"]) != 0
    assert "--prune-raised needs --prior mixture and --corpus" in capsys.readouterr().err
