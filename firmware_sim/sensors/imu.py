"""Accelerometer and gyroscope: true specific force and body rates plus bias, bias drift and
white noise, sampled at the board's internal IMU rate (240 Hz). Body frame is FRD."""

from __future__ import annotations

import math
from dataclasses import dataclass

from firmware_sim.noise import NormalStream

GRAVITY_MPS2 = 9.80665


@dataclass(frozen=True)
class ImuParams:
    accel_noise_mps2: float = 0.06  # per sample, at 240 Hz
    gyro_noise_rad_s: float = 0.004
    accel_bias_mps2: float = 0.04  # 1-sigma turn-on bias
    gyro_bias_rad_s: float = 0.003
    gyro_bias_walk_rad_s_sqrt_s: float = 2e-5


class Imu:
    def __init__(self, params: ImuParams, dt: float, normal: NormalStream):
        self.p = params
        self.dt = dt
        self.n = normal
        self.accel_bias = [params.accel_bias_mps2 * normal() for _ in range(3)]
        self.gyro_bias = [params.gyro_bias_rad_s * normal() for _ in range(3)]
        self._walk = params.gyro_bias_walk_rad_s_sqrt_s * math.sqrt(4 * dt)
        self._k = 0

    def sample(self, accel_body, gyro_body) -> tuple[float, float, float, float, float, float]:
        """accel_body: true specific force (m/s^2, FRD); gyro_body: true rates (rad/s)."""
        p, n = self.p, self.n
        gb = self.gyro_bias
        self._k += 1
        if self._k == 4:  # the bias drifts slowly: step its random walk at a quarter rate
            self._k = 0
            w = self._walk
            gb[0] += w * n()
            gb[1] += w * n()
            gb[2] += w * n()
        ab = self.accel_bias
        an, gn = p.accel_noise_mps2, p.gyro_noise_rad_s
        return (
            accel_body[0] + ab[0] + an * n(),
            accel_body[1] + ab[1] + an * n(),
            accel_body[2] + ab[2] + an * n(),
            gyro_body[0] + gb[0] + gn * n(),
            gyro_body[1] + gb[1] + gn * n(),
            gyro_body[2] + gb[2] + gn * n(),
        )


def specific_force_body(accel_fwd: float, accel_right: float, accel_up_vib: float, roll: float, pitch: float) -> tuple[float, float, float]:
    """Specific force in FRD for a vehicle accelerating in its own frame, tilted by roll/pitch."""
    sr, cr = math.sin(roll), math.cos(roll)
    sp, cp = math.sin(pitch), math.cos(pitch)
    g = GRAVITY_MPS2
    return (
        accel_fwd + g * sp,
        accel_right - g * sr * cp,
        -accel_up_vib - g * cr * cp,
    )
