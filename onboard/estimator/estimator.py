"""Feeds the on-board pose filter from the board's MAVLink telemetry, keeps the pose history
for timestamp lookups, watches freshness, and cross-checks the board's own estimate.

Inputs: HIGHRES_IMU (gyro, accel, compass), GPS_RAW_INT (lat/lon, converted with the board's
HOME_POSITION; its time_usec is the fix's epoch), WHEEL_DISTANCE (wheel speed), and the board's
LOCAL_POSITION_NED / ESTIMATOR_STATUS for the cross-check. The compass declination comes from
the board's MAG_DEC parameter (requested at start, and again until it comes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from onboard.estimator.ekf import EstimatorParams, PoseEkf
from onboard.estimator.history import Pose, PoseHistory
from protocol import ids
from protocol.geo import Home

BOARD_RESTART_S = 1.0  # IMU time this far behind the last: the board restarted, its clock began again
HOME_MOVED_M = 0.05  # a HOME_POSITION this far from the one in use makes a new local frame


@dataclass(frozen=True)
class EstimatorConfig:
    params: EstimatorParams = field(default_factory=EstimatorParams)
    imu_timeout_s: float = 0.2  # no IMU for this long: the estimate is stale
    max_pos_sigma_m: float = 0.5  # more uncertain than this: not fit to drive on
    # Nor a heading this uncertain: the aerial patch would be cut turned (without the board's
    # MAG_DEC the compass is not fused, and a vehicle at rest has no course: 57 degrees).
    # Driving with the compass it stays under 1 degree (99th percentile; 4 right after a reset).
    max_yaw_sigma_deg: float = 10.0
    crosscheck_sigma: float = 3.0  # board and on-board disagree beyond this many sigmas...
    crosscheck_floor_m: float = 0.05  # ...plus this (both filters' model errors)
    crosscheck_persist_s: float = 1.0  # ...for this long: flag it
    mag_every: int = 6  # fuse the compass at a sixth of the IMU rate (10 Hz)


@dataclass
class CrossCheck:
    samples: int = 0
    within: int = 0  # distance within crosscheck_sigma * combined sigma
    max_distance_m: float = 0.0
    disagreeing_since_us: int | None = None
    disagreeing: bool = False


@dataclass(frozen=True)
class EstimatorStatus:
    time_us: int
    initialized: bool
    fresh: bool
    gps_aiding: bool
    pos_sigma_m: float
    usable: bool  # fresh, initialised, GPS-aided and certain enough (position and heading) to drive on
    disagrees_with_board: bool
    yaw_sigma_deg: float = 180.0


class Estimator:
    def __init__(self, config: EstimatorConfig | None = None):
        self.cfg = config or EstimatorConfig()
        self.ekf = PoseEkf(self.cfg.params)
        self.history = PoseHistory(span_s=10.0)
        self.home: Home | None = None
        self.declination_rad: float | None = None
        self.now_us = 0
        self._last_imu_us: int | None = None
        self._imu_count = 0
        self._odom: tuple[int, float] | None = None
        self._board_acc_m = 0.05
        self.check = CrossCheck()
        self.notices: list[str] = []
        self.counts = {"imu": 0, "gps": 0, "gps_no_home": 0, "imu_gaps": 0, "odom": 0, "restarts": 0}

    def handle(self, msg) -> None:
        t = msg.get_type()
        if t == "HIGHRES_IMU":
            self._imu(msg)
        elif t == "GPS_RAW_INT":
            self._gps(msg)
        elif t == "WHEEL_DISTANCE":
            self._wheel(msg)
        elif t == "HOME_POSITION":
            home = Home(msg.latitude * 1e-7, msg.longitude * 1e-7, msg.altitude * 1e-3)
            if self.home is not None and home != self.home:
                n, e, _ = self.home.lla_to_ned(home.lat_deg, home.lon_deg, home.alt_m)
                if math.hypot(n, e) > HOME_MOVED_M:  # the board rebooted or was told a new home
                    self._restart(f"the board's home moved by {math.hypot(n, e):.2f} m")
            self.home = home
        elif t == "PARAM_VALUE":
            if ids.param_name(msg) == "MAG_DEC" and math.isfinite(msg.param_value):
                self.declination_rad = math.radians(msg.param_value)
        elif t == "ESTIMATOR_STATUS":
            if math.isfinite(msg.pos_horiz_accuracy):
                self._board_acc_m = max(0.005, msg.pos_horiz_accuracy)
        elif t == "LOCAL_POSITION_NED":
            self._crosscheck(msg.time_boot_ms * 1000, msg.x, msg.y)

    def _imu(self, m) -> None:
        t_us = int(m.time_usec)
        if self._last_imu_us is not None and t_us <= self._last_imu_us - BOARD_RESTART_S * 1e6:
            # The board restarted: its home may be another now, so GPS waits for its HOME_POSITION.
            self._restart(f"the board's clock went back {(self._last_imu_us - t_us) * 1e-6:.1f} s (it restarted)")
            self.home = None
        if self._last_imu_us is not None and t_us <= self._last_imu_us:
            return  # duplicate or out of order
        dt = 0.0 if self._last_imu_us is None else (t_us - self._last_imu_us) * 1e-6
        self._last_imu_us = t_us
        self.now_us = t_us
        self.counts["imu"] += 1
        if dt > 0.5:
            self.counts["imu_gaps"] += 1
            self.notices.append(f"estimator: IMU gap of {dt:.2f} s")
            return
        if dt > 0:
            self.ekf.propagate(t_us, dt, (m.xgyro, m.ygyro, m.zgyro), (m.xacc, m.yacc, m.zacc))
        self._imu_count += 1
        if self.declination_rad is not None and self._imu_count % self.cfg.mag_every == 0:
            self.ekf.fuse_mag((m.xmag, m.ymag, m.zmag), self.declination_rad)
        if self.ekf.initialized:
            x = self.ekf.x[:, 0]
            self.history.append(Pose(t_us, float(x[0]), float(x[1]), float(x[2]), float(x[3]), self.ekf.pos_sigma_m(),
                                     math.sqrt(max(0.0, self.ekf.P[2, 2]))))
        self.notices += self.ekf.pop_events()

    def _restart(self, why: str) -> None:
        """A new local frame or a new board clock: the filter's state and the pose history
        belong to the old one, so both start again (the steps brake until it has converged)."""
        self.ekf = PoseEkf(self.cfg.params)
        self.history = PoseHistory(span_s=10.0)
        self._last_imu_us = None
        self._odom = None
        self.check.disagreeing_since_us = None
        self.counts["restarts"] += 1
        self.notices.append(f"estimator: {why}; the filter starts again")

    def _gps(self, m) -> None:
        if m.fix_type < 3:
            return
        if self.home is None:
            self.counts["gps_no_home"] += 1
            return
        self.counts["gps"] += 1
        n, e, _ = self.home.lla_to_ned(m.lat * 1e-7, m.lon * 1e-7)
        speed = m.vel / 100.0
        if m.cog != 0xFFFF and speed > 0.0:
            cog = math.radians(m.cog / 100.0)
            vn, ve = speed * math.cos(cog), speed * math.sin(cog)
        else:
            vn = ve = 0.0
        h_acc = m.h_acc / 1000.0 if m.h_acc else 2.0
        vel_acc = m.vel_acc / 1000.0 if m.vel_acc else 0.1
        self.ekf.fuse_gps(self.now_us, int(m.time_usec), n, e, vn, ve, h_acc, vel_acc)
        self.notices += self.ekf.pop_events()

    def _wheel(self, m) -> None:
        t_us, dist = int(m.time_usec), float(m.distance[0])
        if self._odom is not None and t_us > self._odom[0]:
            speed = (dist - self._odom[1]) / ((t_us - self._odom[0]) * 1e-6)
            self.ekf.fuse_speed(speed)
            self.counts["odom"] += 1
        self._odom = (t_us, dist)

    def _crosscheck(self, t_us: int, north_m: float, east_m: float) -> None:
        pose = self.history.at(t_us)
        if pose is None or not self.ekf.gps_aiding(self.now_us):
            return
        cfg, c = self.cfg, self.check
        d = math.hypot(north_m - pose.north_m, east_m - pose.east_m)
        sigma = math.sqrt(pose.pos_sigma_m**2 + self._board_acc_m**2)
        c.samples += 1
        c.max_distance_m = max(c.max_distance_m, d)
        if d <= cfg.crosscheck_sigma * sigma + cfg.crosscheck_floor_m:
            c.within += 1
            c.disagreeing_since_us = None
            if c.disagreeing:
                c.disagreeing = False
                self.notices.append("estimator: agrees with the board again")
        else:
            if c.disagreeing_since_us is None:
                c.disagreeing_since_us = t_us
            elif not c.disagreeing and (t_us - c.disagreeing_since_us) * 1e-6 >= cfg.crosscheck_persist_s:
                c.disagreeing = True
                self.notices.append(f"estimator: disagrees with the board by {d:.2f} m ({d / sigma:.1f} sigma)")

    # --- queries ------------------------------------------------------------------------
    def pose_at(self, t_us: int) -> Pose | None:
        return self.history.at(t_us)

    def status(self, now_us: int | None = None) -> EstimatorStatus:
        now = self.now_us if now_us is None else now_us
        fresh = self._last_imu_us is not None and (now - self._last_imu_us) * 1e-6 <= self.cfg.imu_timeout_s
        ekf = self.ekf
        sigma = ekf.pos_sigma_m()
        # Without GPS the pose drifts and the aerial patch with it: not fit to drive on.
        yaw_sigma_deg = math.degrees(math.sqrt(max(0.0, float(ekf.P[2, 2])))) if ekf.initialized else 180.0
        usable = (fresh and ekf.initialized and ekf.gps_aiding(now) and sigma <= self.cfg.max_pos_sigma_m
                  and yaw_sigma_deg <= self.cfg.max_yaw_sigma_deg)
        return EstimatorStatus(now, ekf.initialized, fresh, ekf.gps_aiding(now), sigma, usable, self.check.disagreeing, yaw_sigma_deg)

    def pop_notices(self) -> list[str]:
        n, self.notices = self.notices, []
        return n
