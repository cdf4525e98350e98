"""The style latent (TrainConfig.style_dims): part of eta comes from another window of the same
recording, so it can carry only what the recording keeps throughout."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from bodyformer.nn import MODEL_CONFIGS, BodyFormer
from bodyformer.train.config import TRAIN_CONFIGS
from bodyformer.train.data import recording_partners, training_data
from bodyformer.train.objectives import CrossModalObjective, window_posteriors, with_partner_style
from bodyformer.train.trainer import Trainer

torch.set_num_threads(1)


def test_partners_are_other_windows_of_the_recording_clear_of_it():
    ids = ("a",) * 4 + ("b",) * 2 + ("c",)
    starts = np.array([0, 150, 300, 450, 0, 150, 0])
    partners = [p.tolist() for p in recording_partners(ids, starts, 300)]
    assert partners[0] == [2, 3]  # window 1 overlaps window 0 by half
    assert partners[1] == [3]
    assert partners[3] == [0, 1]
    assert partners[4] == [5] and partners[5] == [4]  # every other window overlaps: those
    assert partners[6] == [6]  # a recording of one window: itself


def test_dataset_items_carry_a_partner_of_the_same_recording(windows):
    data = training_data(windows, val_fraction=0.34, seed=0)
    assert "partner_motion" not in data.train[0]  # off unless a style latent asks for partners
    data.train.draw_partners = True
    torch.manual_seed(0)
    for i in range(len(data.train)):
        item = data.train[i]
        partner = next(j for j in range(len(data.train)) if torch.equal(data.train.motion[j], item["partner_motion"]))
        assert partner != i and partner in data.train.partners[i]


def test_style_columns_come_from_the_partner():
    own, partner = torch.zeros(2, 8), torch.ones(2, 8)
    mixed = with_partner_style(own, partner, 3)
    assert torch.equal(mixed[:, :5], own[:, :5]) and torch.equal(mixed[:, 5:], partner[:, 5:])
    with pytest.raises(ValueError, match="style_dims 8"):
        with_partner_style(own, partner, 8)


def test_the_style_dimensions_come_from_the_partner_window(windows):
    """In training, eta's last style_dims are drawn from the partner's posterior: a window whose
    own motion changes keeps its style columns as long as its partner stays."""
    data = training_data(windows, val_fraction=0.34, seed=0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16))
    objective = CrossModalObjective(model, TRAIN_CONFIGS["tiny"].with_(style_dims=4), torch.ones(3), torch.zeros(32))
    data.train.draw_partners = True
    etas = []
    model.decode = lambda prev, mode, mode_time, eta, memory, right_context=None: etas.append(eta) or prev
    batch = {k: torch.stack([data.train[i][k] for i in range(4)]) for k in data.train[0]}
    moved = batch | {"motion": batch["motion"] + 1.0}
    for b in (batch, moved):
        torch.manual_seed(0)
        objective(b, kl_weight=1.0, motion_dropout=1.0)
    assert torch.allclose(etas[0][:, -4:], etas[1][:, -4:])
    assert not torch.allclose(etas[0][:, :-4], etas[1][:, :-4])


@pytest.mark.parametrize("posture_in_style", [False, True])
def test_a_run_with_a_style_latent_trains(windows, tmp_path, posture_in_style):
    data = training_data(windows, val_fraction=0.34, seed=0)
    config = TRAIN_CONFIGS["tiny"].with_(style_dims=4, kl_units="elements", prior_fit="aggregate",
                                         posture_in_style=posture_in_style)
    summary = Trainer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16), config, data, tmp_path).fit()
    assert np.isfinite(summary["val"]["kl_window"]) and (tmp_path / "best.pt").is_file()


def test_with_posture_in_style_the_own_half_cannot_see_the_posture(windows):
    """posture_in_style: a window moved to another posture (every pose channel shifted alike) keeps
    its own half of eta, and only the style half, from the whole motion, changes."""
    data = training_data(windows, val_fraction=0.34, seed=0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)).eval()
    config = TRAIN_CONFIGS["tiny"].with_(style_dims=4, posture_in_style=True)
    batch = {k: torch.stack([data.train[i][k] for i in range(4)]) for k in ("motion", "mode", "mode_time")}
    moved = batch | {"motion": batch["motion"] + 1.0}
    with torch.no_grad():
        (mu, _), (mu_moved, _) = (window_posteriors(model, [b], config) for b in (batch, moved))
    assert torch.allclose(mu[:, :-4], mu_moved[:, :-4], atol=1e-5)
    assert not torch.allclose(mu[:, -4:], mu_moved[:, -4:], atol=1e-3)
    with torch.no_grad():  # without the switch the own half sees the posture too
        whole, whole_moved = (window_posteriors(model, [b], config.with_(posture_in_style=False))[0] for b in (batch, moved))
    assert not torch.allclose(whole[:, :-4], whole_moved[:, :-4], atol=1e-3)
    with pytest.raises(ValueError, match="set style_dims"):
        CrossModalObjective(model, TRAIN_CONFIGS["tiny"].with_(posture_in_style=True))
