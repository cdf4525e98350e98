import numpy as np
import pytest

from bodyformer.nn.config import TINY
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.features import SpeechFeatures
from modelkit import export_random_model


@pytest.fixture(scope="session")
def model_dir(tmp_path_factory):
    directory = tmp_path_factory.mktemp("store") / "random" / "1"
    export_random_model(directory, TINY)  # window 32: any longer clip spans several windows
    return directory


@pytest.fixture(scope="session")
def model(model_dir):
    model = GestureModel(model_dir)
    model.load()
    return model


@pytest.fixture
def features():
    """features(frames, seed=0): random speech features with all three modes."""
    return make_features


def make_features(frames: int, seed: int = 0) -> SpeechFeatures:
    rng = np.random.default_rng(seed)
    mode = (np.arange(frames) // 40 % 3).astype(np.int8)
    return SpeechFeatures(rng.standard_normal((frames, 59)).astype(np.float32), mode,
                          (np.arange(frames) % 40).astype(np.float32), 20, False, ())
