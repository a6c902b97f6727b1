"""2D scanning Lidar (Hokuyo UTM-30LX-like): 270 degrees, 30 m, ray-cast against the world's
obstacles (circles) and its boundary, with range noise and dropouts."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from firmware_sim.world import World


@dataclass(frozen=True)
class LidarParams:
    rate_hz: float = 10.0
    fov_deg: float = 270.0
    beams: int = 1081
    range_min_m: float = 0.1
    range_max_m: float = 30.0
    noise_m: float = 0.015
    dropout: float = 0.003


class Lidar:
    def __init__(self, world: World, params: LidarParams, rng: np.random.Generator, mount_forward_m: float):
        self.world = world
        self.p = params
        self.rng = rng
        self.mount_forward_m = mount_forward_m
        half = math.radians(params.fov_deg) / 2
        self.angle_min = -half
        self.angle_inc = 2 * half / (params.beams - 1)
        self.angles = self.angle_min + self.angle_inc * np.arange(params.beams)

    def scan(self, north_m: float, east_m: float, yaw_rad: float) -> np.ndarray:
        p, w = self.p, self.world
        on = north_m + self.mount_forward_m * math.cos(yaw_rad)
        oe = east_m + self.mount_forward_m * math.sin(yaw_rad)
        theta = yaw_rad + self.angles
        dn, de = np.cos(theta), np.sin(theta)
        best = np.full(p.beams, np.inf)
        # World boundary (a fence): distance along each ray to the rectangle's edges.
        with np.errstate(divide="ignore", invalid="ignore"):
            tn = np.where(dn > 0, (w.north_max_m - on) / dn, np.where(dn < 0, (w.north_min_m - on) / dn, np.inf))
            te = np.where(de > 0, (w.east_max_m - oe) / de, np.where(de < 0, (w.east_min_m - oe) / de, np.inf))
        best = np.minimum(best, np.minimum(tn, te))
        if len(w.obstacles):
            rn, re = w.obs_n - on, w.obs_e - oe
            near = np.hypot(rn, re) - w.obs_r < p.range_max_m
            if near.any():
                rn, re, r = rn[near], re[near], w.obs_r[near]
                tca = np.outer(dn, rn) + np.outer(de, re)  # beams x obstacles
                d2 = (rn * rn + re * re)[None, :] - tca * tca
                h2 = (r * r)[None, :] - d2
                t = tca - np.sqrt(np.maximum(h2, 0.0))
                t = np.where((h2 > 0) & (t > 0), t, np.inf)
                best = np.minimum(best, t.min(axis=1))
        ranges = best + p.noise_m * self.rng.standard_normal(p.beams)
        ranges[(best > p.range_max_m) | (self.rng.random(p.beams) < p.dropout)] = np.inf
        ranges[ranges < p.range_min_m] = p.range_min_m
        return ranges.astype(np.float32)
