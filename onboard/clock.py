"""The board's clock seen from the on-board computer: maps host monotonic time to board boot
time, for sources stamped on the host (an OpenCV camera) and for freshness checks.

Each HIGHRES_IMU gives a pair (host arrival, board time). Transport only ever delays, so over a
window the smallest (host - board) is the closest to the true offset.
"""

from __future__ import annotations

from collections import deque


class BoardClock:
    def __init__(self, window: int = 600):
        self._offsets: deque[float] = deque(maxlen=window)  # host_us - board_us
        self._best: float | None = None

    def observe(self, host_s: float, board_us: int) -> None:
        off = host_s * 1e6 - board_us
        self._offsets.append(off)
        if self._best is None or off < self._best or len(self._offsets) == self._offsets.maxlen:
            self._best = min(self._offsets)

    @property
    def synced(self) -> bool:
        return self._best is not None

    def board_us(self, host_s: float) -> int:
        """Board boot time (us) at a host monotonic instant; 0 before the first telemetry."""
        if self._best is None:
            return 0
        return int(host_s * 1e6 - self._best)
