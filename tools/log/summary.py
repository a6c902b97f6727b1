"""`offroad log summary DRIVE`: what a drive log holds, as text and JSON.

Duration on the board's clock, distance, message rates per type in both directions, frames,
scans, patches and control steps with their drops, the failsafe and on-board events, control-step
statistics (reasons, brakes, planner timings), the label histogram, and where the log holds the
emulator's truth (OFFROAD_TRUTH): the true terrain shares, collisions and the episode return
with SPEC's reward (`episode_return`). A drive cut off mid-write (no `ended_unix_s` in
meta.json, torn last records) is read up to its last whole record and reported as cut off.
"""

from __future__ import annotations

import json
import math
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from onboard.recorder.drivelog import META, TLOG, DriveLog, DriveLogError
from protocol import ids
from protocol.statustext import TextJoiner
from protocol.tlog import TlogScan, read_tlog
from trainer.label import LABELS, LabelError, read_labels

SIM_CLASSES = ("smooth", "medium", "rough", "obstacle")  # the emulator's terrain classes (OFFROAD_TRUTH)
# The board's STATUSTEXT events that take the vehicle from the companion or stop it, in capitals as
# the board writes them ("proximity stop released", "failsafe cleared" are not events of their own).
BOARD_ALERTS = ("FAILSAFE", "REMOTE OVERRIDE", "PROXIMITY STOP")
TRUTH_MATCH_US = 100_000  # a step with no OFFROAD_TRUTH this close has no truth (a cut-off or gappy log)
COLLIDED = 1  # OFFROAD_TRUTH flags
IN_TALL_GRASS = 2
UNDER_CANOPY = 4
# Board messages whose own field is the boot clock (GPS_RAW_INT carries the fix epoch, which is
# older than the message; SERVO_OUTPUT_RAW wraps at 2^32 us): used for duration and event times.
_BOARD_USEC = ("HIGHRES_IMU", "OFFROAD_TRUTH", "WHEEL_DISTANCE", "ESTIMATOR_STATUS")


def direction(msg) -> str:
    """Who sent a message: `board` (component 1), `onboard` (191) or `SYS/COMP`."""
    comp = msg.get_srcComponent()
    if msg.get_srcSystem() == ids.VEHICLE_SYSTEM_ID and comp == ids.BOARD_COMPONENT_ID:
        return "board"
    if msg.get_srcSystem() == ids.VEHICLE_SYSTEM_ID and comp == ids.ONBOARD_COMPONENT_ID:
        return "onboard"
    return f"{msg.get_srcSystem()}/{comp}"


def board_time_us(msg) -> int | None:
    """The board clock a message of the board carries, or None."""
    t = msg.get_type()
    if t in _BOARD_USEC:
        return int(msg.time_usec)
    ms = getattr(msg, "time_boot_ms", None)
    return int(ms) * 1000 if ms is not None else None


@dataclass
class Truth:
    """The emulator's OFFROAD_TRUTH series, in board-time order."""

    time_us: np.ndarray
    cls: np.ndarray
    flags: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    reset_count: np.ndarray

    @property
    def collided(self) -> np.ndarray:
        return (self.flags & COLLIDED) != 0


@dataclass
class DriveData:
    """Everything the summary and the plots need from one drive, read in one pass."""

    folder: Path
    meta: dict
    log: DriveLog
    steps: list[dict]
    frames: list
    scans: list
    aerial: list
    other_streams: dict  # camera stream -> frames, for streams other than 0
    tlog_scan: TlogScan
    tlog_present: bool
    counts: dict  # direction -> Counter of message types
    board_t_us: tuple[int, int] | None  # first and last board time seen in the telemetry
    wheel: tuple[np.ndarray, np.ndarray]  # WHEEL_DISTANCE (time_us, metres)
    local: tuple[np.ndarray, np.ndarray, np.ndarray]  # LOCAL_POSITION_NED (time_us, north, east)
    truth: Truth | None
    statustext: list[tuple[int | None, str, int, str]]  # (board time, direction, severity, text)
    home: tuple[float, float] | None  # HOME_POSITION lat, lon (degrees)
    unix_us: tuple[int, int] | None  # first and last tlog timestamp
    labels: dict | None = field(default=None)

    def close(self) -> None:
        self.log.close()


def read_drive(folder: str | Path) -> DriveData:
    """Read a drive log (a cut-off one too); raises DriveLogError / StoreError with the reason."""
    log = DriveLog(folder)
    counts: dict[str, Counter] = defaultdict(Counter)
    scan = TlogScan()
    t_lo = t_hi = None
    u_lo = u_hi = None
    wheel_t, wheel_d, loc_t, loc_n, loc_e = [], [], [], [], []
    tr: list[tuple] = []
    texts: list[tuple[int | None, str, int, str]] = []
    joiner = TextJoiner()
    home = None
    path = log.folder / TLOG
    if path.exists() and not path.is_file():
        raise DriveLogError(f"{path} is not a file: the drive's telemetry cannot be read")
    if path.is_file():
        for rec in read_tlog(path, scan):
            m = rec.msg
            u_lo = rec.unix_us if u_lo is None else u_lo
            u_hi = rec.unix_us
            if m is None:
                continue
            t = m.get_type()
            who = direction(m)
            counts[who][t] += 1
            if who == "board":
                bt = board_time_us(m)
                if bt is not None:
                    t_lo = bt if t_lo is None else min(t_lo, bt)
                    t_hi = bt if t_hi is None else max(t_hi, bt)
                if t == "WHEEL_DISTANCE":
                    wheel_t.append(m.time_usec)
                    wheel_d.append(m.distance[0])
                elif t == "LOCAL_POSITION_NED":
                    loc_t.append(m.time_boot_ms * 1000)
                    loc_n.append(m.x)
                    loc_e.append(m.y)
                elif t == "OFFROAD_TRUTH":
                    tr.append((m.time_usec, m.terrain_class, m.flags, m.x, m.y, m.reset_count))
                elif t == "HOME_POSITION" and home is None:
                    home = (m.latitude * 1e-7, m.longitude * 1e-7)
            if t == "STATUSTEXT":  # whole texts, from their chunks where long
                texts += [(t_hi, who, sev, text) for sev, text in joiner.feed(who, m)]
        texts += [(t_hi, who, sev, text) for who, sev, text in joiner.flush()]
    truth = None
    if tr:
        a = sorted(tr, key=lambda r: r[0])  # stable: messages of one instant keep their order
        truth = Truth(*(np.array([r[k] for r in a]) for k in range(6)))
        truth.time_us = truth.time_us.astype(np.int64)
        truth.cls = truth.cls.astype(np.int64)
        truth.flags = truth.flags.astype(np.int64)
    frames_all = log.store.of_kind(1)
    streams = Counter(e.stream for e in frames_all if e.stream != 0)
    steps = log.steps()
    data = DriveData(
        folder=log.folder, meta=log.meta, log=log, steps=steps, frames=log.frames(), scans=log.scans(), aerial=log.aerial(),
        other_streams=dict(streams), tlog_scan=scan, tlog_present=path.is_file(), counts=dict(counts),
        board_t_us=(t_lo, t_hi) if t_lo is not None else None,
        wheel=(np.array(wheel_t, dtype=np.int64), np.array(wheel_d, dtype=np.float64)),
        local=(np.array(loc_t, dtype=np.int64), np.array(loc_n), np.array(loc_e)),
        truth=truth, statustext=texts, home=home, unix_us=(u_lo, u_hi) if u_lo is not None else None,
    )
    lab = log.folder / LABELS
    if lab.is_file():
        try:
            data.labels = read_labels(log.folder)
        except LabelError as e:  # a damaged labels file is reported, not fatal
            data.labels = {"error": str(e)}
    return data


# --- the episode return ---------------------------------------------------------------------
def step_times_us(data: DriveData) -> np.ndarray:
    """The control steps' frame times: the step records' `t_us`, else the camera frames'."""
    if data.steps:
        return np.array([int(s["t_us"]) for s in data.steps], dtype=np.int64)
    return np.array([e.time_usec for e in data.frames], dtype=np.int64)


def truth_at_steps(truth: Truth, times_us: np.ndarray, max_gap_us: int = TRUTH_MATCH_US) -> dict:
    """The emulator's truth at each step time (see `episode_return` for the rule).

    Returns `cls` (class under the vehicle, -1 where no truth), `collided` (bool), `has` (bool)
    and `dt_us` (distance to the sample the class came from)."""
    tt = truth.time_us
    n = len(times_us)
    cls = np.full(n, -1, dtype=np.int64)
    collided = np.zeros(n, dtype=bool)
    has = np.zeros(n, dtype=bool)
    dt = np.zeros(n, dtype=np.int64)
    if not len(tt):
        return {"cls": cls, "collided": collided, "has": has, "dt_us": dt}
    hit = truth.collided
    for i, t in enumerate(times_us):
        j = int(np.searchsorted(tt, t, side="right"))  # tt[j-1] <= t < tt[j]
        before = j - 1 if j > 0 else None  # the newest sample at or before t (the last of equal times)
        after = j if j < len(tt) else None
        # The nearest sample, unless it is after t and already says collided: a collision that
        # has not happened at the frame's instant.
        near = before
        if after is not None and (before is None or tt[after] - t < t - tt[before]) and not hit[after]:
            near = after
        if near is None:
            near = after
        gap = abs(int(tt[near]) - int(t))
        if gap > max_gap_us:
            continue
        has[i] = True
        dt[i] = gap
        collided[i] = bool(hit[before]) if before is not None else False
        cls[i] = int(truth.cls[near])
    return {"cls": cls, "collided": collided, "has": has, "dt_us": dt}


def episode_return(log, num_classes: int) -> dict:
    """SPEC's episode return of a drive, from the emulator's truth in its telemetry.

    Steps: one per control step, i.e. per step record in the log's order (a log without step
    records: per camera frame of stream 0), each at its frame's board time `t`.
    Truth at a step, from the OFFROAD_TRUTH samples (the emulator sends one every 1/30 s, one
    at each control-step boundary (the instant its frame is taken), and one at the instant of every collision,
    reset and brake change):
      - collided: the newest sample at or before `t` has the COLLIDED flag (exact, because a
        collision always sends a sample at its instant);
      - class: `terrain_class` of the sample nearest to `t` (ties: the earlier one), except a
        later sample that already says collided (the collision comes after the frame): then the
        newest sample at or before `t`. An emulator class >= C-1 counts as C-1.
      - y = C-1 (the obstacle class) when collided, else the class.
    A step with no sample within 0.1 s has no truth: it is not counted (`steps_without_truth`).
    Reward r = C - 1 - y. The return is the sum of r over the steps in order, from the first
    through the first step that is collided (included, with r = 0), or through the last step
    when the drive never collides. When the on-board computer drove (some step records say
    `state: engaged`), only those steps count: the episode starts when the policy drives, not
    while the daemon warms up and engages the board (what `offroad eval` counts too).

    `log`: a DriveLog, a DriveData (read_drive) or a drive folder. Raises ValueError when the
    log holds no OFFROAD_TRUTH (not from the emulator) or num_classes < 2.
    """
    if num_classes < 2:
        raise ValueError(f"num_classes must be at least 2, not {num_classes}")
    own = not isinstance(log, DriveData)
    data = read_drive(log.folder if isinstance(log, DriveLog) else log) if own else log
    try:
        if data.truth is None:
            raise ValueError(f"{data.folder} holds no OFFROAD_TRUTH: the return needs a drive from the emulator")
        times = step_times_us(data)
        at = truth_at_steps(data.truth, times)
        c_obs = num_classes - 1
        y = np.where(at["collided"], c_obs, np.minimum(at["cls"], c_obs))
        total, counted, first = 0, 0, None
        counts = [0] * num_classes
        engaged = [s.get("state") == "engaged" for s in data.steps] if data.steps else []
        policy_only = any(engaged)
        for i in range(len(times)):
            if not at["has"][i] or (policy_only and not engaged[i]):
                continue
            total += c_obs - int(y[i])
            counts[int(y[i])] += 1
            counted += 1
            if at["collided"][i]:
                first = i
                break
        t0 = int(times[0]) if len(times) else 0
        return {
            "return": int(total),
            "num_classes": num_classes,
            "steps_counted": counted,
            "steps_total": int(len(times)),
            "steps_without_truth": int(np.sum(~at["has"][: (first + 1) if first is not None else len(times)])),
            "max_return": c_obs * counted,
            "collided": first is not None,
            "collision_step": first,
            "collision_time_s": round((int(times[first]) - t0) * 1e-6, 3) if first is not None else None,
            "class_counts": counts,
            "truth_max_dt_ms": round(float(at["dt_us"][at["has"]].max()) * 1e-3, 2) if at["has"].any() else None,
            "step_source": "step records" if data.steps else "camera frames",
        }
    finally:
        if own:
            data.close()


# --- the summary ----------------------------------------------------------------------------
def seq_stride(d: np.ndarray) -> int:
    """The usual step between recorded sequence numbers: 1, or 5 for one frame a control step
    from a 30 Hz camera (its frames between the steps are not recorded, not lost)."""
    pos = d[d > 0]
    return max(1, int(round(float(np.median(pos))))) if len(pos) else 1


def _seq_stats(entries: list) -> dict:
    seqs = np.array([e.seq for e in entries], dtype=np.int64)
    out = {"count": int(len(seqs))}
    if len(seqs):
        d = np.diff(seqs)
        stride = seq_stride(d)
        late = d > 1.5 * stride  # a record lost between: more than one stride on
        out.update({"first_seq": int(seqs[0]), "last_seq": int(seqs[-1]),
                    "dropped": int(np.sum(np.rint(d[late] / stride) - 1)), "gaps": int(np.sum(late)), "out_of_order": int(np.sum(d < 1))})
        if stride > 1:
            out["seq_stride"] = stride
        t = np.array([e.time_usec for e in entries], dtype=np.int64)
        if len(t) > 1 and t[-1] > t[0]:
            out["rate_hz"] = round((len(t) - 1) / ((t[-1] - t[0]) * 1e-6), 2)
    return out


def _pct(values, q: float) -> float:
    return round(float(np.percentile(np.asarray(values, dtype=np.float64), q)), 3)


def _distance(data: DriveData) -> tuple[float | None, str]:
    wt, wd = data.wheel
    if len(wd) >= 2:
        d = np.diff(wd)
        return float(np.sum(d[d > 0])), "WHEEL_DISTANCE"  # robust to an odometer restart
    lt, ln, le = data.local
    if len(lt) >= 2:
        hop = np.hypot(np.diff(ln), np.diff(le))
        return float(np.sum(hop[hop < 1.0])), "LOCAL_POSITION_NED"  # a jump is a reset, not driving
    poses = [s["pose"] for s in data.steps if "pose" in s]
    if len(poses) >= 2:
        p = np.array(poses)[:, :2]
        hop = np.hypot(*np.diff(p, axis=0).T)
        return float(np.sum(hop[hop < 2.0])), "step poses"
    return None, "none"


def class_names_for(data: DriveData, num_classes: int | None = None) -> list[str]:
    model = data.meta.get("model") or {}
    if isinstance(model, dict) and model.get("classes"):
        names = [str(c) for c in model["classes"]]
    elif data.labels and "classes" in data.labels:
        names = [str(c) for c in data.labels["classes"]]
    else:
        names = list(SIM_CLASSES)
    if num_classes is not None and num_classes != len(names):
        names = (names + [f"class{i}" for i in range(len(names), num_classes)])[:num_classes]
    return names


def cut_off_reasons(data: DriveData) -> list[str]:
    why = []
    if "ended_unix_s" not in data.meta:
        why.append(f"no ended_unix_s in {META}")
    if data.meta.get("recorder_failed"):  # closed, but the recording stopped before the end
        why.append(f"the recorder stopped: {data.meta['recorder_failed']} ({data.meta.get('dropped_records', 0)} records dropped)")
    if data.tlog_scan.truncated_tail:
        why.append(f"{TLOG} ends in a torn record")
    if not data.tlog_present:
        why.append(f"no {TLOG}")
    s = data.log.store.scan
    if s.torn_tail_bytes:
        why.append(f"records.bin ends in a torn record ({s.torn_tail_bytes} bytes)")
    return why


def summarise(data: DriveData, num_classes: int | None = None) -> dict:
    """The summary of a drive read by read_drive, as a JSON-able dict."""
    meta = data.meta
    names = class_names_for(data, num_classes)
    c = len(names)
    rec_t = [e.time_usec for e in data.log.store.entries]
    lo = [v for v in ((data.board_t_us or (None, None))[0], min(rec_t) if rec_t else None) if v is not None]
    hi = [v for v in ((data.board_t_us or (None, None))[1], max(rec_t) if rec_t else None) if v is not None]
    duration = (max(hi) - min(lo)) * 1e-6 if lo and hi else None
    dist, dist_src = _distance(data)
    s = data.log.store.scan
    why = cut_off_reasons(data)
    out: dict = {
        "drive": str(data.folder),
        "source": meta.get("source"), "world": meta.get("world"), "seed": meta.get("seed"), "episode": meta.get("episode"),
        "policy": meta.get("policy") or ((meta.get("model") or {}).get("variant") if isinstance(meta.get("model"), dict) else None),
        "complete": "ended_unix_s" in meta,
        "cut_off": bool(why),
        "cut_off_reasons": why,
        "started_unix_s": meta.get("started_unix_s"),
        "ended_unix_s": meta.get("ended_unix_s"),
        "board_time_s": [round(min(lo) * 1e-6, 3), round(max(hi) * 1e-6, 3)] if lo and hi else None,
        "duration_s": round(duration, 3) if duration is not None else None,
        "distance_m": round(dist, 2) if dist is not None else None,
        "distance_source": dist_src,
    }
    # Rates over the telemetry's own span: a cut-off tlog can end before the records do.
    span = (data.board_t_us[1] - data.board_t_us[0]) * 1e-6 if data.board_t_us else duration
    dur = span if span and span > 0 else None
    msgs: dict = {}
    for who in sorted(data.counts, key=lambda w: (w != "board", w != "onboard", w)):
        cnt = data.counts[who]
        msgs[who] = {t: {"count": n, "rate_hz": round(n / dur, 2) if dur else None} for t, n in sorted(cnt.items())}
    out["telemetry"] = {
        "messages": sum(sum(v.values()) for v in data.counts.values()),
        "board_time_span_s": round(span, 3) if span is not None else None,
        "records": data.tlog_scan.records, "undecodable": data.tlog_scan.undecodable,
        "truncated_tail": data.tlog_scan.truncated_tail, "resyncs": data.tlog_scan.resyncs,
        "by_direction": msgs,
    }
    out["records"] = {
        "frames": _seq_stats(data.frames), "scans": _seq_stats(data.scans),
        "aerial_patches": len(data.aerial), "steps": len(data.steps),
        # flags bit 0 of a patch: partly off the map (an index that carries the flags)
        "aerial_partly_off_map": sum(1 for e in data.aerial if getattr(e, "flags", 0) & 1),
        "other_camera_streams": data.other_streams,
        "store": {"records": s.records, "index_rebuilt": s.rebuilt_index, "torn_tail_bytes": s.torn_tail_bytes,
                  "corrupt_records": s.corrupt_records},
    }
    if meta.get("counts"):
        out["records"]["counts_in_meta"] = meta["counts"]
    out["events"] = _events(data)
    out["steps"] = _step_stats(data)
    out["labels"] = _label_stats(data, names)
    if data.truth is not None:
        out["truth"] = _truth_stats(data, c)
    return out


def _events(data: DriveData) -> dict:
    board_alerts, board_other, obc = [], [], []
    for t, who, sev, text in data.statustext:
        item = {"board_time_s": round(t * 1e-6, 3) if t is not None else None, "severity": sev, "text": text}
        if who == "board":
            (board_alerts if any(k in text for k in BOARD_ALERTS) else board_other).append(item)
        elif who == "onboard" and text.startswith("OBC:"):
            obc.append(item)
    step_events = Counter()
    step_list = []
    for st in data.steps:
        for e in st.get("events", ()):
            step_events[e.get("event", "?")] += 1
            step_list.append({"seq": st.get("seq"), "t_s": round(int(st["t_us"]) * 1e-6, 3), "event": e.get("event"),
                              "text": e.get("text")})
    return {
        "failsafe_counts": {k: sum(1 for e in board_alerts if k in e["text"]) for k in BOARD_ALERTS},
        "board_alerts": board_alerts,
        "board_statustext": board_other,
        "onboard_statustext": obc,
        "step_event_counts": dict(step_events.most_common()),
        "step_events": step_list,
    }


def _step_stats(data: DriveData) -> dict:
    steps = data.steps
    if not steps:
        return {"count": 0}
    reasons = Counter(str(s.get("reason")) for s in steps)
    states = Counter(str(s.get("state")) for s in steps)
    braking = sum(1 for s in steps if s.get("braking"))
    # A record-only or shadow step commands nothing (the remote drives): its "braking" is not a
    # brake sent.
    brakes = sum(1 for s in steps if s.get("braking") and s.get("reason") != "record_only" and s.get("state") != "record_only")
    out: dict = {"count": len(steps), "reasons": dict(reasons.most_common()), "states": dict(states.most_common()),
                 "brake_steps": brakes, "braking_flag_steps": braking, "record_only_steps": reasons.get("record_only", 0)}
    seqs = np.array([int(s.get("seq", -1)) for s in steps])
    if len(seqs) > 1:
        d = np.diff(seqs)
        out["seq_gaps"] = int(np.sum(d > 1.5 * seq_stride(d)))
    cover = [s["aerial_coverage"] for s in steps if "aerial_coverage" in s]
    if cover:
        out["aerial_partial_steps"] = int(sum(1 for v in cover if v < 1.0))
    plans = [s["plan"] for s in steps if isinstance(s.get("plan"), dict)]
    if plans:
        timings: dict[str, list] = defaultdict(list)
        for p in plans:
            for k, v in (p.get("timings_ms") or {}).items():
                if isinstance(v, (int, float)) and math.isfinite(v):
                    timings[k].append(float(v))
        scores = [float(p["score"]) for p in plans if isinstance(p.get("score"), (int, float))]
        out["planner"] = {
            "plan_steps": len(plans),
            "k": sorted({int(p["k"]) for p in plans if "k" in p}),
            "timings_ms": {k: {"median": _pct(v, 50), "p99": _pct(v, 99), "max": round(max(v), 3), "n": len(v)}
                           for k, v in sorted(timings.items())},
            "best_score": {"median": _pct(scores, 50), "min": round(min(scores), 4), "max": round(max(scores), 4)} if scores else None,
            "steer_abs_mean": round(float(np.mean([abs(float(p.get("action", 0.0))) for p in plans])), 4),
        }
    return out


def _label_stats(data: DriveData, names: list[str]) -> dict | None:
    lab = data.labels
    if lab is None:
        return None
    if "error" in lab:
        return {"error": lab["error"]}
    label = np.asarray(lab.get("label", np.zeros(0)), dtype=np.int64)
    lnames = [str(c) for c in lab["classes"]] if "classes" in lab else names
    out = {"samples": int(len(label)), "classes": lnames,
           "histogram": {n: int(np.sum(label == i)) for i, n in enumerate(lnames)} | {"unknown": int(np.sum(label < 0))}}
    fi = np.asarray(lab.get("frame_index", np.zeros(0)), dtype=np.int64)
    if len(fi) and fi.max() >= len(data.frames):
        out["beyond_log"] = int(np.sum(fi >= len(data.frames)))  # labelled before the log was cut
    if "truth" in lab and len(label):
        tr = np.asarray(lab["truth"], dtype=np.int64)
        known = (label >= 0) & (label < len(lnames) - 1) & (tr < len(lnames) - 1)
        if known.any():
            out["terrain_agreement_with_truth"] = round(float(np.mean(label[known] == tr[known])), 4)
    return out


def _truth_stats(data: DriveData, num_classes: int) -> dict:
    tr = data.truth
    hit = tr.collided
    rises = int(np.sum(hit[1:] & ~hit[:-1]) + (1 if len(hit) and hit[0] else 0))
    resets = int(np.sum(np.diff(tr.reset_count.astype(np.int64)) != 0)) if len(tr.reset_count) > 1 else 0
    same = np.diff(tr.reset_count.astype(np.int64)) == 0
    hop = np.hypot(np.diff(tr.north_m), np.diff(tr.east_m))
    times = step_times_us(data)
    at = truth_at_steps(tr, times)
    k = at["has"]
    y = np.where(at["collided"], len(SIM_CLASSES) - 1, at["cls"])[k]
    # Grass and canopy at the steps, from the sample the class came from.
    flags = []
    for t in times[k]:
        j = int(np.clip(np.searchsorted(tr.time_us, t), 0, len(tr.time_us) - 1))
        if j > 0 and abs(int(tr.time_us[j - 1]) - int(t)) <= abs(int(tr.time_us[j]) - int(t)):
            j -= 1
        flags.append(int(tr.flags[j]))
    flags = np.array(flags, dtype=np.int64)
    out = {
        "samples": int(len(tr.time_us)),
        "collisions": rises,
        "resets": resets,
        "true_distance_m": round(float(np.sum(hop[same])), 2) if len(hop) else 0.0,
        "steps_with_truth": int(k.sum()),
        "step_class_shares": {n: round(float(np.mean(y == i)), 4) if len(y) else None for i, n in enumerate(SIM_CLASSES)},
        "step_in_tall_grass": round(float(np.mean((flags & IN_TALL_GRASS) != 0)), 4) if len(flags) else None,
        "step_under_canopy": round(float(np.mean((flags & UNDER_CANOPY) != 0)), 4) if len(flags) else None,
        "collided_steps": int(np.sum(at["collided"])),
    }
    out["episode"] = episode_return(data, num_classes)
    return out


# --- text ---------------------------------------------------------------------------------
def _rates_line(types: dict, top: int = 0) -> str:
    items = sorted(types.items(), key=lambda kv: -kv[1]["count"])
    parts = [f"{t} {v['rate_hz']:g}/s" if v["rate_hz"] is not None else f"{t} x{v['count']}" for t, v in items]
    return ", ".join(parts)


def render_text(s: dict, max_events: int = 12) -> str:
    L = []
    head = ", ".join(f"{k} {s[k]}" for k in ("source", "world", "seed", "episode", "policy") if s.get(k) is not None)
    L.append(f"drive {s['drive']}" + (f"  ({head})" if head else ""))
    if s["cut_off"]:
        L.append("CUT OFF: " + "; ".join(s["cut_off_reasons"]) + " -- read up to the last whole record")
    else:
        L.append("complete (closed cleanly)")
    bt = s.get("board_time_s")
    dur = f"{s['duration_s']:.1f} s of board time ({bt[0]:.1f} .. {bt[1]:.1f} s)" if s.get("duration_s") is not None else "unknown (no board time)"
    dist = f"{s['distance_m']:.1f} m ({s['distance_source']})" if s.get("distance_m") is not None else "unknown"
    L.append(f"duration {dur}; distance {dist}")
    r = s["records"]
    f, sc = r["frames"], r["scans"]

    def seq(x: dict, what: str) -> str:
        if not x["count"]:
            return f"0 {what}"
        extra = f", {x['rate_hz']:g}/s" if "rate_hz" in x else ""
        return f"{x['count']} {what} (seq {x['first_seq']}..{x['last_seq']}, {x['dropped']} dropped in {x['gaps']} gaps{extra})"

    L.append(f"records: {seq(f, 'frames')}; {seq(sc, 'scans')}; {r['aerial_patches']} aerial patches; {r['steps']} steps")
    st = r["store"]
    if st["index_rebuilt"] or st["torn_tail_bytes"] or st["corrupt_records"]:
        L.append(f"  store: index rebuilt {st['index_rebuilt']}, torn tail {st['torn_tail_bytes']} bytes, "
                 f"{st['corrupt_records']} corrupt records skipped")
    tl = s["telemetry"]
    L.append(f"telemetry: {tl['messages']} messages ({tl['undecodable']} undecodable, "
             f"{'torn last record' if tl['truncated_tail'] else 'whole'}, {tl['resyncs']} resyncs)")
    for who, types in tl["by_direction"].items():
        n = sum(v["count"] for v in types.values())
        label = {"board": "board (1/1) ->", "onboard": "on-board computer (1/191) ->"}.get(who, f"{who} ->")
        L.append(f"  {label} {n}: {_rates_line(types)}")
    ev = s["events"]
    fc = ", ".join(f"{k} {v}" for k, v in ev["failsafe_counts"].items())
    L.append(f"failsafe events (board): {fc}")
    for e in ev["board_alerts"][:max_events]:
        L.append(f"  {e['board_time_s']} s  {e['text']}")
    if ev["board_statustext"]:
        L.append(f"other board STATUSTEXT: {len(ev['board_statustext'])}")
        for e in ev["board_statustext"][:max_events]:
            L.append(f"  {e['board_time_s']} s  {e['text']}")
        if len(ev["board_statustext"]) > max_events:
            L.append(f"  ... {len(ev['board_statustext']) - max_events} more (see --json)")
    if ev["onboard_statustext"]:
        L.append(f"on-board computer events: {len(ev['onboard_statustext'])} OBC STATUSTEXT; step events "
                 + ", ".join(f"{k} {v}" for k, v in ev["step_event_counts"].items()))
        for e in ev["onboard_statustext"][:max_events]:
            L.append(f"  {e['board_time_s']} s  {e['text']}")
        if len(ev["onboard_statustext"]) > max_events:
            L.append(f"  ... {len(ev['onboard_statustext']) - max_events} more (see --json)")
    sp = s["steps"]
    if sp["count"]:
        L.append(f"control steps: {sp['count']}; reasons " + ", ".join(f"{k} {v}" for k, v in sp["reasons"].items())
                 + f"; brake steps {sp['brake_steps']}" + (f" (record only: {sp['record_only_steps']})" if sp["record_only_steps"] else ""))
        pl = sp.get("planner")
        if pl:
            tm = pl["timings_ms"].get("total_ms")
            tms = f", total {tm['median']:.2f} ms median / {tm['p99']:.2f} ms p99" if tm else ""
            inf = pl["timings_ms"].get("infer_ms")
            tms += f", infer {inf['median']:.2f} / {inf['p99']:.2f} ms" if inf else ""
            L.append(f"  planner: {pl['plan_steps']} plans, K {pl['k']}{tms}")
    lb = s.get("labels")
    if lb:
        if "error" in lb:
            L.append(f"labels: {lb['error']}")
        else:
            L.append(f"labels: {lb['samples']} samples: " + ", ".join(f"{k} {v}" for k, v in lb["histogram"].items())
                     + (f"; agreement with truth {lb['terrain_agreement_with_truth']:.1%}" if "terrain_agreement_with_truth" in lb else "")
                     + (f"; {lb['beyond_log']} refer to frames past the log's end" if lb.get("beyond_log") else ""))
    tr = s.get("truth")
    if tr:
        shares = ", ".join(f"{k} {v:.1%}" for k, v in tr["step_class_shares"].items() if v is not None)
        L.append(f"truth (emulator): steps by true class {shares}; {tr['collisions']} collisions, {tr['resets']} resets, "
                 f"true distance {tr['true_distance_m']:.1f} m")
        ep = tr["episode"]
        end = (f"stopped at the first collision (step {ep['collision_step']}, {ep['collision_time_s']} s)" if ep["collided"]
               else "no collision")
        L.append(f"  episode return {ep['return']} over {ep['steps_counted']} of {ep['steps_total']} steps "
                 f"(at most {ep['max_return']}, C = {ep['num_classes']}); {end}")
    return "\n".join(L)


def main_summary(folder: str, json_path: str | None, num_classes: int | None) -> int:
    data = read_drive(folder)
    try:
        s = summarise(data, num_classes)
    finally:
        data.close()
    print(render_text(s))
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(s, indent=2, default=float) + "\n")
    return 0
