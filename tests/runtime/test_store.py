"""runtime.store: where the store is, and what a model reference resolves to."""
import shutil

import pytest

from bodyformer.runtime.store import (ModelNotInStore, ModelRefError, default_model_name, parse_ref, resolve_model,
                                      store_path)


@pytest.fixture
def store(tmp_path, model_dir):
    """Models 'beta' (versions 1, 2; 3 has no manifest) and 'alpha' (version 5)."""
    root = tmp_path / "store"
    for name, version in (("beta", 1), ("beta", 2), ("alpha", 5)):
        shutil.copytree(model_dir, root / name / str(version))
    (root / "beta" / "3").mkdir()
    (root / "text-encoders").mkdir()
    return root


def test_names_versions_default_and_directories(store, monkeypatch):
    monkeypatch.delenv("BODYFORMER_DEFAULT_MODEL", raising=False)
    assert resolve_model("beta", store) == store / "beta" / "2"  # the highest with a manifest
    assert resolve_model("beta@1", store) == store / "beta" / "1"
    assert resolve_model("default", store) == store / "alpha" / "5"  # the first by name
    assert resolve_model("default", store, default_model="beta") == store / "beta" / "2"
    monkeypatch.setenv("BODYFORMER_DEFAULT_MODEL", "beta")
    assert resolve_model("default", store) == store / "beta" / "2"
    assert resolve_model(store / "alpha" / "5") == store / "alpha" / "5"
    assert resolve_model(store / "beta") == store / "beta" / "2"  # a model's folder


def test_the_store_is_the_argument_then_the_environment_then_the_project(monkeypatch, tmp_path):
    from pathlib import Path

    monkeypatch.delenv("BODYFORMER_MODEL_STORE", raising=False)
    project = Path(__file__).resolve().parents[2] / "model_store"
    assert store_path() == project
    monkeypatch.setenv("BODYFORMER_MODEL_STORE", str(tmp_path))
    assert store_path() == tmp_path and store_path("given") == Path("given")


def test_errors_say_what_is_there(store):
    with pytest.raises(ModelNotInStore, match=r"model 'beta@7' not found: beta has versions 1, 2$"):
        resolve_model("beta@7", store)
    with pytest.raises(ModelNotInStore, match=r"'gamma' not found .*\(models: alpha, beta\)"):
        resolve_model("gamma", store)
    with pytest.raises(ModelNotInStore, match="holds no model"):
        resolve_model("default", store / "empty")
    with pytest.raises(ModelRefError, match="invalid model name"):
        parse_ref("../etc")


def test_the_default_rule():
    assert default_model_name(["b", "a"], None) == "a"
    assert default_model_name(["b", "a"], "b") == "b"
    assert default_model_name([], None) is None
