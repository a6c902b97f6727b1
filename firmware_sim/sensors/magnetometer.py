"""Three-axis magnetometer: the world's earth field plus local anomalies, rotated into the body
frame, with a residual hard-iron offset and noise (gauss)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from firmware_sim.noise import NormalStream
from firmware_sim.world import World


@dataclass(frozen=True)
class MagParams:
    noise_gauss: float = 0.004
    hard_iron_gauss: float = 0.004  # residual after calibration, 1-sigma per axis


class Magnetometer:
    def __init__(self, world: World, params: MagParams, normal: NormalStream):
        self.world = world
        self.p = params
        self.n = normal
        self.earth = world.earth_field_ned()
        self.offset = [params.hard_iron_gauss * normal() for _ in range(3)]

    def sample(self, north_m: float, east_m: float, yaw: float, pitch: float, roll: float) -> tuple[float, float, float]:
        dn, de, dd = self.world.mag_disturbance(north_m, east_m)
        bn, be, bd = self.earth[0] + dn, self.earth[1] + de, self.earth[2] + dd
        cy, sy = math.cos(yaw), math.sin(yaw)
        cp, sp = math.cos(pitch), math.sin(pitch)
        cr, sr = math.cos(roll), math.sin(roll)
        # NED -> body (FRD): R = Rx(roll) Ry(pitch) Rz(yaw), applied as a passive rotation.
        x1 = cy * bn + sy * be
        y1 = -sy * bn + cy * be
        z1 = bd
        x2 = cp * x1 - sp * z1
        z2 = sp * x1 + cp * z1
        y3 = cr * y1 + sr * z2
        z3 = -sr * y1 + cr * z2
        s = self.p.noise_gauss
        o = self.offset
        return x2 + o[0] + s * self.n(), y3 + o[1] + s * self.n(), z3 + o[2] + s * self.n()
