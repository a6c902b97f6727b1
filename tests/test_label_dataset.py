"""Exploration data, self-supervised labels and training windows (the learning issue's
points 1 and 7, on a small collection)."""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import subprocess
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import offroad_cmd

from onboard.recorder.drivelog import find_drives
from protocol.tlog import TlogWriter, read_tlog
from trainer.dataset import INDEX_FORMAT, open_dataset
from trainer.label import LabelConfig, LabelError, extract


@pytest.fixture(scope="module")
def data(exploration):
    return exploration


def label(*drives, report=None, process=False):
    """`offroad label` on the drives: through the command's own main() in this process (its
    output captured), or, with process=True, as the installed command in a process of its own."""
    args = ["label", *map(str, drives)] + (["--report", str(report)] if report else [])
    if process:
        return subprocess.run(offroad_cmd(*args), capture_output=True, text=True, timeout=600)
    from tools.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(args)
    return SimpleNamespace(returncode=code, stdout=out.getvalue(), stderr=err.getvalue())


def test_collection_records_whole_episodes(data):
    summary = json.loads((data / "collect.json").read_text())
    assert summary["samples"] == 1000
    drives = find_drives(data)
    assert len(drives) == summary["episodes"] >= 1
    meta = json.loads((drives[0] / "meta.json").read_text())
    assert meta["source"] == "sim" and meta["policy"] == "explore" and "ended_unix_s" in meta
    assert meta["counts"]["camera"] == meta["counts"]["aerial"] == meta["counts"]["steps"]
    assert summary["config"]["proximity_stop"] is True


def test_without_the_proximity_stop_exploration_ends_in_collisions(tmp_path, train_map):
    out = subprocess.run(offroad_cmd("collect", "--world", "train", "--seed", "2", "--samples", "200", "--map", str(train_map),
                                     "--proximity-stop", "off", "--out", str(tmp_path / "col")),
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "col" / "collect.json").read_text())
    assert summary["config"]["proximity_stop"] is False
    ends = {k: sum(w[k] for w in summary["workers"]) for k in ("collisions", "stuck")}
    assert ends["collisions"] >= 1, ends  # 3 in these 200 samples; with the stop these drives end stuck in front of obstacles
    assert not any(b"PROXIMITY STOP" in (d / "telemetry.tlog").read_bytes() for d in find_drives(tmp_path / "col"))


def test_labels_agree_with_the_truth(data, tmp_path):
    out = label(data / "drives", report=tmp_path / "rep", process=True)
    assert out.returncode == 0, out.stderr
    rep = json.loads((tmp_path / "rep" / "labels_report.json").read_text())
    agree = rep["agreement"]
    print("agreement", agree["non_obstacle_agreement"], "obstacle recall", agree["obstacle_recall"])
    assert agree["non_obstacle_agreement"] >= 0.85  # 20,000 samples reach 0.92 (`offroad collect --samples 20000`, then `offroad label`)
    assert agree["obstacle_recall"] >= 0.9 or agree["truth_obstacle_samples"] < 20
    assert rep["cluster_energy"] == sorted(rep["cluster_energy"])  # 0 is the smoothest
    assert (tmp_path / "rep" / "rms_vs_speed.png").stat().st_size > 10_000
    assert (tmp_path / "rep" / "confusion.png").exists()


def test_a_log_without_60hz_imu_is_refused_with_the_reason(data, tmp_path):
    src = find_drives(data)[0]
    dst = tmp_path / "slow-imu"
    shutil.copytree(src, dst)
    keep, n = [], 0
    for r in read_tlog(src / "telemetry.tlog"):
        if r.msg is not None and r.msg.get_type() == "HIGHRES_IMU":
            n += 1
            if n % 2:
                continue  # a 30 Hz IMU
        keep.append(r)
    with TlogWriter(dst / "telemetry.tlog") as w:
        for r in keep:
            w.write(r.unix_us, r.frame)
    with pytest.raises(LabelError, match="30.0 Hz"):
        extract(dst, LabelConfig())


def test_truth_labels_are_the_emulators_and_need_its_truth(data, tmp_path):
    """--source truth (how the paper's simulation experiments were labelled): each sample's label
    is the class of the OFFROAD_TRUTH message at or after its time, the obstacle class where that
    message says collided or an obstacle within stopping distance; a drive without the emulator's
    truth (as from the field) is skipped with the reason, the rest labelled."""
    from onboard.recorder.drivelog import DriveLog

    # The longest drive: the IMU labels beside the truth need a few hundred moving samples.
    src = max(find_drives(data), key=lambda d: json.loads((d / "meta.json").read_text())["summary"]["steps"])
    work = tmp_path / "drives"
    shutil.copytree(src, work / "sim")
    shutil.copytree(src, work / "field")
    with TlogWriter(work / "field" / "telemetry.tlog") as w:
        for r in read_tlog(src / "telemetry.tlog"):
            if r.msg is None or r.msg.get_type() != "OFFROAD_TRUTH":
                w.write(r.unix_us, r.frame)
    out = label(work, "--source", "truth", report=tmp_path / "rep")
    assert out.returncode == 0, out.stderr
    rep = json.loads((tmp_path / "rep" / "labels_report.json").read_text())
    assert rep["source"] == "truth" and rep["drives"] == 1
    assert any(s["drive"].endswith("field") and "no emulator truth" in s["reason"] for s in rep["skipped"]), rep["skipped"]
    assert rep["agreement"]["non_obstacle_agreement"] >= 0.85  # still the IMU labels' agreement
    lab = np.load(work / "sim" / "labels.npz")
    log = DriveLog(work / "sim")
    msgs = [m for _, m in log.messages({"OFFROAD_TRUTH"})]
    log.close()
    j = np.clip(np.searchsorted(np.array([m.time_usec for m in msgs]), lab["time_us"]), 0, len(msgs) - 1)
    stop_m = LabelConfig().stop_distance_m
    want = np.array([3 if (m.flags & 1) or m.obstacle_m <= stop_m or m.terrain_class == 3 else m.terrain_class for m in msgs])[j]
    assert np.array_equal(lab["label"], want)
    assert len(np.unique(want)) >= 3 and rep["class_counts"]["unknown"] == 0
    with pytest.raises(LabelError, match="no emulator truth"):
        extract(work / "field", LabelConfig(source="truth"))


def test_truncated_and_corrupt_drives(data, tmp_path):
    drives = find_drives(data)
    work = tmp_path / "drives"
    for d in drives:
        shutil.copytree(d, work / d.name)
    cut = work / drives[0].name
    size = (cut / "records.bin").stat().st_size
    with open(cut / "records.bin", "r+b") as f:
        f.truncate(size // 2 + 123)  # killed mid-record
    (cut / "records.idx").unlink()
    with open(cut / "telemetry.tlog", "r+b") as f:
        f.truncate((cut / "telemetry.tlog").stat().st_size // 2 + 7)
    broken = work / "broken"
    broken.mkdir()
    (broken / "meta.json").write_text("{not json")
    out = label(work, report=tmp_path / "rep")
    assert out.returncode == 0, out.stderr
    rep = json.loads((tmp_path / "rep" / "labels_report.json").read_text())
    assert rep["drives"] == len(drives)  # the cut one is used up to its cut
    assert any(s["drive"].endswith("broken") and "corrupt" in s["reason"] for s in rep["skipped"])
    assert "skipped" in out.stderr
    # A labels file torn mid-write (labelling writes a whole new one, but a copy can tear): the
    # dataset skips its drive with the reason, the log tools report it; the first drive's too,
    # whose file names the dataset's classes.
    from tools.log.summary import read_drive, summarise
    from trainer.dataset import build

    torn = work / sorted(d.name for d in drives)[0] / "labels.npz"
    torn.write_bytes(torn.read_bytes()[: torn.stat().st_size // 2])
    desc = build(work, progress=False)
    assert any(s["drive"] == str(torn.parent) and "unreadable labels" in s["reason"] for s in desc["skipped"]), desc["skipped"]
    assert "error" in read_drive(torn.parent).labels and summarise(read_drive(torn.parent))


def test_windows_split_by_drive_and_named_by_hash(data):
    assert label(data / "drives").returncode == 0
    train, val, info = open_dataset(data, progress=False)
    assert len(train) > 300 and len(val) > 0
    assert not {d.name for d in train.drives} & {d.name for d in val.drives}
    item = train[len(train) // 2]
    assert item["ground"].shape == (4, 3, 72, 128) and item["aerial"].dtype == np.uint8
    assert item["actions"].shape == (12,) and item["labels"].shape == (12,) and item["labels"].min() >= 0
    assert np.abs(item["actions"]).max() <= 1.0
    again = open_dataset(data, progress=False)[2]
    assert again.dataset_hash == info.dataset_hash
    # hidden: whether the window's path runs through tall grass or under canopy, from the truth
    # the emulator sent (OFFROAD_TRUTH at or after each sample's time)
    from onboard.recorder.drivelog import DriveLog

    seen = set()
    for ds in (train, val):
        for d, dw in enumerate(ds.drives):
            lab, log = np.load(dw.folder / "labels.npz"), DriveLog(dw.folder)
            times = lab["time_us"][(lab["frame_index"] >= 0) & (lab["frame_index"] < len(log.frames()))]
            msgs = [m for _, m in log.messages({"OFFROAD_TRUTH"})]
            log.close()
            tt = np.array([m.time_usec for m in msgs])
            flags = np.array([m.flags for m in msgs])[np.clip(np.searchsorted(tt, times), 0, len(tt) - 1)]
            bits = ((flags & 2) > 0) * 1 | ((flags & 4) > 0) * 2
            for n in np.flatnonzero(ds.index[:, 0] == d)[::7]:
                j = ds.index[n, 1]
                want = int(np.bitwise_or.reduce(bits[j + 1 : j + 13]))
                assert ds[int(n)]["hidden"] == want
                seen.add(want)
    print("hidden values seen", sorted(seen))
    assert 0 in seen and len(seen) > 1
    # The labels name the dataset: relabelling with another class list is another dataset.
    assert label(data / "drives", "--classes", "smooth,medium,rough,obstacle").returncode == 0
    assert open_dataset(data, progress=False)[2].dataset_hash == info.dataset_hash


def test_a_dataset_holds_one_aerial_patch_geometry(data, tmp_path):
    """Each drive records the aerial patch its frames were paired with; a dataset keeps to its
    first drive's and skips, with the reason, a drive of another; the geometry names the dataset."""
    from onboard.aerial import PATCHES, PatchSpec

    drives = find_drives(data)
    assert json.loads((drives[0] / "meta.json").read_text())["aerial_patch"] == PatchSpec().to_meta()
    work = tmp_path / "col"
    for d in drives:
        shutil.copytree(d, work / "drives" / d.name)
    assert label(work / "drives").returncode == 0
    field_hash = open_dataset(work, progress=False)[2].dataset_hash

    def record(folders, spec):
        for f in folders:
            meta = json.loads((f / "meta.json").read_text())
            (f / "meta.json").write_text(json.dumps({**meta, "aerial_patch": spec.to_meta()}))

    copies = find_drives(work)
    record(copies[-1:], PATCHES["sim"])
    train, val, info = open_dataset(work, progress=False)
    built = json.loads((work / "dataset.json").read_text())
    assert {d.name for d in train.drives + val.drives} == {c.name for c in copies[:-1]}
    assert any(s["drive"].endswith(copies[-1].name) and "aerial patches" in s["reason"] for s in built["skipped"])
    assert info.aerial_patch == PatchSpec().to_meta()
    record(copies, PATCHES["sim"])
    train, val, info = open_dataset(work, progress=False)
    assert len(train.drives) + len(val.drives) == len(copies)
    assert info.aerial_patch == PATCHES["sim"].to_meta() and info.dataset_hash != field_hash
    # a drive whose meta.json holds no readable geometry is skipped too, the rest used
    meta = json.loads((copies[0] / "meta.json").read_text())
    (copies[0] / "meta.json").write_text(json.dumps({**meta, "aerial_patch": {"width_m": "wide"}}))
    train, val, info = open_dataset(work, progress=False)
    built = json.loads((work / "dataset.json").read_text())
    assert len(train.drives) + len(val.drives) == len(copies) - 1 and info.aerial_patch == PATCHES["sim"].to_meta()
    assert any(s["drive"].endswith(copies[0].name) and "aerial patch geometry" in s["reason"] for s in built["skipped"])


def test_a_dataset_says_how_long_its_steps_are(data, tmp_path):
    """What one model step is travels from the labels to the model: per control step (1/6 s,
    a sixth of the cruise speed in metres) or by distance (the spacing); one way per dataset."""
    from trainer.train import _steps

    work = tmp_path / "col"
    for d in find_drives(data)[:3]:  # three drives are enough, and keep it short
        shutil.copytree(d, work / "drives" / d.name)
    assert label(work / "drives").returncode == 0
    info = open_dataset(work, progress=False)[2]
    s = info.sampling
    assert s["by"] == "step" and abs(s["step_s"] - 1 / 6) < 1e-3 and 0.28 < s["step_m"] < 0.35, s
    assert _steps(s) == {"control_period_s": 1 / 6, "sampling": "step", "step_m": round(s["step_m"], 4)}
    # an index from before the sampling was recorded is built again
    built = json.loads((work / "dataset.json").read_text())
    del built["sampling"]
    (work / "dataset.json").write_text(json.dumps(built))
    assert open_dataset(work, progress=False)[2].sampling == s
    # one drive labelled every 0.35 m travelled: another way of sampling, skipped with the reason
    copies = find_drives(work)
    assert label(copies[-1], "--sample", "distance").returncode == 0
    train, val, info = open_dataset(work, progress=False)
    built = json.loads((work / "dataset.json").read_text())
    assert copies[-1].name not in {d.name for d in train.drives + val.drives}
    assert any(s["drive"].endswith(copies[-1].name) and "sampled by distance" in s["reason"] for s in built["skipped"])
    # all of them: a step is 0.35 m, and took that over the speed driven
    assert label(work / "drives", "--sample", "distance").returncode == 0
    s = open_dataset(work, progress=False)[2].sampling
    assert s["by"] == "distance" and s["step_m"] == 0.35 and 0.16 < s["step_s"] < 0.2, s


def _slow_imu(drive) -> None:
    """Rewrite a drive's telemetry with its IMU at 30 Hz: a drive `offroad label` refuses."""
    keep, n = [], 0
    for r in read_tlog(drive / "telemetry.tlog"):
        if r.msg is not None and r.msg.get_type() == "HIGHRES_IMU":
            n += 1
            if n % 2:
                continue
        keep.append(r)
    with TlogWriter(drive / "telemetry.tlog") as w:
        for r in keep:
            w.write(r.unix_us, r.frame)


def test_a_drive_that_fails_relabelling_keeps_none_of_its_old_labels(data, tmp_path, capsys):
    """Labelled once, then labelled again when one drive no longer can be: that drive's labels
    from before (another clustering's) are moved aside and said, so the dataset leaves it out;
    `offroad reproduce`'s label stage prints the drive and keeps it in its mark."""
    work = tmp_path / "col"
    for d in find_drives(data):
        shutil.copytree(d, work / "drives" / d.name)
    assert label(work / "drives").returncode == 0
    failing = find_drives(work)[0]
    old = (failing / "labels.npz").read_bytes()
    _slow_imu(failing)
    out = label(work / "drives", report=tmp_path / "rep")
    assert out.returncode == 0, out.stderr
    assert f"skipped {failing}: " in out.stderr and "30.0 Hz" in out.stderr
    assert f"its labels from before moved aside to {failing / 'labels-stale.npz'}" in out.stderr
    (entry,) = json.loads((tmp_path / "rep" / "labels_report.json").read_text())["skipped"]
    assert entry["drive"] == str(failing) and "moved aside" in entry["old_labels"]
    assert not (failing / "labels.npz").exists() and (failing / "labels-stale.npz").read_bytes() == old
    assert (failing / "labels-stale.json").exists() and not (failing / "labels.json").exists()
    train, val, _ = open_dataset(work, progress=False)
    assert failing.name not in {d.name for d in train.drives + val.drives}
    assert {"drive": str(failing), "reason": "not labelled"} in json.loads((work / "dataset.json").read_text())["skipped"]
    # the same through reproduce's label stage, the old labels put back
    from trainer.reproduce import PROFILES, Stage, label_stage

    (failing / "labels.npz").write_bytes(old)
    run = tmp_path / "run"
    run.mkdir()
    capsys.readouterr()
    label_stage(work, PROFILES["smoke"], run / "labels", Stage(run, print))
    said = capsys.readouterr().out
    assert f"[reproduce] label: skipped {failing}: " in said and "moved aside" in said, said
    mark = json.loads((run / "state.json").read_text())["done"]["label"]
    assert [s["drive"] for s in mark["skipped"]] == [str(failing)] and "30.0 Hz" in mark["skipped"][0]["reason"]
    assert not (failing / "labels.npz").exists() and mark["samples"] > 0
    # A labelling that labels no drive at all writes nothing and takes no drive's labels away.
    for d in find_drives(work)[1:]:
        _slow_imu(d)
    before = {d: (d / "labels.npz").read_bytes() for d in find_drives(work)[1:]}
    assert label(work / "drives").returncode != 0
    assert all((d / "labels.npz").read_bytes() == b for d, b in before.items())


def test_a_dataset_of_one_drive_is_refused_by_train_with_the_reason(data, tmp_path, capsys):
    """The split is by drive: one drive all goes to training and validation has nothing."""
    from conftest import offroad_in_process

    longest = max(find_drives(data), key=lambda d: json.loads((d / "meta.json").read_text())["summary"]["steps"])
    work = tmp_path / "one"
    shutil.copytree(longest, work / "drives" / longest.name)
    assert label(work / "drives").returncode == 0
    code, _, err = offroad_in_process(capsys, "train", "--data", str(work), "--run-dir", str(tmp_path / "run"), "--no-progress",
                                      "--max-steps", "1", "--batch-size", "2")
    last = err.strip().splitlines()[-1]  # after the index's progress bar
    assert code == 2 and "Traceback" not in err, err
    assert last.startswith("offroad train: the dataset has no validation windows"), err
    assert "1 drive(s)" in last and "collect more drives" in last
    assert not (tmp_path / "run" / "checkpoints").exists()


def test_a_paths_end_bearing_is_half_its_turn_on_an_arc():
    import math
    from pathlib import Path

    from trainer.dataset import DriveWindows, path_end_bearing_deg

    def drive(yaw):
        z = np.zeros(len(yaw))
        return DriveWindows(Path("."), "d", True, z, z, z, z, np.asarray(yaw, float), np.array([0]), z, z)

    assert path_end_bearing_deg(drive([0.3] * 13), 0, 12) == 0.0
    assert path_end_bearing_deg(drive(np.linspace(0, math.pi / 2, 13)), 0, 12) == pytest.approx(45.0)
    assert path_end_bearing_deg(drive(np.linspace(3.0, 3.0 + math.pi, 13)), 0, 12) == pytest.approx(90.0)  # across +-180
    assert math.isnan(path_end_bearing_deg(drive([0.0] * 5 + [float("nan")] + [0.0] * 7), 0, 12))


def test_a_drive_past_the_boards_32_bit_clock_wrap_keeps_its_commands(tmp_path):
    """SERVO_OUTPUT_RAW stamps its time in 32 bits, which wrap after 4,295 s of board time, and a
    collection worker's board runs on across its episodes: a drive that starts past the wrap
    must still give each sample the command in force then (it once gave every sample the drive's
    last command: 31% of the paper profile's samples)."""
    from firmware_sim.simulation import SimConfig
    from onboard.estimator.estimator import Estimator
    from onboard.pilot import Pilot, PilotConfig
    from onboard.recorder.drivelog import DriveLog, DriveLogWriter
    from trainer.rollout import Rollout

    folder = tmp_path / "late-drive"
    rec = DriveLogWriter(folder, {"source": "sim", "world": "train", "seed": 5, "policy": "explore"}, fsync_period_s=None)
    pilot = Pilot(PilotConfig(engage=False), Estimator(), planner=None, recorder=rec)
    ro = Rollout(SimConfig(world="train", seed=5, drive="explore", on_collision="reset", start_time_s=4_300.0), pilot, rec)
    truths = [ro.step() for _ in range(120)]
    rec.close({"steps": len(truths)})
    samples = extract(folder, LabelConfig())
    assert samples.time_us[0] > 4_300_000_000 > (1 << 32)  # the whole drive past the wrap
    truth = [(m.time_usec, m.steer) for _ts, m in DriveLog(folder).messages({"OFFROAD_TRUTH"})]
    t_truth, steer_truth = np.array(truth).T
    # the wheels follow the command a moment later: the command at a sample against the wheels 0.3 s on
    at = np.clip(np.searchsorted(t_truth, samples.time_us + 300_000), 0, len(t_truth) - 1)
    assert len(np.unique(samples.steer)) > 20, np.unique(samples.steer)[:5]
    r = np.corrcoef(samples.steer, steer_truth[at])[0, 1]
    assert r > 0.7, r


def test_a_window_never_spans_a_lost_step(data, tmp_path):
    """Sampled by step, a window's history and its horizon are consecutive control steps: a lost
    frame (here one sample taken out of a drive's labels) shifts the horizon's labels and
    actions by a step, so every window whose span holds the gap goes, those whose horizon
    alone crosses it too."""
    from trainer.dataset import DatasetConfig, _scan_drive
    from trainer.label import read_labels, write_labels

    src = max(find_drives(data), key=lambda d: (d / "records.bin").stat().st_size)
    drive = tmp_path / "drives" / src.name
    shutil.copytree(src, drive)
    assert label(drive).returncode == 0
    lab = read_labels(drive)
    classes = tuple(str(c) for c in lab["classes"])
    cfg = DatasetConfig()
    m, h = cfg.history, cfg.horizon
    n = len(lab["time_us"])
    k = n // 2
    before = _scan_drive(drive, cfg, classes)
    assert any(k - h <= j <= k - m for j in before.starts)  # windows whose horizon alone will cross the gap
    write_labels(drive, **{key: (np.delete(v, k) if v.ndim and len(v) == n else v) for key, v in lab.items()})
    after = _scan_drive(drive, cfg, classes)
    # the gap lies between samples k - 1 and k now: no window's span holds it
    spanning = [j for j in after.starts if j - m + 1 <= k - 1 and j + h >= k]
    assert not spanning and len(after.starts) < len(before.starts), spanning


def test_windows_that_start_standing_can_be_left_out(data, tmp_path):
    """The index keeps each sample's speed from its labels; `moving` keeps the windows whose
    vehicle moves at their own sample, and a training with --min-start-speed-mps trains and
    validates on those alone."""
    from trainer.label import read_labels
    from trainer.train import TrainConfig, open_data

    work = tmp_path / "col"
    for d in find_drives(data):
        shutil.copytree(d, work / "drives" / d.name)
    assert label(work / "drives").returncode == 0
    train, val, _ = open_dataset(work, progress=False)
    for dw in train.drives:
        speed = read_labels(dw.folder)["speed_mps"]
        np.testing.assert_array_equal(dw.speed, speed[: len(dw.speed)].astype(np.float32))
    speeds = train.start_speeds()
    standing = int((speeds < 0.5).sum())
    assert 0 < standing < len(train), "the exploration both stands (at an obstacle, or setting off) and drives"
    moving = train.moving(0.5)
    assert len(moving) == len(train) - standing and (moving.start_speeds() >= 0.5).all()
    d, j = moving.index[0]
    np.testing.assert_array_equal(moving[0]["labels"], train.drives[d].labels[j + 1 : j + 13])
    tr, va, _ = open_data(str(work), TrainConfig(min_start_speed_mps=0.5))
    assert len(tr) == len(moving) and len(va) == len(val.moving(0.5))
    with pytest.raises(ValueError, match="no training or no validation window"):
        open_data(str(work), TrainConfig(min_start_speed_mps=1e6))
    with pytest.raises(ValueError, match="a speed in m/s"):
        TrainConfig(min_start_speed_mps=-1)


def test_a_dataset_moved_whole_reads_its_own_drives_and_a_torn_index_is_built_again(data, tmp_path):
    """The index names its drives relative to the collection's folder: moved whole, it reads the
    drives where they are now, not built again. A description torn mid-write, or one whose drives
    are not where it says, is built again."""
    from pathlib import Path

    work = tmp_path / "col"
    for d in find_drives(data):
        shutil.copytree(d, work / "drives" / d.name)
    assert label(work / "drives").returncode == 0
    train, val, info = open_dataset(work, progress=False)
    built = json.loads((work / "dataset.json").read_text())
    assert built["index_format"] == INDEX_FORMAT and not any(Path(d["folder"]).is_absolute() for d in built["drives"])
    first = train[0]
    moved = tmp_path / "moved"
    work.rename(moved)
    stamp = (moved / "windows.npz").stat().st_mtime_ns
    train2, val2, info2 = open_dataset(moved, progress=False)
    assert info2.dataset_hash == info.dataset_hash and (moved / "windows.npz").stat().st_mtime_ns == stamp
    assert all(d.folder.parent == moved / "drives" for d in train2.drives + val2.drives)
    again = train2[0]
    for key in ("ground", "aerial", "actions", "labels"):
        np.testing.assert_array_equal(again[key], first[key])
    (moved / "dataset.json").write_text(json.dumps(built)[:100])  # torn by a kill mid-write
    assert open_dataset(moved, progress=False)[2].dataset_hash == info.dataset_hash
    assert json.loads((moved / "dataset.json").read_text())["drives"] == built["drives"]
    # The drives moved from drives/ up into the collection's folder: the same names and labels
    # (the same dataset), but not where the index says: it is built again, naming them there.
    stamp = (moved / "windows.npz").stat().st_mtime_ns
    for d in built["drives"]:
        (moved / d["folder"]).rename(moved / d["name"])
    train3, val3, info3 = open_dataset(moved, progress=False)
    assert info3.dataset_hash == info.dataset_hash and (moved / "windows.npz").stat().st_mtime_ns != stamp
    assert {d.folder for d in train3.drives + val3.drives} == {moved / d["name"] for d in built["drives"]}
