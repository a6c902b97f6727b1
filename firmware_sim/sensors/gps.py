"""RTK GPS receiver (u-blox ZED-F9P-like) at 10 Hz.

Fix type follows the corrections and the sky: RTK fixed (6) in the open with fresh RTCM
corrections once the ambiguities have converged, RTK float (5) under canopy or while
converging, plain 3D (3) without corrections, no fix (1) during an outage. Each mode has its
own error: white noise plus a slowly wandering (Gauss-Markov) bias. A fix is delivered `lag_s`
after its epoch and carries its epoch time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from firmware_sim.faults import Faults
from firmware_sim.noise import NormalStream
from protocol.geo import Home

FIX_NONE, FIX_3D, FIX_RTK_FLOAT, FIX_RTK_FIXED = 1, 3, 5, 6


@dataclass(frozen=True)
class GpsParams:
    rate_hz: float = 10.0
    lag_s: float = 0.1
    correction_timeout_s: float = 5.0
    rtk_convergence_s: float = 4.0
    # (white sigma m, bias sigma m, bias time constant s, reported h_acc m) per mode
    fixed: tuple = (0.008, 0.004, 30.0, 0.014)
    float_: tuple = (0.04, 0.25, 20.0, 0.30)
    single: tuple = (0.30, 1.20, 60.0, 1.50)
    vel_sigma_mps: float = 0.02
    vel_sigma_single_mps: float = 0.06


@dataclass(frozen=True)
class GpsFix:
    time_usec: int  # epoch, board boot clock
    fix_type: int
    lat_deg: float
    lon_deg: float
    alt_m: float
    vel_n_mps: float
    vel_e_mps: float
    satellites: int
    h_acc_m: float
    v_acc_m: float
    vel_acc_mps: float
    hdop: float


class _GaussMarkov:
    def __init__(self, normal: NormalStream):
        self.n = normal
        self.x = [0.0, 0.0]

    def step(self, dt: float, sigma: float, tau: float) -> tuple[float, float]:
        a = math.exp(-dt / tau)
        q = sigma * math.sqrt(1 - a * a)
        self.x = [a * self.x[0] + q * self.n(), a * self.x[1] + q * self.n()]
        return self.x[0], self.x[1]


class GpsReceiver:
    def __init__(self, home: Home, params: GpsParams, normal: NormalStream, faults: Faults):
        self.home = home
        self.p = params
        self.n = normal
        self.faults = faults
        self.period_s = 1.0 / params.rate_hz
        self.last_correction_s = -1e9
        self.converged_since_s: float | None = None
        self.mode = FIX_3D
        self._bias = {FIX_RTK_FIXED: _GaussMarkov(normal), FIX_RTK_FLOAT: _GaussMarkov(normal), FIX_3D: _GaussMarkov(normal)}
        self.corrections_received = 0

    def feed_corrections(self, t_s: float, n_frames: int) -> None:
        """Valid RTCM3 frames reached the receiver (relayed by the board from GPS_RTCM_DATA)."""
        if n_frames > 0:
            self.last_correction_s = t_s
            self.corrections_received += n_frames

    def epoch(self, t_s: float, t_usec: int, north_m: float, east_m: float, vel_n: float, vel_e: float, under_canopy: bool) -> GpsFix:
        p = self.p
        fresh = t_s - self.last_correction_s <= p.correction_timeout_s
        if self.faults.gps_lost(t_s):
            mode = FIX_NONE
        elif not fresh:
            mode = FIX_3D
        elif under_canopy:
            mode = FIX_RTK_FLOAT
        else:
            mode = FIX_RTK_FIXED
        # Ambiguities must stay resolved for rtk_convergence_s of open sky before RTK fixed.
        if mode == FIX_RTK_FIXED:
            if self.converged_since_s is None:
                self.converged_since_s = t_s
            if t_s - self.converged_since_s < p.rtk_convergence_s:
                mode = FIX_RTK_FLOAT
        else:
            self.converged_since_s = None
        self.mode = mode
        # All bias processes run all the time, so switching modes is continuous in each.
        dt = self.period_s
        b_fixed = self._bias[FIX_RTK_FIXED].step(dt, p.fixed[1], p.fixed[2])
        b_float = self._bias[FIX_RTK_FLOAT].step(dt, p.float_[1], p.float_[2])
        b_single = self._bias[FIX_3D].step(dt, p.single[1], p.single[2])
        if mode == FIX_NONE:
            return GpsFix(t_usec, FIX_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 99.0, 99.0, 9.9, 99.0)
        white, _, _, h_acc = {FIX_RTK_FIXED: p.fixed, FIX_RTK_FLOAT: p.float_, FIX_3D: p.single}[mode]
        bias = {FIX_RTK_FIXED: b_fixed, FIX_RTK_FLOAT: b_float, FIX_3D: b_single}[mode]
        gn, ge = self.faults.gps_offset(t_s)
        n = north_m + bias[0] + white * self.n() + gn
        e = east_m + bias[1] + white * self.n() + ge
        lat, lon, alt = self.home.ned_to_lla(n, e, 0.0)
        alt += 2.0 * white * self.n()
        vs = p.vel_sigma_mps if mode != FIX_3D else p.vel_sigma_single_mps
        vn_err, ve_err = self.faults.gps_velocity_error(t_s)
        vel_n, vel_e = vel_n + vn_err, vel_e + ve_err
        sats = 11 if under_canopy else 19
        hdop = 1.6 if under_canopy else 0.7
        return GpsFix(
            t_usec, mode, lat, lon, alt, vel_n + vs * self.n(), vel_e + vs * self.n(), sats, h_acc, 2.0 * h_acc, vs * 1.5, hdop
        )
