"""Estimator accuracy from a tlog that holds the emulator's ground truth (OFFROAD_TRUTH).

Pairs each LOCAL_POSITION_NED/ATTITUDE sample with the truth of the same instant and reports
horizontal position and heading errors, overall and by GPS fix type, plus the largest error in
chosen time windows (a glitch, an outage). Samples right after a pose reset (the estimator
restarts) or while collided (the vehicle stops dead, which no estimator predicts) are left out
and counted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from protocol.geo import Home, wrap_pi
from protocol.tlog import read_tlog

FIX_NAMES = {0: "no_gps", 1: "no_fix", 2: "2d", 3: "3d", 4: "dgps", 5: "rtk_float", 6: "rtk_fixed"}


@dataclass
class Series:
    t_s: list = field(default_factory=list)
    pos_err_m: list = field(default_factory=list)
    yaw_err_deg: list = field(default_factory=list)
    fix: list = field(default_factory=list)


def analyse(path: str, windows: list[tuple[float, float]] = (), settle_s: float = 3.0) -> dict:
    truth: dict[int, object] = {}
    local: dict[int, object] = {}
    att: dict[int, float] = {}
    gps_fix: list[tuple[int, int, float, float]] = []  # (time_ms, fix, lat, lon)
    home = None
    resets: list[int] = []
    last_reset = None
    for rec in read_tlog(path):
        m = rec.msg
        if m is None:
            continue
        t = m.get_type()
        if t == "OFFROAD_TRUTH":
            ms = m.time_usec // 1000
            truth[ms] = m
            if last_reset is not None and m.reset_count != last_reset:
                resets.append(ms)
            last_reset = m.reset_count
        elif t == "LOCAL_POSITION_NED":
            local[m.time_boot_ms] = m
        elif t == "ATTITUDE":
            att[m.time_boot_ms] = m.yaw
        elif t == "GPS_RAW_INT":
            gps_fix.append((m.time_usec // 1000, m.fix_type, m.lat * 1e-7, m.lon * 1e-7))
        elif t == "HOME_POSITION" and home is None:
            home = Home(m.latitude * 1e-7, m.longitude * 1e-7, m.altitude * 1e-3)
    if not truth:
        raise ValueError(f"{path} holds no OFFROAD_TRUTH: estimator accuracy needs a log from the emulator")
    gps_fix.sort()
    gps_times = np.array([g[0] for g in gps_fix]) if gps_fix else np.zeros(0)
    s = Series()
    excluded = {"settling_after_reset": 0, "collided": 0, "no_estimate": 0}
    reset_arr = np.array(resets)
    for ms, tr in sorted(truth.items()):
        lp = local.get(ms)
        if lp is None or ms not in att:
            excluded["no_estimate"] += 1
            continue
        if tr.flags & 1:
            excluded["collided"] += 1
            continue
        if len(reset_arr) and np.any((ms >= reset_arr) & (ms < reset_arr + settle_s * 1000)):
            excluded["settling_after_reset"] += 1
            continue
        i = int(np.searchsorted(gps_times, ms, side="right")) - 1
        fix = gps_fix[i][1] if i >= 0 else 0
        s.t_s.append(ms / 1000)
        s.pos_err_m.append(math.hypot(lp.x - tr.x, lp.y - tr.y))
        s.yaw_err_deg.append(math.degrees(wrap_pi(att[ms] - tr.yaw)))
        s.fix.append(fix)
    t = np.array(s.t_s)
    pe = np.array(s.pos_err_m)
    ye = np.array(s.yaw_err_deg)
    fx = np.array(s.fix)
    # The estimate against the receiver itself, at each fix's epoch: what "following the GPS" means
    # when the GPS is offset from the truth.
    lt = np.array(sorted(local))
    lx = np.array([local[k].x for k in lt])
    ly = np.array([local[k].y for k in lt])
    g_t, g_err = [], []
    if home is not None and len(lt) > 1:
        for ms, fix, lat, lon in gps_fix:
            if fix >= 3 and lt[0] <= ms <= lt[-1]:
                gn, ge_, _ = home.lla_to_ned(lat, lon)
                g_t.append(ms / 1000)
                g_err.append(math.hypot(np.interp(ms, lt, lx) - gn, np.interp(ms, lt, ly) - ge_))
    g_t, g_err = np.array(g_t), np.array(g_err)

    def stats(mask) -> dict:
        if not mask.any():
            return {"samples": 0}
        return {
            "samples": int(mask.sum()),
            "pos_rmse_m": round(float(np.sqrt(np.mean(pe[mask] ** 2))), 4),
            "pos_p99_m": round(float(np.percentile(pe[mask], 99)), 4),
            "pos_max_m": round(float(pe[mask].max()), 4),
            "heading_rmse_deg": round(float(np.sqrt(np.mean(ye[mask] ** 2))), 3),
            "heading_max_deg": round(float(np.abs(ye[mask]).max()), 3),
        }

    out = {
        "log": str(path),
        "duration_s": round(float(t[-1] - t[0]), 1) if len(t) else 0.0,
        "all": stats(np.ones(len(t), bool)),
        "by_fix": {FIX_NAMES.get(int(f), str(f)): stats(fx == f) for f in sorted(set(fx.tolist()))},
        "excluded_samples": excluded,
        "resets": len(resets),
        "windows": [],
    }
    for a, b in windows:
        m = (t >= a) & (t < b)
        w = {"start_s": a, "end_s": b, **stats(m)}
        g = g_err[(g_t >= a) & (g_t < b)] if len(g_t) else g_t
        if len(g):
            w["vs_gps_last_s_median_m"] = round(float(np.median(g[-10:])), 4)  # the window's last second
        out["windows"].append(w)
    return out
