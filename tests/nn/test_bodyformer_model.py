"""BodyFormer modules on the tiny config: shapes, causality, cache parity, ablation switches."""
from __future__ import annotations

import pytest

import torch

from bodyformer.nn import (  # noqa: E402
    MAB,
    AlignmentBias,
    MODEL_CONFIGS,
    BodyFormer,
    BodyFormerConfig,
    EmbeddingLayer,
    GlobalPositionalEmbedding,
    LearnablePrior,
    ModePositionalEmbedding,
    MultiHeadAttention,
    ProjectionNet,
    SetTransformerPosterior,
)

torch.set_num_threads(1)
B, T, J = 3, 12, 4


@pytest.fixture(params=[True, False], ids=["alignment-bias", "paper-cross-attention"])
def config(request) -> BodyFormerConfig:
    return MODEL_CONFIGS["tiny"].with_(pose_dim=6 * J, n_decoder_layers=2, alignment_bias=request.param)


@pytest.fixture
def inputs():
    g = torch.Generator().manual_seed(0)
    speech = torch.randn(B, T, 59, generator=g)
    mode = torch.randint(0, 3, (B, T), generator=g)
    mode_time = torch.randint(0, 8, (B, T), generator=g).float()
    motion = torch.randn(B, T, 6 * J, generator=g)
    return speech, mode, mode_time, motion


@pytest.fixture
def model(config) -> BodyFormer:
    torch.manual_seed(0)
    return BodyFormer(config).eval()


def test_module_shapes(config, inputs):
    speech, mode, mode_time, motion = inputs
    d = config.d_model
    h = torch.randn(B, T, d)
    t = torch.arange(T).float().expand(B, T)
    assert ProjectionNet(config, 59)(speech).shape == (B, T, d)
    assert GlobalPositionalEmbedding(config)(t).shape == (B, T, d)
    assert ModePositionalEmbedding(config)(mode, mode_time).shape == (B, T, d)
    assert EmbeddingLayer(config)(h, t, mode, mode_time).shape == (B, T, d)
    assert MultiHeadAttention(config)(h, h[:, :5]).shape == (B, T, d)
    assert MAB(config)(h[:, :1], h).shape == (B, 1, d)
    mu, logvar = SetTransformerPosterior(config)(h)
    assert mu.shape == logvar.shape == (B, d)
    assert LearnablePrior(config).sample(5).shape == (5, d)


def test_model_shapes(model, config, inputs):
    speech, mode, mode_time, motion = inputs
    memory = model.encode(speech, mode, mode_time)
    assert memory.shape == (B, T, config.d_model)
    mu, logvar = model.posterior_params(motion, mode, mode_time)
    assert mu.shape == (B, config.d_model)
    assert model(speech, mode, mode_time, model.shift(motion), mu).shape == (B, T, 6 * J)
    assert model(speech, mode, mode_time, motion, None, cross_attention=False).shape == (B, T, 6 * J)
    assert model.cross_kv(memory).shape == (2, 2, B, config.n_heads, T, config.d_model // config.n_heads)


def test_gpe_is_sin_cos_of_learnable_frequency(config):
    gpe = GlobalPositionalEmbedding(config)
    t = torch.tensor([[0.0, 3.0]])
    out = gpe(t)
    half = config.d_model // 2
    assert torch.allclose(out[0, 1, :half], torch.sin(3.0 * gpe.frequency))
    assert torch.allclose(out[0, 0, half:], torch.ones(half))
    assert gpe.frequency.requires_grad


def test_mpe_uses_one_frequency_set_per_mode(config):
    mpe = ModePositionalEmbedding(config)
    with torch.no_grad():
        mpe.frequency[1] *= 2.0
    t = torch.full((1, 3), 2.0)
    out = mpe(torch.tensor([[0, 1, 2]]), t)
    assert not torch.allclose(out[0, 0], out[0, 1])
    assert torch.allclose(out[0, 0], out[0, 2])  # modes 0 and 2 still share their initial frequencies


def test_alignment_bias_is_zero_on_the_own_frame_and_falls_with_distance(config):
    bias = AlignmentBias(config)(torch.tensor([0.0, 5.0]), 9)  # [H,2,9]
    assert bias.shape == (config.n_heads, 2, 9)
    assert torch.all(bias[:, 1, 5] == 0)
    assert torch.all(bias[:, 1, :5].diff(dim=-1) > 0) and torch.all(bias[:, 1, 5:].diff(dim=-1) < 0)
    assert torch.all(bias[0] <= bias[-1])  # the first head is the most local


def test_shift_puts_start_pose_first(model, inputs):
    motion = inputs[3]
    prev = model.shift(motion)
    assert torch.equal(prev[:, 0], model.start_pose.expand(B, -1))
    assert torch.equal(prev[:, 1:], motion[:, :-1])


def test_decoder_cannot_see_the_future(model, inputs):
    speech, mode, mode_time, motion = inputs
    eta = torch.randn(B, model.config.d_model)
    out = model(speech, mode, mode_time, model.shift(motion), eta)
    changed = motion.clone()
    changed[:, 6] += 5.0  # pose 6 is the decoder input at position 7
    out2 = model(speech, mode, mode_time, model.shift(changed), eta)
    assert torch.allclose(out[:, :7], out2[:, :7], atol=1e-6)  # outputs at t <= 6 unchanged
    assert not torch.allclose(out[:, 7:], out2[:, 7:])


def test_encoder_sees_the_whole_window(model, inputs):
    speech, mode, mode_time, _ = inputs
    changed = speech.clone()
    changed[:, -1] += 5.0
    memory = model.encode(speech, mode, mode_time)
    assert not torch.allclose(memory[:, 0], model.encode(changed, mode, mode_time)[:, 0])


def test_cross_attention_bypass_ignores_speech(model, inputs):
    speech, mode, mode_time, motion = inputs
    a = model(speech, mode, mode_time, motion, None, cross_attention=False)
    b = model(torch.randn_like(speech), mode, mode_time, motion, None, cross_attention=False)
    assert torch.equal(a, b)


def test_kv_cache_sampling_equals_slow_sampling(model, inputs):
    speech, mode, mode_time, motion = inputs
    fast = model.sample(speech[0], mode[0], mode_time[0], num_samples=4, temperature=0.8,
                        generator=torch.Generator().manual_seed(7))
    slow = model.sample_without_cache(speech[0], mode[0], mode_time[0], num_samples=4, temperature=0.8,
                                      generator=torch.Generator().manual_seed(7))
    assert fast.shape == (4, T, 6 * J)
    assert torch.allclose(fast, slow, atol=1e-5)
    assert not torch.allclose(fast[0], fast[1])  # one eta per sample: the samples differ


def test_sampling_matches_teacher_forcing_on_its_own_output(model, inputs):
    speech, mode, mode_time, _ = inputs
    out = model.sample(speech[0], mode[0], mode_time[0], num_samples=2, temperature=0.0)
    eta = model.prior.mu.expand(2, -1)  # temperature 0 gives the prior mean
    forced = model(speech[:1].expand(2, -1, -1), mode[:1].expand(2, -1), mode_time[:1].expand(2, -1),
                   model.shift(out), eta)
    assert torch.allclose(forced, out, atol=1e-5)


def test_seed_motion_fixes_the_first_frames(model, inputs):
    speech, mode, mode_time, motion = inputs
    seed = motion[0, :3]
    fast = model.sample(speech[0], mode[0], mode_time[0], 2, 1.0, torch.Generator().manual_seed(1), seed)
    slow = model.sample_without_cache(speech[0], mode[0], mode_time[0], 2, 1.0,
                                      torch.Generator().manual_seed(1), seed)
    assert torch.equal(fast[:, :3], seed.expand(2, -1, -1))
    assert torch.allclose(fast, slow, atol=1e-5)


def test_same_generator_seed_same_samples(model, inputs):
    speech, mode, mode_time, _ = inputs
    a = model.sample(speech[0], mode[0], mode_time[0], 2, 1.0, torch.Generator().manual_seed(3))
    b = model.sample(speech[0], mode[0], mode_time[0], 2, 1.0, torch.Generator().manual_seed(3))
    assert torch.equal(a, b)


def test_ablation_switches(config, inputs):
    speech, mode, mode_time, _ = inputs
    no_mpe = BodyFormer(config.with_(use_mpe=False))
    assert no_mpe.speech_embed.mpe is None
    assert not any("mpe" in name for name in no_mpe.state_dict())
    no_audio = BodyFormer(config.with_(use_audio=False)).eval()
    changed = speech.clone()
    changed[..., :27] = torch.randn_like(changed[..., :27])
    assert torch.equal(no_audio.encode(speech, mode, mode_time), no_audio.encode(changed, mode, mode_time))
    no_words = BodyFormer(config.with_(use_words=False)).eval()
    changed = speech.clone()
    changed[..., 27:] = 0.0
    assert torch.equal(no_words.encode(speech, mode, mode_time), no_words.encode(changed, mode, mode_time))


def test_a_cut_right_context_hears_no_further_than_its_lookahead(model, config, inputs):
    speech, mode, mode_time, motion = inputs
    hops = config.n_encoder_layers + 1  # each encoder layer and the cross-attention look ahead once
    per_hop = torch.tensor([0, 2, 1 << 20])  # frames past its own that each window's frames hear, per hop
    changed = speech.clone()
    changed[:, 8:] = torch.randn_like(changed[:, 8:])  # speech from frame 8 on
    prev = model.shift(motion)
    before = model(speech, mode, mode_time, prev, right_context=per_hop)
    after = model(changed, mode, mode_time, prev, right_context=per_hop)
    assert torch.allclose(before[0, :8], after[0, :8], atol=1e-6)  # frames < 8 never hear frame 8
    heard_from = 8 - hops * 2
    assert torch.allclose(before[1, :heard_from], after[1, :heard_from], atol=1e-6)
    assert not torch.allclose(before[1, 7], after[1, 7], atol=1e-4)  # frame 7 hears frames 8 and 9
    assert not torch.allclose(before[2, :8], after[2, :8], atol=1e-4)  # the whole window, as offline
    assert torch.allclose(model(speech, mode, mode_time, prev)[2], before[2], atol=1e-6)


def test_config_round_trip_and_checks(config):
    assert BodyFormerConfig.from_dict(config.to_dict()) == config
    # a checkpoint from before the timeless posterior (v6's trial) left the code reads where it was off
    assert BodyFormerConfig.from_dict(config.to_dict() | {"posterior_positions": True}) == config
    with pytest.raises(ValueError, match="left the code: {'posterior_positions': False}"):
        BodyFormerConfig.from_dict(config.to_dict() | {"posterior_positions": False})
    with pytest.raises(ValueError):
        BodyFormerConfig.from_dict({**config.to_dict(), "bogus": 1})
    with pytest.raises(ValueError):
        config.with_(n_heads=3)
    assert MODEL_CONFIGS["paper"].d_model == 512
