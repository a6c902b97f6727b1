"""Camera source (a): the peripheral stream (docs/peripheral-stream.md), a TCP client to the
server the emulator (or the vehicle's sensor bridge) runs, `tcpin:127.0.0.1:5770` by default.

The same stream carries the Lidar scans, so this source also keeps the newest scan, with the
same staleness rule and its own drop count.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from onboard.camera.source import CameraError, Frame, FrameSource
from protocol.links import LinkError, TcpClientLink, wait_readable
from protocol.peripheral import CameraFrame, LidarScan, PeripheralDecoder

DEFAULT_URL = "tcp:127.0.0.1:5770"


class PeripheralStreamSource(FrameSource):
    name = "peripheral-stream"

    def __init__(self, url: str = DEFAULT_URL, sensor: int = 0, stale_after_s: float = 0.5, scan_stale_after_s: float = 0.5,
                 max_pending: int = 32, clock: Callable[[], float] = time.monotonic, lidar_sensor: int = 0):
        """sensor, lidar_sensor: the camera's and the forward Lidar's sensor ids on the stream; a
        bridge may serve others (a rear Lidar): their records are not this source's."""
        super().__init__(stale_after_s, max_pending, clock)
        scheme, _, rest = url.partition(":")
        host, _, port = rest.rpartition(":")
        if scheme != "tcp" or not port.isdigit():
            raise CameraError(f"peripheral stream {url!r}: expected tcp:HOST:PORT (the emulator serves tcpin:127.0.0.1:5770)")
        try:
            self.link = TcpClientLink(host or "127.0.0.1", int(port), url=url)
        except LinkError as e:
            raise CameraError(f"peripheral stream {url!r}: {e}") from e
        self.url = url
        self.sensor = sensor
        self.lidar_sensor = lidar_sensor
        self.scan_stale_after_s = scan_stale_after_s
        self.decoder = PeripheralDecoder()
        self._sock = self.link.sock
        self._ever_connected = self._sock is not None
        self._scan: LidarScan | None = None
        self._scan_rx_s: float | None = None
        self._scan_seq: int | None = None
        self.scans = 0
        self.scans_dropped = 0

    def _read(self) -> list[Frame]:
        chunks = self.link.recv()
        if self.link.sock is not self._sock:
            new = self.link.sock
            if new is not None:
                # A new connection: the server starts sending from a record boundary, and
                # its sequence numbers need not follow the old connection's.
                if self._ever_connected:
                    self.stats.reconnects += 1
                self._ever_connected = True
                self.decoder = PeripheralDecoder()
                self._reset_sequence()
                self._scan_seq = None
            self._sock = new
        out: list[Frame] = []
        now = self.clock()
        for _, data in chunks:
            for rec in self.decoder.feed(data):
                if isinstance(rec, CameraFrame):
                    if rec.sensor == self.sensor:
                        out.append(Frame(rec.seq, rec.time_usec, rec.image, now, self.url))
                elif isinstance(rec, LidarScan) and rec.sensor == self.lidar_sensor:
                    if self._scan_seq is not None and rec.seq > self._scan_seq + 1:
                        self.scans_dropped += rec.seq - self._scan_seq - 1
                    self._scan_seq = rec.seq
                    self._scan, self._scan_rx_s = rec, now
                    self.scans += 1
        return out

    def _wait_input(self, timeout_s: float) -> None:
        wait_readable([self.link], timeout_s)

    @property
    def connected(self) -> bool:
        return self.link.sock is not None

    @property
    def closed_by_server(self) -> bool:
        """Connected once and not now: the server closed the stream (in lockstep, the emulator's
        run is over) or it is away; the link tries again every second."""
        return self._ever_connected and self.link.sock is None

    def latest_scan(self) -> LidarScan | None:
        """The newest Lidar scan, or None when there is none or it is older than scan_stale_after_s."""
        self._pump()
        if self._scan is None or self.clock() - self._scan_rx_s > self.scan_stale_after_s:
            return None
        return self._scan

    @property
    def scan_stale(self) -> bool:
        self._pump()
        return self._scan is None or self.clock() - self._scan_rx_s > self.scan_stale_after_s

    @property
    def corrupt_records(self) -> int:
        return sum(self.decoder.stats.corrupt.values())

    def close(self) -> None:
        self.link.close()
