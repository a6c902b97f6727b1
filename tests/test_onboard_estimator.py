"""The on-board filterpy estimator, fed the board's telemetry, against the emulator's truth."""

import math

import numpy as np
import pytest

from firmware_sim.simulation import SimConfig, Simulation
from onboard.estimator.estimator import Estimator
from protocol.dialect import mavlink


def run(seconds, seed=1, faults=(), world="train"):
    from firmware_sim.faults import parse_fault

    sim = Simulation(SimConfig(world=world, seed=seed, drive="explore", on_collision="reset", lidar=False, camera=False,
                               faults=tuple(parse_fault(f) for f in faults)))

    def fresh_estimator():
        e = Estimator()
        e.handle(mavlink.MAVLink_param_value_message(b"MAG_DEC", sim.board.params.mag_declination_deg, 9, 1, 0))
        return e

    est = fresh_estimator()
    checks = []
    rows = []  # (t_s, pos_err, yaw_err_deg, fix, gps_aiding)
    resets, settle_until = 0, 3.0
    for _ in range(int(seconds * 240)):
        sim.tick()
        for o in sim.take_outbox():
            m = o.msg
            if m.get_type() == "OFFROAD_TRUTH" and m.reset_count != resets:
                # The emulator carried the vehicle elsewhere: the on-board filter starts over too.
                checks.append(est.check)
                resets, est = m.reset_count, fresh_estimator()
                settle_until = m.time_usec / 1e6 + 3.0
            est.handle(m)
            if m.get_type() == "OFFROAD_TRUTH" and not m.flags & 1 and m.time_usec / 1e6 > settle_until:
                p = est.pose_at(m.time_usec)
                if p is not None:
                    rows.append((m.time_usec / 1e6, math.hypot(p.north_m - m.x, p.east_m - m.y),
                                 math.degrees((p.yaw_rad - m.yaw + math.pi) % (2 * math.pi) - math.pi), sim.gps.mode,
                                 est.status().gps_aiding))
    checks.append(est.check)
    est.all_checks = checks
    return est, np.array(rows)


def rtk_stats(rows):
    fixed = rows[rows[:, 3] == 6]
    return np.sqrt(np.mean(fixed[:, 1] ** 2)), np.sqrt(np.mean(fixed[:, 2] ** 2)), len(fixed)


def test_accuracy_and_agreement_with_the_board():
    est, rows = run(240, seed=1)
    pos, yaw, n = rtk_stats(rows)
    assert n > 3000 and pos <= 0.05 and yaw <= 1.0, (pos, yaw, n)
    samples = sum(c.samples for c in est.all_checks)
    within = sum(c.within for c in est.all_checks)
    assert samples > 3000 and within / samples >= 0.99 and not any(c.disagreeing for c in est.all_checks)


@pytest.mark.slow
def test_ten_minutes_accuracy():
    est, rows = run(600, seed=1)
    pos, yaw, n = rtk_stats(rows)
    samples = sum(c.samples for c in est.all_checks)
    within = sum(c.within for c in est.all_checks)
    print(f"10 min, RTK fixed: position RMSE {pos:.4f} m, heading RMSE {yaw:.3f} deg over {n} samples; "
          f"within the board's covariance {within}/{samples} ({within / samples:.4f})")
    assert pos <= 0.05 and yaw <= 1.0
    assert within / samples >= 0.99 and not any(c.disagreeing for c in est.all_checks)


def test_gps_loss_and_stale_imu_are_reported(woodless_world):
    est, rows = run(70, faults=("gps-loss:at=50,for=10",), world=woodless_world)
    during = rows[(rows[:, 0] > 53) & (rows[:, 0] < 60)]
    assert not during[:, 4].any()  # it knows it is dead reckoning
    assert during[:, 1].max() < 1.0
    st = est.status(est.now_us + 500_000)
    assert not st.fresh and not st.usable


def test_bad_numbers_are_refused():
    est = Estimator()
    est.ekf.fuse_gps(0, 0, float("nan"), 0.0, 0.0, 0.0, 0.01, 0.02)
    est.ekf.fuse_speed(float("inf"))
    est.ekf.propagate(1, 0.016, (float("nan"), 0.0, 0.0), (0.0, 0.0, -9.8))
    assert est.ekf.rejected_inputs == 3 and not est.ekf.initialized


def _feed(est, sim, seconds):
    for _ in range(int(seconds * 240)):
        sim.tick()
        for o in sim.take_outbox():
            est.handle(o.msg)


def test_a_board_that_restarts_or_moves_its_home_restarts_the_filter(woodless_world):
    """The board reboots (its clock starts again from 0) or is given another home (a new local
    frame): what the filter and its pose history hold belongs to the old clock or frame, so the
    estimator starts again, says so, and is usable again once it has converged."""
    def board(seed):
        return Simulation(SimConfig(world=woodless_world, seed=seed, lidar=False, camera=False))

    est = Estimator()
    first = board(1)
    est.handle(mavlink.MAVLink_param_value_message(b"MAG_DEC", first.board.params.mag_declination_deg, 9, 1, 0))
    _feed(est, first, 12)
    assert est.status().usable and est.counts["restarts"] == 0
    rebooted = board(2)  # time_usec from 0 again, and its home may be another: GPS waits for it
    _feed(est, rebooted, 2 / 240)  # its first IMU sample, before its first HOME_POSITION
    assert est.counts["restarts"] == 1 and est.home is None and any("clock went back" in n for n in est.pop_notices())
    _feed(est, rebooted, 12)
    assert est.status().usable and est.pose_at(est.now_us) is not None
    home = est.home
    moved = mavlink.MAVLink_home_position_message(int(home.lat_deg * 1e7) + 100, int(home.lon_deg * 1e7), int(home.alt_m * 1e3),
                                                  0, 0, 0, [1, 0, 0, 0], 0, 0, 0)
    est.handle(moved)  # 1e-5 degrees of latitude: 1.1 m north
    assert est.counts["restarts"] == 2 and est.pose_at(est.now_us) is None and not est.ekf.initialized
    assert any("home moved by 1.1" in n for n in est.pop_notices())
    est.handle(moved)  # the same home again: nothing restarts
    assert est.counts["restarts"] == 2


def _drive_north(ekf, seconds, t_us=0, speed_mps=2.0, mag_heading_deg=None, gps_vel=None):
    """Straight north at speed_mps: IMU at 240 Hz (no turn), RTK fixes at 10 Hz, the compass
    (when given) reading mag_heading_deg, GPS velocity (north, east) gps_vel if given (a
    receiver's velocity glitch), else the truth. Returns the last time."""
    import math as m

    vel_n, vel_e = gps_vel if gps_vel is not None else (speed_mps, 0.0)

    for k in range(int(seconds * 240)):
        t_us += 1_000_000 // 240
        ekf.propagate(t_us, 1 / 240, (0.0, 0.0, 0.0), (0.0, 0.0, -9.81))
        if mag_heading_deg is not None and k % 24 == 0:
            psi = m.radians(mag_heading_deg)
            ekf.fuse_mag((m.cos(psi), -m.sin(psi), 0.4), 0.0)
        if k % 24 == 0:
            ekf.fuse_gps(t_us, t_us, speed_mps * t_us * 1e-6, 0.0, vel_n, vel_e, 0.01, 0.05)
    return t_us


def test_a_gps_velocity_glitch_does_not_reset_a_right_heading():
    """The receiver's velocity points east for two seconds while its positions, and the truth,
    go north: the velocity fails its gate as a wrong heading's would, but the positions' own
    course disagrees with it, so the heading (right, from a good compass) is kept."""
    from onboard.estimator.ekf import EstimatorParams, PoseEkf

    ekf = PoseEkf(EstimatorParams())
    ekf.fuse_mag((1.0, 0.0, 0.4), 0.0)
    ekf.fuse_gps(0, 0, 0.0, 0.0, 0.0, 0.0, 0.01, 0.05)
    t = _drive_north(ekf, 2.0, mag_heading_deg=0.0)
    ekf.pop_events()
    t = _drive_north(ekf, 2.0, t, mag_heading_deg=0.0, gps_vel=(0.0, 2.0))
    events = ekf.pop_events()
    assert not any("heading reset" in e for e in events), events
    assert any("GPS velocity's course +8" in e and "off the GPS positions'" in e for e in events), events
    assert abs(math.degrees(ekf.x[2, 0])) < 1.0 and abs(ekf.x[0, 0] - 2.0 * t * 1e-6) < 0.05 and abs(ekf.x[1, 0]) < 0.05
    t = _drive_north(ekf, 1.0, t, mag_heading_deg=0.0)  # the velocity right again: fused, nothing reset
    assert ekf.vel_test_ratio <= 1.0 and ekf.resets == 0 and abs(math.degrees(ekf.x[2, 0])) < 1.0


def test_a_heading_the_compass_got_wrong_is_reset_onto_the_gps_course():
    """Beside a magnetic anomaly the compass reads 100 degrees off and sets the heading so while
    the vehicle stands; once it drives, GPS velocity keeps failing the gate (the compass holding
    the heading where it reads) and the heading is reset onto the GPS course within a second,
    the dead-reckoned position with it, and the compass is then gated out. Started while moving,
    the course sets the heading from the first fix."""
    from onboard.estimator.ekf import EstimatorParams, PoseEkf

    ekf = PoseEkf(EstimatorParams())
    ekf.fuse_mag((math.cos(math.radians(100)), -math.sin(math.radians(100)), 0.4), 0.0)
    ekf.fuse_gps(0, 0, 0.0, 0.0, 0.0, 0.0, 0.01, 0.05)  # standing: the compass's heading stays
    assert ekf.initialized and math.degrees(ekf.x[2, 0]) == pytest.approx(100.0)
    t = _drive_north(ekf, 1.0, mag_heading_deg=100.0)  # the anomaly stays beside the path
    events = ekf.pop_events()
    assert any("heading reset onto the GPS course (-100 deg)" in e for e in events), events
    t = _drive_north(ekf, 1.0, t, mag_heading_deg=100.0)
    assert abs(math.degrees(ekf.x[2, 0])) < 1.0 and abs(ekf.x[0, 0] - 2.0 * t * 1e-6) < 0.05 and abs(ekf.x[1, 0]) < 0.05
    moving = PoseEkf(EstimatorParams())
    moving.fuse_mag((math.cos(math.radians(100)), -math.sin(math.radians(100)), 0.4), 0.0)
    moving.fuse_gps(0, 0, 0.0, 0.0, 2.0, 0.0, 0.01, 0.05)
    assert abs(math.degrees(moving.x[2, 0])) < 1e-9 and moving.heading_ok
