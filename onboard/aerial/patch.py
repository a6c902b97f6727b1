"""The aerial patch: a window of the aligned aerial map, oriented with the vehicle, resampled to
72x128 in one cv2.warpAffine. By default (the SPEC, the paper's field setup) 12 m x 9 m centred
1.5 m ahead of the vehicle; `PATCHES` names the paper's simulated aerial camera's too.

Convention (docs/aerial-map.md): the 128 columns span the width across the vehicle, left to
right; the 72 rows span the length along the heading, forward at the top (by default row 0 is
6 m ahead of the vehicle's reference point, the last row 3 m behind it). Parts of the window off the map (or where the map
has no data) are filled with mid-grey and counted: `coverage` is the fraction of the patch the
map covers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from onboard.aerial.map import AerialMap
from onboard.estimator.history import Pose, PoseHistory

FILL = 128


@dataclass(frozen=True)
class PatchSpec:
    rows: int = 72  # along the heading
    cols: int = 128  # across
    length_m: float = 9.0
    width_m: float = 12.0
    ahead_m: float = 1.5  # window centre ahead of the reference point

    def __post_init__(self) -> None:
        if not (self.rows > 0 and self.cols > 0 and self.length_m > 0 and self.width_m > 0 and math.isfinite(self.ahead_m)):
            raise ValueError(f"an aerial patch needs positive rows, columns and sides and a finite offset, got {self}")

    @property
    def reach_m(self) -> float:
        """How far from the vehicle's reference point the patch's farthest corner lies: the map
        must reach this far beyond wherever the vehicle may drive."""
        return math.hypot(abs(self.ahead_m) + self.length_m / 2, self.width_m / 2)

    @property
    def resolution_m(self) -> float:
        return max(self.width_m / self.cols, self.length_m / self.rows)

    def to_meta(self) -> dict[str, float]:
        """The geometry as drive logs and model metadata carry it (docs/aerial-map.md)."""
        return {"width_m": self.width_m, "length_m": self.length_m, "ahead_m": self.ahead_m}

    @classmethod
    def from_meta(cls, meta: dict | None, rows: int = 72, cols: int = 128) -> PatchSpec:
        """The geometry a drive log or model recorded; one that records none was made with the
        SPEC's (the field setup's) 12 m x 9 m, 1.5 m ahead."""
        if meta is None:
            return cls(rows, cols)
        try:
            return cls(rows, cols, float(meta["length_m"]), float(meta["width_m"]), float(meta["ahead_m"]))
        except (KeyError, TypeError, ValueError) as e:
            raise ValueError(f"not an aerial patch geometry (width_m, length_m, ahead_m): {meta!r}") from e


# The named geometries. `field`: the SPEC's, the paper's field setup (a 12 m x 9 m window of an
# 80 m drone mosaic, centred 1.5 m ahead). `sim`: the paper's simulation, whose aerial camera
# flies 15 m above the vehicle with a 90 degree field of view: 30 m across (2 x 15 m x tan 45),
# 16.875 m along at the image's 128:72, centred on the vehicle, ~0.23 m per pixel.
PATCHES = {
    "field": PatchSpec(),
    "sim": PatchSpec(length_m=30.0 * 72 / 128, width_m=30.0, ahead_m=0.0),
}


def patch_spec(name: str) -> PatchSpec:
    try:
        return PATCHES[name]
    except KeyError:
        raise ValueError(f"unknown aerial patch {name!r}: use one of {', '.join(PATCHES)}") from None


@dataclass(frozen=True)
class Patch:
    image: np.ndarray  # rows x cols x 3 uint8 RGB
    coverage: float  # fraction of the patch on the map (1.0: all of it)
    north_m: float
    east_m: float
    yaw_rad: float
    time_us: int | None = None
    pos_sigma_m: float = 0.0

    @property
    def complete(self) -> bool:
        return self.coverage >= 0.999


def patch_to_ned(north_m: float, east_m: float, yaw_rad: float, spec: PatchSpec = PatchSpec()) -> np.ndarray:
    """2x3: [north, east] = M @ [column, row, 1] (pixel centres at integers)."""
    sx, sy = spec.width_m / spec.cols, spec.length_m / spec.rows
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    r0 = 0.5 * sx - spec.width_m / 2  # right of column 0
    f0 = spec.ahead_m + spec.length_m / 2 - 0.5 * sy  # ahead of row 0
    return np.array([[-sx * s, -sy * c, north_m + f0 * c - r0 * s], [sx * c, -sy * s, east_m + f0 * s + r0 * c]])


class PatchCutter:
    def __init__(self, amap: AerialMap, spec: PatchSpec = PatchSpec()):
        self.map = amap
        self.spec = spec
        # Sample from a level of the map no finer than ~1.5x the patch's pixels, so one
        # bilinear warp does not alias (a 0.05 m/px mosaic is halved once for 0.09 m pixels).
        px = min(spec.width_m / spec.cols, spec.length_m / spec.rows)
        src = amap.image
        level = 0
        while amap.resolution_m * (2 ** (level + 1)) <= px * 1.5 and min(src.shape[:2]) > 64:
            src = cv2.pyrDown(src)
            level += 1
        self.source = src
        self.level = level
        k = 1.0 / (2**level)
        # cv2.pyrDown centres pixel i of a level on pixel 2i of the level below: x_level = x0 * k.
        self._to_level = np.array([[k, 0.0, 0.0], [0.0, k, 0.0], [0.0, 0.0, 1.0]])
        self._n2p = np.vstack([amap.ned_to_pixel, [0.0, 0.0, 1.0]])
        self._border = (FILL, FILL, FILL, 0)
        self._size = (spec.cols, spec.rows)
        self._n = spec.rows * spec.cols

    def matrix(self, north_m: float, east_m: float, yaw_rad: float) -> np.ndarray:
        """2x3 from patch pixels to source pixels."""
        m = patch_to_ned(north_m, east_m, yaw_rad, self.spec)
        return (self._to_level @ self._n2p @ np.vstack([m, [0.0, 0.0, 1.0]]))[:2]

    def cut(self, north_m: float, east_m: float, yaw_rad: float, time_us: int | None = None, pos_sigma_m: float = 0.0) -> Patch:
        out = cv2.warpAffine(self.source, self.matrix(north_m, east_m, yaw_rad), self._size,
                             flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_CONSTANT, borderValue=self._border)
        alpha = out[..., 3]
        on = int(np.count_nonzero(alpha > 127))
        rgb = np.ascontiguousarray(out[..., :3])
        if on < self._n:
            rgb[alpha <= 127] = FILL
        return Patch(rgb, on / self._n, north_m, east_m, yaw_rad, time_us, pos_sigma_m)


def patch_at(cutter: PatchCutter, history: PoseHistory, time_us: int, max_extrapolate_s: float = 0.1) -> Patch | None:
    """The patch at the pose interpolated for a frame's timestamp; None when the pose history
    does not cover that instant (the frame must then not be paired with a patch)."""
    pose: Pose | None = history.at(time_us, max_extrapolate_s)
    if pose is None:
        return None
    return cutter.cut(pose.north_m, pose.east_m, pose.yaw_rad, time_us, pose.pos_sigma_m)
