"""generate, features, bench and evaluate on the default model, from outside the checkout."""
from __future__ import annotations

import json
import shutil

import numpy as np

from bodyformer.motion import read_bvh
from bodyformer.runtime.store import resolve_model
from clikit import EXAMPLES, ROOT, one_line_error

SPEECH, WORDS = str(EXAMPLES / "speech.wav"), str(EXAMPLES / "speech_words.json")


def test_generate_uses_the_default_model_from_anywhere(bodyformer):
    result = bodyformer("generate", SPEECH, "--words", WORDS, "-o", "out")  # the README's command
    assert result.returncode == 0, result.stderr
    newest = max(int(p.name) for p in (ROOT / "model_store" / "demo").iterdir() if p.name.isdigit())
    assert result.stdout.split() == [f"out/demo-v{newest}-seed0.bvh"]  # the service's name for it
    bvh = read_bvh(bodyformer.cwd / "out" / f"demo-v{newest}-seed0.bvh")
    assert bvh.fps == 20 and abs(bvh.num_frames - 7.38 * 20) <= 2  # examples/speech.wav is 7.38 s


def test_the_store_comes_from_the_environment_and_default_from_the_first_name(bodyformer, tmp_path):
    store = tmp_path / "store"
    shutil.copytree(resolve_model("demo", ROOT / "model_store"), store / "another" / "1")
    (store / "another" / "1" / "model.json").write_text(json.dumps(
        {**json.loads((store / "another" / "1" / "model.json").read_text()), "name": "another", "version": 1}))
    (store / "text-encoders").symlink_to(ROOT / "model_store" / "text-encoders")
    result = bodyformer("generate", SPEECH, "--format", "json", "-o", "out.json",
                        env={"BODYFORMER_MODEL_STORE": str(store)})
    assert result.returncode == 0, result.stderr
    assert json.loads((bodyformer.cwd / "out.json").read_text())["model"] == "another"


def test_features_take_the_default_models_word_pca(bodyformer):
    result = bodyformer("features", SPEECH, "--words", WORDS, "-o", "f.npz")
    assert result.returncode == 0, result.stderr
    with np.load(bodyformer.cwd / "f.npz", allow_pickle=False) as saved:
        assert bool(saved["has_words"]) and np.abs(saved["features"][:, 27:]).sum() > 0


def test_bench_runs_on_the_default_model(bodyformer):
    result = bodyformer("bench", "--seconds", "1", "--samples", "1", "--repeats", "1")
    assert result.returncode == 0, result.stderr
    newest = max(int(p.name) for p in (ROOT / "model_store" / "demo").iterdir() if p.name.isdigit())
    assert result.stdout.startswith(f"model demo v{newest}:")  # the default: demo's highest version


def test_an_unknown_version_names_the_ones_there(bodyformer):
    versions = sorted(int(p.name) for p in (ROOT / "model_store" / "demo").iterdir() if p.name.isdigit())
    missing = f"demo@{versions[-1] + 1}"
    line = one_line_error(bodyformer("generate", SPEECH, "--model", missing, "-o", "out"))
    assert line == f"bodyformer generate: model '{missing}' not found: demo has versions {', '.join(map(str, versions))}"


def test_evaluate_resolves_the_default_model_before_reading_the_corpus(bodyformer):
    line = one_line_error(bodyformer("evaluate", "--corpus", "no-corpus", "--out", "report"))
    assert line.startswith("bodyformer evaluate: ") and "no-corpus" in line


def test_an_empty_store_says_where_a_store_comes_from(bodyformer, tmp_path):
    line = one_line_error(bodyformer("generate", SPEECH, "--store", str(tmp_path / "empty"), "-o", "out"))
    assert "holds no model" in line and "--store" in line and "BODYFORMER_MODEL_STORE" in line
