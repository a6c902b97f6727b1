"""RTK base station emulator: RTCM3 correction frames at 1 Hz, sent to the board as MAVLink
GPS_RTCM_DATA (fragmented into 180-byte pieces), as a ground station's RTK injection would.

The payloads are random bytes in genuine RTCM3 framing (preamble 0xD3, 10-bit length,
CRC-24Q), so the receiver can tell corrections from noise the way a real one does.
"""

from __future__ import annotations

import numpy as np

from protocol.dialect import mavlink

RTCM_PREAMBLE = 0xD3
RTCM_MESSAGES = ((1005, 19), (1077, 220), (1087, 180), (1230, 8))  # (type, payload bytes)
_FRAGMENT = 180


def _crc24q_table() -> list[int]:
    table = []
    for b in range(256):
        crc = b << 16
        for _ in range(8):
            crc <<= 1
            if crc & 0x1000000:
                crc ^= 0x1864CFB
        table.append(crc & 0xFFFFFF)
    return table


_CRC24Q = _crc24q_table()


def crc24q(data: bytes) -> int:
    crc = 0
    for b in data:
        crc = ((crc << 8) & 0xFFFFFF) ^ _CRC24Q[(crc >> 16) ^ b]
    return crc


def rtcm3_frame(msg_type: int, body: bytes) -> bytes:
    payload = bytes(((msg_type >> 4) & 0xFF, ((msg_type & 0xF) << 4))) + body
    head = bytes((RTCM_PREAMBLE, (len(payload) >> 8) & 0x03, len(payload) & 0xFF))
    crc = crc24q(head + payload)
    return head + payload + bytes(((crc >> 16) & 0xFF, (crc >> 8) & 0xFF, crc & 0xFF))


def count_rtcm3_frames(data: bytes) -> int:
    """Number of RTCM3 frames with a valid CRC in a byte string."""
    n, i = 0, 0
    while True:
        i = data.find(bytes((RTCM_PREAMBLE,)), i)
        if i < 0 or len(data) - i < 6:
            return n
        length = ((data[i + 1] & 0x03) << 8) | data[i + 2]
        end = i + 3 + length + 3
        if end <= len(data):
            crc = (data[end - 3] << 16) | (data[end - 2] << 8) | data[end - 1]
            if crc == crc24q(data[i : end - 3]):
                n += 1
                i = end
                continue
        i += 1


class BaseStation:
    def __init__(self, rng: np.random.Generator, period_s: float = 1.0):
        self.rng = rng
        self.period_s = period_s
        self.seq = 0
        # The base's observations change every epoch; its station record (1005) does not.
        self._station = bytes(rng.integers(0, 256, 19, dtype=np.uint8))

    def epoch_messages(self) -> list:
        """GPS_RTCM_DATA messages carrying one epoch of corrections."""
        blob = b"".join(
            rtcm3_frame(t, self._station if t == 1005 else bytes(self.rng.integers(0, 256, size, dtype=np.uint8)))
            for t, size in RTCM_MESSAGES
        )
        pieces = [blob[i : i + _FRAGMENT] for i in range(0, len(blob), _FRAGMENT)]
        seq = self.seq & 0x1F
        self.seq += 1
        out = []
        for k, piece in enumerate(pieces[:4]):  # MAVLink allows 4 fragments per sequence
            flags = (1 if len(pieces) > 1 else 0) | (k << 1) | (seq << 3)
            out.append(mavlink.MAVLink_gps_rtcm_data_message(flags, len(piece), piece.ljust(_FRAGMENT, b"\0")))
        return out


class RtcmReassembler:
    """Board side: rebuilds an epoch's RTCM stream from GPS_RTCM_DATA fragments."""

    def __init__(self) -> None:
        self._seq: int | None = None
        self._parts: dict[int, bytes] = {}

    def add(self, flags: int, data: bytes) -> bytes | None:
        if not flags & 1:
            return data
        seq, frag = flags >> 3, (flags >> 1) & 0x3
        if seq != self._seq:
            out = self._flush()
            self._seq = seq
            self._parts = {frag: data}
            return out
        self._parts[frag] = data
        if len(data) < _FRAGMENT:  # a short fragment ends the sequence
            return self._flush()
        return None

    def _flush(self) -> bytes | None:
        if not self._parts:
            return None
        out = b"".join(self._parts[k] for k in sorted(self._parts))
        self._parts = {}
        self._seq = None
        return out
