"""The terrain model's architecture (trainer/model.py): shapes per variant, the paper's conv
block with 'same' padding, the frame layout, the shared-state rollout."""

import math

import pytest
import torch

from trainer.model import (
    CONV_LAYERS,
    ModelConfig,
    TerrainModel,
    conv_output_hw,
    count_flops,
    frames_to_input,
    l2_penalty,
    same_padding,
)

B = 3


def images(cfg: ModelConfig, b: int = B):
    g = torch.rand(b, cfg.channels, *cfg.image_hw) if cfg.uses_ground else None
    a = torch.rand(b, cfg.channels, *cfg.image_hw) if cfg.uses_aerial else None
    return g, a


@pytest.mark.parametrize("variant", ["fusion", "ground", "air"])
def test_shapes_per_variant(variant):
    torch.manual_seed(0)
    cfg = ModelConfig(variant=variant)
    m = TerrainModel(cfg).eval()
    assert (m.ground is not None) == (variant in ("fusion", "ground"))
    assert (m.aerial is not None) == (variant in ("fusion", "air"))
    g, a = images(cfg)
    actions = torch.rand(B, cfg.horizon) * 2 - 1
    logits = m(g, a, actions)
    assert logits.shape == (B, cfg.horizon, cfg.num_classes)
    h0, c0, read_map = m.encode(g, a)
    assert read_map is None and h0.shape == c0.shape == (B, cfg.hidden_size)
    # the state layer sees both branches' features in fusion, one in the others
    branches = (variant == "fusion") + 1
    assert m.state_fc.in_features == branches * 64 * 5 * 8
    assert m.lstm.input_size == 1 and m.lstm.hidden_size == cfg.hidden_size


def test_conv_block_is_the_papers():
    assert [c[0] for c in CONV_LAYERS] == [32, 64, 64, 64]
    assert [c[1] for c in CONV_LAYERS] == [8, 4, 4, 3]
    assert [c[2] for c in CONV_LAYERS] == [4, 2, 2, 1]
    m = TerrainModel(ModelConfig(variant="ground"))
    convs = list(m.ground.convs)
    assert [c.in_channels for c in convs] == [12, 32, 64, 64]
    # 'same' padding: each output is ceil(input / stride): 72x128 -> 18x32 -> 9x16 -> 5x8 -> 5x8
    x = torch.rand(1, 12, 72, 128)
    sizes = []
    for conv, pad in zip(convs, m.ground.pads):
        x = conv(torch.nn.functional.pad(x, pad))
        sizes.append(tuple(x.shape[2:]))
    assert sizes == [(18, 32), (9, 16), (5, 8), (5, 8)]
    assert conv_output_hw((72, 128)) == (5, 8)
    assert same_padding(9, 4, 2) == (1, 2)  # TF SAME: the odd pixel goes after
    assert same_padding(72, 8, 4) == (2, 2)


def test_frame_layout_oldest_first_rgb_interleaved():
    frames = torch.zeros(1, 4, 3, 72, 128, dtype=torch.uint8)
    for f in range(4):
        for c in range(3):
            frames[0, f, c] = 10 * f + c
    x = frames_to_input(frames)
    assert x.dtype == torch.float32 and x.shape == (1, 12, 72, 128)
    # channel order [f0.R, f0.G, f0.B, f1.R, ...], scaled to [0, 1]
    expect = torch.tensor([10 * f + c for f in range(4) for c in range(3)], dtype=torch.float32) / 255
    assert torch.allclose(x[0, :, 0, 0], expect)
    with pytest.raises(ValueError):
        frames_to_input(torch.zeros(1, 12, 72, 128, dtype=torch.uint8))


def test_missing_branch_input_is_an_error():
    m = TerrainModel(ModelConfig(variant="fusion"))
    g, _ = images(m.config)
    with pytest.raises(ValueError, match="aerial"):
        m(g, None, torch.zeros(B, 12))
    with pytest.raises(ValueError, match="actions"):
        m(g, g, torch.zeros(B, 11))


def test_shared_state_rollout_equals_per_row():
    torch.manual_seed(1)
    cfg = ModelConfig(variant="fusion", horizon=16, class_names=("smooth", "rough", "obstacle"))
    m = TerrainModel(cfg).eval()
    g, a = images(cfg, 1)
    actions = torch.rand(7, 16) * 2 - 1
    p = m.plan_probs(g, a, actions)
    assert p.shape == (7, 16, 3)
    assert torch.allclose(p.sum(-1), torch.ones(7, 16))
    with torch.no_grad():
        per_row = torch.softmax(m(g.expand(7, -1, -1, -1), a.expand(7, -1, -1, -1), actions), -1)
    assert torch.allclose(p, per_row, atol=1e-6)
    # the actions matter: a different sequence gives different predictions
    assert not torch.allclose(p[0], p[1])


def test_dropout_only_in_training():
    torch.manual_seed(2)
    cfg = ModelConfig(variant="ground", dropout=0.5)
    m = TerrainModel(cfg)
    g, _ = images(cfg, 2)
    act = torch.zeros(2, 12)
    m.train()
    assert not torch.equal(m(g, None, act), m(g, None, act))
    m.eval()
    assert torch.equal(m(g, None, act), m(g, None, act))


def test_view_dropout_zeroes_one_whole_view_on_its_share_of_training_samples():
    torch.manual_seed(3)
    cfg = ModelConfig(variant="fusion", view_dropout=0.4)
    m = TerrainModel(cfg)
    b = 4000
    ground, aerial = torch.ones(b, 7), torch.full((b, 5), 2.0)
    (g, a), kept = m._drop_views([ground, aerial])
    g_off, a_off = (g == 0).all(1), (a == 0).all(1)
    assert not (g_off & a_off).any()  # never both views
    assert torch.equal(kept[0], ~g_off) and torch.equal(kept[1], ~a_off)  # what the path readout is dropped by
    assert ((g == 0).any(1) == g_off).all() and ((a == 0).any(1) == a_off).all()  # a view goes whole or not at all
    assert torch.equal(g[~g_off], ground[~g_off]) and torch.equal(a[~a_off], aerial[~a_off])  # the rest untouched
    assert 0.35 < (g_off | a_off).float().mean() < 0.45
    assert 0.15 < g_off.float().mean() < 0.25 and 0.15 < a_off.float().mean() < 0.25
    gi, ai = images(cfg, 64)
    act = torch.zeros(64, 12)
    m.train()
    assert not torch.equal(m(gi, ai, act), m(gi, ai, act))
    m.eval()  # inference sees both views always
    assert torch.equal(m(gi, ai, act), m(gi, ai, act))
    assert ModelConfig.from_dict({k: v for k, v in cfg.to_dict().items() if k != "view_dropout"}).view_dropout == 0.0
    with pytest.raises(ValueError, match="both views"):
        ModelConfig(variant="ground", view_dropout=0.2)


def test_config_validation_and_round_trip():
    cfg = ModelConfig(variant="air", horizon=16, class_names=("smooth", "rough", "obstacle"), dropout=0.2)
    assert ModelConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.steer_max_rad == pytest.approx(math.radians(30))
    assert cfg.control_period_s == pytest.approx(1 / 6)
    for bad in ({"variant": "both"}, {"class_names": ("a",)}, {"class_names": ("a", "a")}, {"horizon": 0}, {"dropout": 1.0},
                {"view_dropout": -0.1}):
        with pytest.raises(ValueError):
            ModelConfig(**bad)
    with pytest.raises(ValueError, match="unknown"):
        ModelConfig.from_dict({**cfg.to_dict(), "extra": 1})


def test_l2_penalty_covers_weights_not_biases():
    m = TerrainModel(ModelConfig(variant="ground"))
    expect = sum(p.pow(2).sum() for n, p in m.named_parameters() if p.dim() > 1)
    assert torch.allclose(l2_penalty(m), expect)
    with torch.no_grad():
        m.head.bias.fill_(100.0)
    assert torch.allclose(l2_penalty(m), expect)


def test_flop_count_is_dominated_by_the_recurrent_matmuls_at_k4096():
    cfg = ModelConfig()
    f = count_flops(cfg, 4096)
    n = cfg.hidden_size
    assert f.lstm_recurrent == 2 * 4096 * 12 * n * 4 * n
    assert f.lstm_recurrent > 0.9 * f.matmul_like
    naive = count_flops(cfg, 4096, encoder_batch=4096)
    assert naive.conv == 4096 * f.conv


def test_initial_state_is_bounded_and_old_configs_keep_theirs():
    m = TerrainModel(ModelConfig(variant="ground"))
    with torch.no_grad():
        m.state_out.weight.mul_(100.0)  # features as large as training grows them
        h0, c0, _ = m.encode(images(m.config)[0], None)
    assert h0.abs().max() < 1 and c0.abs().max() < 1
    old = ModelConfig().to_dict()
    del old["bounded_state"]  # a run configured before the bound existed
    assert ModelConfig.from_dict(old).bounded_state is False


def test_the_steering_changes_the_prediction_after_a_short_training():
    """On the synthetic windows (labels depend on the images and the steering), 200 steps at lr
    5e-4 must teach the model to use the actions: accuracy with each window's own actions beats
    accuracy with another window's. Measured (18x32 frames, seeds 0 / 1 / 2): 51.8% vs 42.0%,
    49.9% vs 40.0%, 49.3% vs 37.6% (800 steps at the paper's lr 1e-4: 55.7% vs 44.4%, 60.4% vs
    45.0%, 51.8% vs 38.5%); with torch's default steering weights and an unbounded initial state,
    49.3% vs 49.3%, 41.4% vs 40.9%, 44.1% vs 45.9% (800 steps at 1e-4: 51.6% vs 51.1%)."""
    import numpy as np
    import torch.nn.functional as F

    from trainer.batch import collate
    from trainer.synthetic import open_synthetic

    torch.manual_seed(0)
    train, val, _ = open_synthetic(1024, seed=0, image_hw=(18, 32))  # small frames: the LSTM is what is tested
    m = TerrainModel(ModelConfig(variant="ground", image_hw=(18, 32)))
    opt = torch.optim.Adam(m.parameters(), lr=5e-4)
    windows = [train[i] for i in range(len(train))]  # rendered once: drawing them is most of the time
    rng = np.random.default_rng(0)
    for _ in range(200):
        b = collate([windows[int(i)] for i in rng.integers(0, len(train), 32)])
        loss = F.cross_entropy(m(frames_to_input(b["ground"]), None, b["actions"]).reshape(-1, 4), b["labels"].reshape(-1))
        opt.zero_grad()
        loss.backward()
        opt.step()
    m.eval()
    b = collate([val[i] for i in range(len(val))])
    with torch.no_grad():
        g = frames_to_input(b["ground"])
        own = (m(g, None, b["actions"]).argmax(-1) == b["labels"]).float().mean().item()
        other = (m(g, None, b["actions"].flip(0)).argmax(-1) == b["labels"]).float().mean().item()
    assert own >= other + 0.07, (own, other)


def test_path_readout_reads_the_aerial_view_where_each_step_leads():
    cfg = ModelConfig(variant="air", path_readout=2)
    m = TerrainModel(cfg).eval()
    spec = cfg.patch_spec
    ds = m.path_ds_m.item()
    # straight on: along the patch's centre line, forward (up, -1) by ds per step from ahead_m
    straight = m.path_grid(torch.zeros(1, cfg.horizon))[0].detach()
    assert torch.allclose(straight[:, 0], torch.zeros(cfg.horizon))
    ys = (spec.ahead_m - ds * torch.arange(1, cfg.horizon + 1)) / (spec.length_m / 2)
    assert torch.allclose(straight[:, 1], ys, atol=1e-6)
    # steering right goes right (columns left to right); the mirror image of a path is its mirror
    acts = torch.rand(5, cfg.horizon) * 2 - 1
    grid, mirrored = m.path_grid(acts).detach(), m.path_grid(-acts).detach()
    assert torch.allclose(mirrored[..., 0], -grid[..., 0], atol=1e-6) and torch.allclose(mirrored[..., 1], grid[..., 1], atol=1e-6)
    assert (m.path_grid(torch.ones(1, cfg.horizon))[0, :4, 0] > 0).all()
    # a map that is 1 on the right half and 0 on the left: a right turn reads 1s, a left one 0s;
    # one sampling for every sequence (one image) is the same as a map per sequence
    read_map = torch.zeros(1, 2, 9, 16)
    read_map[..., 8:] = 1.0
    turns = torch.stack((torch.ones(cfg.horizon), -torch.ones(cfg.horizon)))
    f = m.path_features(read_map, turns)
    assert f.shape == (2, cfg.horizon, 2)
    assert (f[0, 3:] > 0.9).all() and (f[1, 3:] < 0.1).all()
    assert torch.allclose(f, m.path_features(read_map.expand(2, -1, -1, -1), turns))
    # beyond the patch (a path longer than it) nothing is read
    m.path_ds_m.data.fill_(2.0)  # 24 m straight on: off the 9 m patch after a few steps
    beyond = m.path_features(torch.ones(1, 2, 9, 16), torch.zeros(1, cfg.horizon))
    assert (beyond[0, -4:] == 0).all() and (beyond[0, 0] > 0).all()


def test_path_readout_is_dropped_with_the_aerial_view_and_refused_without_one():
    cfg = ModelConfig(variant="fusion", path_readout=3, view_dropout=0.99)
    m = TerrainModel(cfg).train()
    g, a = images(cfg, b=64)
    torch.manual_seed(0)
    st = m.encode(g, a)
    dropped = st.read_map.flatten(1).abs().sum(1) == 0
    assert 10 < int(dropped.sum()) < 54  # about half the samples lose the aerial view, and its readout with it
    assert m.lstm.input_size == 4
    with pytest.raises(ValueError, match="path_readout"):
        ModelConfig(variant="ground", path_readout=2)
