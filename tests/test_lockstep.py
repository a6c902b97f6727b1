"""`offroad sim --lockstep` against companions on real UDP links: every answer is matched to the
cue it answers, also after one came too late, and signed telemetry reaches a signed companion."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

from conftest import free_port, offroad_cmd

from firmware_sim.runner import AnswersOwed
from protocol import ids
from protocol.dialect import mavlink
from protocol.endpoint import MavEndpoint
from protocol.links import open_link, wait_readable
from protocol.signing import SigningConfig, utc_us_to_signing_timestamp
from protocol.tlog import read_tlog

HERE = Path(__file__).resolve().parent
LOCKSTEP_EPOCH_UNIX_US = 1767225600 * 1_000_000  # the tlog's origin in lockstep (docs/sim.md)
STEP_HZ = 6


def start_sim(tmp_path: Path, steps: int, *extra: str) -> tuple[subprocess.Popen, int]:
    """A lockstep emulator that waits for its companion; returns once its links are open."""
    port = free_port()
    sim = subprocess.Popen(offroad_cmd("sim", "--world", "train", "--seed", "2", "--lockstep", "--wait-companion", "30",
                                       "--duration", str(steps / STEP_HZ), "--link", f"udpin:127.0.0.1:{port}", "--no-gcs",
                                       "--no-peripherals", "--status-period", "0", "--report", str(tmp_path / "report.json"),
                                       *extra),
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first = sim.stdout.readline()  # printed once its links are open
    assert first.startswith("offroad sim: world"), first
    return sim, port


def finish(sim: subprocess.Popen, tmp_path: Path) -> dict:
    out, _ = sim.communicate(timeout=120)
    assert sim.returncode == 0, out
    return json.loads((tmp_path / "report.json").read_text())


def step_of(unix_us: int) -> int:
    """The control step whose barrier read a record (the tlog stamps it with simulated time)."""
    return round((unix_us - LOCKSTEP_EPOCH_UNIX_US) * STEP_HZ / 1e6)


def run_companion(tmp_path: Path, steps: int, fault: str) -> tuple[dict[int, int], dict]:
    """A lockstep run with tests/lockstep_companion.py and one fault; the barrier (step) at which
    each answer was read, by the step it answers, and the emulator's report."""
    tlog = tmp_path / "run.tlog"
    sim, port = start_sim(tmp_path, steps, "--tlog", str(tlog))
    comp = subprocess.run([sys.executable, str(HERE / "lockstep_companion.py"), f"udpout:127.0.0.1:{port}", str(steps), fault],
                          capture_output=True, text=True, timeout=120)
    rep = finish(sim, tmp_path)
    assert int(comp.stdout.strip() or 0) >= steps - 1, comp.stderr
    # Each answer carries its step in r; the barrier that read it is the step of its stamp.
    read_at = {r.msg.r: step_of(r.unix_us) for r in read_tlog(tlog)
               if r.msg is not None and r.msg.get_type() == "MANUAL_CONTROL" and r.msg.get_srcComponent() == ids.ONBOARD_COMPONENT_ID}
    return read_at, rep


def test_a_late_answer_does_not_shift_the_answers_after_it(tmp_path):
    late = 20
    read_at, rep = run_companion(tmp_path, 60, f"late:{late}")
    assert read_at[late] == late + 1  # the board went on without it...
    assert sorted(s for s, at in read_at.items() if at != s) == [late]  # ...and read every later answer at its own step
    assert rep["lockstep_timeouts"] == 1, rep


def test_a_skipped_cue_costs_a_few_waits_not_the_run(tmp_path):
    skipped = 20
    read_at, rep = run_companion(tmp_path, 60, f"skip:{skipped}")
    assert skipped not in read_at and all(at == s for s, at in read_at.items())
    assert rep["lockstep_timeouts"] == 1 + AnswersOwed.WRITE_OFF_AFTER, rep  # then the missing answer is written off


def test_signed_lockstep_telemetry_reaches_a_signed_companion(tmp_path):
    """Signatures carry the wall clock, as every receiver judges them by its own: a companion
    built like the on-board daemon's (protocol.endpoint with the same key) takes the board's
    telemetry, and the board takes its commands."""
    key = bytes(range(32))
    (tmp_path / "key").write_text(key.hex())
    steps = 30
    sim, port = start_sim(tmp_path, steps, "--signing-key", str(tmp_path / "key"), "--require-signing")
    ep = MavEndpoint(open_link(f"udpout:127.0.0.1:{port}"), ids.VEHICLE_SYSTEM_ID, ids.ONBOARD_COMPONENT_ID,
                     SigningConfig(key, require=True))
    hb = mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavlink.MAV_AUTOPILOT_INVALID, 0, 0, 4, 3)
    ep.send(hb)
    types: dict[str, int] = {}
    board_stamps = []
    cues = 0
    end = time.monotonic() + 60
    while sim.poll() is None and time.monotonic() < end:
        wait_readable([ep.link], 0.05)
        for r in ep.receive():
            t = r.msg.get_type()
            types[t] = types.get(t, 0) + 1
            board_stamps.append((int.from_bytes(r.frame[-12:-6], "little"), utc_us_to_signing_timestamp(time.time_ns() // 1000)))
            if t == "SYSTEM_TIME":  # the cue: answer it, as a lockstep companion does
                if cues % 3 == 0:
                    ep.send(hb)
                ep.send(mavlink.MAVLink_manual_control_message(ids.VEHICLE_SYSTEM_ID, 0, 0, 0, 0, 0))
                cues += 1
    rep = finish(sim, tmp_path)
    ep.close()
    assert ep.gate.counts["replayed"] == 0, dict(ep.gate.counts)
    assert types.get("HIGHRES_IMU", 0) > 60 * steps / STEP_HZ * 0.9, types
    assert cues >= steps - 1 and ep.gate.counts["signed"] == sum(types.values())
    assert all(abs(sent - now) < 5 * 100_000 for sent, now in board_stamps)  # within 5 s of the wall clock
    link = rep["links"][0]
    assert link["dropped"] == {} and link["signed_accepted"] >= cues, link  # the board took every command
    assert rep["lockstep_timeouts"] == 0, rep
