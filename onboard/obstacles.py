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
    finite = np.isfinite(r)
    np.minimum.at(nearest, idx[finite], r[finite])
    max_cm = int(scan.range_max_m * 100)
    cm = np.where(np.isfinite(nearest), np.clip(nearest * 100, 0, max_cm), max_cm + 1).astype(int)
    return mavlink.MAVLink_obstacle_distance_message(
        time_usec, mavlink.MAV_DISTANCE_SENSOR_LASER, [int(v) for v in cm], 0, int(scan.range_min_m * 100), max_cm,
        inc_deg, math.degrees(scan.angle_min_rad), mavlink.MAV_FRAME_BODY_FRD,
    )


def points_in_vehicle_frame(scan: LidarScan, geom: VehicleGeometry) -> np.ndarray:
    r = np.asarray(scan.ranges_m, dtype=np.float64)
    a = scan.angles_rad()
    ok = np.isfinite(r)
    return np.stack([geom.lidar_forward_m + r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok])], axis=1)


def distance_along_path(points: np.ndarray, steer: float, geom: VehicleGeometry, cfg: StopConfig) -> float:
    """Distance from the bumper, along the arc the steering describes, to the nearest point
    inside the vehicle's corridor; inf when the corridor is clear."""
    if len(points) == 0:
        return math.inf
    x, y = points[:, 0], points[:, 1]
    half = geom.half_width_m + cfg.margin_m
    kappa = math.tan(max(-1.0, min(1.0, steer)) * geom.max_steer_rad) / geom.wheelbase_m
    if abs(kappa) < 1e-3:
        along, lateral = x - geom.front_reach_m, np.abs(y)
    else:
        radius = 1.0 / kappa  # turning centre at (0, radius): right turns have radius > 0
        rho = np.hypot(x, y - radius)
        lateral = np.abs(rho - abs(radius))
        phi = np.arctan2(x, (radius - y) if radius > 0 else (y - radius))
        phi = np.where(phi < -0.5, phi + 2 * np.pi, phi)
        along = abs(radius) * phi - geom.front_reach_m
    inside = (lateral < half) & (along > -0.3)
    return float(np.min(np.maximum(along[inside], 0.0))) if inside.any() else math.inf


def obstacle_ahead(scan: LidarScan, steer: float, geom: VehicleGeometry, cfg: StopConfig) -> float | None:
    """Distance to an obstacle in the path within the stop distance, else None."""
    d = distance_along_path(points_in_vehicle_frame(scan, geom), steer, geom, cfg)
    return d if d <= cfg.stop_distance_m else None
