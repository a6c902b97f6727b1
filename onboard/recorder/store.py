"""An append-only, crash-safe, random-access record store (the drive log's frames and scans).

`records.bin` holds records in the peripheral stream's framing (protocol/peripheral.py: a
32-byte header with magic, kind, stream, sequence number, board time, payload length and two
CRCs, then the payload). `records.idx` holds one 28-byte entry per record
(offset, time_usec, length, kind, stream, flags, seq). Both are appended to and flushed to the OS
at least every `flush_period_s`, so a process killed at any instant leaves a store readable up
to its last flush. The index is a cache: a missing, short or damaged index is rebuilt by
scanning the records, checking every CRC; a torn last record is ignored.
"""

from __future__ import annotations

import mmap
import os
import struct
import time
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from protocol.peripheral import HEADER, HEADER_LEN, MAGIC, VERSION, decode_payload

RECORDS = "records.bin"
INDEX = "records.idx"
_ENTRY = struct.Struct("<QQIBBBxI")  # offset, time_usec, payload length, kind, stream, flags, seq (28 bytes)

KIND_STEP = 16  # a control step's record: JSON payload (docs/drive-log.md)
KIND_AERIAL = 17  # the aerial patch cut for a frame: camera payload encoding


class StoreError(ValueError):
    pass


def encode_record(kind: int, stream: int, seq: int, time_usec: int, payload: bytes, flags: int = 0) -> bytes:
    head = HEADER.pack(MAGIC, VERSION, kind, stream, flags, seq & 0xFFFFFFFF, time_usec, len(payload), zlib.crc32(payload))
    return head + struct.pack("<I", zlib.crc32(head)) + payload


@dataclass(frozen=True)
class Entry:
    offset: int
    time_usec: int
    length: int
    kind: int
    stream: int
    flags: int
    seq: int


class StoreWriter:
    def __init__(self, folder: str | Path, flush_period_s: float = 0.25):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._data = open(self.folder / RECORDS, "ab")
        self._index = open(self.folder / INDEX, "ab")
        self._offset = self._data.tell()
        self.flush_period_s = flush_period_s
        self._last_flush = time.monotonic()
        self.records = 0

    def append(self, kind: int, stream: int, seq: int, time_usec: int, payload: bytes, flags: int = 0) -> None:
        rec = encode_record(kind, stream, seq, time_usec, payload, flags)
        self._data.write(rec)
        # The index entry goes out after its record, so an entry never points past the data.
        self._index.write(_ENTRY.pack(self._offset, time_usec, len(payload), kind, stream, flags, seq & 0xFFFFFFFF))
        self._offset += len(rec)
        self.records += 1
        self.flush_if_due()

    def append_raw(self, record: bytes) -> None:
        """Append a record already in peripheral framing (as it came off the stream)."""
        magic, ver, kind, stream, flags, seq, t_us, plen, _ = HEADER.unpack_from(record)
        if magic != MAGIC or len(record) != HEADER_LEN + plen:
            raise StoreError("not a whole peripheral record")
        self._data.write(record)
        self._index.write(_ENTRY.pack(self._offset, t_us, plen, kind, stream, flags, seq))
        self._offset += len(record)
        self.records += 1
        self.flush_if_due()

    def flush_if_due(self) -> None:
        """Flush when the last flush is `flush_period_s` old; the owner also calls it while
        nothing is written, so the last records never wait in the buffer for a next one."""
        if time.monotonic() - self._last_flush >= self.flush_period_s:
            self.flush()

    def flush(self, fsync: bool = False) -> None:
        self._data.flush()
        self._index.flush()
        self._last_flush = time.monotonic()
        if fsync:
            os.fsync(self._data.fileno())
            os.fsync(self._index.fileno())

    def filenos(self) -> tuple[int, int]:
        """The data and index files' descriptors (for an owner that fsyncs them from another thread)."""
        return self._data.fileno(), self._index.fileno()

    def close(self) -> None:
        """Flush, fsync and close both files. Both are closed even when the disk refuses their last
        bytes (the error is raised after), so a failed drive leaves no descriptor behind."""
        if self._data.closed:
            return
        try:
            self.flush(fsync=True)
        finally:
            try:
                self._data.close()
            finally:
                self._index.close()


@dataclass
class StoreScan:
    records: int = 0
    rebuilt_index: bool = False
    torn_tail_bytes: int = 0
    corrupt_records: int = 0


class StoreReader:
    """Random access by index; `entries` is time-ordered within each stream."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        path = self.folder / RECORDS
        if not path.is_file():
            raise StoreError(f"{self.folder} has no {RECORDS}")
        self._f = open(path, "rb")
        size = os.fstat(self._f.fileno()).st_size
        self._mm = mmap.mmap(self._f.fileno(), 0, access=mmap.ACCESS_READ) if size else None
        self.size = size
        self.scan = StoreScan()
        self.entries = self._load_index()
        self.scan.records = len(self.entries)

    def _load_index(self) -> list[Entry]:
        idx = self.folder / INDEX
        entries: list[Entry] = []
        if idx.is_file():
            raw = idx.read_bytes()
            n = len(raw) // _ENTRY.size
            for k in range(n):
                e = Entry(*_ENTRY.unpack_from(raw, k * _ENTRY.size))
                if not self._valid(e):
                    break
                entries.append(e)
        end = entries[-1].offset + HEADER_LEN + entries[-1].length if entries else 0
        if end < self.size:
            # Records past what the index knows (a kill between the two writes, or no index).
            self.scan.rebuilt_index = True
            entries += self._scan_from(end)
        return entries

    def _valid(self, e: Entry) -> bool:
        if self._mm is None or e.offset + HEADER_LEN + e.length > self.size:
            return False
        return self._mm[e.offset : e.offset + 4] == MAGIC

    def _scan_from(self, pos: int) -> list[Entry]:
        mm, out = self._mm, []
        while mm is not None and pos + HEADER_LEN <= self.size:
            if mm[pos : pos + 4] != MAGIC:
                nxt = mm.find(MAGIC, pos + 1)
                if nxt < 0:  # no record start in the rest: it is not records, and is said to be unreadable
                    self.scan.corrupt_records += 1
                    self.scan.torn_tail_bytes = self.size - pos
                    break
                self.scan.corrupt_records += 1
                pos = nxt
                continue
            magic, ver, kind, stream, flags, seq, t_us, plen, pcrc = HEADER.unpack_from(mm, pos)
            (hcrc,) = struct.unpack_from("<I", mm, pos + HEADER.size)
            if hcrc != zlib.crc32(mm[pos : pos + HEADER.size]):
                self.scan.corrupt_records += 1
                pos += 1
                continue
            end = pos + HEADER_LEN + plen
            if end > self.size:
                self.scan.torn_tail_bytes = self.size - pos
                break
            if zlib.crc32(mm[pos + HEADER_LEN : end]) != pcrc:
                self.scan.corrupt_records += 1
                pos += 1
                continue
            out.append(Entry(pos, t_us, plen, kind, stream, flags, seq))
            pos = end
        return out

    def payload(self, e: Entry, verify: bool = True) -> bytes:
        start = e.offset + HEADER_LEN
        data = self._mm[start : start + e.length]
        if verify:
            (pcrc,) = struct.unpack_from("<I", self._mm, e.offset + HEADER.size - 4)
            if zlib.crc32(data) != pcrc:
                raise StoreError(f"record at offset {e.offset} is corrupt")
        return data

    def decode(self, e: Entry):
        """The record as a CameraFrame / LidarScan (or raw bytes for the project's own kinds)."""
        data = self.payload(e)
        if e.kind in (KIND_STEP,):
            return data
        if e.kind == KIND_AERIAL:
            return decode_payload(1, e.stream, e.seq, e.time_usec, 0, data)
        return decode_payload(e.kind, e.stream, e.seq, e.time_usec, 0, data)

    def of_kind(self, kind: int, stream: int | None = None) -> list[Entry]:
        return [e for e in self.entries if e.kind == kind and (stream is None or e.stream == stream)]

    def __iter__(self) -> Iterator[Entry]:
        return iter(self.entries)

    def close(self) -> None:
        if self._mm is not None:
            self._mm.close()
        self._f.close()
