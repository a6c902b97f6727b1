"""One MAVLink peer over one link: packing (and signing) what we send, and framing, signing
checks and decoding of what we receive, with every drop counted by its reason."""

from __future__ import annotations

import struct
import time
from collections import Counter
from collections.abc import Callable, Hashable
from dataclasses import dataclass

from protocol.dialect import mavlink
from protocol.framing import FrameParser, FrameStats
from protocol.links import Link
from protocol.signing import SignatureGate, SigningConfig, utc_us_to_signing_timestamp

MAX_STREAM_PARSERS = 64

# --- packing: the same bytes as pymavlink's MAVLink 2 packer, at a third of its cost (the board
# sends ~250 messages per simulated second, and the emulator runs at 100x realtime).
_HEADER = struct.Struct("<BBBBBBBHB")
_CRC = struct.Struct("<H")
_SPECS: dict[type, tuple] = {}


def _spec(cls) -> tuple:
    spec = _SPECS.get(cls)
    if spec is None:
        types = dict(zip(cls.fieldnames, cls.fieldtypes))
        fields = []
        for name, n in zip(cls.ordered_fieldnames, cls.array_lengths):
            if types[name] == "char":
                fields.append(("_" + name + "_raw", False))  # pymavlink keeps the bytes of a string here
            else:
                fields.append((name, n > 0))
        fields = tuple(fields)
        spec = _SPECS[cls] = (cls.id, bytes((cls.crc_extra,)), cls.unpacker, fields)
    return spec


def pack_unsigned(msg, seq: int, system_id: int, component_id: int) -> bytes:
    msgid, extra, unpacker, fields = _spec(type(msg))
    values: list = []
    for name, is_array in fields:
        v = getattr(msg, name)
        if is_array:
            values.extend(v)
        else:
            values.append(v)
    payload = unpacker.pack(*values).rstrip(b"\0") or b"\0"  # MAVLink 2 trims trailing zeros, keeps one byte
    head = _HEADER.pack(0xFD, len(payload), 0, 0, seq, system_id, component_id, msgid & 0xFFFF, msgid >> 16)
    body = head + payload
    crc = mavlink.x25crc(body[1:])
    crc.accumulate(extra)
    return body + _CRC.pack(crc.crc)


def wall_utc_us() -> int:
    return time.time_ns() // 1000


@dataclass
class Received:
    msg: object  # a pymavlink MAVLink_message of the offroad dialect
    frame: bytes  # the frame exactly as it came off the wire
    source: Hashable  # the transport address it came from


class MavEndpoint:
    """`clock_utc_us` is the signing clock, of what we sign and of what we judge: the wall clock
    unless both ends share another (an in-process pair on simulated time). A receiver takes a
    new stream only if it is at most a minute behind its own clock."""

    def __init__(
        self,
        link: Link,
        system_id: int,
        component_id: int,
        signing: SigningConfig | None = None,
        clock_utc_us: Callable[[], int] = wall_utc_us,
        name: str = "",
    ):
        self.link = link
        self.name = name or link.url
        self.mav = mavlink.MAVLink(None, system_id, component_id)
        if signing is not None:
            self.mav.signing.secret_key = signing.key
            self.mav.signing.link_id = signing.link_id
            self.mav.signing.sign_outgoing = True
        # Decoding uses a key-less instance: signatures were already judged by the gate.
        self._decoder = mavlink.MAVLink(None, 0, 0)
        self.gate = SignatureGate(signing, clock_utc_us)
        self.clock_utc_us = clock_utc_us
        self.frame_stats = FrameStats()
        self._parsers: dict[Hashable, FrameParser] = {}
        self.decode_errors = 0
        self.tx_messages = 0
        self.rx_messages = 0
        self.rx_by_type: Counter = Counter()

    @property
    def clock_utc_us(self) -> Callable[[], int]:
        return self._clock_utc_us

    @clock_utc_us.setter
    def clock_utc_us(self, clock: Callable[[], int]) -> None:
        # One clock for both directions: signing by one and judging by another drops a peer's
        # every frame as a replay, or takes its old ones.
        self._clock_utc_us = self.gate.clock_utc_us = clock

    def pack(self, msg) -> bytes:
        mav = self.mav
        if mav.signing.sign_outgoing:
            mav.signing.timestamp = max(mav.signing.timestamp, utc_us_to_signing_timestamp(self.clock_utc_us()))
            buf = msg.pack(mav)  # pymavlink signs
        else:
            buf = pack_unsigned(msg, mav.seq, mav.srcSystem, mav.srcComponent)
        mav.seq = (mav.seq + 1) & 0xFF
        return buf

    def send(self, msg) -> bytes:
        buf = self.pack(msg)
        self.link.send(buf)
        self.tx_messages += 1
        return buf

    def _parser(self, source: Hashable) -> FrameParser:
        if self.link.datagram:
            source = None  # one parser, reset after each datagram
        p = self._parsers.get(source)
        if p is None:
            if len(self._parsers) >= MAX_STREAM_PARSERS:
                self._parsers.pop(next(iter(self._parsers)))
            p = self._parsers[source] = FrameParser(self.frame_stats)
        return p

    def receive(self, limit: int | None = None) -> list[Received]:
        """The messages of what the link has now: of at most `limit` datagrams on a datagram link,
        of at most `limit` x STREAM_BYTES_PER_DATAGRAM bytes a peer on a byte stream."""
        out: list[Received] = []
        datagram = self.link.datagram
        for source, data in self.link.recv(limit):
            parser = self._parser(source)
            frames = parser.feed(data, datagram=datagram)
            for frame in frames:
                if not self.gate.check(frame).accepted:
                    continue
                try:
                    msg = self._decoder.decode(bytearray(frame))
                except (mavlink.MAVError, ValueError, IndexError, UnicodeDecodeError):
                    self.decode_errors += 1
                    continue
                self.rx_messages += 1
                self.rx_by_type[msg.get_type()] += 1
                out.append(Received(msg, frame, source))
        return out

    def dropped(self) -> Counter:
        """Every incoming frame or byte run that did not become a message, by reason."""
        c = Counter(self.frame_stats.dropped)
        for k in ("unsigned_rejected", "bad_signature", "replayed"):
            if self.gate.counts[k]:
                c[k] = self.gate.counts[k]
        if self.decode_errors:
            c["decode_error"] = self.decode_errors
        if self.link.counters.kernel_dropped:
            c["kernel_dropped"] = self.link.counters.kernel_dropped
        return c

    def report(self) -> dict:
        return {
            "link": self.link.url,
            "tx_messages": self.tx_messages,
            "rx_messages": self.rx_messages,
            "rx_bytes": self.link.counters.rx_bytes,
            "tx_bytes": self.link.counters.tx_bytes,
            "tx_errors": self.link.counters.tx_errors,
            "signed_accepted": self.gate.counts["signed"],
            "dropped": dict(sorted(self.dropped().items())),
        }

    def close(self) -> None:
        self.link.close()
