"""`offroad sim` as a separate process, driven by a plain pymavlink client (tests/mavclient.py):
the board's telemetry and rates, steering sign, remote override, failsafe, signing and hostile
input (the emulated vehicle issue's points 1-5)."""

from __future__ import annotations

import gc
import json
import math
import random
import socket
import time

import numpy as np
import pytest
from mavclient import Client, SimProcess

from firmware_sim.board.firmware import TICK_HZ
from firmware_sim.board.params import FIELD_BY_ID
from firmware_sim.simulation import SimConfig, Simulation
from firmware_sim.world import load_world
from protocol import ids
from protocol.dialect import mavlink
from protocol.endpoint import MavEndpoint
from protocol.links import MemoryLink

SPEEDUP = 2.0


def open_start(world="train", clearance=8.0) -> str:
    """An open spot (no canopy overhead, room around) for tests that turn in circles."""
    w = load_world(world)
    rng = np.random.default_rng(4)
    for _ in range(5000):
        n, e, _ = w.sample_free_pose(rng, clearance_m=clearance, edge_margin_m=15)
        i, j = w.cell(n, e)
        r = int(6 / w.resolution_m)
        if not w.canopy[max(0, i - r) : i + r, max(0, j - r) : j + r].any() and not w.grass[i, j]:
            return f"{n:.2f},{e:.2f},0"
    raise RuntimeError("no open start")


START = open_start()


@pytest.fixture(autouse=True)
def no_collection_pauses():
    """These tests act as the companion in wall time against the board's 0.5 s command failsafe
    (0.25 s of wall time at --speedup 2); a full garbage collection of the suite's heap in this
    process must not fall between two commands (the likely cause of a "FAILSAFE: companion
    stale" seen in full-suite runs, never with this file alone)."""
    gc.collect()
    gc.disable()
    yield
    gc.enable()


@pytest.fixture
def sim(tmp_path, udp_port):
    procs = []

    def start(*extra: str) -> tuple[SimProcess, str]:
        p = SimProcess(["--world", "train", "--seed", "3", "--link", f"udpin:127.0.0.1:{udp_port}", "--no-gcs", "--no-peripherals",
                        f"--start={START}", "--status-period", "0", "--report", str(tmp_path / "report.json"), *extra],
                       tmp_path / f"sim{len(procs)}.log")
        procs.append(p)
        return p, f"udpout:127.0.0.1:{udp_port}"

    yield start
    for p in procs:
        p.stop()


def report(tmp_path) -> dict:
    return json.loads((tmp_path / "report.json").read_text())


def yaw_of(msgs):
    return [(m.time_boot_ms, m.yaw) for m in msgs if m.get_type() == "ATTITUDE"]


def turned(msgs) -> float:
    """Total yaw change (rad, + clockwise) over the ATTITUDE samples."""
    ys = [y for _, y in yaw_of(msgs)]
    return sum(((b - a + math.pi) % (2 * math.pi)) - math.pi for a, b in zip(ys, ys[1:]))


def test_telemetry_rates_rover_type_and_rtk_fixed(sim):
    speedup = 2 * SPEEDUP  # no commands to keep fresh: the rates are measured on 20 s of the board's time in 5 s, on its clock
    proc, url = sim("--speedup", str(speedup))
    c = Client(url, sysid=255, compid=190, mav_type=6)  # a ground station
    c.heartbeat()
    c.wait_ready()
    c.pump(8.0 / speedup)  # let the GPS converge to RTK fixed
    msgs = c.pump(20.0 / speedup)
    c.close()
    by = {}
    board_s = None  # HEARTBEAT and SYS_STATUS carry no time: the board time of the ATTITUDE before each
    for m in msgs:
        if m.get_type() == "ATTITUDE":
            board_s = m.time_boot_ms / 1e3
        m._board_s = board_s
        by.setdefault(m.get_type(), []).append(m)
    stamp = {"HIGHRES_IMU": lambda m: m.time_usec / 1e6, "ATTITUDE": lambda m: m.time_boot_ms / 1e3,
             "LOCAL_POSITION_NED": lambda m: m.time_boot_ms / 1e3, "GLOBAL_POSITION_INT": lambda m: m.time_boot_ms / 1e3,
             "GPS_RAW_INT": lambda m: m.time_usec / 1e6, "RC_CHANNELS": lambda m: m.time_boot_ms / 1e3,
             "ESTIMATOR_STATUS": lambda m: m.time_usec / 1e6,
             "HEARTBEAT": lambda m: m._board_s, "SYS_STATUS": lambda m: m._board_s}
    expected = {"HIGHRES_IMU": 60, "ATTITUDE": 30, "LOCAL_POSITION_NED": 30, "GLOBAL_POSITION_INT": 30, "GPS_RAW_INT": 10,
                "RC_CHANNELS": 5, "ESTIMATOR_STATUS": 5, "HEARTBEAT": 1, "SYS_STATUS": 1}
    rates = {}
    for name, hz in expected.items():
        ts = sorted(t for t in map(stamp[name], by.get(name, [])) if t is not None)
        assert len(ts) >= 10, f"{name}: only {len(ts)} messages"
        rates[name] = (len(ts) - 1) / (ts[-1] - ts[0])
        assert abs(rates[name] - hz) <= 0.1 * hz, f"{name} at {rates[name]:.2f} Hz, SPEC says {hz}"
    hb = by["HEARTBEAT"][-1]
    assert hb.type == 10 and hb.get_srcSystem() == 1  # MAV_TYPE_GROUND_ROVER
    assert by["GPS_RAW_INT"][-1].fix_type == 6  # RTK fixed in the open
    print("rates", json.dumps({k: round(v, 3) for k, v in rates.items()}))


def engage(c: Client) -> None:
    c.drive(1.0, 0, 0)  # fresh heartbeats and commands first (the board requires them)
    c.arm()
    c.drive(0.5, 0, 0)
    c.engage()
    # the board's HEARTBEAT is 1 Hz: wait up to 3 s of driving for one that reports the new mode
    for _ in range(6):
        c.drive(0.5, 0, 0)
        if c.last("HEARTBEAT").custom_mode == 15:
            break
    assert c.last("HEARTBEAT").custom_mode == 15, c.texts()


def test_manual_control_steers_with_spec_sign_and_remote_overrides(sim):
    proc, url = sim("--speedup", str(SPEEDUP))
    c = Client(url, speedup=SPEEDUP)
    c.wait_ready()
    engage(c)
    right = c.drive(3.0, steer=+700)
    left = c.drive(3.0, steer=-700)
    assert turned(right[10:]) > 1.0 and turned(left[10:]) < -1.0, c.texts()  # + is right: yaw grows clockwise
    speeds = [m.vx for m in right if m.get_type() == "GLOBAL_POSITION_INT"]
    assert max(math.hypot(m.vx, m.vy) for m in right if m.get_type() == "GLOBAL_POSITION_INT") > 150  # cm/s
    # The hand-held remote (RC override from a ground station) takes over at once.
    gcs = Client(url, sysid=255, compid=190, mav_type=6, speedup=SPEEDUP)
    gcs.heartbeat()
    got = []
    end = time.monotonic() + 3.0
    while time.monotonic() < end:
        gcs.rc_override(1000, 1800)  # full left, forward
        got += c.drive(0.1, steer=+1000)  # the companion keeps asking for full right
    assert any("REMOTE OVERRIDE" in t for t in c.texts()), c.texts()
    assert c.last("HEARTBEAT").custom_mode == 0, c.texts()  # MANUAL
    assert turned(got[15:]) < -1.0, c.texts()
    gcs.close()
    c.close()
    assert speeds


def test_failsafe_brakes_within_half_a_second_and_needs_reengage(sim, tmp_path):
    tlog = tmp_path / "fs.tlog"
    proc, url = sim("--speedup", "1", "--tlog", str(tlog))
    c = Client(url)
    c.wait_ready()
    engage(c)
    c.drive(2.0, steer=200)
    c.pump(2.0)  # the companion stops
    assert any("FAILSAFE" in t for t in c.texts())
    # Fresh commands alone do not move it...
    c.drive(2.0, steer=0)
    assert c.last("HEARTBEAT").custom_mode == 4
    # ...a re-engage does.
    c.engage()
    c.drive(2.0, steer=0)
    assert c.last("HEARTBEAT").custom_mode == 15
    c.close()
    proc.stop()
    # Measure on the emulator's own clock: the last command before the gap, and braking.
    from protocol.tlog import read_tlog

    recs = [r for r in read_tlog(tlog) if r.msg is not None]
    mc = [r.unix_us for r in recs if r.msg.get_type() == "MANUAL_CONTROL"]
    gap = max(range(1, len(mc)), key=lambda i: mc[i] - mc[i - 1])
    last_cmd = mc[gap - 1]
    truth = [(r.unix_us, r.msg) for r in recs if r.msg.get_type() == "OFFROAD_TRUTH" and last_cmd <= r.unix_us < mc[gap]]
    brake_at = next(t for t, m in truth if m.flags & 8)
    stopped_at = next(t for t, m in truth if m.speed == 0.0)
    reengaged = [(r.unix_us, r.msg) for r in recs if r.msg.get_type() == "OFFROAD_TRUTH" and r.unix_us > mc[gap] + 2_500_000]
    assert (brake_at - last_cmd) / 1e6 <= 0.5  # truth is also sent the instant the brake engages
    assert (stopped_at - brake_at) / 1e6 < 1.0
    assert max(m.speed for _, m in reengaged) > 1.0
    print(f"braking {(brake_at - last_cmd) / 1e6:.3f} s after the last command, stopped {(stopped_at - brake_at) / 1e6:.3f} s later")


def test_required_signing_drops_unsigned_wrong_key_and_replays(sim, tmp_path):
    key = bytes(range(32))
    (tmp_path / "key").write_text(key.hex())
    proc, url = sim("--speedup", "2", "--signing-key", str(tmp_path / "key"), "--require-signing")
    good = Client(url, key=key, speedup=2)
    good.wait_ready()
    good.arm()
    good.drive(1.0, 0, 0)
    arm_frames = [f for f in good.sent_frames if f[7] == 76]  # COMMAND_LONG, signed
    good.disarm()
    good.drive(1.0, 0, 0)
    assert good.last("HEARTBEAT").base_mode & 128 == 0  # disarmed again
    bad = Client(url, sysid=1, compid=192, speedup=2)  # unsigned
    bad.drive(1.0, 0, 0)
    bad.arm()
    wrong = Client(url, sysid=1, compid=193, key=bytes(32), speedup=2)
    wrong.drive(1.0, 0, 0)
    wrong.arm()
    raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    host, port = url.split(":")[1], int(url.split(":")[2])
    for f in arm_frames:  # replay the good client's signed ARM
        raw.sendto(f, (host, port))
    good.drive(2.0, 0, 0)
    assert good.last("HEARTBEAT").base_mode & 128 == 0, good.texts()  # nothing armed it
    st = good.last("SYS_STATUS")
    assert st.errors_count1 > 0 and st.errors_count2 > 0 and st.errors_count3 > 0  # unsigned, bad signature, replayed
    # Correctly signed commands work.
    good.arm()
    good.drive(1.0, 0, 0)
    assert good.last("HEARTBEAT").base_mode & 128
    for cl in (good, bad, wrong):
        cl.close()
    raw.close()
    proc.stop()
    counts = report(tmp_path)["links"][0]["dropped"]
    assert counts["unsigned_rejected"] > 0 and counts["bad_signature"] > 0 and counts["replayed"] >= len(arm_frames)


def test_a_companion_takes_over_from_the_exploration_driver(sim):
    proc, url = sim("--speedup", str(SPEEDUP), "--drive", "explore")
    c = Client(url, speedup=SPEEDUP)
    c.wait_ready()
    engage(c)  # the driver lets go of the sticks at the companion's commands
    right = c.drive(3.0, steer=+700)
    assert turned(right[10:]) > 1.0, c.texts()
    assert not any("REMOTE OVERRIDE" in t or "refused" in t for t in c.texts()), c.texts()
    c.close()


class WiredBoard:
    """The emulated board at one end of an in-memory link and a companion's endpoint at the
    other: the runner's path (packing, framing, decoding, the board's handler) in simulated time."""

    def __init__(self, **config):
        n, e, yaw_deg = (float(v) for v in START.split(","))
        self.sim = Simulation(SimConfig(world="train", seed=3, start_pose=(n, e, math.radians(yaw_deg)), camera=False, lidar=False,
                                        **config))
        board_link, companion_link = MemoryLink.pair("wired")
        self.board_ep = MavEndpoint(board_link, ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID)
        self.ep = MavEndpoint(companion_link, ids.VEHICLE_SYSTEM_ID, ids.ONBOARD_COMPONENT_ID)
        self.msgs: list = []

    def send(self, msg) -> None:
        self.ep.send(msg)

    def run(self, seconds: float, steer: int | None = None, throttle: int = 0) -> list:
        """Advance `seconds`; with `steer`, act as the companion (HEARTBEAT at 2 Hz, MANUAL_CONTROL at 6 Hz)."""
        got = []
        for _ in range(int(round(seconds * TICK_HZ))):
            k = self.sim.tick_count
            if steer is not None and k % (TICK_HZ // 2) == 0:
                self.send(mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavlink.MAV_AUTOPILOT_INVALID, 0, 0, 4, 3))
            if steer is not None and k % self.sim.ticks_per_step == 0:
                self.send(mavlink.MAVLink_manual_control_message(ids.VEHICLE_SYSTEM_ID, 0, steer, throttle, 0, 0))
            for r in self.board_ep.receive():
                self.sim.board.handle(r.msg, 0)
            self.sim.tick()
            for item in self.sim.take_outbox():
                self.board_ep.send(item.msg)
            got += [r.msg for r in self.ep.receive()]
        self.msgs += got
        return got

    def command(self, command: int, *params: float) -> None:
        p = list(params) + [0.0] * (7 - len(params))
        self.send(mavlink.MAVLink_command_long_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, command, 0, *p))

    def set_param(self, name: str, value: float) -> None:
        self.send(mavlink.MAVLink_param_set_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, name.encode(), value,
                                                    mavlink.MAV_PARAM_TYPE_REAL32))

    def engage(self) -> None:
        self.run(1.0, 0, 0)
        self.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)
        self.run(0.5, 0, 0)
        self.command(mavlink.MAV_CMD_DO_SET_MODE, mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, ids.CustomMode.COMPANION)
        self.run(0.5, 0, 0)
        assert self.sim.board.state.mode == ids.CustomMode.COMPANION, [m.text for m in self.msgs if m.get_type() == "STATUSTEXT"]


def of_type(msgs, t: str) -> list:
    return [m for m in msgs if m.get_type() == t]


def test_the_exploration_driver_keeps_the_sticks_for_a_companion_that_only_records():
    w = WiredBoard(drive="explore")
    hb = mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavlink.MAV_AUTOPILOT_INVALID, 0, 0, 4, 3)
    for _ in range(6):  # heartbeats alone, as the record-only stack of data collection sends
        w.send(hb)
        w.run(0.5)
    assert max(m.chan3_raw for m in of_type(w.msgs, "RC_CHANNELS")) == 2000  # full throttle on the remote
    w.engage()  # its MANUAL_CONTROL makes the driver let go
    assert {m.chan3_raw for m in of_type(w.msgs[-8:] + w.run(1.0, 0, 0), "RC_CHANNELS")} == {1500}


def heading_offset_deg(msgs) -> float:
    """Mean of the board's heading (ATTITUDE) less the true one (OFFROAD_TRUTH), in degrees."""
    est = [m.yaw for m in of_type(msgs, "ATTITUDE")]
    true = [m.yaw for m in of_type(msgs, "OFFROAD_TRUTH")]
    d = [math.remainder(a - b, 2 * math.pi) for a, b in zip(est, true)]
    return math.degrees(sum(d) / len(d))


def test_mag_dec_set_over_mavlink_turns_the_compass_heading_also_after_a_reset():
    w = WiredBoard()  # standing still: the compass alone gives the heading
    w.run(3.0)
    before = heading_offset_deg(w.run(2.0))
    dec = w.sim.board.params.mag_declination_deg
    w.set_param("MAG_DEC", dec + 6.0)
    w.run(3.0)
    after = heading_offset_deg(w.run(2.0))
    assert of_type(w.msgs, "PARAM_VALUE")[-1].param_value == pytest.approx(dec + 6.0)
    assert after - before == pytest.approx(6.0, abs=1.0)
    s = w.sim.vehicle.s
    w.sim.reset_pose((s.north_m, s.east_m, s.yaw_rad))  # the estimator starts again where it stands
    w.run(3.0)
    assert heading_offset_deg(w.run(2.0)) - before == pytest.approx(6.0, abs=1.0)


def test_cruise_speed_zero_brakes_a_driving_companion():
    w = WiredBoard()
    w.engage()
    w.run(3.0, 0, 1000)
    assert of_type(w.msgs, "OFFROAD_TRUTH")[-1].speed > 1.5
    w.set_param("CRUISE_SPEED", 0.0)
    got = w.run(1.0, 0, 1000)  # full throttle of a speed of 0
    truth = of_type(got, "OFFROAD_TRUTH")
    assert of_type(got, "PARAM_VALUE")[-1].param_value == 0.0
    assert all(m.flags & mavlink.OFFROAD_TRUTH_BRAKING for m in truth[2:]), [m.flags for m in truth[:6]]
    assert truth[len(truth) // 2].speed == 0.0  # stopped within half a second (coasting takes two)
    assert {m.servo4_raw for m in of_type(got, "SERVO_OUTPUT_RAW")[1:]} == {2000}  # the brake servo


def test_the_board_refuses_parameters_and_commands_that_would_switch_off_its_safety():
    """PARAM_SET outside a parameter's range (a failsafe timeout of hours, a deadband wider than a
    stick's travel) is refused, the answer says the value kept; another vehicle's PARAM_SET is not
    this board's; a disarm whose param1 is junk is denied; MANUAL_CONTROL whose steering or
    throttle axis is marked invalid (INT16_MAX) is no command, so the companion sending only those
    is braked by the failsafe."""
    w = WiredBoard()
    w.run(2.0)
    p = w.sim.board.params
    for name, value in (("FS_CMD_TIMEOUT", 1e6), ("RC_OVR_DEADBAND", 1000.0), ("FS_HB_TIMEOUT", -1.0), ("MAG_DEC", 400.0)):
        before = getattr(p, FIELD_BY_ID[name])
        w.set_param(name, value)
        got = w.run(0.2)
        assert getattr(p, FIELD_BY_ID[name]) == before, name
        assert of_type(got, "PARAM_VALUE")[-1].param_value == pytest.approx(before), name
        assert any(f"param {name} = {value:g} refused" in m.text for m in of_type(got, "STATUSTEXT")), name
    w.set_param("FS_CMD_TIMEOUT", 0.8)
    w.run(0.2)
    assert p.cmd_timeout_s == pytest.approx(0.8)
    w.send(mavlink.MAVLink_param_set_message(7, 1, b"FS_CMD_TIMEOUT", 5.0, mavlink.MAV_PARAM_TYPE_REAL32))  # vehicle 7's
    assert not of_type(w.run(0.2), "PARAM_VALUE") and p.cmd_timeout_s == pytest.approx(0.8)
    w.set_param("FS_CMD_TIMEOUT", 0.5)
    w.engage()
    for junk in (float("nan"), 0.3):
        w.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, junk)
        acks = of_type(w.run(0.2, 0, 0), "COMMAND_ACK")
        assert acks[-1].result == mavlink.MAV_RESULT_DENIED and w.sim.board.state.armed, junk
    w.command(mavlink.MAV_CMD_DO_SET_MODE, mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, float("nan"))
    assert of_type(w.run(0.2, 0, 0), "COMMAND_ACK")[-1].result == mavlink.MAV_RESULT_DENIED
    assert w.sim.board.state.mode == ids.CustomMode.COMPANION
    # another board's PARAM_VALUE on a shared radio: not this board's business, and no error
    other = mavlink.MAVLink(None, 2, 1)
    w.sim.board.handle(other.decode(bytearray(mavlink.MAVLink_param_value_message(b"FS_CMD_TIMEOUT", 9.0, 9, 10, 0).pack(other))))
    assert p.cmd_timeout_s == pytest.approx(0.5)
    got = w.run(1.0, 0, 32767)  # throttle marked invalid: not full throttle, no command at all
    assert w.sim.board.state.mode == ids.CustomMode.HOLD and w.sim.board.drive_stats["failsafes"] == 1
    assert max(m.speed for m in of_type(got, "OFFROAD_TRUTH")) < 0.3
    # a disarm with its force flag unset (NaN, as MAVSDK sends it) disarms
    w.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, float("nan"))
    assert of_type(w.run(0.2), "COMMAND_ACK")[-1].result == mavlink.MAV_RESULT_ACCEPTED and not w.sim.board.state.armed


def test_an_expired_rc_override_brings_none_of_its_channels_back():
    """A ground station overrides the throttle, the override times out (back to the radio); a
    later override of the steering alone leaves the throttle where the radio has it."""
    w = WiredBoard()
    w.run(2.0)
    w.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)
    keep = [0xFFFF] * 8
    throttle = list(keep)
    throttle[ids.RC_THROTTLE - 1] = 2000
    w.send(mavlink.MAVLink_rc_channels_override_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, *throttle))
    w.run(0.5)
    assert w.sim.board._remote_channels()[ids.RC_THROTTLE - 1] == 2000
    w.run(2.0)  # past RC_OVR_TIMEOUT
    steering = list(keep)
    steering[ids.RC_STEERING - 1] = 1600
    w.send(mavlink.MAVLink_rc_channels_override_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, *steering))
    got = w.run(1.0)
    ch = w.sim.board._remote_channels()
    assert ch[ids.RC_STEERING - 1] == 1600 and ch[ids.RC_THROTTLE - 1] == ids.RC_NEUTRAL_US
    speeds = [m.speed for m in of_type(got, "OFFROAD_TRUTH")]
    assert speeds[-1] < speeds[0], speeds  # coasting down, not driven by the old full throttle


def mutated_datagrams(n: int, seed: int = 0):
    """Random and mutated MAVLink: truncated, bad CRC, bad length, unknown ids, garbage."""
    from pymavlink.dialects.v20 import common as m

    mav = m.MAVLink(None, 7, 7)
    seeds = [
        m.MAVLink_heartbeat_message(6, 8, 0, 0, 0, 3).pack(mav),
        m.MAVLink_manual_control_message(1, 0, 900, 1000, 0, 0).pack(mav),
        m.MAVLink_command_long_message(1, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0).pack(mav),
        m.MAVLink_command_long_message(1, 1, 176, 0, 1, 15, 0, 0, 0, 0, 0).pack(mav),
        m.MAVLink_rc_channels_override_message(1, 1, 2000, 0, 2000, 0, 0, 0, 0, 0).pack(mav),
    ]
    rng = random.Random(seed)
    for i in range(n):
        f = bytearray(rng.choice(seeds))
        kind = i % 6
        if kind == 0:
            f = f[: rng.randint(1, len(f) - 1)]  # truncated
        elif kind == 1:
            f[rng.randint(10, len(f) - 1)] ^= 1 << rng.randint(0, 7)  # payload or CRC bit flip
        elif kind == 2:
            f[1] = rng.choice([v for v in (0, 255, rng.randint(1, 254)) if v != f[1]])  # bad length
        elif kind == 3:
            f[7], f[8], f[9] = rng.randint(0, 255), rng.randint(100, 255), rng.randint(0, 255)  # unknown id
        elif kind == 4:
            f = bytearray(rng.randbytes(rng.randint(1, 300)))  # garbage
        else:
            f[rng.randint(1, len(f) - 1)] ^= 0xFF  # a broken frame...
            f = f + bytearray(rng.randbytes(rng.randint(1, 20)))  # ...with junk after it
        yield bytes(f)


FLOOD = """
import random, socket, sys
sys.path.insert(0, sys.argv[3])
from test_sim_mavlink import mutated_datagrams
port, n_frames, how = int(sys.argv[1]), int(sys.argv[2]), sys.argv[4]
n = 0
if how == "udp":
    raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    for d in mutated_datagrams(n_frames):
        raw.sendto(d, ("127.0.0.1", port))
        n += 1
else:  # the same frames back to back on one TCP connection, as fast as the emulator takes them
    s = socket.create_connection(("127.0.0.1", port))
    frames = list(mutated_datagrams(n_frames, seed=1))
    s.sendall(b"".join(frames))
    n = len(frames)
    # Done when the emulator has read it all and closes (its telemetry read meanwhile: a close
    # with unread data would reset the connection and discard what it has not read yet).
    s.shutdown(socket.SHUT_WR)
    s.settimeout(60.0)
    while s.recv(65536):
        pass
print(n)
"""


class KernelStampedMonitor:
    """A ground station whose receive times are the kernel's (SO_TIMESTAMP), so a busy test
    machine cannot make the emulator's heartbeats look late or bunched."""

    SO_TIMESTAMP = getattr(socket, "SO_TIMESTAMP", 29)  # Linux; the ancillary data is a timeval

    def __init__(self, port: int):
        from pymavlink.dialects.v20 import common

        self.mavlink = common
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, self.SO_TIMESTAMP, 1)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
        self.sock.setblocking(False)
        self.dest = ("127.0.0.1", port)
        self.mav = common.MAVLink(None, 255, 190)
        self.parser = common.MAVLink(None, 0, 0)
        self.received = []  # (kernel time s, msg)

    def heartbeat(self) -> None:
        self.sock.sendto(self.mav.heartbeat_encode(6, 8, 0, 0, 0).pack(self.mav), self.dest)

    def pump(self, seconds: float) -> None:
        import select
        import struct

        end = time.monotonic() + seconds
        next_hb = 0.0
        while time.monotonic() < end:
            if time.monotonic() >= next_hb:
                self.heartbeat()
                next_hb = time.monotonic() + 1.0
            select.select([self.sock], [], [], 0.05)
            while True:
                try:
                    data, anc, _flags, _addr = self.sock.recvmsg(65536, 1024)
                except BlockingIOError:
                    break
                sec, usec = next(struct.unpack("qq", d[:16]) for _lvl, typ, d in anc if typ == self.SO_TIMESTAMP)
                for m in self.parser.parse_buffer(data) or []:
                    self.received.append((sec + usec * 1e-6, m))

    def of_type(self, t: str) -> list:
        return [(ts, m) for ts, m in self.received if m.get_type() == t]


def test_hostile_datagrams_do_not_crash_or_delay_heartbeats(sim, tmp_path, tcp_port):
    import subprocess
    import sys
    from pathlib import Path

    proc, url = sim("--speedup", "1", "--link", f"tcpin:127.0.0.1:{tcp_port}")
    port = int(url.split(":")[2])
    mon = KernelStampedMonitor(port)
    end = time.monotonic() + 60.0
    while not mon.of_type("HEARTBEAT") and time.monotonic() < end:  # a loaded machine starts it late
        mon.pump(0.2)
    mon.pump(2.0)
    def flood(*senders: tuple[int, int, str]) -> list[subprocess.Popen]:
        fs = [subprocess.Popen([sys.executable, "-c", FLOOD, str(p), str(n), str(Path(__file__).parent), how], stdout=subprocess.PIPE,
                               text=True) for p, n, how in senders]
        while any(f.poll() is None for f in fs):
            mon.pump(0.2)
        return fs

    t_flood = time.monotonic()
    flood_from = time.time()  # the kernel's stamps are wall-clock time
    # Two UDP senders at once: more than the emulator can parse (~20 us a datagram), so it must
    # shed the excess rather than fall behind its clock (read 256 at a time, it slipped ~0.5 s
    # here). Then one TCP sender, whose excess must wait in the socket (read a MiB at a time,
    # the emulator slipped its clock under it).
    floods = flood((port, 100_000, "udp"), (port, 100_000, "udp")) + flood((tcp_port, 60_000, "tcp"))
    flood_s = time.monotonic() - t_flood
    flood_to = time.time()
    mon.pump(3.0)
    sent = [int(f.stdout.read()) for f in floods]
    hbs = np.array([ts for ts, _ in mon.of_type("HEARTBEAT")])
    assert proc.p.poll() is None, "the emulator died"
    assert sent == [100_000, 100_000, 60_000]
    # the heartbeats from the one before the flood to the one after it (however long it lasts)
    around = hbs[(hbs >= hbs[hbs < flood_from].max()) & (hbs <= hbs[hbs > flood_to].min())]
    gaps = np.diff(around)
    assert len(around) >= 1 + int(flood_s) and gaps.max() < 1.1 and gaps.min() > 0.9, gaps  # on time (1 Hz) throughout
    st = mon.of_type("SYS_STATUS")[-1][1]
    assert st.errors_comm > 1000  # counted, and reported
    assert mon.of_type("HEARTBEAT")[-1][1].base_mode & 128 == 0  # nothing armed it
    mon.sock.close()
    proc.stop()
    rep = report(tmp_path)
    dropped, dropped_tcp = rep["links"][0]["dropped"], rep["links"][1]["dropped"]
    for reason in ("bad_crc", "truncated", "unknown_id", "bad_length"):
        assert dropped.get(reason, 0) > 0, dropped
    for reason in ("bad_crc", "unknown_id", "bad_length", "garbage_bytes"):  # a stream has no truncated frame, only junk
        assert dropped_tcp.get(reason, 0) > 0, dropped_tcp
    assert rep["handler_errors"] == 0
    # its clock never slipped: what it could not parse was shed in the socket's buffer (counted
    # as kernel_dropped where the machine is slower than the two senders)
    assert rep["realtime_slips"] == 0, (dropped, dropped_tcp, rep["realtime_slips"])
    print(f"flood of {sum(sent)} frames in {flood_s:.1f} s; dropped {dropped} (UDP), {dropped_tcp} (TCP);"
          f" heartbeat gaps {gaps.min():.3f}..{gaps.max():.3f} s;"
          f" realtime slips {rep['realtime_slips']}")
