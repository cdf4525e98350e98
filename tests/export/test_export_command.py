import shutil
from pathlib import Path

import numpy as np
import torch

from bodyformer.cli import main
from bodyformer.data.windows import TrainingWindows
from bodyformer.constants import SPEECH_DIM, WORD_DIM
from bodyformer.motion.bvh import read_bvh
from bodyformer.runtime.manifest import ModelManifest
from bodyformer.speech.pca import WordPCA
from bodyformer.train.checkpoint import save_checkpoint
from modelkit import FIXTURE_SKELETON, random_model


def _checkpoint_state(model) -> dict:
    """What the trainer saves of a model, with unit normalisation and the fixture's skeleton."""
    joints = read_bvh(FIXTURE_SKELETON).skeleton
    P = model.config.pose_dim
    return {"model_config": model.config.to_dict(), "model": model.state_dict(), "best_val": 0.5,
            "normalisation": {"speech_mean": torch.zeros(SPEECH_DIM), "speech_std": torch.ones(SPEECH_DIM),
                              "motion_mean": torch.zeros(P), "motion_std": torch.ones(P)},
            "joint_names": list(joints.names), "parents": joints.parents.tolist(), "fps": 20}


def _corpus(tmp_path) -> Path:
    """A training corpus as export reads it: a skeleton BVH and a word PCA."""
    corpus = tmp_path / "corpus"
    (corpus / "train").mkdir(parents=True)
    shutil.copy(FIXTURE_SKELETON, corpus / "train" / "a.bvh")
    WordPCA.fit(np.random.default_rng(0).standard_normal((100, 384)), WORD_DIM).save(corpus / "word_pca.npz")
    return corpus


def test_export_command_writes_a_loadable_version(tmp_path):
    model = random_model()
    joints = read_bvh(FIXTURE_SKELETON).skeleton
    save_checkpoint(tmp_path / "best.pt", _checkpoint_state(model))
    corpus = _corpus(tmp_path)
    out = tmp_path / "store" / "demo" / "2"
    assert main(["export", "--checkpoint", str(tmp_path / "best.pt"), "--out", str(out), "--corpus", str(corpus)]) == 0
    manifest = ModelManifest.load(out)
    assert (manifest.name, manifest.version, manifest.joint_names) == ("demo", 2, joints.names)
    assert read_bvh(out / "skeleton.bvh").num_frames == 1
    assert np.array_equal(np.load(out / "word_pca.npz")["components"], np.load(corpus / "word_pca.npz")["components"])

    # a run's own PCA (bodyformer train keeps it beside the checkpoint) wins over the corpus's
    run_pca = WordPCA.fit(np.random.default_rng(1).standard_normal((100, 384)), WORD_DIM)
    run_pca.save(tmp_path / "word_pca.npz")
    out = tmp_path / "store" / "demo" / "3"
    assert main(["export", "--checkpoint", str(tmp_path / "best.pt"), "--out", str(out), "--corpus", str(corpus)]) == 0
    assert np.allclose(np.load(out / "word_pca.npz")["components"], run_pca.components)

    # --prior-scale narrows the served prior: its std is the checkpoint's times the scale
    out = tmp_path / "store" / "demo" / "4"
    assert main(["export", "--checkpoint", str(tmp_path / "best.pt"), "--out", str(out), "--corpus", str(corpus),
                 "--prior-scale", "0.5"]) == 0
    std = np.exp(0.5 * np.load(out / "prior.npz")["logvar"])
    assert np.allclose(std, 0.5 * np.exp(0.5 * model.prior.logvar.detach().numpy()), rtol=1e-5)
    assert ModelManifest.load(out).evaluation["prior_scale"] == 0.5
    assert "sampled from a learned prior (spread x 0.5)." in (out / "MODEL_CARD.md").read_text()


def test_export_samples_the_posterior_mixture_when_asked(tmp_path, capsys):
    model = random_model()
    d = model.config.d_model
    state = _checkpoint_state(model)
    corpus = _corpus(tmp_path)
    save_checkpoint(tmp_path / "old.pt", state)
    args = ["export", "--out", str(tmp_path / "store" / "demo" / "5"), "--corpus", str(corpus), "--prior", "mixture"]
    assert main(args + ["--checkpoint", str(tmp_path / "old.pt")]) != 0
    assert "--prior gaussian" in capsys.readouterr().err  # an older checkpoint says what to do instead

    components = torch.randn(6, d) * 2
    save_checkpoint(tmp_path / "best.pt", state | {"posterior_mixture": {"mu": components,
                                                                         "logvar": torch.full((6, d), -4.0)}})
    assert main(args + ["--checkpoint", str(tmp_path / "best.pt"), "--prior-scale", "0.5"]) == 0
    prior = np.load(tmp_path / "store" / "demo" / "5" / "prior.npz")
    mean = components.mean(0).numpy()
    assert np.allclose(prior["component_mu"], mean + 0.5 * (components.numpy() - mean), atol=1e-5)
    assert np.allclose(prior["mu"], mean, atol=1e-5)
    assert ModelManifest.load(tmp_path / "store" / "demo" / "5").evaluation["prior_form"] == "mixture"
    card = (tmp_path / "store" / "demo" / "5" / "MODEL_CARD.md").read_text()
    assert "sampled from a mixture of the training windows' posteriors (spread x 0.5)." in card

    # --prior full: the Gaussian with the posterior means' covariance, its factor in the file
    out = tmp_path / "store" / "demo" / "6"
    assert main(["export", "--out", str(out), "--corpus", str(corpus), "--prior", "full",
                 "--checkpoint", str(tmp_path / "best.pt")]) == 0
    prior = np.load(out / "prior.npz")
    covariance = np.cov(components.numpy(), rowvar=False, bias=True) + np.exp(-4.0) * np.eye(d)
    assert np.allclose(prior["scale_tril"] @ prior["scale_tril"].T, covariance, atol=1e-4)
    assert ModelManifest.load(out).evaluation["prior_form"] == "full"
    assert "sampled from a full-covariance Gaussian fitted to the aggregate posterior" in (out / "MODEL_CARD.md").read_text()


def test_export_samples_the_training_recordings_styles(tmp_path, capsys):
    """--prior styles: one component per training recording, at the mean of its windows' posteriors,
    read from the windows the run kept beside its checkpoint."""
    model = random_model()
    joints = read_bvh(FIXTURE_SKELETON).skeleton
    P, T = model.config.pose_dim, 24
    (tmp_path / "run").mkdir()
    save_checkpoint(tmp_path / "run" / "best.pt", _checkpoint_state(model))
    corpus = _corpus(tmp_path)
    out = tmp_path / "store" / "demo" / "7"
    args = ["export", "--checkpoint", str(tmp_path / "run" / "best.pt"), "--out", str(out), "--corpus", str(corpus),
            "--prior", "styles", "--prior-scale", "0.5"]
    assert main(args) != 0
    assert "windows/train.npz: missing" in capsys.readouterr().err

    rng = np.random.default_rng(1)
    windows = TrainingWindows(
        speech=np.zeros((5, T, SPEECH_DIM), np.float32), mode=np.zeros((5, T), np.int64),
        mode_time=np.tile(np.arange(T, dtype=np.float32), (5, 1)),
        motion=(rng.normal(0, 1, (5, T, P)) + np.array([0, 0, 0, 2, 2])[:, None, None]).astype(np.float32),
        joint_names=tuple(joints.names), parents=joints.parents, fps=20,
        recording_ids=("r1", "r1", "r1", "r2", "r2"), starts=np.array([0, 24, 48, 0, 24]),
        gesture=np.zeros((5, T), bool))
    (tmp_path / "run" / "windows").mkdir()
    windows.save(tmp_path / "run" / "windows" / "train.npz")
    assert main(args) == 0
    with torch.no_grad():
        mu, _ = model.posterior_params(torch.as_tensor(windows.motion), torch.as_tensor(windows.mode),
                                       torch.as_tensor(windows.mode_time))
    styles = np.stack([mu[:3].mean(0).numpy(), mu[3:].mean(0).numpy()])
    prior = np.load(out / "prior.npz")
    assert np.allclose(prior["component_mu"], styles.mean(0) + 0.5 * (styles - styles.mean(0)), atol=1e-4)
    assert ModelManifest.load(out).evaluation["prior_form"] == "styles"
    assert "sampled from a mixture over the training recordings, one style each (spread x 0.5)." in \
        (out / "MODEL_CARD.md").read_text()

    # --style-prior-scale spreads the style half (the last style_dims dimensions) by its own factor
    d = model.config.d_model
    assert main(args + ["--style-prior-scale", "1.0"]) != 0
    assert "no style half" in capsys.readouterr().err  # this run was trained without style_dims
    save_checkpoint(tmp_path / "run" / "best.pt", _checkpoint_state(model) | {"train_config": {"style_dims": d // 2}})
    assert main(args + ["--style-prior-scale", "1.0"]) == 0
    prior, centre = np.load(out / "prior.npz"), styles.mean(0)
    spread = np.r_[np.full(d - d // 2, 0.5), np.ones(d // 2)]
    assert np.allclose(prior["component_mu"], centre + spread * (styles - centre), atol=1e-4)
    assert ModelManifest.load(out).evaluation["style_prior_scale"] == 1.0
    assert "one style each (spread x 0.5, its style half x 1)." in (out / "MODEL_CARD.md").read_text()
