"""`offroad log summary|plot|dump` on real drive logs: exploration drives made with `offroad
collect` and labelled with `offroad label`, a drive of the on-board planner (a randomly
initialised model) that runs into a boulder, and a copy of it cut off mid-write."""

from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path
from types import SimpleNamespace

import cv2
import numpy as np
import pytest

from onboard.recorder.drivelog import DriveLog
from protocol.tlog import read_tlog
from tools.log import cli
from tools.log.plots import CameraGeometry, PathModel, integrate_path, path_model, plot_all, project_ground
from tools.log.summary import episode_return, read_drive, summarise

PLANNED_STEPS = 150


def _open_start(world):
    """A pose 0.5 m in front of a boulder in the open (no canopy, no tall grass), facing it."""
    from firmware_sim.vehicle import VehicleParams

    reach = VehicleParams().front_reach_m
    for o in world.obstacles:
        if o.kind != "boulder":
            continue
        n, e = o.north_m - (reach + 0.5 + o.radius_m), o.east_m
        if world.contains(n, e) and not world.under_canopy(n, e) and not world.grass[world.cell(n, e)]:
            return n, e, 0.0
    raise AssertionError("the train world has no boulder in the open")


def _planned_drive(folder: Path, map_dir: Path, model_path: Path) -> list:
    """The real Pilot with a planner, in lockstep with the emulator; no Lidar, so nothing stops
    it before the boulder. Returns the emulator's truth of every step."""
    from firmware_sim.simulation import SimConfig
    from firmware_sim.world import load_world
    from onboard.aerial import load_map
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from onboard.recorder.drivelog import DriveLogWriter
    from trainer.rollout import Rollout

    world = load_world("train")
    sess = ModelSession(InferConfig(str(model_path), warmup_k=64))
    planner = Planner(sess, PlannerConfig(k=64, top_n=8))
    rec = DriveLogWriter(folder, {"source": "sim", "world": "train", "seed": 1, "aerial_map": str(map_dir), "policy": "model",
                                  "model": sess.describe()})
    pilot = Pilot(PilotConfig(), Estimator(), planner, load_map(map_dir), rec, sess.info.image_inputs)
    sim_cfg = SimConfig(world="train", seed=1, lidar=False, on_collision="reset", start_pose=_open_start(world))
    ro = Rollout(sim_cfg, pilot, rec, world=world)
    truths = [ro.step() for _ in range(PLANNED_STEPS)]
    rec.close({"steps": PLANNED_STEPS})
    return truths


def _cut_off_copy(src: Path, dst: Path) -> dict:
    """A copy as a kill -9 leaves it: meta.json never completed, both files torn mid-record, no
    index. Returns what a reader must still find."""
    shutil.copytree(src, dst)
    meta = json.loads((dst / "meta.json").read_text())
    for k in ("ended_unix_s", "counts", "summary"):
        meta.pop(k, None)
    (dst / "meta.json").write_text(json.dumps(meta))
    log = DriveLog(src)
    frames = log.frames()
    k = int(0.7 * len(frames))
    cut = frames[k].offset + 32 + 1000  # inside frame k's payload
    whole = [e for e in log.store.entries if e.offset + 32 + e.length <= cut]
    log.close()
    os.truncate(dst / "records.bin", cut)
    (dst / "records.idx").unlink()
    # The tlog: torn inside the record after the one at 60% of the file.
    size, pos, n = (dst / "telemetry.tlog").stat().st_size, 0, 0
    for rec in read_tlog(dst / "telemetry.tlog", decode=False):
        pos += 8 + len(rec.frame)
        n += 1
        if pos > 0.6 * size:
            break
    os.truncate(dst / "telemetry.tlog", pos + 8 + 4)
    return {"frames": k, "entries": len(whole), "steps": sum(1 for e in whole if e.kind == 16), "tlog_records": n}


@pytest.fixture(scope="module")
def drives(tmp_path_factory, train_map, exploration):
    import torch

    from trainer import label
    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel

    root = tmp_path_factory.mktemp("log_tools")
    col = root / "collect"
    for d in (exploration / "drives").iterdir():  # the suite's exploration drives, labelled here
        if (d / "meta.json").exists():
            shutil.copytree(d, col / "drives" / d.name)
    assert label.main([str(col / "drives")]) == 0
    explore = sorted(p for p in (col / "drives").iterdir() if (p / "meta.json").exists())
    torch.manual_seed(0)
    cfg = ModelConfig()
    export_onnx(TerrainModel(cfg).eval(), cfg, root / "model.onnx", parity_ks=(1, 16))
    planned = root / "planned"
    truths = _planned_drive(planned, train_map, root / "model.onnx")
    assert label.main([str(planned)]) == 0
    cut = root / "cut"
    expect_cut = _cut_off_copy(planned, cut)
    return SimpleNamespace(root=root, explore=explore, samples=json.loads((exploration / "collect.json").read_text())["samples"], planned=planned, truths=truths, map=train_map, cut=cut, expect_cut=expect_cut)


def _summary(folder):
    data = read_drive(folder)
    try:
        return summarise(data)
    finally:
        data.close()


# --- summary --------------------------------------------------------------------------------
def test_summary_of_exploration_drives_matches_the_log(drives):
    total_steps = 0
    for d in drives.explore:
        s = _summary(d)
        meta = json.loads((d / "meta.json").read_text())
        r = s["records"]
        assert s["complete"] and not s["cut_off"]
        # One frame, patch and step record per control step, as the recorder counted them.
        assert r["frames"]["count"] == r["steps"] == meta["counts"]["camera"] == meta["summary"]["steps"]
        assert r["aerial_patches"] == meta["counts"]["aerial"]  # none for a frame without a pose (after a reset)
        assert r["scans"]["count"] == meta["counts"]["lidar"]
        assert r["frames"]["dropped"] == 0 and r["scans"]["dropped"] == 0
        assert s["duration_s"] == pytest.approx(r["frames"]["count"] / 6.0, abs=0.5)
        board, obc = s["telemetry"]["by_direction"]["board"], s["telemetry"]["by_direction"]["onboard"]
        # Rates within 3%, and a few messages either way on a short drive (the collection's last
        # one ends wherever the sample budget does, as little as a second in).
        for name, hz in (("HIGHRES_IMU", 60), ("LOCAL_POSITION_NED", 30)):
            assert board[name]["count"] == pytest.approx(hz * s["duration_s"], rel=0.03, abs=3), name
        assert obc["OBSTACLE_DISTANCE"]["count"] == r["scans"]["count"]  # every scan forwarded to the board
        assert obc["HEARTBEAT"]["rate_hz"] >= 1.0
        assert sum(v["count"] for w in s["telemetry"]["by_direction"].values() for v in w.values()) == meta["counts"]["telemetry"]
        # Distance from the odometer, against the emulator's own.
        assert s["distance_source"] == "WHEEL_DISTANCE"
        assert s["distance_m"] == pytest.approx(s["truth"]["true_distance_m"], rel=0.05, abs=0.2)  # abs: one WHEEL_DISTANCE report (10 Hz at 2 m/s)
        assert s["steps"]["reasons"] == {"record_only": r["steps"]} and s["steps"]["brake_steps"] == 0
        # The board's alerts, counted straight from the log.
        log = DriveLog(d)
        texts = [m.text for _, m in log.messages({"STATUSTEXT"}) if m.get_srcComponent() == 1]
        log.close()
        assert s["events"]["failsafe_counts"]["PROXIMITY STOP"] == sum(t.startswith("PROXIMITY STOP:") for t in texts)
        lab = np.load(d / "labels.npz")
        assert sum(s["labels"]["histogram"].values()) == len(lab["label"])
        assert s["labels"]["histogram"]["smooth"] == int(np.sum(lab["label"] == 0))
        # each of the four shares is rounded to 4 decimals: their sum is 1 within 4 x 0.00005
        assert sum(s["truth"]["step_class_shares"].values()) == pytest.approx(1.0, abs=2e-4)
        total_steps += r["steps"]
    assert total_steps == drives.samples == 1000  # every step the collection counted, and asked for
    # The exploration ran into the Lidar's proximity stop at least once in these drives.
    assert sum(_summary(d)["events"]["failsafe_counts"]["PROXIMITY STOP"] for d in drives.explore) >= 1


def test_episode_return_equals_the_emulators_own_count(drives):
    log = DriveLog(drives.planned)
    engaged = [s.get("state") == "engaged" for s in log.steps()]
    # The episode starts when the policy drives: the steps while the daemon arms and engages
    # the board do not count.
    assert 0 < engaged.index(True) and all(engaged[engaged.index(True):])
    direct, steps, last = 0, 0, None
    for i, tr in enumerate(drives.truths):  # what the emulator knew at each step, never written to the log
        if not engaged[i]:
            continue
        y = 3 if tr.collided else tr.terrain_class
        direct += 3 - y
        steps += 1
        last = i
        if tr.collided:
            break
    assert any(t.collided for t in drives.truths), "the planned drive was meant to run into the boulder"
    r = episode_return(log, 4)
    log.close()
    assert r["collided"] and r["collision_step"] == last
    assert r["return"] == direct
    assert r["steps_counted"] == steps and r["steps_total"] == PLANNED_STEPS
    assert r["max_return"] == 3 * steps and sum(r["class_counts"]) == steps and r["class_counts"][3] == 1
    # Every step's class agrees with the emulator's, not only the sum.
    data = read_drive(drives.planned)
    from tools.log.summary import step_times_us, truth_at_steps

    at = truth_at_steps(data.truth, step_times_us(data))
    data.close()
    mine = np.where(at["collided"], 3, at["cls"])
    theirs = np.array([3 if t.collided else t.terrain_class for t in drives.truths])
    assert np.mean(mine == theirs) >= 0.98
    # Three classes: the same steps, the obstacle is class 2 and the emulator's 2 and 3 count as 2.
    r3 = episode_return(str(drives.planned), 3)
    assert r3["steps_counted"] == steps
    counted = [t for i, t in enumerate(drives.truths[: last + 1]) if engaged[i]]
    assert r3["return"] == sum(2 - min(2, 3 if t.collided else t.terrain_class) for t in counted)
    no_truth = drives.root / "no_truth"
    shutil.copytree(drives.planned, no_truth)
    (no_truth / "telemetry.tlog").unlink()
    with pytest.raises(ValueError, match="OFFROAD_TRUTH"):
        episode_return(str(no_truth), 4)


def test_summary_of_a_planned_drive(drives, tmp_path, capsys):
    out = tmp_path / "s.json"
    assert cli.main(["summary", str(drives.planned), "--json", str(out)]) == 0
    text = capsys.readouterr().out
    s = json.loads(out.read_text())
    steps = DriveLog(drives.planned).steps()
    st = s["steps"]
    assert st["count"] == len(steps) == PLANNED_STEPS
    assert sum(st["reasons"].values()) == PLANNED_STEPS
    assert st["brake_steps"] == sum(1 for x in steps if x["braking"])
    assert st["planner"]["plan_steps"] == st["reasons"]["plan"] == sum(1 for x in steps if "plan" in x)
    assert st["planner"]["k"] == [64]
    tot = st["planner"]["timings_ms"]["total_ms"]
    assert 0 < tot["median"] <= tot["p99"] <= tot["max"]
    assert tot["median"] == pytest.approx(np.median([x["plan"]["timings_ms"]["total_ms"] for x in steps if "plan" in x]), abs=1e-3)
    # The on-board computer's events: its STATUSTEXT and the step records' events.
    ev = s["events"]
    assert ev["step_event_counts"].get("engaged") == 1
    assert len(ev["onboard_statustext"]) >= sum(ev["step_event_counts"].values()) > 0
    assert all(e["text"].startswith("OBC:") for e in ev["onboard_statustext"])
    assert "MANUAL_CONTROL" in s["telemetry"]["by_direction"]["onboard"]
    assert s["telemetry"]["by_direction"]["onboard"]["MANUAL_CONTROL"]["rate_hz"] == pytest.approx(6.0, rel=0.05)
    assert s["truth"]["collisions"] == 1 and s["truth"]["resets"] == 1
    assert s["truth"]["episode"]["return"] == episode_return(str(drives.planned), 4)["return"]
    assert "episode return" in text and "stopped at the first collision" in text and "planner:" in text
    assert "complete" in text and "CUT OFF" not in text


def test_a_cut_off_drive_still_summarises_and_says_so(drives, capsys):
    exp = drives.expect_cut
    s = _summary(drives.cut)
    assert s["cut_off"] and not s["complete"]
    why = " ".join(s["cut_off_reasons"])
    assert "ended_unix_s" in why and "telemetry.tlog" in why and "records.bin" in why
    assert s["records"]["store"]["index_rebuilt"] and s["records"]["store"]["torn_tail_bytes"] > 0
    assert s["records"]["frames"]["count"] == exp["frames"]
    assert s["records"]["store"]["records"] == exp["entries"]
    assert s["records"]["steps"] == exp["steps"]
    assert s["telemetry"]["truncated_tail"] and s["telemetry"]["records"] == exp["tlog_records"]
    # The collision is early in the drive: the return is the full drive's.
    assert s["truth"]["episode"]["return"] == _summary(drives.planned)["truth"]["episode"]["return"]
    assert s["labels"]["beyond_log"] > 0  # labelled before the cut
    assert cli.main(["summary", str(drives.cut)]) == 0
    assert "CUT OFF" in capsys.readouterr().out
    assert cli.main(["dump", str(drives.cut), "--types", "HEARTBEAT"]) == 0
    err = capsys.readouterr().err
    assert "cut off" in err and "torn" in err
    assert cli.main(["plot", str(drives.cut), "--steps", "2", "--out", str(drives.root / "cut_plots")]) == 0
    assert "was cut off" in capsys.readouterr().out
    assert (drives.root / "cut_plots" / "trajectory.png").stat().st_size > 10_000


# --- plots ----------------------------------------------------------------------------------
def _image(path: Path) -> np.ndarray:
    img = cv2.imread(str(path))
    assert img is not None, f"{path} is not a readable image"
    return img


def test_plots_of_a_planned_drive(drives, tmp_path, capsys):
    out = tmp_path / "plots"
    assert cli.main(["plot", str(drives.planned), "--out", str(out), "--steps", "3"]) == 0
    printed = capsys.readouterr().out
    for name in ("trajectory.png", "rms_vs_speed.png", "plan_paths.png"):
        img = _image(out / name)
        assert img.shape[0] > 300 and img.shape[1] > 300 and img.std() > 20, name
        assert f"wrote {out / name}" in printed
    data = read_drive(drives.planned)
    res = plot_all(data, tmp_path / "again", steps=3)
    data.close()
    assert res["written"]["trajectory"]["map"] == str(drives.map)  # meta.json's aerial map was drawn
    assert len(res["written"]["trajectory"]["panels"]) == 2  # by label and by true class
    assert len(res["written"]["plan_paths"]["steps"]) == 3
    # The map shows through: without it the same figure is mostly white.
    plain = tmp_path / "plain"
    data = read_drive(drives.planned)
    data.meta = {k: v for k, v in data.meta.items() if k != "aerial_map"}
    res = plot_all(data, plain)
    data.close()
    assert "no aerial map" in res["written"]["trajectory"]["note"]
    with_map, without = _image(out / "trajectory.png"), _image(plain / "trajectory.png")
    assert np.mean(without > 245) > np.mean(with_map > 245) + 0.2


def test_plots_of_an_exploration_drive_without_plans_or_labels(drives, tmp_path, capsys):
    d = tmp_path / "drive"
    shutil.copytree(max(drives.explore, key=lambda p: json.loads((p / "meta.json").read_text())["summary"]["steps"]), d)  # the longest
    (d / "labels.npz").unlink()
    assert cli.main(["plot", str(d)]) == 0
    printed = capsys.readouterr().out
    assert (d / "plots" / "trajectory.png").exists() and (d / "plots" / "rms_vs_speed.png").exists()
    assert "skipped plan_paths" in printed and not (d / "plots" / "plan_paths.png").exists()
    data = read_drive(d)
    res = plot_all(data, tmp_path / "p")
    data.close()
    assert res["written"]["rms_vs_speed"]["source"] == "HIGHRES_IMU windows"
    assert res["written"]["rms_vs_speed"]["samples"] > 200
    assert cli.main(["plot", str(d), "--map", str(tmp_path / "no_map")]) == 2
    assert "no aerial map" in capsys.readouterr().err


def test_projection_matches_the_ground_cameras_rays():
    """A pixel's ray, as the emulator's camera renders it, meets the ground where the plot's
    projection puts that pixel."""
    from firmware_sim.sensors.camera import GroundCamera
    from firmware_sim.world import load_world

    cam = GroundCamera(load_world("train"), np.random.default_rng(0))
    rays = cam._rays_body.astype(np.float64)  # (3, H*W) body FRD, row-major pixels
    mount = cam._mount_body
    down = rays[2] > 0.02
    t = -mount[2] / rays[2, down]
    ground = mount[:2, None] + t * rays[:2, down]
    uv, front = project_ground(ground.T, CameraGeometry(cam.p, cam.width, cam.height))
    idx = np.flatnonzero(down)
    want = np.stack([idx % cam.width, idx // cam.width], axis=1)
    assert front.all()
    assert np.abs(uv - want).max() < 1e-3


def test_integrated_paths_follow_the_bicycle_model():
    m = PathModel()
    straight = integrate_path([0.0] * 12, m)
    assert straight[-1] == pytest.approx([m.speed_mps * 12 * m.control_period_s, 0.0])
    right = integrate_path([1.0] * 12, m)
    r = m.wheelbase_m / math.tan(m.steer_max_rad)  # turning radius at full lock, about 1.04 m
    assert np.hypot(right[:, 0], right[:, 1] - r) == pytest.approx(np.full(len(right), r), abs=1e-4)
    assert right[3, 1] > 0  # +1 steers right
    assert integrate_path([-1.0] * 3, m)[-1, 1] == pytest.approx(-right[3 * m.substeps, 1])
    # A drive of the daemon records its model's steps: 0.35 m each (the paper's field spacing)
    # and its steering scale; an evaluation's drive (the model's path only) has the buggy's.
    field = path_model({"model": {"step_m": 0.35, "steer_max_rad": 0.4, "variant": "fusion"}})
    assert integrate_path([0.0] * 16, field)[-1] == pytest.approx([16 * 0.35, 0.0]) and field.steer_max_rad == 0.4
    assert path_model({"model": "fusion.onnx"}) == path_model({"model": {"step_m": None}}) == PathModel()


# --- dump -----------------------------------------------------------------------------------
def test_dump_filters(drives, capsys):
    d = str(drives.planned)
    s = _summary(drives.planned)
    assert cli.main(["dump", d, "--types", "HEARTBEAT,GPS_RAW_INT", "--json"]) == 0
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    types = {(x["meta"]["type"], x["meta"]["srcComponent"]) for x in lines}
    assert types == {("HEARTBEAT", 1), ("HEARTBEAT", 191), ("GPS_RAW_INT", 1)}  # both directions
    by = s["telemetry"]["by_direction"]
    assert len(lines) == by["board"]["HEARTBEAT"]["count"] + by["onboard"]["HEARTBEAT"]["count"] + by["board"]["GPS_RAW_INT"]["count"]
    gps = next(x for x in lines if x["meta"]["type"] == "GPS_RAW_INT")
    assert {"lat", "lon", "fix_type"} <= set(gps["data"]) and gps["meta"]["direction"] == "board"
    assert cli.main(["dump", d, "--types", "attitude", "--json", "--limit", "3"]) == 0
    att = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [a["meta"]["board_time_s"] for a in att] == [a["data"]["time_boot_ms"] / 1000 for a in att]
    assert cli.main(["dump", d, "--source", "onboard", "--limit", "50"]) == 0
    text = capsys.readouterr().out.splitlines()
    assert len(text) == 50 and all(" onboard " in x for x in text)
    assert cli.main(["dump", d, "--records", "--json"]) == 0
    recs = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    log = DriveLog(drives.planned)
    assert len(recs) == len(log.store.entries)
    assert cli.main(["dump", d, "--records", "--kinds", "step"]) == 0
    assert len(capsys.readouterr().out.splitlines()) == PLANNED_STEPS
    assert cli.main(["dump", d, "--steps", "--json"]) == 0
    assert [json.loads(x) for x in capsys.readouterr().out.splitlines()] == log.steps()
    log.close()
    assert cli.main(["dump", d, "--steps"]) == 0
    assert "engaged: driving" in capsys.readouterr().out
    assert cli.main(["dump", d, "--types", "HEARTBEAT,NOT_A_MESSAGE"]) == 2
    assert "NOT_A_MESSAGE" in capsys.readouterr().err
    assert cli.main(["dump", d, "--records", "--kinds", "video"]) == 2
    assert "video" in capsys.readouterr().err


def test_bad_drives_give_clear_errors(tmp_path, capsys):
    assert cli.main(["summary", str(tmp_path / "nothing")]) == 2
    assert "not a drive log" in capsys.readouterr().err
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "meta.json").write_text("{not json")
    for cmd in ("summary", "plot", "dump"):
        assert cli.main([cmd, str(tmp_path / "bad")]) == 2
        assert "corrupt" in capsys.readouterr().err


def test_sequence_gaps_are_judged_against_the_records_stride():
    """One frame a control step from a 30 Hz camera: sequence numbers 5 apart are the stride, not
    four frames lost each time; one record missing is one lost."""
    from types import SimpleNamespace

    from tools.log.summary import _seq_stats

    def entries(seqs):
        return [SimpleNamespace(seq=q, time_usec=1000 + 166_667 * i) for i, q in enumerate(seqs)]

    st = _seq_stats(entries([0, 5, 10, 15, 25, 30]))
    assert (st["dropped"], st["gaps"], st["seq_stride"]) == (1, 1, 5)
    st = _seq_stats(entries([0, 1, 2, 4, 5]))
    assert (st["dropped"], st["gaps"]) == (1, 1) and "seq_stride" not in st
