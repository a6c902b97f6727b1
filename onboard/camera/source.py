"""One camera interface for the on-board daemon, whatever the camera: frames stamped on the
board's clock, sequence-checked, and never handed out stale.

A source counts what it loses: `dropped` frames never arrived (a gap in the sequence numbers),
`skipped` frames arrived but were replaced by newer ones before the consumer took them. When
no new frame has arrived for `stale_after_s`, the source is stale: `latest()` returns None and
`stale` is True until a new frame arrives, and each such stall is counted.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np


class CameraError(RuntimeError):
    """A camera source that cannot be opened; the message says which and why."""


@dataclass(frozen=True)
class Frame:
    seq: int  # per source; consecutive frames differ by 1
    time_usec: int  # board clock at capture
    image: np.ndarray  # HxWx3 uint8 RGB
    received_s: float  # host monotonic clock when it arrived
    source: str = ""


@dataclass
class SourceStats:
    frames: int = 0  # frames received
    dropped: int = 0  # missing from the sequence
    skipped: int = 0  # received but superseded before being taken
    restarts: int = 0  # the sequence went backwards (the source restarted)
    stalls: int = 0  # times the source went stale
    reconnects: int = 0


@dataclass(frozen=True)
class SourceStatus:
    stale: bool
    age_s: float | None  # since the newest frame arrived; None before the first
    last_seq: int | None
    stats: SourceStats = field(default_factory=SourceStats)


class FrameSource:
    """Base of the camera sources. Subclasses implement `_read()` (non-blocking: the frames
    that arrived since the last call, oldest first) and `_wait_input(timeout_s)`."""

    name = "camera"

    def __init__(self, stale_after_s: float = 0.5, max_pending: int = 32, clock: Callable[[], float] = time.monotonic):
        if stale_after_s <= 0:
            raise ValueError("stale_after_s must be positive")
        self.stale_after_s = stale_after_s
        self.clock = clock
        self.stats = SourceStats()
        self._pending: deque[Frame] = deque()
        self._max_pending = max_pending
        self._latest: Frame | None = None
        self._last_seq: int | None = None
        self._was_stale = False
        self._opened_s = clock()

    # --- for subclasses -------------------------------------------------------------------
    def _read(self) -> list[Frame]:
        raise NotImplementedError

    def _wait_input(self, timeout_s: float) -> None:
        time.sleep(timeout_s)

    def _reset_sequence(self) -> None:
        """The transport restarted (a new connection): the next sequence number starts afresh."""
        self._last_seq = None

    def _accept(self, frame: Frame) -> None:
        last = self._last_seq
        if last is not None:
            if frame.seq > last + 1:
                self.stats.dropped += frame.seq - last - 1
            elif frame.seq <= last:
                self.stats.restarts += 1
        self._last_seq = frame.seq
        self.stats.frames += 1
        self._latest = frame
        self._pending.append(frame)
        while len(self._pending) > self._max_pending:
            self._pending.popleft()
            self.stats.skipped += 1

    def _pump(self) -> None:
        for f in self._read():
            self._accept(f)
        self._check_stale()

    def _check_stale(self) -> bool:
        now = self.clock()
        ref = self._latest.received_s if self._latest is not None else self._opened_s
        stale = now - ref > self.stale_after_s
        if stale and not self._was_stale:
            self.stats.stalls += 1
        self._was_stale = stale
        return stale

    # --- the interface --------------------------------------------------------------------
    def poll(self) -> list[Frame]:
        """Every frame that arrived since the last call, oldest first (never blocks)."""
        self._pump()
        out = list(self._pending)
        self._pending.clear()
        return out

    def wait(self, timeout_s: float) -> list[Frame]:
        """Like poll(), but waits up to timeout_s for a frame to arrive."""
        deadline = self.clock() + timeout_s
        while True:
            out = self.poll()
            left = deadline - self.clock()
            if out or left <= 0:
                return out
            self._wait_input(min(left, 0.05))

    def latest(self) -> Frame | None:
        """The newest frame, or None when there is none or the source is stale. Frames that
        arrived before it and were never taken count as skipped."""
        self._pump()
        if self._pending:
            self.stats.skipped += len(self._pending) - 1
            self._pending.clear()
        if self._was_stale:
            return None
        return self._latest

    @property
    def stale(self) -> bool:
        return self._check_stale()

    def status(self) -> SourceStatus:
        self._pump()
        age = None if self._latest is None else self.clock() - self._latest.received_s
        return SourceStatus(self._was_stale, age, self._last_seq, self.stats)

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
