"""The shipped recipes by name: each step is a valid `bodyformer train` run, the export is the one the
shipped model records, and `bodyformer recipe` runs the steps in order into one run directory."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from bodyformer.cli import build_parser, main
from bodyformer.cli.train_command import _train_config
from bodyformer.train import recipes
from bodyformer.train.config import TrainConfig
from bodyformer.train.recipes import RECIPES, ExportStep, Recipe, TrainingStep, train_arguments

STORE = Path(__file__).resolve().parents[2] / "model_store"
CLIPS = Path(__file__).resolve().parents[1] / "fixtures" / "data" / "bandai-namco"


@pytest.mark.parametrize("name", sorted(RECIPES))
def test_every_step_is_a_valid_training_run(name):
    recipe = RECIPES[name]
    for step in recipe.steps:
        args = build_parser().parse_args(["train", *train_arguments(step, "corpus/demo", "runs/r", 0, 1)])
        config = _train_config(args, None)
        assert all(getattr(config, key) == value for key, value in step.settings.items()), step.name
        if step.init_from is not None:
            assert args.init_from == Path(f"runs/r/{step.init_from}/last.pt")
            assert step.init_from in [earlier.name for earlier in recipe.steps]


@pytest.mark.parametrize("name", [n for n in sorted(RECIPES) if (STORE / "demo" / n.split("-v")[1]).is_dir()])
def test_the_export_is_the_one_the_shipped_model_records(name):
    recipe = RECIPES[name]
    evaluation = json.loads((STORE / recipe.model / str(recipe.version) / "model.json").read_text())["evaluation"]
    assert evaluation["prior_form"] == recipe.export.prior
    assert evaluation["prior_scale"] == recipe.export.prior_scale
    assert evaluation.get("style_prior_scale") == recipe.export.style_prior_scale


def test_options_that_name_a_choice_are_checked_and_retired_switches_read_only_when_off():
    with pytest.raises(ValueError, match="joint_weighting='joints': expected one of channel, variance"):
        TrainConfig(joint_weighting="joints")
    with pytest.raises(ValueError, match="speech_front_end='loud'"):
        TrainConfig().with_settings(["speech_front_end=loud"])
    old = TrainConfig().to_dict() | {"speed_distribution_weight": 0.0, "speed_distribution_frames": 20}
    assert TrainConfig.from_dict(old) == TrainConfig()
    with pytest.raises(ValueError, match="uses switches that have left the code: {'speed_distribution_weight': 0.5}"):
        TrainConfig.from_dict(old | {"speed_distribution_weight": 0.5})


def test_a_recipe_runs_its_steps_into_one_run_and_exports(tmp_path, monkeypatch, capsys):
    from bodyformer.data.corpus_builder import CorpusConfig, build_corpus

    corpus = tmp_path / "corpus"
    build_corpus(CorpusConfig(source=CLIPS, out=corpus, hours=0.02, seed=0, recording_seconds=(20.0, 25.0)),
                 progress=False)
    tiny = Recipe("tiny-test", "two tiny steps", "tiny", 3,
                  (TrainingStep("base", "tiny", {"style_dims": 16}, epochs=1, epochs_pretrain=1),
                   TrainingStep("tuned", "tiny", {"style_dims": 16, "lr": 1e-4}, epochs=1, init_from="base")),
                  ExportStep("gaussian", 0.5))
    monkeypatch.setitem(recipes.RECIPES, tiny.name, tiny)
    run = tmp_path / "run"
    assert main(["recipe", "tiny-test", "--corpus", str(corpus), "--out", str(run), "--threads", "1"]) == 0
    printed = capsys.readouterr().out.splitlines()
    commands = [line.split()[1] for line in printed if re.match(r"bodyformer \w+ --", line)]
    assert commands == ["train", "train", "export"]
    tuned = json.loads((run / "tuned" / "config.json").read_text())
    assert tuned["init_from"] == str(run / "base" / "last.pt") and tuned["train"]["lr"] == 1e-4
    manifest = json.loads((run / "model" / "tiny" / "3" / "model.json").read_text())
    assert manifest["name"] == "tiny" and manifest["evaluation"]["prior_scale"] == 0.5


def test_an_unknown_recipe_is_one_line_naming_the_recipes(capsys):
    assert main(["recipe", "demo-v99", "--corpus", "c", "--out", "o"]) == 2
    assert "no recipe 'demo-v99'; the recipes: demo-v10, demo-v11, demo-v12, demo-v13" in capsys.readouterr().err
