"""Injected faults: GPS glitches, persistent offsets and outages, at chosen simulated times.

Command-line form (repeatable `--fault`), times in seconds of simulated time:
    gps-glitch:at=60,for=3,north=10,east=0     position jump that ends
    gps-offset:at=120,north=3,east=-2          position offset that stays
    gps-loss:at=200,for=20                     no fix at all
    gps-velocity:at=90,for=2,north=0,east=2    velocity error (m/s) while the positions stay right
    rtcm-loss:at=300,for=30                    base-station corrections stop
"""

from __future__ import annotations

import math
from dataclasses import dataclass

KINDS = ("gps-glitch", "gps-offset", "gps-loss", "rtcm-loss", "gps-velocity")


class FaultSpecError(ValueError):
    pass


@dataclass(frozen=True)
class Fault:
    kind: str
    at_s: float
    for_s: float = float("inf")
    north_m: float = 0.0  # m, or m/s for gps-velocity
    east_m: float = 0.0

    def active(self, t_s: float) -> bool:
        return self.at_s <= t_s < self.at_s + self.for_s


def parse_fault(text: str) -> Fault:
    kind, _, rest = text.partition(":")
    if kind not in KINDS:
        raise FaultSpecError(f"unknown fault {kind!r}: use one of {', '.join(KINDS)}")
    vals: dict[str, float] = {}
    for item in filter(None, rest.split(",")):
        k, sep, v = item.partition("=")
        if not sep or k not in ("at", "for", "north", "east"):
            raise FaultSpecError(f"fault {text!r}: expected at=S, for=S, north=M, east=M")
        try:
            vals[k] = float(v)
        except ValueError as e:
            raise FaultSpecError(f"fault {text!r}: {k} must be a number") from e
    if "at" not in vals:
        raise FaultSpecError(f"fault {text!r}: needs at=SECONDS")
    if not all(math.isfinite(v) for v in vals.values()) or vals["at"] < 0 or vals.get("for", 1.0) <= 0:
        raise FaultSpecError(f"fault {text!r}: at= must be 0 or more, for= more than 0, all finite")
    if kind in ("gps-glitch", "gps-velocity") and "for" not in vals:
        raise FaultSpecError(f"fault {text!r}: a glitch needs for=SECONDS (use gps-offset for one that stays)")
    return Fault(kind, vals["at"], vals.get("for", float("inf")), vals.get("north", 0.0), vals.get("east", 0.0))


@dataclass
class Faults:
    faults: tuple[Fault, ...] = ()

    def gps_offset(self, t_s: float) -> tuple[float, float]:
        dn = de = 0.0
        for f in self.faults:
            if f.kind in ("gps-glitch", "gps-offset") and f.active(t_s):
                dn += f.north_m
                de += f.east_m
        return dn, de

    def gps_velocity_error(self, t_s: float) -> tuple[float, float]:
        dn = de = 0.0
        for f in self.faults:
            if f.kind == "gps-velocity" and f.active(t_s):
                dn += f.north_m
                de += f.east_m
        return dn, de

    def gps_lost(self, t_s: float) -> bool:
        return any(f.kind == "gps-loss" and f.active(t_s) for f in self.faults)

    def rtcm_lost(self, t_s: float) -> bool:
        return any(f.kind == "rtcm-loss" and f.active(t_s) for f in self.faults)
