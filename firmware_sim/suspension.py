"""Vertical vibration of the body: road roughness through a quarter-car suspension.

The road under the wheels is a random profile whose spatial PSD follows ISO 8608 (waviness 2):
G(n) = G0 (n / n0)^-2. Driven at speed v, the road's vertical velocity is then white noise of
one-sided PSD 4 pi^2 G0 n0^2 v, so the body's acceleration grows with roughness and with speed
(paper, Fig. 8). Rough ground adds discrete impacts (rocks, roots), which broaden the spectrum.
G0 comes from the world's per-cell roughness coefficient, which varies within a class, so the
classes overlap in what the IMU feels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from firmware_sim.noise import NormalStream, UniformStream

N0_CYCLES_PER_M = 0.1


@dataclass(frozen=True)
class SuspensionParams:
    sprung_mass_kg: float = 2.5  # one corner of a ~10 kg buggy
    unsprung_mass_kg: float = 0.35
    spring_n_per_m: float = 2500.0  # body mode near 5 Hz: a small buggy's stiff suspension
    damper_n_s_per_m: float = 45.0
    tyre_n_per_m: float = 5500.0  # wheel hop near 20 Hz
    roughness_unit_m3: float = 4.0e-6  # world roughness 1.0 is this G0
    road_leak_s: float = 2.0
    bump_rate_per_m: tuple[float, float, float, float] = (0.02, 0.15, 0.6, 0.6)  # by class
    bump_height_m: tuple[float, float, float, float] = (0.002, 0.004, 0.008, 0.008)
    tilt_gain_rad_s: float = 0.35  # roll/pitch rate per unit sqrt(G0 v) scaled vibration
    tilt_leak_s: float = 0.4


class Suspension:
    def __init__(self, params: SuspensionParams, dt: float, normal: NormalStream, uniform: UniformStream):
        self.p = p = params
        self.dt = dt
        self.normal = normal
        self.uniform = uniform
        ms, mu, ks, cs, kt = p.sprung_mass_kg, p.unsprung_mass_kg, p.spring_n_per_m, p.damper_n_s_per_m, p.tyre_n_per_m
        # x = [z_s, v_s, z_u, v_u], input z_r.
        a = np.array(
            [[0, 1, 0, 0], [-ks / ms, -cs / ms, ks / ms, cs / ms], [0, 0, 0, 1], [ks / mu, cs / mu, -(ks + kt) / mu, -cs / mu]],
            dtype=np.float64,
        )
        b = np.array([[0.0], [0.0], [0.0], [kt / mu]])
        m = np.zeros((5, 5))
        m[:4, :4] = a * dt
        m[:4, 4:] = b * dt
        e = expm(m)
        self.ad = e[:4, :4].tolist()
        self.bd = e[:4, 4].tolist()
        self.k_s, self.c_s, self.m_s = ks, cs, ms
        self.x = [0.0, 0.0, 0.0, 0.0]
        self.z_road = 0.0
        self.roll = self.pitch = 0.0
        self.roll_rate = self.pitch_rate = 0.0
        self._leak = math.exp(-dt / p.road_leak_s)
        self._tilt_leak = math.exp(-dt / p.tilt_leak_s)
        self._lp = math.exp(-dt * 2 * math.pi * 6.0)  # tilt-rate noise colour

    def step(self, speed_mps: float, roughness: float, terrain_class: int) -> float:
        """Advance one tick; returns the body's vertical acceleration (m/s^2, up positive)."""
        p, dt = self.p, self.dt
        g0 = roughness * p.roughness_unit_m3
        v = speed_mps if speed_mps > 0.0 else 0.0
        psd = 4.0 * math.pi * math.pi * g0 * N0_CYCLES_PER_M * N0_CYCLES_PER_M * v
        dz = math.sqrt(psd / (2.0 * dt)) * self.normal() * dt
        if v > 0.0 and self.uniform() < p.bump_rate_per_m[terrain_class] * v * dt:
            dz += p.bump_height_m[terrain_class] * self.normal()
        self.z_road = self.z_road * self._leak + dz
        x, ad, bd, u = self.x, self.ad, self.bd, self.z_road
        nx = [
            ad[0][0] * x[0] + ad[0][1] * x[1] + ad[0][2] * x[2] + ad[0][3] * x[3] + bd[0] * u,
            ad[1][0] * x[0] + ad[1][1] * x[1] + ad[1][2] * x[2] + ad[1][3] * x[3] + bd[1] * u,
            ad[2][0] * x[0] + ad[2][1] * x[1] + ad[2][2] * x[2] + ad[2][3] * x[3] + bd[2] * u,
            ad[3][0] * x[0] + ad[3][1] * x[1] + ad[3][2] * x[2] + ad[3][3] * x[3] + bd[3] * u,
        ]
        self.x = nx
        acc_up = (-self.k_s * (nx[0] - nx[2]) - self.c_s * (nx[1] - nx[3])) / self.m_s
        # Body roll and pitch from the left/right and front/rear differences of the road.
        amp = p.tilt_gain_rad_s * math.sqrt(g0 * v / p.roughness_unit_m3) * 0.05
        lp = self._lp
        self.roll_rate = lp * self.roll_rate + (1 - lp) * amp * self.normal() * 4.0
        self.pitch_rate = lp * self.pitch_rate + (1 - lp) * amp * self.normal() * 4.0
        self.roll = self.roll * self._tilt_leak + self.roll_rate * dt
        self.pitch = self.pitch * self._tilt_leak + self.pitch_rate * dt
        return acc_up
