"""Local NED frame <-> WGS84 latitude/longitude around a home point.

A local tangent plane with WGS84 radii of curvature at the home latitude: for the few hundred
metres a world spans the error is far below a millimetre, and both sides of every link use this
same conversion, so it is part of the contract (SPEC: Frames).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

WGS84_A_M = 6378137.0
WGS84_E2 = 6.69437999014e-3


@dataclass(frozen=True)
class Home:
    lat_deg: float
    lon_deg: float
    alt_m: float = 0.0

    def radii_m(self) -> tuple[float, float]:
        """Meridian (north) and prime-vertical (east) radii of curvature at the home latitude."""
        s = math.sin(math.radians(self.lat_deg))
        w = math.sqrt(1.0 - WGS84_E2 * s * s)
        meridian = WGS84_A_M * (1.0 - WGS84_E2) / (w * w * w)
        prime = WGS84_A_M / w
        return meridian, prime

    def ned_to_lla(self, north_m: float, east_m: float, down_m: float = 0.0) -> tuple[float, float, float]:
        rm, rn = self.radii_m()
        lat = self.lat_deg + math.degrees(north_m / rm)
        lon = self.lon_deg + math.degrees(east_m / (rn * math.cos(math.radians(self.lat_deg))))
        return lat, lon, self.alt_m - down_m

    def lla_to_ned(self, lat_deg: float, lon_deg: float, alt_m: float | None = None) -> tuple[float, float, float]:
        rm, rn = self.radii_m()
        north = math.radians(lat_deg - self.lat_deg) * rm
        east = math.radians(lon_deg - self.lon_deg) * rn * math.cos(math.radians(self.lat_deg))
        down = 0.0 if alt_m is None else self.alt_m - alt_m
        return north, east, down


def wrap_pi(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi
