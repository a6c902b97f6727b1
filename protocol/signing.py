"""MAVLink 2 message signing: key files, outgoing signatures and the incoming gate.

Incoming signatures are checked here rather than by pymavlink because pymavlink records a
stream's timestamp before it checks the signature (a forged frame with a future timestamp would
then lock the real sender out) and does not tell a wrong key from a replay.
"""

from __future__ import annotations

import hashlib
import hmac
import struct
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

from protocol.framing import IFLAG_SIGNED, STX_V2

# MAVLink signing timestamps count 10 microseconds since 2015-01-01T00:00:00Z.
SIGNING_EPOCH_UNIX_US = 1420070400 * 1_000_000
# A stream seen for the first time may lag our clock by at most a minute (MAVLink spec).
NEW_STREAM_MAX_LAG = 60 * 100_000


class KeyFileError(ValueError):
    pass


def load_key(path: str | Path) -> bytes:
    """Read a 32-byte secret key. The file holds 64 hex digits, or 32 raw bytes, or a passphrase
    (its SHA-256 is the key, as MAVProxy's `signing setup PASSPHRASE` does). 32 bytes that are
    all printable text (a line end aside) are a passphrase: random key bytes almost never are."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise KeyFileError(f"cannot read signing key {p}: {e.strerror}") from e
    text = raw.strip()
    if len(text) == 64:
        try:
            return bytes.fromhex(text.decode("ascii"))
        except (UnicodeDecodeError, ValueError):
            pass
    if len(raw) == 32 and not all(32 <= b < 127 for b in raw.rstrip(b"\r\n")):
        return raw
    if not text:
        raise KeyFileError(f"signing key file {p} is empty")
    return hashlib.sha256(text).digest()


def utc_us_to_signing_timestamp(utc_us: int) -> int:
    return max(0, (utc_us - SIGNING_EPOCH_UNIX_US) // 10)


@dataclass(frozen=True)
class SigningConfig:
    key: bytes
    require: bool = False
    link_id: int = 0

    def __post_init__(self) -> None:
        if len(self.key) != 32:
            raise KeyFileError("a MAVLink signing key is 32 bytes")


class Verdict(Enum):
    ACCEPT_SIGNED = "signed"
    ACCEPT_UNSIGNED = "unsigned"
    REJECT_UNSIGNED = "unsigned_rejected"
    REJECT_BAD_SIGNATURE = "bad_signature"
    REJECT_REPLAY = "replayed"

    @property
    def accepted(self) -> bool:
        return self in (Verdict.ACCEPT_SIGNED, Verdict.ACCEPT_UNSIGNED)


@dataclass
class SignatureGate:
    """Decides, per incoming frame, whether signing rules let it through; counts every verdict."""

    config: SigningConfig | None
    clock_utc_us: Callable[[], int]
    counts: Counter = field(default_factory=Counter)
    _streams: dict = field(default_factory=dict)
    _local_ts: int = 0

    def check(self, frame: bytes) -> Verdict:
        verdict = self._check(frame)
        self.counts[verdict.value] += 1
        return verdict

    def _check(self, frame: bytes) -> Verdict:
        signed = frame[0] == STX_V2 and bool(frame[2] & IFLAG_SIGNED)
        cfg = self.config
        if cfg is None:
            return Verdict.ACCEPT_SIGNED if signed else Verdict.ACCEPT_UNSIGNED
        if not signed:
            return Verdict.REJECT_UNSIGNED if cfg.require else Verdict.ACCEPT_UNSIGNED
        link_id = frame[-13]
        lo, hi = struct.unpack_from("<IH", frame, len(frame) - 12)
        timestamp = lo | (hi << 32)
        expected = hashlib.sha256(cfg.key + frame[:-6]).digest()[:6]
        if not hmac.compare_digest(expected, frame[-6:]):
            return Verdict.REJECT_BAD_SIGNATURE
        key = (link_id, frame[5], frame[6])
        last = self._streams.get(key)
        local = max(self._local_ts, utc_us_to_signing_timestamp(self.clock_utc_us()))
        if last is not None:
            if timestamp <= last:
                return Verdict.REJECT_REPLAY
        elif timestamp + NEW_STREAM_MAX_LAG < local:
            return Verdict.REJECT_REPLAY
        # Only an authentic frame may move a stream's timestamp forward.
        self._streams[key] = timestamp
        self._local_ts = max(local, timestamp)
        return Verdict.ACCEPT_SIGNED
