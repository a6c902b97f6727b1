"""A plain pymavlink client, written against pymavlink alone (no offroad code), standing in for
a third-party companion computer or ground station in the end-to-end tests."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

COMPANION_MODE = 15  # the board's COMPANION custom mode (docs/mavlink.md)


class Client:
    def __init__(self, url: str, sysid: int = 1, compid: int = 191, mav_type: int | None = None, key: bytes | None = None,
                 speedup: float = 1.0):
        # The companion's rates are the emulator's (simulated) seconds: at --speedup 2 it sends twice
        # as often in wall time, or a busy test machine would trip the 0.5 s command failsafe.
        self.speedup = speedup
        self.m = mavutil.mavlink_connection(url, source_system=sysid, source_component=compid, dialect="common")
        self.mav_type = mavutil.mavlink.MAV_TYPE_ONBOARD_CONTROLLER if mav_type is None else mav_type
        if key is not None:
            self.m.setup_signing(key, sign_outgoing=True, initial_timestamp=int((time.time() - 1420070400) * 100000))
        self.msgs: list = []
        self.sent_frames: list[bytes] = []
        self._next_hb = 0.0

    def _send(self, msg) -> None:
        self.m.mav.send(msg)
        self.sent_frames.append(bytes(msg.get_msgbuf()))

    def heartbeat(self) -> None:
        self._send(self.m.mav.heartbeat_encode(self.mav_type, mavutil.mavlink.MAV_AUTOPILOT_INVALID, 0, 0, 0))

    def manual_control(self, steer: int, throttle: int) -> None:
        self._send(self.m.mav.manual_control_encode(1, 0, steer, throttle, 0, 0))

    def command(self, command: int, *params: float) -> None:
        p = list(params) + [0.0] * (7 - len(params))
        self._send(self.m.mav.command_long_encode(1, 1, command, 0, *p))

    def arm(self) -> None:
        self.command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)

    def disarm(self) -> None:
        self.command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0)

    def engage(self) -> None:
        self.command(mavutil.mavlink.MAV_CMD_DO_SET_MODE, mavutil.mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, COMPANION_MODE)

    def rc_override(self, steer_us: int, throttle_us: int) -> None:
        ch = [0xFFFF] * 8
        ch[0], ch[2] = steer_us, throttle_us
        self._send(self.m.mav.rc_channels_override_encode(1, 1, *ch))

    def wait_ready(self, timeout_s: float = 60.0) -> None:
        """Pump until the board's first HEARTBEAT (a loaded machine may take seconds to start it)."""
        end = time.monotonic() + timeout_s
        while self.last("HEARTBEAT") is None:
            if time.monotonic() > end:
                raise TimeoutError(f"no HEARTBEAT from the emulator in {timeout_s} s")
            self.pump(0.2)

    def pump(self, seconds: float, heartbeat: bool = True) -> list:
        """Receive for `seconds` (sending our 1 Hz heartbeat, as any MAVLink peer does);
        returns (and keeps) the messages, stamped with arrival time."""
        got = []
        end = time.monotonic() + seconds
        while True:
            now = time.monotonic()
            left = end - now
            if left <= 0:
                break
            if heartbeat and now >= self._next_hb:
                self.heartbeat()
                self._next_hb = now + 1.0
            msg = self.m.recv_match(blocking=True, timeout=min(left, 0.05))
            if msg is not None and msg.get_type() != "BAD_DATA":
                msg._arrival = time.monotonic()
                got.append(msg)
        self.msgs += got
        return got

    def drive(self, seconds: float, steer: int, throttle: int = 1000, rate_hz: float = 10.0, hb_hz: float = 4.0) -> list:
        """Act as the companion for `seconds` (wall time): heartbeats and MANUAL_CONTROL at their
        rates in the emulator's seconds."""
        rate_hz, hb_hz = rate_hz * self.speedup, hb_hz * self.speedup
        got = []
        end = time.monotonic() + seconds
        next_mc = next_hb = 0.0
        while time.monotonic() < end:
            now = time.monotonic()
            if now >= next_hb:
                self.heartbeat()
                next_hb = now + 1 / hb_hz
            if now >= next_mc:
                self.manual_control(steer, throttle)
                next_mc = now + 1 / rate_hz
            got += self.pump(min(next_mc, next_hb, end) - time.monotonic(), heartbeat=False)
        return got

    def last(self, type_: str):
        for m in reversed(self.msgs):
            if m.get_type() == type_:
                return m
        return None

    def texts(self) -> list[str]:
        return [m.text for m in self.msgs if m.get_type() == "STATUSTEXT"]

    def close(self) -> None:
        self.m.close()


class SimProcess:
    """`offroad sim` as a child process."""

    def __init__(self, args: list[str], log: Path):
        self.log = log
        self.f = open(log, "w")
        self.p = subprocess.Popen([sys.executable, "-m", "tools.cli", "sim", *args], stdout=self.f, stderr=subprocess.STDOUT)

    def stop(self, timeout: float = 20.0) -> int:
        if self.p.poll() is None:
            self.p.send_signal(2)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
        self.f.close()
        return self.p.returncode

    def output(self) -> str:
        return self.log.read_text()
