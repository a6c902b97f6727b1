"""`offroad log dump DRIVE`: a drive's contents, one item a line, as text or JSON lines.

    offroad log dump DRIVE [--types HEARTBEAT,GPS_RAW_INT] [--source board|onboard|SYS/COMP] [--json]
    offroad log dump DRIVE --records [--kinds camera,lidar,aerial,step] [--json]
    offroad log dump DRIVE --steps [--json]

Messages are printed as pymavlink's mavlogdump.py prints a tlog (the JSON lines have its
`{"meta": ..., "data": ...}` shape, plus the sender and the board time where the message
carries it); `--records` lists the record store (frames, scans, patches, step records) and
`--steps` prints the control-step records. A cut-off drive is dumped up to its last whole
record, and a note on stderr says so.
"""

from __future__ import annotations

import array
import json
import time
from collections.abc import Callable, Iterator

from onboard.recorder.drivelog import TLOG, DriveLog
from onboard.recorder.store import KIND_AERIAL, KIND_STEP
from protocol.dialect import mavlink
from protocol.peripheral import KIND_CAMERA, KIND_LIDAR
from protocol.tlog import TlogScan, read_tlog
from tools.log.summary import board_time_us, direction

KIND_NAMES = {KIND_CAMERA: "camera", KIND_LIDAR: "lidar", KIND_STEP: "step", KIND_AERIAL: "aerial"}
KINDS_BY_NAME = {v: k for k, v in KIND_NAMES.items()}
MESSAGE_NAMES = {cls.msgname for cls in mavlink.mavlink_map.values()}


class DumpError(ValueError):
    """A bad filter (an unknown message type or record kind); the message says which."""


def parse_types(text: str | None) -> set[str] | None:
    if not text:
        return None
    names = {t.strip().upper() for t in text.split(",") if t.strip()}
    bad = sorted(names - MESSAGE_NAMES)
    if bad:
        raise DumpError(f"unknown message type(s) {', '.join(bad)} (the dialect's are MAVLink common plus OFFROAD_TRUTH)")
    return names


def parse_kinds(text: str | None) -> set[int] | None:
    if not text:
        return None
    out = set()
    for t in (t.strip().lower() for t in text.split(",") if t.strip()):
        if t not in KINDS_BY_NAME:
            raise DumpError(f"unknown record kind {t!r}: one of {', '.join(KINDS_BY_NAME)}")
        out.add(KINDS_BY_NAME[t])
    return out


def _jsonable(v):
    if isinstance(v, (bytes, bytearray)):
        return v.decode("utf-8", "replace").rstrip("\x00")
    if isinstance(v, array.array):
        return list(v)
    if isinstance(v, float) and v != v:
        return None  # NaN is not JSON
    return v


def message_dicts(log: DriveLog, types: set[str] | None, source: str | None, scan: TlogScan) -> Iterator[tuple[int, object, dict]]:
    """(unix_us, msg, mavlogdump-style dict) of every message that passes the filters."""
    path = log.folder / TLOG
    if not path.is_file():
        return
    for rec in read_tlog(path, scan):
        m = rec.msg
        if m is None:
            continue
        t = m.get_type()
        if types is not None and t not in types:
            continue
        who = direction(m)
        if source is not None and who != source:
            continue
        data = {k: _jsonable(v) for k, v in m.to_dict().items() if k != "mavpackettype"}
        meta = {"type": t, "timestamp": round(rec.unix_us * 1e-6, 6), "srcSystem": m.get_srcSystem(), "srcComponent": m.get_srcComponent(),
                "direction": who}
        bt = board_time_us(m) if who == "board" else None
        if bt is not None:
            meta["board_time_s"] = round(bt * 1e-6, 6)
        yield rec.unix_us, m, {"meta": meta, "data": data}


def _utc(unix_us: int) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(unix_us // 1_000_000)) + f".{(unix_us // 1000) % 1000:03d}"


def dump(folder: str, out: Callable[[str], None], *, types: str | None = None, source: str | None = None,
         records: bool = False, kinds: str | None = None, steps: bool = False, as_json: bool = False,
         limit: int | None = None) -> dict:
    """Write the lines through `out`; returns what was read (counts, whether the log was cut off)."""
    type_set = parse_types(types)
    kind_set = parse_kinds(kinds)
    log = DriveLog(folder)
    scan = TlogScan()
    n = 0
    try:
        if records:
            for e in log.store.entries:
                if kind_set is not None and e.kind not in kind_set:
                    continue
                if limit is not None and n >= limit:
                    break
                item = {"kind": KIND_NAMES.get(e.kind, str(e.kind)), "stream": e.stream, "seq": e.seq, "time_usec": e.time_usec,
                        "length": e.length, "offset": e.offset}
                if hasattr(e, "flags"):
                    item["flags"] = e.flags
                out(json.dumps(item) if as_json else
                    f"{e.time_usec * 1e-6:12.6f}  {item['kind']:<6} stream {e.stream}  seq {e.seq:>7}  {e.length:>7} bytes  @{e.offset}")
                n += 1
        elif steps:
            for s in log.steps():
                if limit is not None and n >= limit:
                    break
                if as_json:
                    out(json.dumps(s, separators=(",", ":")))
                else:
                    pose = s.get("pose")
                    where = f"  pose {pose[0]:.2f},{pose[1]:.2f} yaw {pose[2]:+.2f}" if pose else ""
                    plan = s.get("plan")
                    plan_s = f"  score {plan['score']:.3f}" if isinstance(plan, dict) and "score" in plan else ""
                    ev = "".join(f"  [{e.get('text') or e.get('event')}]" for e in s.get("events", ()))
                    out(f"{int(s['t_us']) * 1e-6:10.3f}  seq {s.get('seq'):>6}  {s.get('reason', '?'):<18} steer {float(s.get('steer', 0)):+.3f} "
                        f"throttle {float(s.get('throttle', 0)):.2f}{' BRAKE' if s.get('braking') else ''}  {s.get('state', '')}{where}{plan_s}{ev}")
                n += 1
        else:
            for unix_us, m, d in message_dicts(log, type_set, source, scan):
                if limit is not None and n >= limit:
                    break
                out(json.dumps(d) if as_json else f"{_utc(unix_us)} {d['meta']['direction']:<7} {m}")
                n += 1
        store = log.store.scan
        cut = []
        if "ended_unix_s" not in log.meta:
            cut.append("no ended_unix_s in meta.json")
        if scan.truncated_tail:
            cut.append(f"{TLOG} ends in a torn record")
        if store.torn_tail_bytes:
            cut.append(f"records.bin ends in a torn record ({store.torn_tail_bytes} bytes)")
        return {"lines": n, "cut_off": cut, "undecodable": scan.undecodable}
    finally:
        log.close()
