"""`offroad onboard` and `offroad sim` as two processes (the on-board daemon issue's points 1, 2
and 6 and its serial link)."""

from __future__ import annotations

import json
import os
import pty
import signal
import subprocess
import threading
import time
import tty
from collections import Counter

import numpy as np
import pytest
from conftest import free_port, offroad_cmd, offroad_in_process

from onboard.recorder.drivelog import DriveLog
from protocol.tlog import read_tlog

LOCKSTEP_EPOCH_US = 1767225600 * 1_000_000


def start_sim(tmp_path, link, *extra, name="sim"):
    periph = free_port(kind=1)
    cmd = offroad_cmd("sim", "--world", "train", "--seed", "1", "--link", link, "--no-gcs", "--peripherals", f"tcpin:127.0.0.1:{periph}",
                      "--tlog", str(tmp_path / f"{name}.tlog"), "--report", str(tmp_path / f"{name}.json"), "--status-period", "0", *extra)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first = p.stdout.readline()
    assert first.startswith("offroad sim: world"), first + p.stdout.read()
    return p, periph


def start_onboard(tmp_path, link, periph, model, amap, *extra):
    cmd = offroad_cmd("onboard", "--model", str(model), "--map", str(amap), "--link", link, "--peripherals", f"tcp:127.0.0.1:{periph}",
                      "--log-dir", str(tmp_path / "drives"), "--report", str(tmp_path / "onboard.json"), "--status-period", "0", *extra)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def the_drive(tmp_path) -> DriveLog:
    (folder,) = [p for p in (tmp_path / "drives").iterdir() if p.is_dir()]
    return DriveLog(folder)


def manual_control_times(tlog) -> np.ndarray:
    return np.array([r.unix_us for r in read_tlog(tlog) if r.msg is not None and r.msg.get_type() == "MANUAL_CONTROL"])


def lockstep_pair(tmp_path, model, amap, seconds, k, sim_extra=(), onboard_extra=()):
    """offroad sim --lockstep and offroad onboard --lockstep over UDP, run to the end."""
    port = free_port()
    sim, periph = start_sim(tmp_path, f"udpin:127.0.0.1:{port}", "--lockstep", "--wait-companion", "60", "--duration", str(seconds), *sim_extra)
    onb = start_onboard(tmp_path, f"udpout:127.0.0.1:{port}", periph, model, amap, "--lockstep", "--k", str(k), *onboard_extra)
    try:
        sim_out, _ = sim.communicate(timeout=seconds * 6 + 120)
        onb_out, _ = onb.communicate(timeout=60)
    finally:
        for p in (sim, onb):
            if p.poll() is None:
                p.kill()
    assert sim.returncode == 0 and onb.returncode == 0, sim_out + onb_out
    return json.loads((tmp_path / "sim.json").read_text())


def run_lockstep(tmp_path, model, amap, seconds, k):
    rep = lockstep_pair(tmp_path, model, amap, seconds, k, onboard_extra=("--duration", str(seconds)))
    mc = manual_control_times(tmp_path / "sim.tlog")
    engaged = [r for r in read_tlog(tmp_path / "sim.tlog") if r.msg is not None and r.msg.get_type() == "HEARTBEAT"
               and r.msg.get_srcComponent() == 1 and r.msg.custom_mode == 15]
    log = the_drive(tmp_path)
    scan = log.scan()
    steps = log.steps()
    return rep, mc, engaged, log, scan, steps


def check_lockstep(rep, mc, engaged, log, scan, steps, seconds):
    assert rep["drive"]["failsafes"] == 0, rep["events"]
    # both have the --duration: whichever end the daemon sees first, the run was not cut short
    assert json.loads((log.folder.parents[1] / "onboard.json").read_text())["ended"] in ("duration", "emulator_done")
    rate = (len(mc) - 1) / ((mc[-1] - mc[0]) / 1e6)
    assert abs(rate - 6.0) <= 0.06, rate  # 6 Hz +- 1%
    assert len(mc) >= seconds * 6 - 2
    assert len(engaged) >= seconds - 15  # engaged within the first seconds, and stays
    assert scan.closed_cleanly and not scan.tlog.truncated_tail and scan.store_corrupt_records == 0
    assert len(steps) == len(log.frames()) == len(log.aerial()) >= seconds * 6 - 2
    # Past the start-up steps, the planner drives (its best plan, or its best clear one where the
    # Lidar blocks the best) or the Lidar stops it; nothing else (stale inputs, a failing model).
    # An untrained model may well steer into a dead end it then waits in: no reverse gear.
    reasons = Counter(s["reason"] for s in steps)
    startup = sum(n for r, n in reasons.items() if r.startswith("not_engaged") or r in ("warming_up", "pose_invalid"))
    assert startup <= 30, reasons
    assert reasons["plan"] + reasons["obstacle_avoid"] + reasons["obstacle_stop"] == len(steps) - startup, reasons
    assert reasons["plan"] >= 0.1 * len(steps), reasons
    return rate


def test_lockstep_drive_over_udp(tmp_path, model_and_map):
    model, amap = model_and_map
    rep, mc, engaged, log, scan, steps = run_lockstep(tmp_path, model, amap, 40, 256)
    rate = check_lockstep(rep, mc, engaged, log, scan, steps, 40)
    print(f"MANUAL_CONTROL at {rate:.4f} Hz over {len(mc)} commands; {len(steps)} steps recorded")


@pytest.mark.slow
def test_five_minutes_lockstep_at_k4096(tmp_path, model_and_map):
    model, amap = model_and_map
    rep, mc, engaged, log, scan, steps = run_lockstep(tmp_path, model, amap, 300, 4096)
    rate = check_lockstep(rep, mc, engaged, log, scan, steps, 300)
    print(f"MANUAL_CONTROL at {rate:.4f} Hz over {len(mc)} commands; {len(steps)} steps recorded")


def test_kill9_of_the_daemon_brakes_and_keeps_its_log(tmp_path, model_and_map):
    model, amap = model_and_map
    port = free_port()
    sim, periph = start_sim(tmp_path, f"udpin:127.0.0.1:{port}")
    onb = start_onboard(tmp_path, f"udpout:127.0.0.1:{port}", periph, model, amap, "--k", "256")
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:  # wait until it drives
            time.sleep(0.5)
            steps = [f for f in (tmp_path / "drives").glob("*")]
            if steps:
                try:
                    if sum(s["reason"] == "plan" for s in DriveLog(steps[0]).steps()) > 15:
                        break
                except Exception:
                    pass
        os.kill(onb.pid, signal.SIGKILL)
        onb.wait()
        time.sleep(2.0)
    finally:
        sim.send_signal(signal.SIGINT)
        sim.wait(30)
    recs = [r for r in read_tlog(tmp_path / "sim.tlog") if r.msg is not None]
    mc = [r.unix_us for r in recs if r.msg.get_type() == "MANUAL_CONTROL" and r.msg.z > 0]
    last_cmd = max(r.unix_us for r in recs if r.msg.get_type() == "MANUAL_CONTROL")
    assert mc, "the daemon never drove"
    truth = [(r.unix_us, r.msg) for r in recs if r.msg.get_type() == "OFFROAD_TRUTH" and r.unix_us >= last_cmd]
    brake_at = next(t for t, m in truth if m.flags & 8)
    stopped = [t for t, m in truth if m.speed == 0.0]
    assert (brake_at - last_cmd) / 1e6 <= 0.5, (brake_at - last_cmd) / 1e6
    assert stopped and stopped[0] - brake_at < 1.0e6
    texts = [r.msg.text for r in recs if r.msg.get_type() == "STATUSTEXT"]
    assert any("FAILSAFE" in t for t in texts)
    # The drive log reads back to within its last second: the board time of its newest record
    # against the board time of the daemon's last command (the sim stamps its tlog from its start).
    log = the_drive(tmp_path)
    scan = log.scan()
    assert not scan.closed_cleanly
    imu = next(r for r in recs if r.msg.get_type() == "HIGHRES_IMU")  # realtime tlogs: wall clock = origin + board time
    last_cmd_board_us = last_cmd - (imu.unix_us - imu.msg.time_usec)
    newest = max(e.time_usec for e in log.store.entries)
    assert last_cmd_board_us - newest <= 1_000_000, (last_cmd_board_us - newest) / 1e6
    print(f"braking {(brake_at - last_cmd) / 1e6:.3f} s after the daemon's last command; drive log ends "
          f"{(last_cmd_board_us - newest) / 1e6:.3f} s before it")


def pty_bridge():
    """Two ptys whose masters are wired together: a null-modem cable between two UARTs."""
    ma, sa = pty.openpty()
    mb, sb = pty.openpty()
    for fd in (sa, sb):
        tty.setraw(fd)
    stop = threading.Event()

    def pump(src, dst):
        while not stop.is_set():
            try:
                data = os.read(src, 65536)
            except OSError:
                return
            if data:
                os.write(dst, data)

    for a, b in ((ma, mb), (mb, ma)):
        threading.Thread(target=pump, args=(a, b), daemon=True).start()
    return os.ttyname(sa), os.ttyname(sb), stop, (ma, sa, mb, sb)


def test_serial_link_over_a_pty_pair(tmp_path, model_and_map):
    model, amap = model_and_map
    dev_a, dev_b, stop, fds = pty_bridge()
    sim, periph = start_sim(tmp_path, f"{dev_a},921600", "--lockstep", "--wait-companion", "60", "--duration", "20")
    onb = start_onboard(tmp_path, f"{dev_b},921600", periph, model, amap, "--lockstep", "--duration", "20", "--k", "128")
    try:
        sim_out, _ = sim.communicate(timeout=240)
        onb_out, _ = onb.communicate(timeout=60)
    finally:
        stop.set()
        for p in (sim, onb):
            if p.poll() is None:
                p.kill()
    assert sim.returncode == 0 and onb.returncode == 0, sim_out + onb_out
    rep = json.loads((tmp_path / "sim.json").read_text())
    assert rep["drive"]["failsafes"] == 0
    assert rep["messages_in"].get("MANUAL_CONTROL", 0) >= 110
    assert any(e["text"].startswith("mode MANUAL -> COMPANION") for e in rep["events"])
    assert rep["links"][0]["dropped"] == {} or sum(v for k, v in rep["links"][0]["dropped"].items() if k != "garbage_bytes") == 0


@pytest.mark.parametrize("case", ["classes", "horizon", "truncated", "no_map"])
def test_bad_models_are_refused_before_anything_starts(tmp_path, model_and_map, case, capsys):
    model, amap = model_and_map
    args = ["--model", str(model), "--map", str(amap)]
    if case == "classes":
        args += ["--classes", "smooth,rough,obstacle"]
    elif case == "horizon":
        args += ["--horizon", "16"]
    elif case == "truncated":
        bad = tmp_path / "cut.onnx"
        bad.write_bytes(model.read_bytes()[: 100_000])
        args = ["--model", str(bad), "--map", str(amap)]
    else:
        args = ["--model", str(model)]
    code, stdout, stderr = offroad_in_process(capsys, "onboard", *args, "--log-dir", str(tmp_path / "drives"), "--duration", "1")
    assert code == 2, stdout + stderr  # a message and exit 2, never a traceback
    expected = {"classes": "class", "horizon": "horizon", "truncated": "cut.onnx", "no_map": "needs the aerial map"}[case]
    assert expected in stderr, stderr
    assert not (tmp_path / "drives").exists() or not any((tmp_path / "drives").iterdir())  # nothing started


def lockstep_case(tmp_path, model, amap, seconds, *sim_extra):
    """A lockstep pair where only the emulator has a --duration: the daemon ends its run when the
    emulator closes its stream, as an end of the run rather than a lost board."""
    rep, log = lockstep_pair(tmp_path, model, amap, seconds, 128, sim_extra), the_drive(tmp_path)
    onboard = json.loads((tmp_path / "onboard.json").read_text())
    assert onboard["ended"] == "emulator_done", onboard["ended"]
    assert not any(e["event"] == "board_lost" for e in onboard["events"])
    return rep, log


def test_gps_lost_brakes_with_a_typed_event(tmp_path, model_and_map):
    model, amap = model_and_map
    rep, log = lockstep_case(tmp_path, model, amap, 45, "--fault", "gps-loss:at=25,for=10")
    steps = log.steps()
    during = [s for s in steps if 28e6 <= s["t_us"] <= 35e6]
    assert during and all(s["braking"] and s["reason"] == "gps_lost" for s in during)
    after = [s for s in steps if s["t_us"] >= 42e6]
    assert any(s["reason"] == "plan" for s in after)  # it drives again once GPS is back
    events = [e["event"] for s in steps for e in s.get("events", [])]
    assert "gps_lost" in events and "recovered" in events
    assert rep["drive"]["failsafes"] == 0 and log.scan().closed_cleanly


def test_a_map_that_does_not_cover_the_vehicle_brakes(tmp_path, model_and_map, tmp_path_factory):
    from onboard_fixtures import make_map

    model, _ = model_and_map
    other = make_map("test", tmp_path_factory.mktemp("other"))  # the test world's map, ~600 m away
    rep, log = lockstep_case(tmp_path, model, other, 15)
    steps = log.steps()
    assert all(s["braking"] for s in steps)
    assert sum(s["reason"] == "aerial_off_map" for s in steps) > len(steps) - 10
    assert any(e["event"] == "aerial_off_map" for s in steps for e in s.get("events", []))
    assert rep["distance_m"] < 0.5  # the vehicle never drove


class StreamProxy:
    """A TCP relay for the peripheral stream whose 'cable' can be pulled: frames stop."""

    def __init__(self, upstream_port: int):
        import socket

        self.listen = socket.socket()
        self.listen.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.listen.bind(("127.0.0.1", 0))
        self.listen.listen(1)
        self.port = self.listen.getsockname()[1]
        self.upstream_port = upstream_port
        self.cut = threading.Event()
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        import socket

        down, _ = self.listen.accept()
        up = socket.create_connection(("127.0.0.1", self.upstream_port))
        while True:
            data = up.recv(65536)
            if not data:
                return
            if not self.cut.is_set():
                down.sendall(data)


def test_a_camera_that_stops_brakes_without_a_failsafe(tmp_path, model_and_map):
    """The emulated camera runs at 30 Hz, as the vehicle's does: the daemon plans one frame a
    control step (6 Hz, frames 1/6 s apart); then the camera stops and it brakes."""
    model, amap = model_and_map
    port = free_port()
    sim, periph = start_sim(tmp_path, f"udpin:127.0.0.1:{port}", "--camera-hz", "30")
    proxy = StreamProxy(periph)
    onb = start_onboard(tmp_path, f"udpout:127.0.0.1:{port}", proxy.port, model, amap, "--k", "128")
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            time.sleep(0.5)
            drives = list((tmp_path / "drives").glob("*"))
            try:
                if drives and sum(s["reason"] == "plan" for s in DriveLog(drives[0]).steps()) > 15:
                    break
            except Exception:
                pass
        proxy.cut.set()
        time.sleep(4.0)
        # Nothing has been written to the store since the frames stopped; what was is on disk
        # already (a kill -9 now would keep it), not waiting in a buffer for a next record.
        live = DriveLog(drives[0])
        steps_live, stored_live = len(live.steps()), (drives[0] / "records.bin").stat().st_size
        live.close()
    finally:
        onb.send_signal(signal.SIGINT)
        onb.wait(30)
        sim.send_signal(signal.SIGINT)
        sim.wait(30)
    rep = json.loads((tmp_path / "sim.json").read_text())
    recs = [r for r in read_tlog(tmp_path / "sim.tlog") if r.msg is not None]
    last_frame_cmd = max(r.unix_us for r in recs if r.msg.get_type() == "MANUAL_CONTROL" and r.msg.z > 0)
    brakes_after = [r for r in recs if r.msg.get_type() == "MANUAL_CONTROL" and r.unix_us > last_frame_cmd]
    assert len(brakes_after) >= 10 and all(r.msg.z == 0 for r in brakes_after)  # it keeps commanding: brake
    truth = [r.msg for r in recs if r.msg.get_type() == "OFFROAD_TRUTH" and r.unix_us > last_frame_cmd + 1_500_000]
    assert truth and max(m.speed for m in truth) == 0.0  # stopped
    # braked by the on-board computer, not by the board's failsafe; and once stopped (SIGINT,
    # the emulator still running) the daemon put the board in HOLD: no failsafe then either
    failsafes = [r.msg.text for r in recs if r.msg.get_type() == "STATUSTEXT" and "FAILSAFE" in r.msg.text]
    assert not failsafes and rep["drive"]["failsafes"] == 0, (failsafes, rep["drive"])
    texts = [r.msg.text for r in recs if r.msg.get_type() == "STATUSTEXT"]
    board_texts = [t for t in texts if not t.startswith("OBC: ")]
    assert board_texts[-1] == "mode COMPANION -> HOLD", texts[-5:]
    assert any(t == "OBC: stopped while driving: board put in HOLD" for t in texts[-5:]), texts[-5:]
    assert any("camera stopped" in t for t in texts), texts[-10:]
    log = the_drive(tmp_path)
    assert log.scan().closed_cleanly
    assert (len(log.steps()), (log.folder / "records.bin").stat().st_size) == (steps_live, stored_live)
    # One frame a control step from the 30 Hz camera: planned frames 1/6 s apart (five camera
    # frames), commands at 6 Hz, the frames between counted as such and not as lost.
    plans = np.array([s["t_us"] for s in log.steps() if s["reason"] == "plan"])
    gaps = np.diff(plans) * 1e-6
    assert len(plans) > 15 and np.median(gaps) == pytest.approx(1 / 6, abs=0.005) and gaps.min() > 0.15, gaps
    driving = np.array([r.unix_us for r in recs if r.msg.get_type() == "MANUAL_CONTROL" and r.msg.z > 0])
    rate_hz = (len(driving) - 1) / ((driving[-1] - driving[0]) * 1e-6)
    assert 5.0 < rate_hz < 7.0, rate_hz
    onboard = json.loads((tmp_path / "onboard.json").read_text())
    assert onboard["frames_between_steps"] >= 3 * onboard["steps"], onboard
    assert onboard["camera_interval_s"] == pytest.approx(1 / 30, abs=0.005)
