"""`bodyformer train` on saved synthetic windows, and on a tiny built corpus where the tools exist."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import torch


from bodyformer.cli import main  # noqa: E402
from bodyformer.train.checkpoint import load_checkpoint, load_model  # noqa: E402
from bodyformer.train.corpus import save_windows  # noqa: E402

TEXT_ENCODER = Path(__file__).resolve().parents[2] / "model_store" / "text-encoders" / "all-minilm-l6-v2"


def _train(windows_dir, run_dir, *extra: str) -> int:
    return main(["train", "--windows", str(windows_dir), "--config", "tiny", "--out", str(run_dir),
                 "--epochs-pretrain", "1", "--epochs", "1", "--threads", "1", *extra])


@pytest.fixture
def windows_dir(tmp_path, windows_factory):
    save_windows(tmp_path / "windows", windows_factory(clips=2), windows_factory(clips=1, seed=1))
    return tmp_path / "windows"


def test_both_phases_then_resume(windows_dir, tmp_path):
    run = tmp_path / "run"
    assert _train(windows_dir, run) == 0
    config = json.loads((run / "config.json").read_text())
    assert config["model"]["window"] == 16
    # the libraries that trained it, so a rerun elsewhere knows what it compares against
    assert config["software"]["torch"] == torch.__version__ and config["software"]["device"] == "cpu"
    assert load_checkpoint(run / "last.pt")["epoch"] == 1
    assert _train(windows_dir, run, "--resume", "--epochs", "2") == 0
    state = load_checkpoint(run / "last.pt")
    assert (state["phase"], state["epoch"]) == ("crossmodal", 2)
    rows = list(csv.DictReader((run / "epochs.csv").open()))
    assert [r["phase"] for r in rows].count("pretrain") == 2  # train + val, once
    model, _ = load_model(run / "best.pt")
    assert model.config.pose_dim == 18


def test_ablation_switches_reach_the_configs(windows_dir, tmp_path):
    run = tmp_path / "run"
    assert _train(windows_dir, run, "--no-mpe", "--no-audio", "--no-words", "--no-pretrain", "--seed", "3") == 0
    config = json.loads((run / "config.json").read_text())
    assert not config["model"]["use_mpe"] and not config["model"]["use_audio"] and not config["model"]["use_words"]
    assert not config["train"]["pretrain"] and config["train"]["seed"] == 3
    assert "pretrain" not in (run / "log.jsonl").read_text()


def test_set_changes_any_train_config_field_and_refuses_what_it_cannot_read(windows_dir, tmp_path, capsys):
    run = tmp_path / "run"
    assert _train(windows_dir, run, "--set", "scheduled_sampling=0.75", "--set", "joint_weighting=variance",
                  "--set", "pretrain=false") == 0
    config = json.loads((run / "config.json").read_text())["train"]
    assert (config["scheduled_sampling"], config["joint_weighting"], config["pretrain"]) == (0.75, "variance", False)
    for wrong in ("scheduled_sampling=lots", "no_such_field=1", "pretrain=maybe"):
        assert _train(windows_dir, tmp_path / "other", "--set", wrong) == 2
        assert wrong.split("=")[0] in capsys.readouterr().err
    assert _train(windows_dir, run, "--resume", "--set", "scheduled_sampling=1.0") == 2


def test_init_from_fine_tunes_a_trained_run_without_pre_training(windows_dir, tmp_path, capsys):
    import torch

    first = tmp_path / "first"
    assert _train(windows_dir, first, "--no-mpe") == 0
    tuned = tmp_path / "tuned"
    # at lr 0 the fine-tuned weights stay the ones it started from, and the network is the first run's
    assert _train(windows_dir, tuned, "--init-from", str(first / "last.pt"), "--set", "lr=0") == 0
    config = json.loads((tuned / "config.json").read_text())
    assert config["init_from"] == str(first / "last.pt")
    assert not config["train"]["pretrain"] and not config["model"]["use_mpe"]
    assert "pretrain" not in (tuned / "log.jsonl").read_text()
    started, ended = load_checkpoint(first / "last.pt")["model"], load_checkpoint(tuned / "last.pt")["model"]
    assert all(torch.equal(started[k], ended[k]) for k in started)
    assert _train(windows_dir, tuned, "--resume", "--init-from", str(first / "last.pt")) == 2
    assert "drop --init-from" in capsys.readouterr().err
    assert _train(windows_dir, tmp_path / "other", "--init-from", str(tmp_path / "missing.pt")) == 2
    assert "missing.pt" in capsys.readouterr().err


def test_trained_weights_put_the_learned_prior_back_where_a_servable_checkpoint_replaced_it():
    import torch

    from bodyformer.train.checkpoint import trained_weights

    servable = {"model": {"prior.mu": torch.zeros(2), "prior.logvar": torch.zeros(2), "head.weight": torch.ones(2)},
                "learned_prior": {"mu": torch.full((2,), 0.5), "logvar": torch.full((2,), -1.0)}}
    weights = trained_weights(servable)
    assert weights["prior.mu"].tolist() == [0.5, 0.5] and weights["prior.logvar"].tolist() == [-1.0, -1.0]
    assert torch.equal(weights["head.weight"], torch.ones(2))
    assert servable["model"]["prior.mu"].tolist() == [0.0, 0.0]  # the checkpoint itself is left as it was


@pytest.mark.slow
def test_train_from_a_built_corpus(tmp_path):
    from bodyformer.data.corpus_builder import CorpusConfig, build_corpus

    clips = Path(__file__).resolve().parents[1] / "fixtures" / "data" / "bandai-namco"
    corpus = tmp_path / "corpus"
    build_corpus(CorpusConfig(source=clips, out=corpus, hours=0.02, seed=0, recording_seconds=(20.0, 25.0)),
                 progress=False)
    run = tmp_path / "run"
    assert main(["train", "--corpus", str(corpus), "--config", "tiny", "--out", str(run), "--epochs-pretrain", "1",
                 "--epochs", "2", "--threads", "1", "--text-encoder", str(TEXT_ENCODER),
                 "--set", "free_run_every=1", "--set", "free_run_figures=true", "--set", "free_run_samples=2",
                 "--set", "word_pca_fit=classes", "--set", "tagged_words=0.5", "--set", "short_windows=0.5",
                 "--set", "mirrored=0.5"]) == 0
    assert (run / "windows" / "train.npz").exists()
    # the gesture tags the run trained with, in its word space, for the export to carry
    from bodyformer.speech.gesture_tags import GestureTags
    from bodyformer.data.windows import TrainingWindows

    tags = GestureTags.load(run / "gesture_tags.npz")
    assert tags.classes and tags.vectors.shape == (len(tags.classes), 32)
    assert (TrainingWindows.load(run / "windows" / "train.npz").tag_class >= 0).any()
    # and the skeleton's mirror, which the mirrored windows used
    from bodyformer.motion.mirror import Mirror

    names = load_checkpoint(run / "last.pt")["joint_names"]
    partner = Mirror.load(run / "mirror.npz").partner
    assert names[partner[names.index("Hand_L")]] == "Hand_R" and names[partner[names.index("Spine")]] == "Spine"
    # --set reaches the word columns too: the run's words were projected by the class-fitted basis
    assert (run / "word_pca.npz").read_bytes() == (corpus / "word_pca-classes.npz").read_bytes()
    state = load_checkpoint(run / "last.pt")
    assert len(state["joint_names"]) * 6 == state["model_config"]["pose_dim"]
    # each free-running epoch scored whole validation recordings as `bodyformer evaluate` does, was
    # kept, and best.pt is the epoch with the lowest choice score
    rows = [r for r in csv.DictReader((run / "epochs.csv").open()) if r["phase"] == "crossmodal" and r["split"] == "val"]
    scores = [float(r["choice_score"]) for r in rows]
    assert len(scores) == 2 and all(score > 0 for score in scores)
    for row in rows:
        assert 0 <= float(row["val_stroke_found"]) <= 1 and float(row["val_fgd"]) > 0
        assert float(row["val_jerk_ratio"]) > 0  # logged beside the speed ratios, not scored
    # the FGD ratio is to one reference, real train motion on these recordings, scored once
    references = [float(r["val_fgd"]) / float(r["val_fgd_ratio"]) for r in rows]
    assert references[0] > 0 and references[1] == pytest.approx(references[0])
    best = load_checkpoint(run / "best.pt")
    assert best["best_epoch"] == 1 + scores.index(min(scores)) and best["best_val"] == pytest.approx(min(scores))
    kept = sorted(path.name for path in run.glob("epoch-*.pt"))
    assert kept == ["epoch-001.pt", "epoch-002.pt"] and "optimizer" not in load_checkpoint(run / kept[0])

    # the kept epochs ranked again afterwards, on the same figures
    report = tmp_path / "ranked"
    exported = tmp_path / "store" / "tiny" / "1"  # a kept epoch exports as best.pt does
    assert main(["export", "--checkpoint", str(run / kept[0]), "--corpus", str(corpus), "--out", str(exported),
                 "--prior-scale", "0.35"]) == 0
    # trained on mirrored windows, each recording's mirror image is a style component of its own
    styled = tmp_path / "store" / "tiny" / "2"
    live_window = state["model_config"]["window"] // 2  # and live streams decode in windows half as long
    assert main(["export", "--checkpoint", str(run / "best.pt"), "--corpus", str(corpus), "--out", str(styled),
                 "--prior", "styles", "--encoder-context-frames", str(live_window)]) == 0
    assert json.loads((styled / "model.json").read_text())["encoder_context_frames"] == live_window
    recordings = set(TrainingWindows.load(run / "windows" / "train.npz").recording_ids)
    with np.load(styled / "prior.npz") as prior:
        assert prior["component_mu"].shape[0] == 2 * len(recordings)
    styles = json.loads((styled / "model.json").read_text())["styles"]
    assert sorted(k for style in styles for k in style["components"]) == list(range(2 * len(recordings)))
    assert main(["evaluate", "--checkpoints", *(str(run / name) for name in kept), "--corpus", str(corpus),
                 "--out", str(report), "--num-samples", "2", "--ablation", f"exported={exported}"]) == 0
    ranked = json.loads((report / "checkpoints.json").read_text())
    # scored alike: the same figures as its checkpoint's row
    assert [row["checkpoint"] for row in ranked["others"]] == ["exported"]
    assert ranked["others"][0]["val_fgd"] == pytest.approx(ranked["checkpoints"][0]["val_fgd"], rel=1e-4)
    ranked = ranked["checkpoints"]
    assert [row["epoch"] for row in ranked] == [1, 2]
    assert [row["val_fgd"] for row in ranked] == pytest.approx([float(r["val_fgd"]) for r in rows], rel=1e-4)
    table = (report / "CHECKPOINTS.md").read_text()
    assert f"**{run / kept[scores.index(min(scores))]}**" in table and (report / "checkpoints.png").stat().st_size
    assert main(["evaluate", "--checkpoints", str(run / "epoch-009.pt"), "--corpus", str(corpus),
                 "--out", str(report)]) == 2
