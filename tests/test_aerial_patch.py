"""The on-board aerial patch: registration against the emulator's truth, the orientation
convention, off-map poses, pose-history lookups, and bad map files."""

from __future__ import annotations

import json
import math
import shutil

import cv2
import numpy as np
import pytest

from firmware_sim.survey import LANDMARKS_CSV, MARGIN_M, SURVEY_IMAGE, ortho_for, truth_patch, write_survey
from firmware_sim.world import load_world
from onboard.aerial import PATCHES, AerialMapError, PatchCutter, PatchSpec, load_map, patch_at, patch_spec
from onboard.aerial.patch import FILL
from onboard.estimator.history import Pose, PoseHistory
from tools import align


@pytest.fixture(scope="module")
def aligned(tmp_path_factory):
    world = load_world("train")
    d = tmp_path_factory.mktemp("aerial")
    write_survey(world, d / "survey")
    home = f"{world.home.lat_deg:.9f},{world.home.lon_deg:.9f}"
    rc = align.main(["--image", str(d / "survey" / SURVEY_IMAGE), "--landmarks", str(d / "survey" / LANDMARKS_CSV),
                     "--out", str(d / "map"), "--home", home])
    assert rc == 0
    return world, d / "map"


def gray(img: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32)


def test_patch_matches_the_truth_within_a_pixel(aligned):
    world, mdir = aligned
    cutter = PatchCutter(load_map(mdir))
    rng = np.random.default_rng(12)
    win = cv2.createHanningWindow((128, 72), cv2.CV_32F)
    shifts = []
    for _ in range(200):
        n = rng.uniform(world.north_min_m + 8, world.north_max_m - 8)
        e = rng.uniform(world.east_min_m + 8, world.east_max_m - 8)
        yaw = rng.uniform(-math.pi, math.pi)
        p = cutter.cut(n, e, yaw)
        assert p.image.shape == (72, 128, 3) and p.complete
        (dx, dy), _ = cv2.phaseCorrelate(gray(p.image), gray(truth_patch(world, n, e, yaw)), win)
        shifts.append(math.hypot(dx, dy))
    shifts = np.array(shifts)
    print(f"\npatch misregistration over 200 poses: median {np.median(shifts):.3f} px, max {shifts.max():.3f} px")
    assert shifts.max() <= 1.0


def test_every_named_patch_is_whole_anywhere_in_the_world_and_registered(aligned):
    """The paper's simulated aerial camera (`sim`: 15 m up, 90 degree field of view) sees 30 m
    across; the mosaic reaches far enough past the fence that even its corners stay on it."""
    world, mdir = aligned
    assert PATCHES["field"] == PatchSpec()
    sim = PATCHES["sim"]
    assert (sim.width_m, sim.ahead_m) == (30.0, 0.0) and sim.resolution_m == pytest.approx(0.234, abs=1e-3)
    amap = load_map(mdir)
    rng = np.random.default_rng(3)
    win = cv2.createHanningWindow((128, 72), cv2.CV_32F)
    for name, spec in PATCHES.items():
        assert spec.reach_m < MARGIN_M, name
        cutter = PatchCutter(amap, spec)
        inset = 0.5  # the vehicle's reference point stays this far inside the fence at least
        for n in (world.north_min_m + inset, world.north_max_m - inset):
            for e in (world.east_min_m + inset, world.east_max_m - inset):
                for yaw_deg in (0, 45, 130, -100):
                    assert cutter.cut(n, e, math.radians(yaw_deg)).complete, (name, n, e, yaw_deg)
        shifts = []
        for _ in range(40):
            n, e = rng.uniform(-50, 50, size=2)
            yaw = rng.uniform(-math.pi, math.pi)
            truth = truth_patch(world, n, e, yaw, width_m=spec.width_m, length_m=spec.length_m, ahead_m=spec.ahead_m)
            (dx, dy), _ = cv2.phaseCorrelate(gray(cutter.cut(n, e, yaw).image), gray(truth), win)
            shifts.append(math.hypot(dx, dy))
        assert max(shifts) <= 1.0, (name, max(shifts))


def test_a_map_given_by_hand_must_reach_the_patch_beyond_the_fence(aligned, tmp_path, capsys):
    from onboard_fixtures import short_map

    from trainer import collect as collect_mod
    from trainer.collect import check_map_reach

    world, mdir = aligned
    for spec in PATCHES.values():
        check_map_reach(mdir, "train", spec)  # the survey reaches past the widest patch's corners
    short = short_map(mdir, tmp_path / "short", "train", beyond_m=5.0)
    # The premise: at the fence, heading out, the field patch runs off this map (the vehicle brakes).
    assert not PatchCutter(load_map(short), PATCHES["field"]).cut(world.north_min_m + 0.5, 0.0, math.pi).complete
    check_map_reach(short, "train", PatchSpec(width_m=4.0, length_m=4.0, ahead_m=0.0))  # reaches 2.8 m: enough
    with pytest.raises(AerialMapError, match=r"does not reach 8\.5 m beyond world train's fence") as e:
        check_map_reach(short, "train", PATCHES["field"])
    north = float(str(e.value).split("north ")[1].split(" m")[0])
    assert world.north_min_m - 8.5 <= north < world.north_min_m - 5.0  # the point it names is past the mosaic's edge
    code = collect_mod.main(["--world", "train", "--samples", "30", "--out", str(tmp_path / "data"), "--map", str(short)])
    assert code == 2 and "does not reach 8.5 m" in capsys.readouterr().err
    assert not (tmp_path / "data").exists()  # refused before anything was written


def test_patch_geometry_round_trips_and_checks(aligned):
    sim = PATCHES["sim"]
    assert PatchSpec.from_meta(sim.to_meta()) == sim
    assert PatchSpec.from_meta(None) == PatchSpec()  # drives and models from before it was recorded
    assert patch_spec("sim") is sim
    with pytest.raises(ValueError, match="unknown aerial patch"):
        patch_spec("wide")
    with pytest.raises(ValueError, match="aerial patch geometry"):
        PatchSpec.from_meta({"width_m": 30.0})
    with pytest.raises(ValueError, match="positive"):
        PatchSpec(width_m=0.0)


def test_patch_orientation_convention(aligned):
    """Columns run left to right across the vehicle, rows from 6 m ahead (top) to 3 m behind:
    the patch's pixels, placed on the ground by that rule alone, show what the world's top
    view shows there (and a mirrored or turned rule would not)."""
    world, mdir = aligned
    cutter = PatchCutter(load_map(mdir))
    ortho = ortho_for(world)
    top = cv2.GaussianBlur(gray(ortho.half), (0, 0), 1.0)
    sx, sy = 12.0 / 128, 9.0 / 72
    rng = np.random.default_rng(5)

    def truth_at(n, e):
        x = (e - ortho.east_min_m) / (2 * ortho.res_m) - 0.25
        y = (n - ortho.north_min_m) / (2 * ortho.res_m) - 0.25
        return float(cv2.getRectSubPix(top, (1, 1), (x, y))[0, 0])

    for yaw_deg in (0.0, 90.0, -135.0, 33.0):
        yaw = math.radians(yaw_deg)
        n0, e0 = rng.uniform(-40, 40, size=2)
        img = cv2.GaussianBlur(gray(cutter.cut(n0, e0, yaw).image), (0, 0), 1.0)
        rows = rng.integers(4, 68, size=300)
        cols = rng.integers(4, 124, size=300)
        right = (cols + 0.5) * sx - 6.0
        ahead = 6.0 - (rows + 0.5) * sy
        n = n0 + ahead * math.cos(yaw) - right * math.sin(yaw)
        e = e0 + ahead * math.sin(yaw) + right * math.cos(yaw)
        seen = img[rows, cols]
        truth = np.array([truth_at(a, b) for a, b in zip(n, e)])
        mirrored = np.array([truth_at(a, b) for a, b in zip(n0 + ahead * math.cos(yaw) + right * math.sin(yaw),
                                                             e0 + ahead * math.sin(yaw) - right * math.cos(yaw))])
        r_ok = np.corrcoef(seen, truth)[0, 1]
        r_mirror = np.corrcoef(seen, mirrored)[0, 1]
        assert r_ok > 0.8 and r_mirror < r_ok - 0.3, (yaw_deg, r_ok, r_mirror)


def test_poses_off_the_map_are_filled_and_flagged(aligned):
    world, mdir = aligned
    amap = load_map(mdir)
    cutter = PatchCutter(amap)
    far = cutter.cut(world.north_max_m + 500.0, 0.0, 0.3)
    assert far.coverage == 0.0 and not far.complete
    assert np.all(far.image == FILL)
    # Near the mosaic's corner, part of the patch is off it.
    xs = np.array([0.0, amap.width_px - 1.0])
    n, e = amap.pixel_to_ned[:, :2] @ np.array([xs[0], 0.0]) + amap.pixel_to_ned[:, 2]
    edge = cutter.cut(n, e, 0.7)
    assert 0.0 < edge.coverage < 1.0
    grey = np.all(edge.image == FILL, axis=2).mean()
    assert abs(grey - (1.0 - edge.coverage)) < 0.1


def test_patch_at_a_frame_timestamp_from_the_pose_history(aligned):
    world, mdir = aligned
    cutter = PatchCutter(load_map(mdir))
    hist = PoseHistory(span_s=5.0)
    for k in range(11):  # 10 Hz poses driving north-east at 2 m/s
        t = 1_000_000 + k * 100_000
        hist.append(Pose(t, 0.2 * k * math.cos(0.6), 0.2 * k * math.sin(0.6), 0.6, 2.0, 0.02))
    p = patch_at(cutter, hist, 1_450_000)
    assert p is not None and p.time_us == 1_450_000
    assert p.north_m == pytest.approx(0.9 * math.cos(0.6)) and p.east_m == pytest.approx(0.9 * math.sin(0.6))
    assert np.array_equal(p.image, cutter.cut(p.north_m, p.east_m, 0.6).image)
    assert patch_at(cutter, hist, 500_000) is None  # before the history
    assert patch_at(cutter, hist, 3_000_000) is None  # too far past its end
    assert patch_at(cutter, PoseHistory(), 1_000_000) is None


def test_bad_map_files_give_clear_errors(aligned, tmp_path):
    world, mdir = aligned

    def broken(edit) -> str:
        d = tmp_path / f"m{len(list(tmp_path.iterdir()))}"
        shutil.copytree(mdir, d)
        edit(d)
        with pytest.raises(AerialMapError) as e:
            load_map(d)
        return str(e.value)

    with pytest.raises(AerialMapError, match="does not exist"):
        load_map(tmp_path / "nothing")
    assert "not valid JSON" in broken(lambda d: (d / "georef.json").write_text("{ not json"))
    assert "not a PNG" in broken(lambda d: (d / "aerial.png").write_text("hello"))
    png = (mdir / "aerial.png").read_bytes()
    assert "corrupt or truncated" in broken(lambda d: (d / "aerial.png").write_bytes(png[: len(png) // 50]))
    assert "does not exist" in broken(lambda d: (d / "aerial.png").unlink())

    def edit_json(change):
        def f(d):
            g = json.loads((d / "georef.json").read_text())
            change(g)
            (d / "georef.json").write_text(json.dumps(g))
        return f

    assert "2x3" in broken(edit_json(lambda g: g.__setitem__("pixel_to_ned", [[1, 2], [3, 4]])))
    assert "not the inverse" in broken(edit_json(lambda g: g["ned_to_pixel"][0].__setitem__(2, 5.0)))
    assert "home" in broken(edit_json(lambda g: g.pop("home")))
    assert "format" in broken(edit_json(lambda g: g.__setitem__("format", "other")))
    assert "says" in broken(edit_json(lambda g: g.__setitem__("image_width_px", 17)))
