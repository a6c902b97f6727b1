"""The drive log: one directory per drive, the same from the emulator and from the vehicle.

    DRIVE/meta.json         what, where, which versions (written at start, completed at the end)
    DRIVE/telemetry.tlog    every MAVLink message, both directions (pymavlink reads it)
    DRIVE/records.bin/.idx  camera frames, Lidar scans, aerial patches and control-step records

docs/drive-log.md describes the formats. A drive killed at any instant stays readable up to
its last second: both files are flushed at least every 0.25 s, and readers stop cleanly at a
torn last record. Against a power cut a thread fsyncs the files every second (the OS alone may
hold tens of seconds back). A full disk or a failing card stops the recording, never the
caller (DriveLogWriter.failed).
"""

from __future__ import annotations

import errno
import json
import os
import platform
import secrets
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import numpy as np

from onboard.recorder.store import KIND_AERIAL, KIND_STEP, StoreReader, StoreWriter
from protocol.peripheral import CAMERA_META, ENCODING_RGB8, KIND_CAMERA, KIND_LIDAR, LIDAR_META, CameraFrame, LidarScan
from protocol.tlog import TlogScan, TlogWriter, read_tlog

FORMAT = "offroad-drive-log"
FORMAT_VERSION = 1
TLOG = "telemetry.tlog"
META = "meta.json"
FLUSH_PERIOD_S = 0.25  # Python's buffers to the OS: what a killed process keeps
FSYNC_PERIOD_S = 1.0  # the OS's cache to the disk: what a power cut keeps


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


def fsync_dir(folder: Path) -> None:
    """A new or renamed file survives a power cut only once its directory entry is on disk too."""
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    except OSError as e:
        if e.errno != errno.EINVAL:  # a file system that cannot sync a directory (some FUSE, 9p) syncs it by itself
            raise
    finally:
        os.close(fd)


def atomic_write(path: Path, write: Callable[[BinaryIO], object], fsync: bool = True) -> None:
    """Replace `path` whole or not at all: `write` fills a temporary file of its own in the same
    folder, which is renamed over it, so a kill at any instant leaves the old file or the new one,
    and two processes writing the same file at once each rename a whole one. With `fsync` the new
    contents and the rename are on the disk when it returns (a power cut leaves one or the other)."""
    path = Path(path)
    while True:  # mkstemp's unique name, but the umask's permissions (mkstemp's are private), no chmod
        tmp = path.parent / f".{path.name}.{secrets.token_hex(6)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            break
        except FileExistsError:
            continue
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            if fsync:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)  # a full disk leaves no half-written temporary behind
        raise
    if fsync:
        fsync_dir(path.parent)


def write_json_atomic(path: Path, data: dict, fsync: bool = False) -> None:
    """`data` as indented JSON, through atomic_write."""
    text = json.dumps(data, indent=2, default=str) + "\n"
    atomic_write(path, lambda f: f.write(text.encode()), fsync)


class DriveLogWriter:
    """Writes one drive log from a realtime loop.

    Durability: the caller's writes and flush_if_due() flush the files to the OS at least every
    0.25 s (a killed process loses nothing older), and a daemon thread fsyncs them every
    `fsync_period_s` (a power cut loses about the last 1.25 s). fsync can take tens of
    milliseconds on an SD card: it never runs on the caller's thread. None: fsync only at close.

    Write errors: an OSError from any write, flush or fsync (a full disk, a failing card) never
    reaches the caller. The first one is kept in `failed`, a one-line reason ("No space left on
    device writing camera frame"); from then on every record is dropped, counted in
    `dropped_records`, and what reached the disk before stays readable. The caller checks
    `failed` (the pilot brakes). close() never raises: it still writes what the disk takes (the
    buffered records, meta.json with `recorder_failed`). Only the constructor raises.
    """

    def __init__(self, folder: str | Path, meta: dict, fsync_period_s: float | None = FSYNC_PERIOD_S):
        self.folder = Path(folder)
        if self.folder.exists() and any(self.folder.iterdir()):
            raise DriveLogError(f"{self.folder} exists and is not empty: a drive log is never appended to")
        self.folder.mkdir(parents=True, exist_ok=True)
        self.meta = {"format": FORMAT, "version": FORMAT_VERSION, "started_unix_s": time.time(), "versions": software_versions(), **meta}
        write_json_atomic(self.folder / META, self.meta, fsync=True)  # without meta.json no drive is readable
        self.tlog = TlogWriter(self.folder / TLOG, flush_period_s=FLUSH_PERIOD_S)
        self.store = StoreWriter(self.folder, flush_period_s=FLUSH_PERIOD_S)
        fsync_dir(self.folder)  # the files' entries
        fsync_dir(self.folder.parent)  # the drive folder's own
        self.counts = {"telemetry": 0, "camera": 0, "lidar": 0, "aerial": 0, "steps": 0}
        self.failed: str | None = None
        self.dropped_records = 0
        self._fail_lock = threading.Lock()  # the caller's thread and the fsync thread both fail
        self._closed = False
        self.fsync_period_s = fsync_period_s
        self._fds = (*self.store.filenos(), self.tlog.fileno())
        self._stop = threading.Event()
        self._syncer: threading.Thread | None = None
        if fsync_period_s is not None:
            self._syncer = threading.Thread(target=self._sync_loop, args=(fsync_period_s,), name="drive-log-fsync", daemon=True)
            self._syncer.start()

    def telemetry(self, unix_us: int, frame: bytes) -> None:
        if self._dropping():
            return
        with self._guard("writing telemetry"):
            self.tlog.write(unix_us, frame)
            self.counts["telemetry"] += 1

    def camera(self, f: CameraFrame, stream: int = 0) -> None:
        if self._dropping():
            return
        img = np.ascontiguousarray(f.image, dtype=np.uint8)
        with self._guard("writing camera frame"):
            self.store.append(KIND_CAMERA, stream, f.seq, f.time_usec, CAMERA_META.pack(img.shape[0], img.shape[1], 3, ENCODING_RGB8) + img.tobytes(), f.flags)
            self.counts["camera"] += 1

    def lidar(self, s: LidarScan) -> None:
        if self._dropping():
            return
        r = np.ascontiguousarray(s.ranges_m, dtype="<f4")
        meta = LIDAR_META.pack(s.angle_min_rad, s.angle_increment_rad, s.range_min_m, s.range_max_m, len(r))
        with self._guard("writing Lidar scan"):
            self.store.append(KIND_LIDAR, s.sensor, s.seq, s.time_usec, meta + r.tobytes(), s.flags)
            self.counts["lidar"] += 1

    def aerial(self, seq: int, time_usec: int, image: np.ndarray, flags: int = 0) -> None:
        if self._dropping():
            return
        img = np.ascontiguousarray(image, dtype=np.uint8)
        with self._guard("writing aerial patch"):
            self.store.append(KIND_AERIAL, 0, seq, time_usec, CAMERA_META.pack(img.shape[0], img.shape[1], 3, ENCODING_RGB8) + img.tobytes(), flags)
            self.counts["aerial"] += 1

    def step(self, seq: int, time_usec: int, record: dict) -> None:
        if self._dropping():
            return
        payload = json.dumps(record, separators=(",", ":"), default=float).encode()
        with self._guard("writing step record"):
            self.store.append(KIND_STEP, 0, seq, time_usec, payload)
            self.counts["steps"] += 1

    def flush(self) -> None:
        if self.failed is None:
            with self._guard("flushing the drive log", record=False):
                self.tlog.flush()
                self.store.flush()

    def flush_if_due(self) -> None:
        """What a long-running writer calls while idle: what was written reaches the OS within
        the flush period even when nothing more comes (a camera that stopped, a quiet link)."""
        if self.failed is None:
            with self._guard("flushing the drive log", record=False):
                self.tlog.flush_if_due()
                self.store.flush_if_due()

    def close(self, summary: dict | None = None) -> None:
        """Stop the fsync thread, flush, fsync and close the files and complete meta.json. Never
        raises; after a failure it still writes what the disk takes."""
        if self._closed:
            return
        self._closed = True
        if self._syncer is not None:
            self._stop.set()
            self._syncer.join()  # before the files close: no fsync of a closed (or reused) descriptor
        with self._guard("closing the telemetry log", record=False):
            try:
                self.tlog.flush(fsync=True)
            finally:
                self.tlog.close()
        with self._guard("closing the records", record=False):
            self.store.close()
        self.meta.update({"ended_unix_s": time.time(), "counts": self.counts, **({"summary": summary} if summary else {})})
        if self.failed is not None:
            self.meta.update({"recorder_failed": self.failed, "dropped_records": self.dropped_records})
        with self._guard("completing meta.json", record=False):
            write_json_atomic(self.folder / META, self.meta, fsync=True)

    def raise_if_failed(self) -> None:
        """For the offline drivers (collection, evaluation): the episodes after a failure would be
        driven unrecorded, so they stop with the reason."""
        if self.failed is not None:
            raise DriveLogError(f"{self.folder}: the drive log failed: {self.failed}")

    def _dropping(self) -> bool:
        """After a failure records are dropped, not written: a full disk takes nothing more."""
        if self.failed is None:
            return False
        self.dropped_records += 1
        return True

    @contextmanager
    def _guard(self, doing: str, record: bool = True) -> Iterator[None]:
        """An OSError inside becomes `failed` instead of reaching the caller; the record being
        written then counts as dropped (part of it may be on disk: readers skip a torn record)."""
        try:
            yield
        except OSError as e:
            self._fail(e, doing)
            if record:
                self.dropped_records += 1

    def _fail(self, e: OSError, doing: str) -> None:
        with self._fail_lock:
            if self.failed is None:  # the first error is the cause; later ones follow from it
                self.failed = f"{e.strerror or e} {doing}"

    def _sync_loop(self, period_s: float) -> None:
        # Only the OS's cache is written here: the Python buffers belong to the caller's thread.
        while not self._stop.wait(period_s) and self.failed is None:
            try:
                for fd in self._fds:
                    os.fsync(fd)
            except OSError as e:
                self._fail(e, "syncing the drive log to disk")


@dataclass
class DriveLogScan:
    tlog: TlogScan
    store_rebuilt_index: bool
    store_torn_tail_bytes: int
    store_corrupt_records: int
    closed_cleanly: bool
    recorder_failed: str | None = None  # why the writer stopped recording (a full disk), when it did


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
        return DriveLogScan(self._tlog_scan, s.rebuilt_index, s.torn_tail_bytes, s.corrupt_records, "ended_unix_s" in self.meta,
                            self.meta.get("recorder_failed"))

    def close(self) -> None:
        self.store.close()
