"""The aerial survey and `offroad align`: the fit against the emulator's true mosaic geometry,
the rejection of a bad landmark, and clear refusals of bad input."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from firmware_sim import cli as sim_cli
from firmware_sim.survey import LANDMARKS_CSV, SURVEY_IMAGE, survey_geometry, write_survey
from firmware_sim.world import load_world, world_from_spec
from onboard.aerial import load_map
from protocol.geo import Home
from tools import align


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    world = load_world("train")
    d = tmp_path_factory.mktemp("survey")
    write_survey(world, d)
    return world, d


def home_arg(world) -> str:
    return f"{world.home.lat_deg:.9f},{world.home.lon_deg:.9f}"


def read_rows(path: Path) -> list[dict]:
    with open(path) as f:
        return list(csv.DictReader(f))


def write_rows(path: Path, rows: list[dict]) -> Path:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["name", "pixel_x", "pixel_y", "lat_deg", "lon_deg"])
        w.writeheader()
        w.writerows(rows)
    return path


def check_grid_error(world, georef: dict) -> tuple[float, float]:
    """RMS and max distance between the fitted and the true pixel -> NED map over a grid of
    check points covering the world."""
    geo = survey_geometry(world)
    m = np.array(georef["pixel_to_ned"])
    n, e = np.meshgrid(np.linspace(world.north_min_m, world.north_max_m, 25), np.linspace(world.east_min_m, world.east_max_m, 25))
    x, y = geo.ned_to_pixel(n.ravel(), e.ravel())
    fit = m[:, :2] @ np.vstack([x, y]) + m[:, 2:]
    err = np.hypot(fit[0] - n.ravel(), fit[1] - e.ravel())
    return float(np.sqrt(np.mean(err**2))), float(err.max())


def test_survey_files(survey):
    world, d = survey
    img = cv2.imread(str(d / SURVEY_IMAGE))
    geo = survey_geometry(world)
    assert img is not None and img.shape[:2] == (geo.height_px, geo.width_px)
    assert geo.resolution_m <= 0.05
    assert 1.0 < abs(math.degrees(geo.rotation_rad)) < 7.0  # not aligned with north
    rows = read_rows(d / LANDMARKS_CSV)
    assert [r["name"] for r in rows] == [lm.name for lm in world.landmarks] and len(rows) >= 6
    for r, lm in zip(rows, world.landmarks):
        # The pixel is where the panel is; lat/lon are a few cm off (RTK GPS).
        x, y = geo.ned_to_pixel(lm.north_m, lm.east_m)
        assert abs(float(r["pixel_x"]) - x) < 0.01 and abs(float(r["pixel_y"]) - y) < 0.01
        n, e, _ = world.home.lla_to_ned(float(r["lat_deg"]), float(r["lon_deg"]))
        assert math.hypot(n - lm.north_m, e - lm.east_m) < 0.1


def test_landmark_panels_are_checkerboards_centred_on_their_pixel(survey):
    world, d = survey
    img = cv2.cvtColor(cv2.imread(str(d / SURVEY_IMAGE)), cv2.COLOR_BGR2GRAY).astype(np.float32)
    geo = survey_geometry(world)
    for r in read_rows(d / LANDMARKS_CSV):
        x, y = float(r["pixel_x"]), float(r["pixel_y"])
        # The panel's four central squares (0.15 m) meet at its centre: sample the middle of
        # each, along the panel's north/east axes as they lie in the image.
        inv = geo.inverse()[:, :2]
        vals = []
        for dn, de in ((1, 1), (1, -1), (-1, -1), (-1, 1)):
            ux, uy = inv @ (0.075 * dn, 0.075 * de)
            vals.append(float(cv2.getRectSubPix(img, (1, 1), (x + ux, y + uy))[0, 0]))
        ne, nw, sw, se = vals
        assert abs(ne - sw) < 40 and abs(nw - se) < 40  # diagonal squares alike
        assert abs(ne - nw) > 120 and abs(sw - se) > 120  # neighbours black and white


def test_alignment_on_the_emulator_survey(survey, tmp_path, capsys):
    world, d = survey
    out = tmp_path / "map"
    rc = align.main(["--image", str(d / SURVEY_IMAGE), "--landmarks", str(d / LANDMARKS_CSV), "--out", str(out), "--home", home_arg(world)])
    assert rc == 0
    georef = json.loads((out / align.GEOREF_JSON).read_text())
    res = [lm["residual_m"] for lm in georef["landmarks"]]
    assert georef["rejected"] == [] and all(lm["used"] for lm in georef["landmarks"])
    assert max(res) <= 0.1
    rms, worst = check_grid_error(world, georef)
    print(f"\nalignment: landmark residuals {np.round(res, 3).tolist()} m, RMS {georef['rms_m']:.3f} m; "
          f"against truth over a 25x25 grid: RMS {rms:.3f} m, max {worst:.3f} m")
    assert rms <= 0.1
    # The map onboard reads carries the home and both directions of the similarity.
    amap = load_map(out)
    assert amap.home.lat_deg == pytest.approx(world.home.lat_deg) and amap.home.lon_deg == pytest.approx(world.home.lon_deg)
    assert np.allclose(amap.ned_to_pixel[:, :2] @ amap.pixel_to_ned[:, :2], np.eye(2))
    assert amap.resolution_m == pytest.approx(survey_geometry(world).resolution_m, rel=1e-3)
    assert (out / align.MAP_IMAGE).is_file() and (out / align.PRJ_FILE).is_file()


def test_world_file_matches_the_georeference(survey, tmp_path):
    world, d = survey
    out = tmp_path / "map"
    assert align.main(["--image", str(d / SURVEY_IMAGE), "--landmarks", str(d / LANDMARKS_CSV), "--out", str(out), "--home", home_arg(world)]) == 0
    A, D, B, E, C, F = (float(v) for v in (out / align.WORLD_FILE).read_text().split())
    m = np.array(json.loads((out / align.GEOREF_JSON).read_text())["pixel_to_ned"])
    for x, y in ((0, 0), (1000, 250), (2000, 2500)):
        north, east = m[:, :2] @ (x, y) + m[:, 2]
        assert A * x + B * y + C == pytest.approx(east, abs=1e-6)  # X: east
        assert D * x + E * y + F == pytest.approx(north, abs=1e-6)  # Y: north
    assert E < 0  # north-up image: y down is south


def test_home_defaults_to_the_first_landmark_and_maps_reframe(survey, tmp_path):
    world, d = survey
    out = tmp_path / "map"
    assert align.main(["--image", str(d / SURVEY_IMAGE), "--landmarks", str(d / LANDMARKS_CSV), "--out", str(out)]) == 0
    first = read_rows(d / LANDMARKS_CSV)[0]
    amap = load_map(out)
    assert amap.home.lat_deg == pytest.approx(float(first["lat_deg"]))
    # In the vehicle's frame (the world's home), the map agrees with the truth.
    framed = amap.in_frame(Home(world.home.lat_deg, world.home.lon_deg))
    rms, _ = check_grid_error(world, {"pixel_to_ned": framed.pixel_to_ned.tolist()})
    assert rms <= 0.1


def test_one_bad_landmark_among_six_is_flagged_and_left_out(survey, tmp_path, capsys):
    world, d = survey
    rows = read_rows(d / LANDMARKS_CSV)
    assert len(rows) == 6
    bad = rows[2]["name"]
    lat = float(rows[2]["lat_deg"])
    rows[2]["lat_deg"] = f"{lat + math.degrees(5.0 / 6_367_000.0):.9f}"  # moved 5 m north
    table = write_rows(tmp_path / "bad.csv", rows)
    out = tmp_path / "map"
    rc = align.main(["--image", str(d / SURVEY_IMAGE), "--landmarks", str(table), "--out", str(out), "--home", home_arg(world)])
    assert rc == 0
    assert "REJECTED" in capsys.readouterr().out
    georef = json.loads((out / align.GEOREF_JSON).read_text())
    assert georef["rejected"] == [bad]
    flags = {lm["name"]: lm for lm in georef["landmarks"]}
    assert not flags[bad]["used"] and flags[bad]["residual_m"] > 4.0
    assert max(lm["residual_m"] for lm in georef["landmarks"] if lm["used"]) <= 0.1
    rms, _ = check_grid_error(world, georef)
    assert rms <= 0.1


def run_align(d: Path, table: Path, out: Path, *extra) -> int:
    return align.main(["--image", str(d / SURVEY_IMAGE), "--landmarks", str(table), "--out", str(out), *extra])


def test_refusals(survey, tmp_path, capsys):
    world, d = survey
    rows = read_rows(d / LANDMARKS_CSV)

    def refused(table: Path, needle: str, *extra):
        assert run_align(d, table, tmp_path / "m", *extra) == 2
        err = capsys.readouterr().err
        assert needle in err, err
        assert not (tmp_path / "m" / align.GEOREF_JSON).exists()

    refused(write_rows(tmp_path / "none.csv", []), "no landmarks")
    (tmp_path / "empty.csv").write_text("")
    refused(tmp_path / "empty.csv", "empty")
    refused(write_rows(tmp_path / "three.csv", rows[:3]), "needs 4 or more")
    refused(tmp_path / "missing.csv", "does not exist")
    (tmp_path / "garbled.csv").write_text("name,pixel_x,pixel_y,lat_deg,lon_deg\nL1,12,abc,45.5,-73.5\n")
    refused(tmp_path / "garbled.csv", "garbled.csv:2")
    # Four landmarks on one line (in the image and on the ground).
    geo = survey_geometry(world)
    line = []
    for k, t in enumerate((-30.0, -10.0, 5.0, 25.0)):
        x, y = geo.ned_to_pixel(t, 0.5 * t)
        lat, lon, _ = world.home.ned_to_lla(t, 0.5 * t)
        line.append({"name": f"C{k}", "pixel_x": f"{x:.3f}", "pixel_y": f"{y:.3f}", "lat_deg": f"{lat:.9f}", "lon_deg": f"{lon:.9f}"})
    refused(write_rows(tmp_path / "line.csv", line), "collinear")
    # One bad landmark among four cannot be told from the others: refused, with residuals.
    four = [dict(r) for r in rows[:4]]
    four[1]["lat_deg"] = f"{float(four[1]['lat_deg']) + math.degrees(2.0 / 6_367_000.0):.9f}"
    refused(write_rows(tmp_path / "four_bad.csv", four), "residuals exceed")
    # A tight threshold refuses a good survey too.
    refused(d / LANDMARKS_CSV, "residuals exceed", "--max-residual", "0.001", "--home", home_arg(world))
    # A landmark outside the image.
    off = [dict(r) for r in rows]
    off[0]["pixel_x"] = "-500"
    refused(write_rows(tmp_path / "off.csv", off), "outside")


def test_a_survey_without_landmarks_cannot_be_aligned(tmp_path, capsys):
    bare = world_from_spec({"name": "bare", "size_north_m": 30, "size_east_m": 30, "layout_seed": 5, "landmarks": 0})
    write_survey(bare, tmp_path / "s")
    assert read_rows(tmp_path / "s" / LANDMARKS_CSV) == []
    assert run_align(tmp_path / "s", tmp_path / "s" / LANDMARKS_CSV, tmp_path / "m") == 2
    assert "no landmarks" in capsys.readouterr().err


def test_bad_images_are_refused(survey, tmp_path, capsys):
    world, d = survey
    corrupt = tmp_path / "corrupt.png"
    corrupt.write_bytes((d / SURVEY_IMAGE).read_bytes()[:5000])
    rc = align.main(["--image", str(corrupt), "--landmarks", str(d / LANDMARKS_CSV), "--out", str(tmp_path / "m")])
    assert rc == 2 and "cannot be read" in capsys.readouterr().err
    rc = align.main(["--image", str(tmp_path / "nope.png"), "--landmarks", str(d / LANDMARKS_CSV), "--out", str(tmp_path / "m")])
    assert rc == 2 and "does not exist" in capsys.readouterr().err


def test_offroad_sim_writes_the_survey(tmp_path, capsys):
    out = tmp_path / "s"
    assert sim_cli.main(["--world", "test", "--write-survey", str(out)]) == 0
    assert "home" in capsys.readouterr().out
    rows = read_rows(out / LANDMARKS_CSV)
    assert len(rows) == len(load_world("test").landmarks) >= 4
    assert cv2.imread(str(out / SURVEY_IMAGE)) is not None
    assert sim_cli.main(["--world", "nowhere", "--write-survey", str(out)]) == 2


def test_a_map_of_another_version_of_its_world_is_made_again(tmp_path, capsys):
    from trainer.collect import ensure_map

    spec = {"name": "field", "size_north_m": 40, "size_east_m": 40, "layout_seed": 5, "scatter": {"boulders": 3}}
    world_file = tmp_path / "field.json"
    world_file.write_text(json.dumps(spec))
    folder = ensure_map(str(world_file), tmp_path / "map")
    stamp = json.loads((folder / "world.json").read_text())
    georef = (folder / "georef.json").read_text()
    ensure_map(str(world_file), folder)  # the same world: kept
    assert "making it again" not in capsys.readouterr().err
    world_file.write_text(json.dumps({**spec, "layout_seed": 6}))  # the world file edited: its landmarks moved
    ensure_map(str(world_file), folder)
    assert "made of another version of world" in capsys.readouterr().err
    assert json.loads((folder / "world.json").read_text())["world_digest"] != stamp["world_digest"]
    assert (folder / "georef.json").read_text() != georef
    (folder / "world.json").unlink()  # a map from before maps said what they were made of
    ensure_map(str(world_file), folder)
    assert "an unrecorded version of world" in capsys.readouterr().err and (folder / "world.json").exists()
    # A map from before the mosaic reached past the widest patch's corners (its stamp names no
    # margin): too narrow for the `sim` patch near the fence, so made again.
    stamp = json.loads((folder / "world.json").read_text())
    (folder / "world.json").write_text(json.dumps({k: v for k, v in stamp.items() if k != "margin_m"}))
    ensure_map(str(world_file), folder)
    assert "reaches 4.0 m beyond the world" in capsys.readouterr().err
    assert json.loads((folder / "world.json").read_text()) == stamp
