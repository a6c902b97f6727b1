"""The board's pose estimator: what the vehicle's ARM microcontroller runs.

A five-state EKF for a ground vehicle whose velocity lies along its heading:
    x = [north_m, east_m, yaw_rad, speed_mps, gyro_z_bias_rad_s]
predicted at 30 Hz from the integrated gyro, corrected by RTK GPS position and velocity (10 Hz, delayed by
the receiver's lag: innovations are formed against the state history at the fix's epoch), by
the motor's wheel speed, and by the tilt-compensated magnetometer heading. Every correction is
gated on its innovation; GPS position that keeps failing the gate for `gps_reset_s` is taken as
a real shift (the filter resets onto it), and without GPS the filter dead-reckons with growing
covariance. Roll and pitch come from a complementary filter.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from protocol.geo import wrap_pi

_E0, _E1, _E2, _E3 = np.eye(5)[:4]  # measurement rows that pick one state


@dataclass(frozen=True)
class EkfParams:
    gyro_noise_rad_s: float = 0.003  # yaw-rate process noise
    accel_noise_mps2: float = 0.8  # speed process noise (vibration dominates)
    gyro_bias_walk: float = 5e-5  # rad/s per sqrt(s)
    pos_process_m: float = 0.005  # per sqrt(s): model error of the kinematics
    gate_sigma: float = 5.0  # innovation gate, in standard deviations
    mag_sigma_rad: float = math.radians(4.0)
    mag_gate_sigma: float = 3.0
    wheel_speed_sigma_mps: float = 0.05
    gps_reset_s: float = 5.0  # persistent rejection -> reset onto GPS
    gps_timeout_s: float = 2.0  # no GPS position fused for this long -> dead reckoning
    declination_rad: float = 0.0
    tilt_gain: float = 0.02  # complementary filter weight of the accelerometer per step


class BoardEkf:
    STATE = ("north_m", "east_m", "yaw_rad", "speed_mps", "gyro_bias_rad_s")

    def __init__(self, params: EkfParams):
        self.p = params
        self.x = np.zeros(5)
        self.P = np.diag([100.0, 100.0, 1.0, 1.0, 0.01 ** 2])
        self.initialized = False
        self.heading_ok = False
        self.roll = 0.0
        self.pitch = 0.0
        self.history: deque = deque(maxlen=60)  # (t_us, north, east, yaw, speed) at each prediction
        self.last_gps_fused_us = -(10**12)
        self.rejecting_since_us: int | None = None
        self.pos_test_ratio = 0.0
        self.vel_test_ratio = 0.0
        self.mag_test_ratio = 0.0
        self.gps_glitching = False
        self.resets = 0
        self.events: list[str] = []
        self.yaw_rate = 0.0
        self.z_m = 0.0
        self._F = np.eye(5)
        self._q_cache: dict[float, np.ndarray] = {}

    # --- prediction ----------------------------------------------------------------------
    def _process_noise(self, dt: float) -> np.ndarray:
        q = self._q_cache.get(dt)
        if q is None:
            p = self.p
            q = self._q_cache[dt] = np.array(
                [p.pos_process_m**2, p.pos_process_m**2, p.gyro_noise_rad_s**2, p.accel_noise_mps2**2, p.gyro_bias_walk**2]
            ) * dt
        return q

    def predict(self, t_us: int, dt: float, gyro: tuple[float, float, float], accel: tuple[float, float, float]) -> None:
        x = self.x
        self._tilt(dt, gyro, accel)
        if not self.initialized:
            return
        n, e, yaw, v, bg = x
        w = gyro[2] - bg
        self.yaw_rate = w
        # Mid-point heading over the interval: the buggy yaws up to 2 rad/s.
        c, s = math.cos(yaw + 0.5 * w * dt), math.sin(yaw + 0.5 * w * dt)
        x[0] = n + v * c * dt
        x[1] = e + v * s * dt
        x[2] = wrap_pi(yaw + w * dt)
        # Speed is held (a random walk): the accelerometer's forward axis carries the terrain's
        # pitching, so the motor's wheel speed is the better source and corrects it.
        F = self._F
        F[0, 2] = -v * s * dt
        F[0, 3] = c * dt
        F[1, 2] = v * c * dt
        F[1, 3] = s * dt
        F[2, 4] = -dt
        P = F @ self.P @ F.T
        P.flat[::6] += self._process_noise(dt)
        self.P = P
        self.history.append((t_us, x[0], x[1], x[2], x[3]))

    def _tilt(self, dt: float, gyro, accel) -> None:
        # Roll/pitch: integrate rates, pull towards the accelerometer's gravity direction
        # (minus the turn's centripetal part, which the speed and yaw rate predict).
        self.roll += gyro[0] * dt
        self.pitch += gyro[1] * dt
        ay = accel[1] - self.x[3] * self.yaw_rate
        g = math.sqrt(accel[0] ** 2 + ay**2 + accel[2] ** 2)
        if 7.0 < g < 12.5:
            roll_acc = math.atan2(-ay, -accel[2])
            pitch_acc = math.atan2(accel[0], math.sqrt(ay**2 + accel[2] ** 2))
            k = self.p.tilt_gain
            self.roll += k * (roll_acc - self.roll)
            self.pitch += k * (pitch_acc - self.pitch)

    # --- corrections ---------------------------------------------------------------------
    # Measurements with independent noise are fused one scalar at a time (equivalent to the
    # joint update and much cheaper on a microcontroller, or in Python).
    def _ratio_row(self, h: np.ndarray, y: float, r: float, gate: float) -> float:
        return y * y / (gate * gate * (float(h @ self.P @ h) + r))

    def _update_row(self, h: np.ndarray, y: float, r: float) -> None:
        P = self.P
        ph = P @ h
        k = ph / (float(h @ ph) + r)
        self.x += k * y
        self.P = P - np.outer(k, ph)
        self.x[2] = wrap_pi(self.x[2])
        if self.x[3] < 0.0:
            self.x[3] = 0.0

    def _state_at(self, t_us: int) -> tuple[float, float, float, float]:
        """Estimated (north, east, yaw, speed) at a past instant, from the prediction history."""
        h = self.history
        if not h or t_us >= h[-1][0]:
            return self.x[0], self.x[1], self.x[2], self.x[3]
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

    def fuse_gps(self, now_us: int, fix_time_us: int, north_m: float, east_m: float, vel_n: float, vel_e: float,
                 h_acc_m: float, vel_acc_mps: float, alt_down_m: float) -> None:
        p = self.p
        if not self.initialized:
            self.x[:] = [north_m, east_m, self.x[2], math.hypot(vel_n, vel_e), 0.0]
            self.P = np.diag([h_acc_m**2 * 4, h_acc_m**2 * 4, self.P[2, 2], 0.5, 0.01**2])
            self.initialized = True
            self.last_gps_fused_us = now_us
            self.history.clear()
            self.history.append((now_us, north_m, east_m, self.x[2], self.x[3]))
            self.events.append("EKF: initialised from GPS")
            return
        self.z_m += 0.1 * (alt_down_m - self.z_m)
        # Innovations are formed against the state at the fix's epoch: in the receiver's tenth
        # of a second of lag a turning buggy yaws by up to 10 degrees.
        pn, pe, yaw, v = self._state_at(fix_time_us)
        gate = p.gate_sigma
        # Velocity (Doppler) first: it is not affected by position glitches.
        c, s = math.cos(yaw), math.sin(yaw)
        hn = np.array([0.0, 0.0, -v * s, c, 0.0])
        he = np.array([0.0, 0.0, v * c, s, 0.0])
        yn, ye = vel_n - v * c, vel_e - v * s
        rv = max(vel_acc_mps, 0.01) ** 2
        self.vel_test_ratio = max(self._ratio_row(hn, yn, rv, gate), self._ratio_row(he, ye, rv, gate))
        if self.vel_test_ratio <= 1.0:
            self._update_row(hn, yn, rv)
            self._update_row(he, ye, rv)
            if v > 0.5:
                self.heading_ok = True
        # Position.
        dn, de = north_m - pn, east_m - pe
        r = max(h_acc_m, 0.005) ** 2
        self.pos_test_ratio = max(dn * dn / (gate * gate * (self.P[0, 0] + r)), de * de / (gate * gate * (self.P[1, 1] + r)))
        if self.pos_test_ratio <= 1.0:
            self._update_row(_E0, dn, r)
            self._update_row(_E1, de, r)
            # GPS errors are correlated in time (float and single-point biases wander for tens of
            # seconds): never be surer of the position than half the receiver's own accuracy, so
            # the estimate follows when the receiver's accuracy changes (float -> fixed).
            floor = (0.5 * h_acc_m) ** 2
            self.P[0, 0] = max(self.P[0, 0], floor)
            self.P[1, 1] = max(self.P[1, 1], floor)
            self.last_gps_fused_us = now_us
            self.rejecting_since_us = None
            self.gps_glitching = False
            return
        self.gps_glitching = True
        if self.rejecting_since_us is None:
            self.rejecting_since_us = now_us
            self.events.append(f"EKF: GPS position rejected ({math.hypot(dn, de):.1f} m innovation)")
        elif (now_us - self.rejecting_since_us) * 1e-6 >= p.gps_reset_s:
            # The receiver has insisted for too long: believe it.
            self.x[0] += dn
            self.x[1] += de
            self.history = deque(((t, a + dn, b + de, c_, d) for t, a, b, c_, d in self.history), maxlen=self.history.maxlen)
            self.P[0, 0] = self.P[1, 1] = max(h_acc_m, 0.01) ** 2 * 4
            self.P[0, 1] = self.P[1, 0] = 0.0
            self.resets += 1
            self.rejecting_since_us = None
            self.gps_glitching = False
            self.last_gps_fused_us = now_us
            self.events.append(f"EKF: position reset onto GPS ({math.hypot(dn, de):.1f} m)")

    def fuse_wheel_speed(self, speed_mps: float) -> None:
        if not self.initialized:
            return
        y, r = speed_mps - self.x[3], self.p.wheel_speed_sigma_mps**2
        if self._ratio_row(_E3, y, r, self.p.gate_sigma) <= 1.0:
            self._update_row(_E3, y, r)

    def mag_heading(self, mag: tuple[float, float, float]) -> float:
        """Tilt-compensated heading from the magnetometer, corrected for declination."""
        cr, sr = math.cos(self.roll), math.sin(self.roll)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        mx, my, mz = mag
        xh = cp * mx + sp * (sr * my + cr * mz)
        yh = cr * my - sr * mz
        return wrap_pi(math.atan2(-yh, xh) + self.p.declination_rad)

    def fuse_mag(self, mag: tuple[float, float, float]) -> None:
        psi = self.mag_heading(mag)
        if not self.initialized or (not self.heading_ok and self.P[2, 2] > 0.05):
            # Before GPS has made heading observable, the compass sets it.
            self.x[2] = psi
            self.P[2, 2] = self.p.mag_sigma_rad**2
            return
        y, r = wrap_pi(psi - self.x[2]), self.p.mag_sigma_rad**2
        self.mag_test_ratio = self._ratio_row(_E2, y, r, self.p.mag_gate_sigma)
        if self.mag_test_ratio <= 1.0:
            self._update_row(_E2, y, r)

    # --- status --------------------------------------------------------------------------
    def gps_aiding(self, now_us: int) -> bool:
        return self.initialized and (now_us - self.last_gps_fused_us) * 1e-6 < self.p.gps_timeout_s

    def horizontal_accuracy_m(self) -> float:
        return math.sqrt(max(0.0, self.P[0, 0] + self.P[1, 1]))

    def pop_events(self) -> list[str]:
        ev, self.events = self.events, []
        return ev
