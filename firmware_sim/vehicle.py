"""The 1:5 electric buggy: kinematic bicycle model with a rate-limited steering servo, a speed-
controlled motor, a mechanical brake and collisions with the world's obstacles.

The pose reference point is the centre of the rear axle, where the IMU and GPS antenna sit, so
the velocity is along the heading (no side slip) and course equals heading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from firmware_sim.world import World


@dataclass(frozen=True)
class VehicleParams:
    wheelbase_m: float = 0.60
    max_steer_rad: float = math.radians(30.0)
    steer_rate_rad_s: float = math.radians(300.0)  # servo slew: 60 degrees in 0.2 s
    cruise_speed_mps: float = 2.0  # speed at full throttle command
    max_accel_mps2: float = 2.0
    brake_decel_mps2: float = 5.0
    coast_decel_mps2: float = 1.0
    speed_gain_per_s: float = 3.0  # motor speed loop: accel = gain * speed error
    # Footprint rectangle about the reference point (x forward, y right).
    rear_overhang_m: float = 0.15
    front_reach_m: float = 0.78
    half_width_m: float = 0.26
    lidar_forward_m: float = 0.70  # Lidar mount ahead of the reference point

    @property
    def centre_offset_m(self) -> float:
        """Distance from the reference point forward to the footprint's centre."""
        return 0.5 * (self.front_reach_m - self.rear_overhang_m)


@dataclass
class VehicleState:
    north_m: float = 0.0
    east_m: float = 0.0
    yaw_rad: float = 0.0
    speed_mps: float = 0.0
    steer_rad: float = 0.0
    accel_mps2: float = 0.0  # longitudinal, this step
    yaw_rate_rad_s: float = 0.0
    collided: bool = False
    collided_with: int = -1  # obstacle index, -2 for the world's edge
    braking: bool = True
    odometer_m: float = 0.0


@dataclass
class Actuation:
    """What the board drives the vehicle with."""

    steer: float = 0.0  # -1..1, + right
    throttle: float = 0.0  # 0..1 of cruise speed
    brake: bool = True


class Vehicle:
    def __init__(self, world: World, params: VehicleParams | None = None):
        self.world = world
        self.p = params or VehicleParams()
        self.s = VehicleState()

    def reset(self, north_m: float, east_m: float, yaw_rad: float) -> None:
        self.s = VehicleState(north_m=north_m, east_m=east_m, yaw_rad=yaw_rad, odometer_m=self.s.odometer_m)

    def centre(self) -> tuple[float, float]:
        s, c = self.s, self.p.centre_offset_m
        return s.north_m + c * math.cos(s.yaw_rad), s.east_m + c * math.sin(s.yaw_rad)

    def step(self, dt: float, act: Actuation) -> None:
        p, s = self.p, self.s
        # Steering servo, rate limited.
        target = max(-1.0, min(1.0, act.steer)) * p.max_steer_rad
        d = target - s.steer_rad
        lim = p.steer_rate_rad_s * dt
        s.steer_rad += lim if d > lim else (-lim if d < -lim else d)

        v0 = s.speed_mps
        if act.brake:
            a = -p.brake_decel_mps2 if v0 > 0 else 0.0
        else:
            v_target = max(0.0, min(1.0, act.throttle)) * p.cruise_speed_mps
            a = p.speed_gain_per_s * (v_target - v0)
            a = max(-p.coast_decel_mps2, min(p.max_accel_mps2, a))
        v = max(0.0, v0 + a * dt)
        s.accel_mps2 = (v - v0) / dt
        s.braking = act.brake
        if s.collided:
            # Pressed against an obstacle: it cannot move on until the episode is reset.
            v = 0.0
            s.accel_mps2 = 0.0
        s.speed_mps = v
        s.yaw_rate_rad_s = v * math.tan(s.steer_rad) / p.wheelbase_m
        if v == 0.0:
            return
        yaw_mid = s.yaw_rad + 0.5 * s.yaw_rate_rad_s * dt
        n = s.north_m + v * math.cos(yaw_mid) * dt
        e = s.east_m + v * math.sin(yaw_mid) * dt
        yaw = s.yaw_rad + s.yaw_rate_rad_s * dt
        hit = self.collision(n, e, yaw)
        if hit is not None:
            s.collided = True
            s.collided_with = hit
            s.speed_mps = 0.0
            s.accel_mps2 = -v0 / dt
            s.yaw_rate_rad_s = 0.0
            return
        s.odometer_m += v * dt
        s.north_m, s.east_m = n, e
        s.yaw_rad = (yaw + math.pi) % (2 * math.pi) - math.pi

    def collision(self, north_m: float, east_m: float, yaw_rad: float) -> int | None:
        """Index of an obstacle the footprint would touch at this pose, -2 for the edge, else None."""
        p, w = self.p, self.world
        c, sn = math.cos(yaw_rad), math.sin(yaw_rad)
        if not w.contains(north_m, east_m, 1.0):  # only near the edge can a corner cross it
            for fx in (-p.rear_overhang_m, p.front_reach_m):
                for fy in (-p.half_width_m, p.half_width_m):
                    if not w.contains(north_m + fx * c - fy * sn, east_m + fx * sn + fy * c):
                        return -2
        for idx, on, oe, r in w.obstacles_near(north_m, east_m):
            dn = on - north_m
            de = oe - east_m
            x = dn * c + de * sn  # obstacle centre in the body frame
            y = -dn * sn + de * c
            cx = -p.rear_overhang_m if x < -p.rear_overhang_m else (p.front_reach_m if x > p.front_reach_m else x)
            cy = -p.half_width_m if y < -p.half_width_m else (p.half_width_m if y > p.half_width_m else y)
            if (x - cx) ** 2 + (y - cy) ** 2 < r * r:
                return idx
        return None


def arc_poses(north_m: float, east_m: float, yaw_rad: float, kappa: float, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses of the reference point after driving arc lengths `s` at curvature `kappa` (+ right)."""
    if abs(kappa) < 1e-6:
        return north_m + s * math.cos(yaw_rad), east_m + s * math.sin(yaw_rad), np.full_like(s, yaw_rad)
    yaw = yaw_rad + kappa * s
    r = 1.0 / kappa
    return north_m + r * (np.sin(yaw) - math.sin(yaw_rad)), east_m - r * (np.cos(yaw) - math.cos(yaw_rad)), yaw


def path_clearance_m(world: World, p: VehicleParams, north_m: float, east_m: float, yaw_rad: float, steer_rad: float,
                     max_m: float = 3.0, margin_m: float = 0.1, step_m: float = 0.05) -> float:
    """How far the vehicle can drive along the arc its steering describes before its footprint
    (grown by `margin_m` at the front and sides) touches an obstacle or the world's fence; 99 m
    when the first `max_m` are clear. The footprint is swept exactly (sampled every `step_m`), so
    a tight turn's outer front corner counts. Ground truth for checking the Lidar's obstacle
    labels, whose own sweep (onboard/obstacles.py) sees only what the Lidar sees."""
    none = 99.0
    s = np.arange(0.0, max_m + 1e-9, step_m)
    pn, pe, py = arc_poses(north_m, east_m, yaw_rad, math.tan(steer_rad) / p.wheelbase_m, s)
    c, sn = np.cos(py), np.sin(py)
    front, rear, half = p.front_reach_m + margin_m, p.rear_overhang_m, p.half_width_m + margin_m
    hit = np.zeros(len(s), dtype=bool)
    # The fence: any corner of the grown footprint outside the world.
    for fx, fy in ((front, half), (front, -half), (-rear, half), (-rear, -half)):
        cn, ce = pn + fx * c - fy * sn, pe + fx * sn + fy * c
        hit |= (cn < world.north_min_m) | (cn >= world.north_max_m) | (ce < world.east_min_m) | (ce >= world.east_max_m)
    if len(world.obstacles):
        dn0, de0 = world.obs_n - north_m, world.obs_e - east_m
        near = dn0 * dn0 + de0 * de0 < (max_m + 2.5) ** 2
        if near.any():
            dn = world.obs_n[near][None, :] - pn[:, None]  # poses x obstacles
            de = world.obs_e[near][None, :] - pe[:, None]
            x = dn * c[:, None] + de * sn[:, None]
            y = -dn * sn[:, None] + de * c[:, None]
            cx = np.clip(x, -rear, front)
            cy = np.clip(y, -half, half)
            r = world.obs_r[near][None, :]
            hit |= ((x - cx) ** 2 + (y - cy) ** 2 < r * r).any(axis=1)
    if not hit.any():
        return none
    return float(s[int(np.argmax(hit))])
