"""The peripheral stream: camera frames and Lidar scans from the sensors wired to the on-board
computer (served by the emulator on a local TCP socket; docs/peripheral-stream.md).

A record is a 32-byte little-endian header followed by its payload:

    magic 'ORPS' | version u8 | kind u8 | sensor u8 | flags u8 | seq u32 | time_usec u64 |
    payload_len u32 | payload_crc32 u32 | header_crc32 u32 (of the 28 bytes before it)

`time_usec` is the board's boot clock at the instant of capture; `seq` counts per sensor, so a
gap is a dropped record.
"""

from __future__ import annotations

import math
import struct
import zlib
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

MAGIC = b"ORPS"
VERSION = 1
HEADER = struct.Struct("<4sBBBBIQII")  # without the trailing header CRC
HEADER_LEN = HEADER.size + 4
MAX_PAYLOAD = 16 * 1024 * 1024

KIND_CAMERA = 1
KIND_LIDAR = 2

# Camera payload: height u16, width u16, channels u8, encoding u8, then the pixels.
CAMERA_META = struct.Struct("<HHBB")
ENCODING_RGB8 = 0  # the only one: a reader refuses others
# Lidar payload: angle_min, angle_increment, range_min, range_max (f32, rad and m), count u32,
# then count f32 ranges; +inf means no return within range_max. Angles are measured from the
# vehicle's forward axis, positive to the right (clockwise seen from above, like yaw).
LIDAR_META = struct.Struct("<ffffI")

FLAG_SYNTHETIC = 0x01  # produced by the emulator


@dataclass(frozen=True)
class CameraFrame:
    sensor: int
    seq: int
    time_usec: int
    image: np.ndarray  # HxWx3 uint8 RGB
    flags: int = 0


@dataclass(frozen=True)
class LidarScan:
    sensor: int
    seq: int
    time_usec: int
    angle_min_rad: float
    angle_increment_rad: float
    range_min_m: float
    range_max_m: float
    ranges_m: np.ndarray  # float32
    flags: int = 0

    def angles_rad(self) -> np.ndarray:
        return self.angle_min_rad + self.angle_increment_rad * np.arange(len(self.ranges_m), dtype=np.float64)


def _record(kind: int, sensor: int, seq: int, time_usec: int, payload: bytes, flags: int) -> bytes:
    head = HEADER.pack(MAGIC, VERSION, kind, sensor, flags, seq & 0xFFFFFFFF, time_usec, len(payload), zlib.crc32(payload))
    return head + struct.pack("<I", zlib.crc32(head)) + payload


def encode_camera(frame: CameraFrame) -> bytes:
    img = np.ascontiguousarray(frame.image, dtype=np.uint8)
    if img.ndim != 3 or img.shape[2] != 3:
        raise ValueError("camera frames are HxWx3 RGB")
    meta = CAMERA_META.pack(img.shape[0], img.shape[1], 3, ENCODING_RGB8)
    return _record(KIND_CAMERA, frame.sensor, frame.seq, frame.time_usec, meta + img.tobytes(), frame.flags)


def encode_lidar(scan: LidarScan) -> bytes:
    r = np.ascontiguousarray(scan.ranges_m, dtype="<f4")
    meta = LIDAR_META.pack(scan.angle_min_rad, scan.angle_increment_rad, scan.range_min_m, scan.range_max_m, len(r))
    return _record(KIND_LIDAR, scan.sensor, scan.seq, scan.time_usec, meta + r.tobytes(), scan.flags)


class PeripheralFormatError(ValueError):
    pass


def decode_payload(kind: int, sensor: int, seq: int, time_usec: int, flags: int, payload: bytes):
    if kind == KIND_CAMERA:
        if len(payload) < CAMERA_META.size:
            raise PeripheralFormatError("camera payload shorter than its header")
        h, w, c, enc = CAMERA_META.unpack_from(payload)
        if enc != ENCODING_RGB8 or c != 3:
            raise PeripheralFormatError(f"unsupported camera encoding {enc} with {c} channels")
        pix = payload[CAMERA_META.size :]
        if len(pix) != h * w * c:
            raise PeripheralFormatError(f"camera payload holds {len(pix)} bytes, {h}x{w}x{c} needs {h * w * c}")
        img = np.frombuffer(pix, dtype=np.uint8).reshape(h, w, c)
        return CameraFrame(sensor, seq, time_usec, img, flags)
    if kind == KIND_LIDAR:
        if len(payload) < LIDAR_META.size:
            raise PeripheralFormatError("lidar payload shorter than its header")
        amin, ainc, rmin, rmax, count = LIDAR_META.unpack_from(payload)
        body = payload[LIDAR_META.size :]
        if len(body) != 4 * count:
            raise PeripheralFormatError(f"lidar payload holds {len(body)} bytes for {count} ranges")
        check_lidar_meta(amin, ainc, rmin, rmax, count)
        ranges = np.frombuffer(body, dtype="<f4")
        return LidarScan(sensor, seq, time_usec, amin, ainc, rmin, rmax, ranges, flags)
    raise PeripheralFormatError(f"unknown record kind {kind}")


MAX_LIDAR_RANGE_M = 655.35  # OBSTACLE_DISTANCE carries centimetres in a uint16


def check_lidar_meta(angle_min_rad: float, angle_increment_rad: float, range_min_m: float, range_max_m: float, count: int) -> None:
    """A scan whose geometry cannot be a Lidar's is refused (a record of the stream that is
    corrupt though its CRC holds, or a bridge that fills it wrong), not handed on to crash or
    mislead the obstacle stop."""
    if count < 2:
        raise PeripheralFormatError(f"lidar scan of {count} ranges (at least 2)")
    if not (math.isfinite(angle_min_rad) and math.isfinite(angle_increment_rad) and angle_increment_rad > 0
            and angle_increment_rad * (count - 1) <= 2 * math.pi + 1e-6):
        raise PeripheralFormatError(f"lidar angles from {angle_min_rad} rad by {angle_increment_rad} rad over {count} ranges")
    if not (math.isfinite(range_min_m) and math.isfinite(range_max_m) and 0 <= range_min_m < range_max_m <= MAX_LIDAR_RANGE_M):
        raise PeripheralFormatError(f"lidar range {range_min_m}..{range_max_m} m (0 <= min < max <= {MAX_LIDAR_RANGE_M} m)")


@dataclass
class StreamStats:
    records: int = 0
    corrupt: Counter = field(default_factory=Counter)
    gaps: Counter = field(default_factory=Counter)  # records missing, by (kind, sensor)
    skipped_bytes: int = 0


class PeripheralDecoder:
    """Incremental decoder of the byte stream; resynchronises on MAGIC after corruption."""

    def __init__(self) -> None:
        self._buf = bytearray()
        self.stats = StreamStats()
        self._last_seq: dict[tuple[int, int], int] = {}

    def feed(self, data: bytes) -> list:
        buf = self._buf
        buf += data
        out = []
        pos = 0
        while True:
            i = buf.find(MAGIC, pos)
            if i < 0:
                keep = max(pos, len(buf) - 3)
                self.stats.skipped_bytes += keep - pos
                pos = keep
                break
            if i > pos:
                self.stats.skipped_bytes += i - pos
                pos = i
            if len(buf) - pos < HEADER_LEN:
                break
            magic, ver, kind, sensor, flags, seq, t_us, plen, pcrc = HEADER.unpack_from(buf, pos)
            (hcrc,) = struct.unpack_from("<I", buf, pos + HEADER.size)
            if hcrc != zlib.crc32(bytes(buf[pos : pos + HEADER.size])) or ver != VERSION or plen > MAX_PAYLOAD:
                self.stats.corrupt["header"] += 1
                pos += 1
                continue
            if len(buf) - pos < HEADER_LEN + plen:
                break
            payload = bytes(buf[pos + HEADER_LEN : pos + HEADER_LEN + plen])
            if zlib.crc32(payload) != pcrc:
                self.stats.corrupt["payload_crc"] += 1
                pos += 1
                continue
            pos += HEADER_LEN + plen
            try:
                rec = decode_payload(kind, sensor, seq, t_us, flags, payload)
            except PeripheralFormatError:
                self.stats.corrupt["payload_format"] += 1
                continue
            key = (kind, sensor)
            last = self._last_seq.get(key)
            if last is not None and seq > last + 1:
                self.stats.gaps[key] += seq - last - 1
            self._last_seq[key] = seq
            self.stats.records += 1
            out.append(rec)
        del buf[:pos]
        return out
