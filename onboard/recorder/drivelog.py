"""The drive log: one directory per drive, the same from the emulator and from the vehicle.

    DRIVE/meta.json         what, where, which versions (written at start, completed at the end)
    DRIVE/telemetry.tlog    every MAVLink message, both directions (pymavlink reads it)
    DRIVE/records.bin/.idx  camera frames, Lidar scans, aerial patches and control-step records

docs/drive-log.md describes the formats. A drive killed at any instant stays readable up to
its last second: both files are flushed at least every 0.25 s, and readers stop cleanly at a
torn last record.
"""

from __future__ import annotations

import json
import os
import platform
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from onboard.recorder.store import KIND_AERIAL, KIND_STEP, StoreReader, StoreWriter
from protocol.peripheral import CAMERA_META, ENCODING_RGB8, KIND_CAMERA, KIND_LIDAR, LIDAR_META, CameraFrame, LidarScan
from protocol.tlog import TlogScan, TlogWriter, read_tlog

FORMAT = "offroad-drive-log"
FORMAT_VERSION = 1
TLOG = "telemetry.tlog"
META = "meta.json"


class DriveLogError(ValueError):
    pass


def software_versions() -> dict:
    """The versions of Python, the packages the stack runs on and offroad itself (a drive's
    meta.json, `offroad --version`)."""
    out = {"python": platform.python_version()}
    for mod in ("numpy", "onnxruntime", "pymavlink", "cv2", "filterpy"):
        try:
            out[mod] = __import__(mod).__version__
        except Exception:  # a missing optional package is simply not listed
            pass
    try:
        from importlib.metadata import version

        out["offroad"] = version("offroad")
    except Exception:
        pass
    return out


def find_drives(root: str | Path) -> list[Path]:
    """The drive logs at `root`: the folder itself when it is one, else those directly inside it
    and inside its `drives/` (where `offroad collect` writes them), sorted."""
    root = Path(root)
    if (root / META).exists():
        return [root]
    return sorted({p.parent for pattern in (f"*/{META}", f"drives/*/{META}") for p in root.glob(pattern)})


def write_json_atomic(path: Path, data: dict) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, default=str) + "\n")
    os.replace(tmp, path)


class DriveLogWriter:
    def __init__(self, folder: str | Path, meta: dict):
        self.folder = Path(folder)
        if self.folder.exists() and any(self.folder.iterdir()):
            raise DriveLogError(f"{self.folder} exists and is not empty: a drive log is never appended to")
        self.folder.mkdir(parents=True, exist_ok=True)
        self.meta = {"format": FORMAT, "version": FORMAT_VERSION, "started_unix_s": time.time(), "versions": software_versions(), **meta}
        write_json_atomic(self.folder / META, self.meta)
        self.tlog = TlogWriter(self.folder / TLOG, flush_period_s=0.25)
        self.store = StoreWriter(self.folder, flush_period_s=0.25)
        self.counts = {"telemetry": 0, "camera": 0, "lidar": 0, "aerial": 0, "steps": 0}

    def telemetry(self, unix_us: int, frame: bytes) -> None:
        self.tlog.write(unix_us, frame)
        self.counts["telemetry"] += 1

    def camera(self, f: CameraFrame, stream: int = 0) -> None:
        img = np.ascontiguousarray(f.image, dtype=np.uint8)
        self.store.append(KIND_CAMERA, stream, f.seq, f.time_usec, CAMERA_META.pack(img.shape[0], img.shape[1], 3, ENCODING_RGB8) + img.tobytes(), f.flags)
        self.counts["camera"] += 1

    def lidar(self, s: LidarScan) -> None:
        r = np.ascontiguousarray(s.ranges_m, dtype="<f4")
        meta = LIDAR_META.pack(s.angle_min_rad, s.angle_increment_rad, s.range_min_m, s.range_max_m, len(r))
        self.store.append(KIND_LIDAR, s.sensor, s.seq, s.time_usec, meta + r.tobytes(), s.flags)
        self.counts["lidar"] += 1

    def aerial(self, seq: int, time_usec: int, image: np.ndarray, flags: int = 0) -> None:
        img = np.ascontiguousarray(image, dtype=np.uint8)
        self.store.append(KIND_AERIAL, 0, seq, time_usec, CAMERA_META.pack(img.shape[0], img.shape[1], 3, ENCODING_RGB8) + img.tobytes(), flags)
        self.counts["aerial"] += 1

    def step(self, seq: int, time_usec: int, record: dict) -> None:
        self.store.append(KIND_STEP, 0, seq, time_usec, json.dumps(record, separators=(",", ":"), default=float).encode())
        self.counts["steps"] += 1

    def flush(self) -> None:
        self.tlog.flush()
        self.store.flush()

    def flush_if_due(self) -> None:
        """What a long-running writer calls while idle: what was written reaches the OS within
        the flush period even when nothing more comes (a camera that stopped, a quiet link)."""
        self.tlog.flush_if_due()
        self.store.flush_if_due()

    def close(self, summary: dict | None = None) -> None:
        self.tlog.close()
        self.store.close()
        self.meta.update({"ended_unix_s": time.time(), "counts": self.counts, **({"summary": summary} if summary else {})})
        write_json_atomic(self.folder / META, self.meta)


@dataclass
class DriveLogScan:
    tlog: TlogScan
    store_rebuilt_index: bool
    store_torn_tail_bytes: int
    store_corrupt_records: int
    closed_cleanly: bool


class DriveLog:
    """Reads a drive log, including one cut off mid-write."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        if not (self.folder / META).is_file():
            raise DriveLogError(f"{self.folder} is not a drive log (no {META})")
        try:
            self.meta = json.loads((self.folder / META).read_text())
        except (ValueError, UnicodeDecodeError) as e:  # not JSON, or not text at all
            raise DriveLogError(f"{self.folder / META} is corrupt: {e}") from e
        if not isinstance(self.meta, dict):
            raise DriveLogError(f"{self.folder / META} is corrupt: a JSON {type(self.meta).__name__}, not an object")
        if self.meta.get("format") != FORMAT:
            raise DriveLogError(f"{self.folder} holds {self.meta.get('format')!r}, not a {FORMAT}")
        self.store = StoreReader(self.folder)
        self._tlog_scan = TlogScan()

    def messages(self, types: set[str] | None = None):
        """(unix_us, msg) of every decodable telemetry message, in order."""
        path = self.folder / TLOG
        if not path.exists():
            return
        self._tlog_scan = TlogScan()
        for rec in read_tlog(path, self._tlog_scan):
            if rec.msg is not None and (types is None or rec.msg.get_type() in types):
                yield rec.unix_us, rec.msg

    def frames(self, stream: int = 0) -> list:
        return self.store.of_kind(KIND_CAMERA, stream)

    def scans(self) -> list:
        return self.store.of_kind(KIND_LIDAR)

    def aerial(self) -> list:
        return self.store.of_kind(KIND_AERIAL)

    def steps(self) -> list[dict]:
        return [json.loads(self.store.payload(e)) for e in self.store.of_kind(KIND_STEP)]

    def scan(self) -> DriveLogScan:
        for _ in self.messages(set()):
            pass
        s = self.store.scan
        return DriveLogScan(self._tlog_scan, s.rebuilt_index, s.torn_tail_bytes, s.corrupt_records, "ended_unix_s" in self.meta)

    def close(self) -> None:
        self.store.close()
