"""Obstacles from the 2D Lidar: the OBSTACLE_DISTANCE forwarded to the board, and the
pre-emptive stop (the paper stops before contact: an obstacle within stopping distance along
the path the steering describes).

Geometry (vehicle frame): x forward from the rear axle, y to the right. The Lidar sits
`lidar_forward_m` ahead of the rear axle; its angles are measured from forward, positive to
the right.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from protocol.dialect import mavlink
from protocol.peripheral import LidarScan

SECTORS = 72  # OBSTACLE_DISTANCE carries 72 distances


@dataclass(frozen=True)
class VehicleGeometry:
    wheelbase_m: float = 0.60
    max_steer_rad: float = math.radians(30.0)
    front_reach_m: float = 0.78  # rear axle to front bumper
    rear_overhang_m: float = 0.15  # rear axle to the back
    half_width_m: float = 0.26
    lidar_forward_m: float = 0.70


@dataclass(frozen=True)
class StopConfig:
    stop_distance_m: float = 1.0  # brake for an obstacle this far ahead of the bumper, or closer
    margin_m: float = 0.15  # corridor half-width beyond the vehicle's own
    max_age_s: float = 0.3  # an older scan cannot clear the way


def obstacle_distance(scan: LidarScan, time_usec: int) -> object:
    """The scan as OBSTACLE_DISTANCE: the nearest return in each of 72 sectors, in cm."""
    fov = scan.angle_increment_rad * (len(scan.ranges_m) - 1)
    inc_deg = math.degrees(fov) / SECTORS
    r = np.asarray(scan.ranges_m, dtype=np.float64)
    angles = scan.angles_rad()
    idx = np.clip(((angles - scan.angle_min_rad) / fov * SECTORS).astype(int), 0, SECTORS - 1)
    nearest = np.full(SECTORS, np.inf)
    finite = valid_returns(scan)
    np.minimum.at(nearest, idx[finite], r[finite])
    max_cm = int(scan.range_max_m * 100)
    cm = np.where(np.isfinite(nearest), np.clip(nearest * 100, 0, max_cm), max_cm + 1).astype(int)
    # MAVLink reads element k as pointing at angle_offset + k * increment: the sector's centre.
    return mavlink.MAVLink_obstacle_distance_message(
        time_usec, mavlink.MAV_DISTANCE_SENSOR_LASER, [int(v) for v in cm], 0, int(scan.range_min_m * 100), max_cm,
        inc_deg, math.degrees(scan.angle_min_rad) + inc_deg / 2, mavlink.MAV_FRAME_BODY_FRD,
    )


def valid_returns(scan: LidarScan) -> np.ndarray:
    """The beams that saw something: a finite range from range_min on (a Lidar reports its
    errors as ranges below range_min, 0 among them; +inf or NaN: no return)."""
    r = np.asarray(scan.ranges_m, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        return np.isfinite(r) & (r >= scan.range_min_m)


def points_in_vehicle_frame(scan: LidarScan, geom: VehicleGeometry) -> np.ndarray:
    r = np.asarray(scan.ranges_m, dtype=np.float64)
    a = scan.angles_rad()
    ok = valid_returns(scan)
    return np.stack([geom.lidar_forward_m + r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok])], axis=1)


def distance_along_path(points: np.ndarray, steer: float, geom: VehicleGeometry, cfg: StopConfig, max_m: float = 3.0,
                        step_m: float = 0.05) -> float:
    """How far the vehicle can drive along the arc the steering describes before its footprint
    (grown by cfg.margin_m at the front and sides) reaches a Lidar return; inf when the first
    `max_m` are clear. The footprint is swept exactly (sampled every `step_m`), so a tight turn's
    outer front corner counts."""
    if len(points) == 0:
        return math.inf
    reach = max_m + geom.front_reach_m + 1.0
    pts = points[np.hypot(points[:, 0], points[:, 1]) < reach]
    if len(pts) == 0:
        return math.inf
    s = np.arange(0.0, max_m + 1e-9, step_m)
    kappa = math.tan(max(-1.0, min(1.0, steer)) * geom.max_steer_rad) / geom.wheelbase_m
    if abs(kappa) < 1e-6:
        x, y, yaw = s, np.zeros_like(s), np.zeros_like(s)
    else:
        yaw = kappa * s  # + right, like the frame's y
        x, y = np.sin(yaw) / kappa, (1.0 - np.cos(yaw)) / kappa
    c, sn = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    dx, dy = pts[None, :, 0] - x[:, None], pts[None, :, 1] - y[:, None]
    u = dx * c + dy * sn  # the returns in the frame of each pose along the arc
    v = -dx * sn + dy * c
    half = geom.half_width_m + cfg.margin_m
    inside = ((u > -geom.rear_overhang_m) & (u < geom.front_reach_m + cfg.margin_m) & (np.abs(v) < half)).any(axis=1)
    return float(s[int(np.argmax(inside))]) if inside.any() else math.inf


def obstacle_ahead(scan: LidarScan | np.ndarray, steer: float, geom: VehicleGeometry, cfg: StopConfig) -> float | None:
    """How far the vehicle can drive before reaching an obstacle, when that is within the stop
    distance; else None. `scan`: a LidarScan, or its points_in_vehicle_frame when several
    steerings are checked against one scan."""
    pts = points_in_vehicle_frame(scan, geom) if isinstance(scan, LidarScan) else scan
    d = distance_along_path(pts, steer, geom, cfg, max_m=cfg.stop_distance_m)  # no farther than it matters
    return d if d <= cfg.stop_distance_m else None
