"""Split a byte stream (or one datagram) into whole, CRC-checked MAVLink frames.

pymavlink's own parser keeps partial frames across calls and gives no reason for what it drops.
The board must survive hostile input and count every drop by its reason, so framing is done
here and pymavlink is used only to unpack payloads of frames that passed.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from protocol.dialect import mavlink

STX_V1 = 0xFE
STX_V2 = 0xFD
HEADER_V1 = 6
HEADER_V2 = 10
SIGNATURE_LEN = 13
IFLAG_SIGNED = 0x01

# Drop reasons (keys of FrameStats.dropped).
BAD_CRC = "bad_crc"
BAD_LENGTH = "bad_length"
UNKNOWN_ID = "unknown_id"
TRUNCATED = "truncated"
BAD_FLAGS = "bad_incompat_flags"
GARBAGE = "garbage_bytes"  # counted in runs of bytes skipped between frames

_CRC_EXTRA = {msgid: cls.crc_extra for msgid, cls in mavlink.mavlink_map.items()}
_MAX_LEN = {msgid: cls.unpacker.size for msgid, cls in mavlink.mavlink_map.items()}
_crc = mavlink.x25crc


def frame_crc(frame: bytes | bytearray, header_len: int, payload_len: int, crc_extra: int) -> int:
    c = _crc(frame[1 : header_len + payload_len])
    c.accumulate(bytes((crc_extra,)))
    return c.crc


@dataclass
class FrameStats:
    frames: int = 0
    bytes: int = 0
    dropped: Counter = field(default_factory=Counter)

    def total_dropped(self) -> int:
        return sum(v for k, v in self.dropped.items() if k != GARBAGE)


class FrameParser:
    """Incremental MAVLink v1/v2 framer. `feed` returns complete frames that pass length and CRC."""

    def __init__(self, stats: FrameStats | None = None):
        self.stats = stats if stats is not None else FrameStats()
        self._buf = bytearray()

    def feed(self, data: bytes | bytearray, datagram: bool = False) -> list[bytes]:
        """Frames complete in what has come so far. `datagram`: `data` is one whole datagram, so
        a frame that runs past its end was torn; the search goes on inside it (a whole frame may
        follow), and nothing is kept for the next call."""
        self.stats.bytes += len(data)
        buf = self._buf
        buf += data
        frames: list[bytes] = []
        pos = 0
        n = len(buf)
        stats = self.stats
        torn = False  # a torn frame since the last whole one: counted once, not per STX inside it
        # Where an unknown message's frame is judged: a frame that passes its CRC found at
        # `checked_at`, and none starting in [.., clean_to): each byte is searched once, so
        # hostile bytes cannot make the search quadratic.
        checked_at, clean_to = -1, 0

        def checked_frame_within(start: int, stop: int) -> bool | None:
            """Whether a frame that passes its CRC starts in buf[start:stop]; None: one may,
            but it has not all come yet (a stream: wait for it)."""
            nonlocal checked_at, clean_to
            if checked_at >= start:
                return checked_at < stop
            q = _next_stx(buf, max(start, clean_to))
            while q < stop:
                r = _checked_frame_at(buf, q)
                if r is None and not datagram:
                    return None
                if r:
                    checked_at = clean_to = q
                    return True
                q = _next_stx(buf, q + 1)
            clean_to = max(clean_to, stop)
            return False

        def incomplete() -> bool:
            """A frame that runs past what has come: wait for more (a stream), or skip a byte."""
            nonlocal pos, torn
            if not datagram:
                return True
            torn = True
            pos += 1
            return False

        while pos < n:
            b = buf[pos]
            if b != STX_V2 and b != STX_V1:
                nxt = _next_stx(buf, pos)
                stats.dropped[GARBAGE] += nxt - pos
                pos = nxt
                continue
            if b == STX_V2:
                if n - pos < HEADER_V2:
                    if incomplete():
                        break
                    continue
                plen = buf[pos + 1]
                iflags = buf[pos + 2]
                msgid = buf[pos + 7] | (buf[pos + 8] << 8) | (buf[pos + 9] << 16)
                hlen = HEADER_V2
                if iflags & ~IFLAG_SIGNED:
                    stats.dropped[BAD_FLAGS] += 1
                    pos += 1
                    continue
                flen = hlen + plen + 2 + (SIGNATURE_LEN if iflags & IFLAG_SIGNED else 0)
            else:
                if n - pos < HEADER_V1:
                    if incomplete():
                        break
                    continue
                plen = buf[pos + 1]
                msgid = buf[pos + 5]
                hlen = HEADER_V1
                flen = hlen + plen + 2
            extra = _CRC_EXTRA.get(msgid)
            if extra is None:
                if n - pos < flen:
                    if incomplete():
                        break
                    continue
                inside = checked_frame_within(pos + 1, pos + flen)
                if inside is None:
                    break  # a frame inside it is still coming: judge it once it has
                if inside:
                    # There is no CRC to check it by, and a frame that passes its CRC starts
                    # inside it: this was an STX byte inside something else (a torn frame's
                    # header), not a frame. Skip the byte only.
                    stats.dropped[GARBAGE] += 1
                    pos += 1
                    continue
                # A well-formed frame from a dialect we do not know: skip it whole.
                stats.dropped[UNKNOWN_ID] += 1
                pos += flen
                continue
            max_len = _MAX_LEN[msgid]
            if plen > max_len or (b == STX_V2 and plen == 0):
                stats.dropped[BAD_LENGTH] += 1
                pos += 1
                continue
            if n - pos < flen:
                if incomplete():
                    break
                continue
            frame = bytes(buf[pos : pos + flen])
            crc = frame[hlen + plen] | (frame[hlen + plen + 1] << 8)
            if crc != frame_crc(frame, hlen, plen, extra):
                stats.dropped[BAD_CRC] += 1
                pos += 1  # resynchronise inside the bad frame: a good one may start there
                continue
            if torn:
                stats.dropped[TRUNCATED] += 1
                torn = False
            frames.append(frame)
            stats.frames += 1
            pos += flen
        if torn:
            stats.dropped[TRUNCATED] += 1
        del buf[:pos]
        return frames

    def pending(self) -> int:
        return len(self._buf)


def _checked_frame_at(buf: bytearray, q: int) -> bool | None:
    """Whether a frame of a known message that passes its CRC starts at buf[q] (an STX); None
    when its header or its bytes have not all come."""
    hlen = HEADER_V2 if buf[q] == STX_V2 else HEADER_V1
    if len(buf) - q < hlen:
        return None
    plen = buf[q + 1]
    if hlen == HEADER_V2:
        iflags = buf[q + 2]
        if iflags & ~IFLAG_SIGNED or plen == 0:  # what the framer drops unread (bad flags, bad length)
            return False
        msgid, signed = buf[q + 7] | (buf[q + 8] << 8) | (buf[q + 9] << 16), iflags & IFLAG_SIGNED
    else:
        msgid, signed = buf[q + 5], 0
    extra = _CRC_EXTRA.get(msgid)
    if extra is None or plen > _MAX_LEN[msgid]:
        return False
    flen = hlen + plen + 2 + (SIGNATURE_LEN if signed else 0)
    if len(buf) - q < flen:
        return None
    crc = buf[q + hlen + plen] | (buf[q + hlen + plen + 1] << 8)
    return crc == frame_crc(buf[q : q + flen], hlen, plen, extra)


def _next_stx(buf: bytearray, pos: int) -> int:
    a = buf.find(STX_V2, pos)
    b = buf.find(STX_V1, pos)
    if a < 0 and b < 0:
        return len(buf)
    if a < 0:
        return b
    if b < 0:
        return a
    return min(a, b)


def frame_info(frame: bytes) -> tuple[int, int, int, bool]:
    """(msgid, src_system, src_component, signed) of a frame that passed FrameParser."""
    if frame[0] == STX_V2:
        return frame[7] | (frame[8] << 8) | (frame[9] << 16), frame[5], frame[6], bool(frame[2] & IFLAG_SIGNED)
    return frame[5], frame[3], frame[4], False


def frame_length(header: bytes) -> int | None:
    """Total length of the frame whose first bytes are `header`, or None if not a frame start."""
    if not header:
        return None
    if header[0] == STX_V2 and len(header) >= 3:
        return HEADER_V2 + header[1] + 2 + (SIGNATURE_LEN if header[2] & IFLAG_SIGNED else 0)
    if header[0] == STX_V1 and len(header) >= 2:
        return HEADER_V1 + header[1] + 2
    return None
