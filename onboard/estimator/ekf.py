"""The on-board computer's pose filter: filterpy's ExtendedKalmanFilter with the same model as
the board's own (firmware_sim/board/ekf.py mirrors it on the microcontroller):

    x = [north_m, east_m, yaw_rad, speed_mps, gyro_z_bias_rad_s]

predicted from the gyro of each HIGHRES_IMU; corrected by GPS position and velocity (delayed
measurements: the innovation is formed against the state at the fix's epoch), wheel speed
(WHEEL_DISTANCE) and the tilt-compensated compass. Every correction is gated on its
innovation; a GPS position that keeps failing the gate for `gps_reset_s` is taken as a real
shift, and GPS velocity that keeps failing it at speed as a wrong heading (reset onto the GPS
course). Inputs that are not finite are refused and counted.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter

from protocol.geo import wrap_pi


@dataclass(frozen=True)
class EstimatorParams:
    gyro_noise_rad_s: float = 0.003
    speed_walk_mps2: float = 0.8
    gyro_bias_walk: float = 5e-5
    pos_process_m: float = 0.005
    gate_sigma: float = 5.0
    mag_sigma_rad: float = math.radians(4.0)
    mag_gate_sigma: float = 3.0
    wheel_speed_sigma_mps: float = 0.05
    gps_reset_s: float = 5.0
    # GPS velocity that keeps failing the gate while the vehicle drives this fast, for this
    # long, says the heading is wrong (a compass near a magnetic anomaly set it): the heading
    # is reset onto the GPS course, as the position is onto GPS.
    course_reset_speed_mps: float = 1.0
    course_reset_s: float = 0.6
    # ... unless the GPS positions' own course says otherwise: over the last `course_check_s`
    # of fixes, the chord's direction (plus half the gyro's turn) must be within
    # `course_check_deg` of the velocity's course, else the velocity is what is wrong (a
    # receiver's velocity glitch) and the heading is kept.
    course_check_s: float = 3.0
    course_check_deg: float = 20.0
    gps_timeout_s: float = 2.0
    tilt_gain: float = 0.02


def _residual_angle(idx: int):
    def residual(a, b):
        r = a - b
        r[idx, 0] = wrap_pi(float(r[idx, 0]))
        return r

    return residual


class PoseEkf(ExtendedKalmanFilter):
    def __init__(self, params: EstimatorParams):
        super().__init__(dim_x=5, dim_z=2)
        self.p = params
        self.P = np.diag([100.0, 100.0, 1.0, 1.0, 0.01**2])
        self.initialized = False
        self.heading_ok = False
        self.roll = self.pitch = 0.0
        self.yaw_rate = 0.0
        self.history: deque = deque(maxlen=90)  # (t_us, north, east, yaw, speed)
        self.fixes: deque = deque(maxlen=64)  # (fix_us, north, east, h_acc, the filter's yaw then): the positions' course
        self.course_disputed = False  # the velocity's course and the positions' disagree (said once)
        self.last_gps_fused_us = -(10**15)
        self.rejecting_since_us: int | None = None
        self.vel_rejecting_since_us: int | None = None
        self.position_suspect = False  # the heading was just reset: a position the gate rejects was dead-reckoned on the wrong one
        self.gps_glitching = False
        self.pos_test_ratio = self.vel_test_ratio = self.mag_test_ratio = 0.0
        self.resets = 0
        self.rejected_inputs = 0
        self.events: list[str] = []

    # --- prediction -------------------------------------------------------------------
    def predict_x(self, u=0):
        dt, w = u
        n, e, yaw, v, _ = self.x[:, 0]
        mid = yaw + 0.5 * w * dt
        self.x[0, 0] = n + v * math.cos(mid) * dt
        self.x[1, 0] = e + v * math.sin(mid) * dt
        self.x[2, 0] = wrap_pi(yaw + w * dt)

    def propagate(self, t_us: int, dt: float, gyro: tuple[float, float, float], accel: tuple[float, float, float]) -> None:
        if not all(math.isfinite(v) for v in (*gyro, *accel)) or not (0.0 < dt < 1.0):
            self.rejected_inputs += 1
            return
        self._tilt(dt, gyro, accel)
        if not self.initialized:
            return
        p = self.p
        yaw, v, bg = self.x[2, 0], self.x[3, 0], self.x[4, 0]
        w = gyro[2] - bg
        self.yaw_rate = w
        c, s = math.cos(yaw), math.sin(yaw)
        F = np.eye(5)
        F[0, 2], F[0, 3] = -v * s * dt, c * dt
        F[1, 2], F[1, 3] = v * c * dt, s * dt
        F[2, 4] = -dt
        self.F = F
        self.Q = np.diag([p.pos_process_m**2, p.pos_process_m**2, p.gyro_noise_rad_s**2, p.speed_walk_mps2**2, p.gyro_bias_walk**2]) * dt
        self.predict(u=(dt, w))
        self.history.append((t_us, self.x[0, 0], self.x[1, 0], self.x[2, 0], self.x[3, 0]))

    def _tilt(self, dt: float, gyro, accel) -> None:
        self.roll += gyro[0] * dt
        self.pitch += gyro[1] * dt
        ay = accel[1] - self.x[3, 0] * self.yaw_rate
        g = math.sqrt(accel[0] ** 2 + ay**2 + accel[2] ** 2)
        if 7.0 < g < 12.5:
            k = self.p.tilt_gain
            self.roll += k * (math.atan2(-ay, -accel[2]) - self.roll)
            self.pitch += k * (math.atan2(accel[0], math.sqrt(ay**2 + accel[2] ** 2)) - self.pitch)

    # --- helpers ----------------------------------------------------------------------
    def state_at(self, t_us: int) -> tuple[float, float, float, float]:
        h = self.history
        x = self.x[:, 0]
        if not h or t_us >= h[-1][0]:
            return x[0], x[1], x[2], x[3]
        if t_us <= h[0][0]:
            return h[0][1:]
        lo, hi = 0, len(h) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if h[mid][0] <= t_us:
                lo = mid
            else:
                hi = mid
        t0, n0, e0, y0, v0 = h[lo]
        t1, n1, e1, y1, v1 = h[hi]
        a = (t_us - t0) / max(1, t1 - t0)
        return n0 + a * (n1 - n0), e0 + a * (e1 - e0), wrap_pi(y0 + a * wrap_pi(y1 - y0)), v0 + a * (v1 - v0)

    def _gated_update(self, z: np.ndarray, H: np.ndarray, hx: np.ndarray, R: np.ndarray, gate: float, residual=np.subtract) -> float:
        """Test the innovation first (per-axis normalised), update only if it passes."""
        y = residual(z, hx)
        S = H @ self.P @ H.T + R
        ratio = float(np.max((y[:, 0] ** 2) / (gate * gate * np.diag(S))))
        if ratio <= 1.0:
            self.update(z, lambda _x: H, lambda _x: hx, R=R, residual=residual)
            self.x[2, 0] = wrap_pi(self.x[2, 0])
            self.x[3, 0] = max(0.0, self.x[3, 0])
        return ratio

    # --- corrections ------------------------------------------------------------------
    def fuse_gps(self, now_us: int, fix_us: int, north_m: float, east_m: float, vel_n: float, vel_e: float,
                 h_acc_m: float, vel_acc_mps: float) -> None:
        vals = (north_m, east_m, vel_n, vel_e, h_acc_m, vel_acc_mps)
        if not all(math.isfinite(v) for v in vals) or h_acc_m <= 0:
            self.rejected_inputs += 1
            return
        p = self.p
        if not self.initialized:
            speed = math.hypot(vel_n, vel_e)
            yaw, yaw_var = self.x[2, 0], self.P[2, 2]  # the compass's
            if speed >= p.course_reset_speed_mps:  # moving: the course is surer than a compass that may be near an anomaly
                yaw, yaw_var = math.atan2(vel_e, vel_n), self._course_variance(speed, vel_acc_mps)
                self.heading_ok = True
            self.x = np.array([[north_m], [east_m], [yaw], [speed], [0.0]])
            self.P = np.diag([4 * h_acc_m**2, 4 * h_acc_m**2, yaw_var, 0.5, 0.01**2])
            self.initialized = True
            self.last_gps_fused_us = now_us
            self.history.clear()
            self.history.append((now_us, north_m, east_m, self.x[2, 0], self.x[3, 0]))
            self.fixes.clear()
            self.fixes.append((fix_us, north_m, east_m, h_acc_m, self.x[2, 0]))
            self.events.append("estimator: initialised from GPS")
            return
        pn, pe, yaw_then, v_then = self.state_at(fix_us)
        self.fixes.append((fix_us, north_m, east_m, h_acc_m, yaw_then))
        n_now, e_now, yaw_now, v_now = self.x[:4, 0]
        # Velocity at the epoch: the heading then is the heading now minus what the gyro turned since.
        dyaw = wrap_pi(yaw_then - yaw_now)
        c, s = math.cos(yaw_now + dyaw), math.sin(yaw_now + dyaw)
        v = v_now
        H = np.array([[0, 0, -v * s, c, 0], [0, 0, v * c, s, 0]], dtype=float)
        hx = np.array([[v * c], [v * s]])
        R = np.eye(2) * max(vel_acc_mps, 0.01) ** 2
        self.vel_test_ratio = self._gated_update(np.array([[vel_n], [vel_e]]), H, hx, R, p.gate_sigma)
        if self.vel_test_ratio <= 1.0 and v > 0.5:
            self.heading_ok = True
        self._check_course(now_us, vel_n, vel_e, vel_acc_mps, dyaw)
        # Position at the epoch = position now minus the displacement since (from the history).
        off_n, off_e = pn - n_now, pe - e_now
        n_now, e_now = self.x[0, 0], self.x[1, 0]
        H = np.zeros((2, 5))
        H[0, 0] = H[1, 1] = 1.0
        hx = np.array([[n_now + off_n], [e_now + off_e]])
        R = np.eye(2) * max(h_acc_m, 0.005) ** 2
        z = np.array([[north_m], [east_m]])
        self.pos_test_ratio = self._gated_update(z, H, hx, R, p.gate_sigma)
        if self.pos_test_ratio <= 1.0:
            floor = (0.5 * h_acc_m) ** 2  # GPS errors are correlated: see the board's filter
            self.P[0, 0] = max(self.P[0, 0], floor)
            self.P[1, 1] = max(self.P[1, 1], floor)
            self.last_gps_fused_us = now_us
            self.rejecting_since_us = None
            self.gps_glitching = False
            self.position_suspect = False
            return
        dn, de = north_m - hx[0, 0], east_m - hx[1, 0]
        self.gps_glitching = True
        if self.rejecting_since_us is None and not self.position_suspect:
            self.rejecting_since_us = now_us
            self.events.append(f"estimator: GPS position rejected ({math.hypot(dn, de):.1f} m innovation)")
        elif self.position_suspect or (now_us - self.rejecting_since_us) * 1e-6 >= p.gps_reset_s:
            self.position_suspect = False
            self.x[0, 0] += dn
            self.x[1, 0] += de
            self._shift_history(dn, de, 0.0)
            self.P[0, 0] = self.P[1, 1] = 4 * max(h_acc_m, 0.01) ** 2
            self.P[0, 1] = self.P[1, 0] = 0.0
            self.resets += 1
            self.rejecting_since_us = None
            self.gps_glitching = False
            self.last_gps_fused_us = now_us
            self.events.append(f"estimator: position reset onto GPS ({math.hypot(dn, de):.1f} m)")

    def _check_course(self, now_us: int, vel_n: float, vel_e: float, vel_acc_mps: float, dyaw: float) -> None:
        """Reset the heading onto the GPS course after `course_reset_s` of GPS velocity failing
        the gate at speed. `dyaw`: the heading at the fix's epoch minus the heading now."""
        p = self.p
        speed = math.hypot(vel_n, vel_e)
        if self.vel_test_ratio <= 1.0 or speed < p.course_reset_speed_mps:
            self.vel_rejecting_since_us = None
            self.course_disputed = False
            return
        if self.vel_rejecting_since_us is None:
            self.vel_rejecting_since_us = now_us
            return
        if (now_us - self.vel_rejecting_since_us) * 1e-6 < p.course_reset_s:
            return
        off = self._positions_course_offset(math.atan2(vel_e, vel_n))
        if off is not None and abs(off) > math.radians(p.course_check_deg):
            if not self.course_disputed:
                self.course_disputed = True
                self.events.append(f"estimator: GPS velocity's course {math.degrees(off):+.0f} deg off the GPS positions': heading kept")
            return
        self.course_disputed = False
        turn = wrap_pi(math.atan2(vel_e, vel_n) - dyaw - self.x[2, 0])  # the course then, carried to now by the gyro
        self.x[2, 0] = wrap_pi(self.x[2, 0] + turn)
        self.x[3, 0] = speed
        self._shift_history(0.0, 0.0, turn)
        self.P[2, :] = self.P[:, 2] = 0.0  # what the old heading said of the rest no longer holds
        self.P[2, 2] = self._course_variance(speed, vel_acc_mps)
        self.heading_ok = True
        self.resets += 1
        self.vel_rejecting_since_us = None
        self.position_suspect = True
        self.events.append(f"estimator: heading reset onto the GPS course ({math.degrees(turn):+.0f} deg)")

    def _positions_course_offset(self, vel_course_rad: float) -> float | None:
        """The velocity's course minus the course the last fixes' positions drove, less what the
        positions' noise allows: the chord back to the newest fix far enough for its noise,
        turned by half the gyro's turn since (as on an arc; a short chord keeps that close).
        None when no fix within course_check_s is far enough (slow, or positions too noisy for
        the distance: then the velocity is trusted)."""
        if len(self.fixes) < 2:
            return None
        t1, n1, e1, acc1, yaw1 = self.fixes[-1]
        for t0, n0, e0, acc0, yaw0 in reversed(self.fixes):
            if t1 - t0 > self.p.course_check_s * 1e6:
                return None
            dist_m = math.hypot(n1 - n0, e1 - e0)
            noise_m = 2.0 * (acc0 + acc1)
            if dist_m >= max(0.5, 5.0 * noise_m):
                chord = math.atan2(e1 - e0, n1 - n0) + 0.5 * wrap_pi(yaw1 - yaw0)
                off = wrap_pi(vel_course_rad - chord)
                return math.copysign(max(0.0, abs(off) - math.atan2(noise_m, dist_m)), off)
        return None

    def _course_variance(self, speed_mps: float, vel_acc_mps: float) -> float:
        """The variance of a heading taken from the GPS course: the velocity's error across it."""
        return max((max(vel_acc_mps, 0.01) / speed_mps) ** 2, self.p.mag_sigma_rad**2)

    def _shift_history(self, dn_m: float, de_m: float, dyaw_rad: float) -> None:
        """Move the prediction history with a reset, so delayed fixes are judged against it."""
        self.history = deque(((t, n + dn_m, e + de_m, wrap_pi(y + dyaw_rad), v) for t, n, e, y, v in self.history),
                             maxlen=self.history.maxlen)
        if dyaw_rad:  # the fixes' positions are the receiver's; the headings beside them were the filter's
            self.fixes = deque(((t, n, e, acc, wrap_pi(y + dyaw_rad)) for t, n, e, acc, y in self.fixes), maxlen=self.fixes.maxlen)

    def fuse_speed(self, speed_mps: float) -> None:
        if not math.isfinite(speed_mps) or speed_mps < 0:
            self.rejected_inputs += 1
            return
        if not self.initialized:
            return
        H = np.array([[0, 0, 0, 1.0, 0]])
        self._gated_update(np.array([[speed_mps]]), H, H @ self.x, np.array([[self.p.wheel_speed_sigma_mps**2]]), self.p.gate_sigma)

    def mag_heading(self, mag: tuple[float, float, float], declination_rad: float) -> float:
        cr, sr = math.cos(self.roll), math.sin(self.roll)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        mx, my, mz = mag
        xh = cp * mx + sp * (sr * my + cr * mz)
        yh = cr * my - sr * mz
        return wrap_pi(math.atan2(-yh, xh) + declination_rad)

    def fuse_mag(self, mag: tuple[float, float, float], declination_rad: float) -> None:
        if not all(math.isfinite(v) for v in mag) or not any(mag):
            self.rejected_inputs += 1
            return
        psi = self.mag_heading(mag, declination_rad)
        if not self.initialized or (not self.heading_ok and self.P[2, 2] > 0.05):
            self.x[2, 0] = psi
            self.P[2, 2] = self.p.mag_sigma_rad**2
            return
        H = np.array([[0, 0, 1.0, 0, 0]])
        self.mag_test_ratio = self._gated_update(
            np.array([[psi]]), H, H @ self.x, np.array([[self.p.mag_sigma_rad**2]]), self.p.mag_gate_sigma, residual=_residual_angle(0)
        )

    # --- status -----------------------------------------------------------------------
    def gps_aiding(self, now_us: int) -> bool:
        return self.initialized and (now_us - self.last_gps_fused_us) * 1e-6 < self.p.gps_timeout_s

    def pos_sigma_m(self) -> float:
        return math.sqrt(max(0.0, self.P[0, 0] + self.P[1, 1]))

    def pop_events(self) -> list[str]:
        ev, self.events = self.events, []
        return ev
