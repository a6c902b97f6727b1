"""The ground camera: geometry, occlusion, grass, visual difficulty, determinism, the sim hook."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from firmware_sim.appearance import appearance_for
from firmware_sim.sensors.camera import NOT_GROUND, CameraParams, GroundCamera
from firmware_sim.simulation import SimConfig, Simulation
from firmware_sim.world import Obstacle, load_world, world_from_spec
from protocol.peripheral import CameraFrame, PeripheralDecoder, encode_camera

OPEN_SPEC = {
    "name": "open", "size_north_m": 40, "size_east_m": 40, "resolution_m": 0.1, "layout_seed": 77,
    "terrain": {"patch_scale_m": 8.0, "smooth_fraction": 0.3, "rough_fraction": 0.2},
    "landmarks": 0,
}


def open_world(**changes):
    w = world_from_spec(OPEN_SPEC)
    return dataclasses.replace(w, **changes) if changes else w


def changed_columns(a: np.ndarray, b: np.ndarray, row: int) -> np.ndarray:
    d = np.abs(a.astype(int) - b.astype(int)).sum(axis=2)
    return np.flatnonzero(d[row] > 12)


def test_tree_appears_where_the_pinhole_model_puts_it():
    base = open_world()
    p = CameraParams()
    cam0 = GroundCamera(base, np.random.default_rng(0))
    # Camera at (0.7, 0) ahead of the reference point; a trunk 5 m ahead of the camera, and one
    # 30 degrees to the right at 6 m.
    trunks = [Obstacle("tree", p.forward_m + 5.0, 0.0, 0.3, 8.0, 0.0),
              Obstacle("tree", p.forward_m + 6.0 * math.cos(math.radians(30)), 6.0 * math.sin(math.radians(30)), 0.3, 8.0, 0.0)]
    cam1 = GroundCamera(open_world(obstacles=trunks), np.random.default_rng(0))
    a = cam0.render(0.0, 0.0, 0.0, vary=False)
    b = cam1.render(0.0, 0.0, 0.0, vary=False)
    # The row whose ray is level (camera height) sees both trunks at their bearing.
    pc = math.radians(p.pitch_down_deg)
    row = int(round(cam1.cy - cam1.focal_px * math.tan(pc)))
    cols = changed_columns(a, b, row)
    left = cols[cols < 90]
    right = cols[cols >= 90]
    assert abs(left.mean() - cam1.cx) < 1.0
    expect = cam1.cx + cam1.focal_px * math.tan(math.radians(30)) / math.cos(pc)
    assert abs(right.mean() - expect) < 1.5
    # Nearer is wider: 0.3 m at 5 m spans about 2 * f * 0.3 / 5 pixels.
    assert abs(len(left) - 2 * cam1.focal_px * 0.3 / 5.0) <= 2.5


def test_near_obstacle_hides_far_one():
    p = CameraParams()
    near = Obstacle("boulder", p.forward_m + 3.0, 0.0, 0.6, 0.9, 0.0)
    far = Obstacle("tree", p.forward_m + 9.0, 0.0, 0.25, 8.0, 0.0)
    only_far = GroundCamera(open_world(obstacles=[far]), np.random.default_rng(0)).render(0, 0, 0, vary=False)
    both = GroundCamera(open_world(obstacles=[near, far]), np.random.default_rng(0)).render(0, 0, 0, vary=False)
    only_near = GroundCamera(open_world(obstacles=[near]), np.random.default_rng(0)).render(0, 0, 0, vary=False)
    cam = GroundCamera(open_world(), np.random.default_rng(0))
    row = int(round(cam.cy - cam.focal_px * math.tan(math.radians(p.pitch_down_deg)))) + 2  # just below level: boulder height
    # Where the boulder is, the far trunk does not show through.
    assert np.array_equal(both[row, 60:68], only_near[row, 60:68])
    assert not np.array_equal(only_far[row, 60:68], only_near[row, 60:68])


def test_tall_grass_blinds_the_camera_inside_and_hides_the_ground_behind_it():
    w0 = open_world()
    grass = np.zeros_like(w0.grass)
    # A stand of grass from 4 m to 9 m north of the vehicle, 10 m wide.
    i0 = int((4.0 - w0.north_min_m) / w0.resolution_m)
    i1 = int((9.0 - w0.north_min_m) / w0.resolution_m)
    j0 = int((-5.0 - w0.east_min_m) / w0.resolution_m)
    j1 = int((5.0 - w0.east_min_m) / w0.resolution_m)
    grass[i0:i1, j0:j1] = True
    w = open_world(grass=grass)
    cam = GroundCamera(w, np.random.default_rng(0))
    clear = GroundCamera(w0, np.random.default_rng(0))
    # Inside the stand: no ground visible at all.
    _, cls_in = cam.render(6.0, 0.0, 0.0, classes=True, vary=False)
    assert (cls_in != NOT_GROUND).mean() < 0.01
    # Before the stand: the near ground shows, the ground beyond it does not.
    _, cls_before = cam.render(0.0, 0.0, 0.0, classes=True, vary=False)
    _, cls_clear = clear.render(0.0, 0.0, 0.0, classes=True, vary=False)
    ground_before = (cls_before != NOT_GROUND).mean(axis=1)
    ground_clear = (cls_clear != NOT_GROUND).mean(axis=1)
    assert ground_before[-5:].mean() > 0.95  # the bottom rows: ground under the camera's nose
    # Rows whose ground lies beyond the stand's near edge (3.3 m from the camera) are hidden:
    # ground distance of a row at the centre column, from the camera's pitch and height.
    p = CameraParams()
    rows = np.arange(cam.height)
    below = math.radians(p.pitch_down_deg) + np.arctan((rows - cam.cy) / cam.focal_px)
    dist = np.where(below > 0, p.height_m / np.tan(np.maximum(below, 1e-6)), np.inf)
    far_rows = (dist > 4.0) & (dist < 30.0)
    near_rows = dist < 3.0
    assert far_rows.sum() >= 5 and near_rows.sum() >= 5
    assert ground_clear[far_rows].mean() > 0.9
    assert ground_before[far_rows].mean() < 0.1
    assert ground_before[near_rows].mean() > 0.9


def test_canopy_shades_the_ground():
    w = load_world("train")
    app = appearance_for(w)
    vis = app.sun_visibility().astype(np.float32) / 255.0
    albedo = app.albedo_rgb().astype(np.float32).mean(axis=2) / 255.0
    canopy = np.repeat(np.repeat(w.canopy, 2, axis=0), 2, axis=1)[: vis.shape[0], : vis.shape[1]]
    lum = albedo * (app.sun.ambient + app.sun.direct * vis)
    assert vis[canopy].mean() < 0.65 * vis[~canopy].mean()
    assert lum[canopy].mean() < 0.7 * lum[~canopy].mean()


def _texture_features(img: np.ndarray) -> np.ndarray:
    """Per pixel: colour, local mean colour and local contrast over 3, 7 and 15 pixels."""
    import cv2

    g = img.astype(np.float32) / 255.0
    lum = g.mean(axis=2)
    feats = [g]
    for k in (3, 7, 15):
        m1 = cv2.blur(lum, (k, k))
        feats += [cv2.blur(g, (k, k)), np.sqrt(np.maximum(cv2.blur(lum * lum, (k, k)) - m1 * m1, 0.0))[..., None]]
    return np.concatenate(feats, axis=2).reshape(img.shape[0] * img.shape[1], -1)


def test_pixel_colour_does_not_give_the_class_away():
    """Visual difficulty: a per-pixel linear classifier on RGB does little better than always
    answering the most common class (SPEC: class appearance overlaps), while the texture
    around a pixel does tell the classes apart."""
    from sklearn.ensemble import HistGradientBoostingClassifier
    from sklearn.linear_model import LogisticRegression

    w = load_world("train")
    cam = GroundCamera(w, np.random.default_rng(2))
    rng = np.random.default_rng(3)
    xs, ts, ys, fs = [], [], [], []
    for f in range(90):
        n, e, y = w.sample_free_pose(rng)
        img, cls = cam.render(n, e, y, classes=True)
        m = cls.ravel() < 3
        xs.append(img.reshape(-1, 3)[m])
        ts.append(_texture_features(img)[m])
        ys.append(cls.ravel()[m])
        fs.append(np.full(int(m.sum()), f))
    x = np.concatenate(xs).astype(np.float32) / 255.0
    tex = np.concatenate(ts)
    y = np.concatenate(ys)
    f = np.concatenate(fs)
    train, test = f < 60, f >= 60
    pick = np.random.default_rng(0).choice(np.flatnonzero(train), min(30000, int(train.sum())), replace=False)
    acc = float((LogisticRegression(max_iter=500).fit(x[pick], y[pick]).predict(x[test]) == y[test]).mean())
    acc_tex = float((HistGradientBoostingClassifier(max_iter=40).fit(tex[pick[:15000]], y[pick[:15000]]).predict(tex[test]) == y[test]).mean())
    majority = float(np.bincount(y[test], minlength=3).max() / test.sum())
    print(f"\nper-pixel logistic regression on RGB: accuracy {acc:.3f}, majority class rate {majority:.3f}, "
          f"local texture features: {acc_tex:.3f}; class shares {np.round(np.bincount(y, minlength=3) / len(y), 3).tolist()}, "
          f"{len(y)} ground pixels")
    assert len(np.unique(y)) == 3  # every class is in view
    assert majority < 0.7  # else the bound below would say nothing
    assert acc <= 0.70
    assert acc_tex >= majority + 0.08  # the classes are learnable from what the camera sees


def test_frames_vary_but_runs_are_reproducible():
    w = load_world("train")
    pose = w.sample_free_pose(np.random.default_rng(8))
    a = GroundCamera(w, np.random.default_rng(5))
    b = GroundCamera(w, np.random.default_rng(5))
    fa = [a.render(*pose) for _ in range(5)]
    fb = [b.render(*pose) for _ in range(5)]
    assert all(np.array_equal(x, y) for x, y in zip(fa, fb))  # same seed, same frames
    assert not np.array_equal(fa[0], fa[1])  # noise and exposure change from frame to frame
    assert np.array_equal(a.render(*pose, vary=False), a.render(*pose, vary=False))


def test_larger_frames_and_poses_off_the_world():
    w = load_world("test")
    cam = GroundCamera(w, np.random.default_rng(0), height=144, width=256)
    img, cls = cam.render(0.0, 0.0, 1.0, 0.02, -0.03, classes=True)
    assert img.shape == (144, 256, 3) and img.dtype == np.uint8 and cls.shape == (144, 256)
    # Beyond the boundary: the hedge fills the view, nothing crashes.
    img = cam.render(w.north_max_m + 5.0, 0.0, math.pi)
    assert img.shape == (144, 256, 3)


def test_simulation_serves_camera_frames_at_the_control_rate():
    sim = Simulation(SimConfig(world="train", seed=4, drive="explore"))
    assert sim.camera is not None  # on by default
    frames = []
    for _ in range(12):
        sim.step()
        frames += [r for r in sim.take_peripherals() if isinstance(r, CameraFrame)]
    assert [f.seq for f in frames] == list(range(12))
    dt = np.diff([f.time_usec for f in frames])
    assert np.all(np.abs(dt - 1e6 / 6) <= 1)
    dec = PeripheralDecoder()
    out = dec.feed(b"".join(encode_camera(f) for f in frames))
    assert len(out) == 12 and np.array_equal(out[-1].image, frames[-1].image)


@pytest.mark.parametrize("world", ["train", "test"])
def test_worlds_have_blind_spots_for_each_view(world):
    """Tall grass (blinds the ground camera) and canopy (blinds the aerial image) both cover a
    real share of each world, in separate places."""
    w = load_world(world)
    assert 0.05 < w.grass.mean() < 0.3
    assert 0.03 < w.canopy.mean() < 0.3
    assert (w.grass & w.canopy).mean() < 0.5 * min(w.grass.mean(), w.canopy.mean())
