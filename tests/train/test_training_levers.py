"""demo v4's training levers: the KL in ELBO units with free bits, joint weighting, scheduled
sampling, the aggregate-posterior prior and free-running validation."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

import torch

from bodyformer.nn import MODEL_CONFIGS, BodyFormer
from bodyformer.train.checkpoint import load_checkpoint
from bodyformer.train.config import TRAIN_CONFIGS
from bodyformer.constants import FPS, N_MELS
from bodyformer.speech.mel import MEL_POWER_FLOOR
from bodyformer.train.data import drop_words, shorten_windows, training_data, vary_recording
from bodyformer.train.losses import (gesture_frame_weights, joint_variance_weights, kl_term, magnitude_loss,
                                     scheduled_sampling_share, weighted_mse)
from bodyformer.runtime.prior import mixture_prior
from bodyformer.train.objectives import CrossModalObjective, free_running, live_right_context, swap_latents, window_posteriors
from bodyformer.train.trainer import Trainer

torch.set_num_threads(1)

V4_LEVERS = {k: v for k, v in TRAIN_CONFIGS["small-v4"].to_dict().items()
             if k in ("kl_units", "free_bits", "prior_fit", "scheduled_sampling", "scheduled_sampling_passes",
                      "joint_weighting", "word_dropout", "free_run_every")}


def test_kl_in_elbo_units_and_free_bits():
    kl = torch.tensor([2.0, 6.0])  # nats per window, mean 4
    assert kl_term(kl, "latent", 8, 100, 0.0).item() == pytest.approx(4 / 8)
    assert kl_term(kl, "elements", 8, 100, 0.0).item() == pytest.approx(4 / 100)
    held = kl.clone().requires_grad_()
    floor = kl_term(held, "elements", 8, 100, free_bits=5.0)
    floor.backward()
    assert floor.item() == pytest.approx(5 / 100) and held.grad.abs().sum() == 0  # below the floor: no push
    with pytest.raises(KeyError):
        kl_term(kl, "per-dimension", 8, 100, 0.0)


def test_joint_weights_follow_variance_and_weigh_the_mse():
    std = torch.tensor([2.0] * 6 + [1.0] * 6)  # joint 0 has 4x the variance of joint 1
    weights = joint_variance_weights(std)
    assert torch.allclose(weights, torch.tensor([1.6, 0.4]))
    pred, target = torch.zeros(1, 1, 12), torch.cat([torch.zeros(6), torch.ones(6)]).view(1, 1, 12)
    assert weighted_mse(pred, target).item() == pytest.approx(0.5)
    assert weighted_mse(pred, target, weights).item() == pytest.approx(0.5 * 0.4)  # error on the still joint


def test_gesture_frames_take_the_loss_budget():
    gesture = torch.tensor([[True, False, False, False]])
    weights = gesture_frame_weights(gesture, 3.0)
    assert torch.allclose(weights, torch.tensor([[2.0, 2 / 3, 2 / 3, 2 / 3]]))  # 3:1, mean 1
    target = torch.zeros(1, 4, 6)
    on_gesture, off_gesture = target.clone(), target.clone()
    on_gesture[0, 0], off_gesture[0, 1] = 1.0, 1.0  # the same error, on a gesture frame or not
    assert weighted_mse(on_gesture, target, None, weights) == pytest.approx(3 * weighted_mse(off_gesture, target, None, weights))
    assert weighted_mse(on_gesture, target) == weighted_mse(off_gesture, target)  # without: alike
    moving = torch.zeros(1, 4, 6)
    moving[0, 1:, 0] = torch.tensor([1.0, 2.0, 3.0])  # moves at 1 a frame from frame 1 on
    late = moving.clone()
    late[0, 1] = 0.0  # the move into frame 1 (no gesture) is lost, and frame 2's (none either) doubled
    assert magnitude_loss(late, moving, None, weights).item() == pytest.approx(
        (2 / 3 * 1 + 2 / 3 * 1) / 3)


def test_scheduled_sampling_share_ramps_with_the_dropout_annealing():
    assert scheduled_sampling_share(0, 100, 0.5) == 0.0
    assert scheduled_sampling_share(50, 100, 0.5) == pytest.approx(0.25)
    assert scheduled_sampling_share(500, 100, 0.5) == 0.5


def test_dropped_words_look_like_a_request_without_word_timings():
    speech = torch.randn(200, 5, 59)
    no_words = torch.full((59 - N_MELS,), -0.7)  # the normalised zero vector
    out = drop_words(speech, 0.25, no_words)
    dropped = (out[:, :, N_MELS:] == -0.7).all(dim=(1, 2))
    assert 20 < int(dropped.sum()) < 80  # about a quarter of the windows, whole windows only
    assert torch.equal(out[~dropped], speech[~dropped]) and torch.equal(out[:, :, :N_MELS], speech[:, :, :N_MELS])


def test_varied_recordings_change_whole_windows_as_a_room_or_a_telephone_would():
    torch.manual_seed(0)
    mel = torch.randn(400, 30, N_MELS) - 5.0
    out = vary_recording(mel, 0.5)
    varied = (out != mel).any(-1).any(-1)
    assert 150 < int(varied.sum()) < 250  # about half the windows, whole windows only
    assert torch.equal(out[~varied], mel[~varied])
    floor = math.log(MEL_POWER_FLOOR)
    assert torch.isfinite(out).all() and out.min() >= floor
    # some windows lost the bands above a cutoff (a telephone), the rest of each window kept its shape
    top_at_floor = (out[varied][:, :, -1] == floor).all(-1)
    assert 0.2 < float(top_at_floor.float().mean()) < 0.8


def test_live_cut_windows_hear_at_most_a_second_past_each_pose():
    torch.manual_seed(0)
    hops = 3
    cut = live_right_context(1000, 0.5, hops, torch.device("cpu"))
    live = cut < 1 << 20
    assert 0.4 < live.float().mean() < 0.6  # the share asked for; the rest hear the whole window
    assert (hops * cut[live]).max() <= FPS and cut[live].min() >= 1
    assert not (live_right_context(100, 0.0, hops, torch.device("cpu")) < 1 << 20).any()


def test_swapped_latents_come_from_other_windows_and_carry_no_gradient():
    torch.manual_seed(0)
    eta = torch.randn(64, 8, requires_grad=True)
    out = swap_latents(eta, 0.5)
    swapped = ~torch.isclose(out, eta).all(dim=1)
    assert 0.3 < swapped.float().mean() < 0.7
    # a swapped row is the row before it, so it describes another window
    assert torch.equal(out[swapped], eta.detach().roll(1, dims=0)[swapped])
    out.sum().backward()
    assert torch.equal(eta.grad[:, 0], (~swapped).float())
    assert torch.equal(swap_latents(eta, 0.0), eta)


def test_aggregate_posterior_moment_matches_the_posteriors(windows):
    data = training_data(windows, val_fraction=0.34, seed=0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)).eval()
    batch = {k: torch.stack([data.train[i][k] for i in range(len(data.train))]) for k in data.train[0]}
    q_mu, q_logvar = window_posteriors(model, [batch], TRAIN_CONFIGS["tiny"])
    assert torch.equal(q_mu, model.posterior_params(batch["motion"], batch["mode"], batch["mode_time"])[0])
    aggregate = mixture_prior(q_mu.numpy(), q_logvar.numpy())  # what the trainer fits and export serves
    mu, logvar = torch.as_tensor(aggregate.mu), torch.as_tensor(2 * np.log(aggregate.std))
    assert torch.allclose(mu, q_mu.mean(0), atol=1e-6)
    assert torch.allclose(logvar.exp(), q_logvar.exp().mean(0) + q_mu.var(0, unbiased=False), rtol=1e-5)


def test_free_running_is_the_served_sampling(windows):
    """The batched free-running validation generates what `BodyFormer.sample` does for the same eta."""
    torch.manual_seed(0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)).eval()
    data = training_data(windows, val_fraction=0.34, seed=0)
    window = data.val[0]
    generator = torch.Generator().manual_seed(3)
    served = model.sample(window["speech"], window["mode"], window["mode_time"], num_samples=1, generator=generator)
    eta = model.prior.sample(1, generator=torch.Generator().manual_seed(3))
    batch = {k: v.unsqueeze(0) for k, v in window.items()}
    assert torch.allclose(free_running(model, batch, eta), served, atol=1e-5)


def test_rollout_windows_take_their_inputs_from_the_free_running_output(windows):
    """With rollout_windows 2 of 3, the first two windows' pose inputs are the shifted output of the
    served free-running decoder, the third's the scheduled-sampling pass; training mode is kept."""
    torch.manual_seed(0)
    model = BodyFormer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)).train()
    data = training_data(windows, val_fraction=0.34, seed=0)
    batch = {k: torch.stack([data.train[i][k] for i in range(3)]) for k in data.train[0]}
    objective = CrossModalObjective(model, TRAIN_CONFIGS["tiny"].with_(rollout_windows=2))
    speech, mode, mode_time, motion = batch["speech"], batch["mode"], batch["mode_time"], batch["motion"]
    eta = torch.randn(3, model.config.d_model)
    inputs = objective._own_inputs(speech, mode, mode_time, model.shift(motion), eta, 0.0, 1.0, None)
    assert model.training
    model.eval()
    rolled = model.shift(free_running(model, {k: v[:2] for k, v in batch.items()}, eta[:2]))
    assert torch.allclose(inputs[:2], rolled, atol=1e-6)
    assert not torch.allclose(inputs[:2], model.shift(motion[:2]), atol=1e-2)
    passed = model.shift(model(speech[2:], mode[2:], mode_time[2:], model.shift(motion[2:]), eta[2:]))
    assert torch.allclose(inputs[2:], passed, atol=1e-6)
    with pytest.raises(ValueError, match="right_context_cut"):
        CrossModalObjective(model, TRAIN_CONFIGS["tiny"].with_(rollout_windows=2, right_context_cut=0.5))


def test_short_windows_are_consecutive_frames_of_each_window_and_keep_the_partners_whole():
    torch.manual_seed(0)
    B, T = 4, 30
    frame = torch.arange(T, dtype=torch.float32).expand(B, T)  # each tensor holds its frame index
    batch = {"speech": frame.unsqueeze(-1).expand(B, T, 3), "mode": frame.long(), "gesture": frame > 10,
             "motion": frame.unsqueeze(-1).expand(B, T, 2), "partner_motion": frame.unsqueeze(-1).expand(B, T, 2)}
    short = shorten_windows(batch, 12)
    assert short["partner_motion"].shape == (B, T, 2)
    first = short["mode"][:, :1]
    assert torch.equal(short["mode"], first + torch.arange(12))  # 12 consecutive frames
    assert len(set(first.flatten().tolist())) > 1  # each window at its own offset
    assert torch.equal(short["speech"][..., 0], short["mode"].float()) and torch.equal(short["gesture"], short["mode"] > 10)
    with pytest.raises(ValueError, match="31 frames"):
        shorten_windows(batch, 31)


def test_short_windows_train_together_with_free_running_rollouts(windows, tmp_path):
    """The live issue's bounded context is trained with short windows, which keep the rollouts."""
    data = training_data(windows, val_fraction=0.34, seed=0)
    config = TRAIN_CONFIGS["tiny"].with_(short_windows=1.0, short_window_frames=6, rollout_windows=1,
                                         scheduled_sampling=1.0)
    summary = Trainer(MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16), config, data, tmp_path).fit()
    assert math.isfinite(summary["val"]["metric"])


def test_the_levers_train_and_export_the_aggregate_prior(windows, tmp_path):
    data = training_data(windows, val_fraction=0.34, seed=0)
    # with the later switches too: live-cut right contexts and swapped latents
    model_config = MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)
    config = TRAIN_CONFIGS["tiny"].with_(**(V4_LEVERS | {"free_run_every": 1, "gesture_weight": 3.0,
                                                         "right_context_cut": 0.5, "latent_swap": 0.5}))
    summary = Trainer(model_config, config, data, tmp_path).fit()
    val = summary["val"]
    assert {"free_speed_NS", "free_speed_SS", "free_speed_LS", "free_diversity", "kl_window"} <= set(val)
    assert summary["best_val"] == pytest.approx(min(
        json.loads(line)["free_metric"] for line in (tmp_path / "log.jsonl").read_text().splitlines()
        if '"split": "val"' in line and "free_metric" in line))
    steps = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()
             if '"kind": "step"' in line and '"crossmodal"' in line]
    assert steps[-1]["sampled_share"] > 0  # the second pass ran
    best = load_checkpoint(tmp_path / "best.pt")
    assert best["prior_fit"] == "aggregate"
    # the exported prior is the aggregate posterior, not the learned one, and is finite and spread
    assert not torch.allclose(best["model"]["prior.mu"], best["learned_prior"]["mu"])
    assert torch.isfinite(best["model"]["prior.logvar"]).all()
    # beside it, the posteriors it was fitted to, from windows spread over the whole training set
    mixture = best["posterior_mixture"]
    assert mixture["mu"].shape == (len(data.train), model_config.d_model) == mixture["logvar"].shape
    assert torch.allclose(mixture["mu"].mean(0), best["model"]["prior.mu"], atol=1e-5)


def test_tags_mark_the_first_word_of_each_trigger_phrase():
    from pathlib import Path

    from bodyformer.data.genea_reader import GestureLabel, Recording
    from bodyformer.data.lexicon import GESTURE_CLASSES
    from bodyformer.data.windows import tag_frames
    from bodyformer.speech.words import Word

    words = [Word("well", 0.2, 0.5), Word("hey", 1.0, 1.3), Word("there", 1.35, 1.7), Word("this", 2.0, 2.2),
             Word("way", 2.25, 2.6)]
    labels = (GestureLabel("wave", "hey there", False, (1.0, 1.7), (1.0, 2.0), None),
              GestureLabel("guide", "this way", False, (2.0, 2.6), (2.0, 3.0), None),
              GestureLabel("shrug", "well", False, (0.2, 0.5), (0.2, 1.0), None))  # not a class the tags know
    recording = Recording("r", "train", Path("r.wav"), Path("r.bvh"), None, labels)
    tags = tag_frames(recording, words, 60, FPS)
    assert set(np.flatnonzero(tags == GESTURE_CLASSES.index("wave"))) == set(range(20, 26))  # "hey" only
    assert set(np.flatnonzero(tags == GESTURE_CLASSES.index("guide"))) == set(range(40, 44))  # "this" only
    assert (tags[:20] == -1).all() and (tags[26:40] == -1).all() and (tags[44:] == -1).all()


def test_tagged_words_hear_their_class_vector_in_a_share_of_the_windows():
    from bodyformer.train.data import tag_words

    torch.manual_seed(0)
    B, T = 64, 10
    speech = torch.randn(B, T, N_MELS + 32)
    tag_class = torch.full((B, T), -1)
    tag_class[:, 3:5] = 1
    vectors = torch.arange(3 * 32, dtype=torch.float32).view(3, 32)
    tagged = tag_words(speech, tag_class, 0.5, vectors)
    changed = (tagged != speech).any(-1)  # [B,T]
    assert torch.equal(tagged[..., :N_MELS], speech[..., :N_MELS])
    assert not changed[:, :3].any() and not changed[:, 5:].any()
    hit = changed[:, 3]
    assert 16 < int(hit.sum()) < 48  # about half the windows
    assert torch.equal(tagged[hit][:, 3:5, N_MELS:], vectors[1].expand(int(hit.sum()), 2, 32))
    assert torch.equal(tag_words(speech, tag_class, 0.0, vectors), speech)


def test_mirrored_windows_and_their_partners_are_the_capture_mirrored_left_for_right():
    from pathlib import Path

    from bodyformer.data.windows import TrainingWindows
    from bodyformer.motion.bvh import read_bvh
    from bodyformer.motion.mirror import fit_mirror
    from bodyformer.motion.rotations import matrix_to_sixd

    clip = read_bvh(Path(__file__).resolve().parents[1] / "fixtures" / "data" / "bandai-namco"
                    / "dataset-2_raise-up-left-hand_normal_001.bvh")
    rotations = clip.rotations()
    J, T = rotations.shape[1], 8
    mirror = fit_mirror(clip.skeleton, rotations)
    sixd = matrix_to_sixd(rotations).reshape(len(rotations), -1).astype(np.float32)
    starts = np.arange(0, len(sixd) - T, T)[:6]
    windows = TrainingWindows(
        speech=np.random.default_rng(0).normal(size=(len(starts), T, 59)).astype(np.float32),
        mode=np.zeros((len(starts), T), np.int64), mode_time=np.zeros((len(starts), T), np.float32),
        motion=np.stack([sixd[s:s + T] for s in starts]), joint_names=clip.skeleton.names,
        parents=clip.skeleton.parents, fps=20, recording_ids=("a",) * 3 + ("b",) * 3, starts=starts)
    data = training_data(windows, windows, mirror=mirror)
    dataset = data.train
    dataset.mirrored, dataset.draw_partners = 1.0, True
    item = dataset[0]
    raw = item["motion"].numpy() * data.stats.motion_std + data.stats.motion_mean
    source, signs = mirror.sixd()
    expected = (signs * sixd[starts[0]:starts[0] + T].reshape(T, J, 6)[:, source]).reshape(T, -1)
    assert np.allclose(raw, expected, atol=1e-4)
    partner = item["partner_motion"].numpy() * data.stats.motion_std + data.stats.motion_mean
    assert any(np.allclose(partner, (signs * sixd[s:s + T].reshape(T, J, 6)[:, source]).reshape(T, -1), atol=1e-4)
               for s in starts[:3])  # a window of the same recording, mirrored with it
    assert torch.allclose(dataset.mirrored_motion(dataset.mirrored_motion(dataset.motion[0])), dataset.motion[0],
                          atol=1e-4)
    dataset.mirrored = 0.0
    assert torch.equal(dataset[0]["motion"], dataset.motion[0])
