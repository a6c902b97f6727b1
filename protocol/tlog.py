"""Telemetry logs (.tlog): each record is an 8-byte big-endian Unix time in microseconds
followed by one MAVLink frame, the format MAVProxy writes and pymavlink's mavlogdump.py reads.

The writer flushes to the operating system at least every `flush_period_s`, so a process killed
at any instant leaves a file readable up to its last flush; the reader stops cleanly at a
truncated last record and says so.
"""

from __future__ import annotations

import os
import struct
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from protocol.dialect import mavlink
from protocol.framing import STX_V1, STX_V2, frame_length

_TS = struct.Struct(">Q")


class TlogWriter:
    def __init__(self, path: str | Path, flush_period_s: float = 0.2, append: bool = False):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.path, "ab" if append else "wb")
        self.flush_period_s = flush_period_s
        self._last_flush = time.monotonic()
        self.records = 0

    def write(self, unix_us: int, frame: bytes) -> None:
        self._f.write(_TS.pack(unix_us) + frame)
        self.records += 1
        self.flush_if_due()

    def flush_if_due(self) -> None:
        if time.monotonic() - self._last_flush >= self.flush_period_s:
            self.flush()

    def flush(self, fsync: bool = False) -> None:
        self._f.flush()
        self._last_flush = time.monotonic()
        if fsync:
            os.fsync(self._f.fileno())

    def fileno(self) -> int:
        return self._f.fileno()

    def close(self) -> None:
        if not self._f.closed:
            self._f.close()  # flushes first; the file is closed even when that flush fails

    def __enter__(self) -> TlogWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


@dataclass
class TlogRecord:
    unix_us: int
    frame: bytes
    msg: object | None  # decoded message, or None where the frame could not be decoded


@dataclass
class TlogScan:
    records: int = 0
    undecodable: int = 0
    truncated_tail: bool = False
    resyncs: int = 0


def read_tlog(path: str | Path, scan: TlogScan | None = None, decode: bool = True) -> Iterator[TlogRecord]:
    """Yield the records of a tlog. A torn last record ends the iteration (scan.truncated_tail)."""
    scan = scan if scan is not None else TlogScan()
    data = Path(path).read_bytes()
    decoder = mavlink.MAVLink(None, 0, 0)
    pos, n = 0, len(data)
    while pos < n:
        if n - pos < 8 + 3:
            scan.truncated_tail = True
            return
        (ts,) = _TS.unpack_from(data, pos)
        start = pos + 8
        flen = frame_length(data[start : start + 3])
        if flen is None or data[start] not in (STX_V1, STX_V2):
            # Not a record boundary (a torn write in the middle): look for the next frame start.
            scan.resyncs += 1
            pos += 1
            continue
        if start + flen > n:
            scan.truncated_tail = True
            return
        frame = data[start : start + flen]
        pos = start + flen
        scan.records += 1
        msg = None
        if decode:
            try:
                msg = decoder.decode(bytearray(frame))
            except (mavlink.MAVError, ValueError, IndexError, UnicodeDecodeError):
                scan.undecodable += 1
        yield TlogRecord(ts, frame, msg)
