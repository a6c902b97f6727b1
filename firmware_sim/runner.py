"""Runs a Simulation against real links: the `offroad sim` process.

Clock modes:
- lockstep: simulated time runs as fast as the CPU allows. At every control step boundary the
  board sends SYSTEM_TIME (the cue), then waits (up to the failsafe timeout, in wall time) for
  an active companion's MANUAL_CONTROL answering it (AnswersOwed), and reads its links only
  there, so a run is deterministic for a seed and the same companion inputs.
- realtime: simulated time is paced by the wall clock (times `speedup`); links are read every
  tick.

Everything the board sends goes to every link; the tlog records each message once, with the
simulated clock as its timestamp (a fixed origin in lockstep, so two runs give identical bytes).
"""

from __future__ import annotations

import json
import signal
import sys
import time
from collections import Counter
from dataclasses import dataclass, field

from firmware_sim.board.firmware import TICK_HZ, Outgoing
from firmware_sim.simulation import Simulation
from protocol.endpoint import MavEndpoint
from protocol.links import Link, wait_readable
from protocol.peripheral import CameraFrame, LidarScan, encode_camera, encode_lidar
from protocol.tlog import TlogWriter

ONBOARD_CONTROLLER = 18  # MAV_TYPE_ONBOARD_CONTROLLER
# Lockstep runs stamp their tlog from this origin (2026-01-01T00:00:00Z) plus simulated time.
LOCKSTEP_EPOCH_UNIX_US = 1767225600 * 1_000_000
# Datagrams parsed at a time from each UDP link in realtime. Parsing costs ~20 us a datagram
# (pymavlink, one core), so a flood read 256 at a time held each 4.2 ms tick past its deadline
# until simulated time slipped and every stream (the heartbeat too) came late. Read a slice,
# then see the clock: a flood holds a tick at most a slice per link (~0.3 ms); what the loop
# cannot take overflows the socket's buffer and is counted there, as on a saturated radio.
# Byte streams (TCP, serial) read 32 bytes a datagram of the slice (protocol/links.py); the
# rest waits in the OS's buffer, and TCP slows its sender. Read a MiB a call, a TCP flood held
# the heartbeat 1.2 s.
REALTIME_READ_SLICE = 16


@dataclass
class RunnerConfig:
    lockstep: bool = False
    speedup: float = 1.0
    duration_s: float | None = None
    status_period_s: float = 5.0  # console status line, in simulated seconds (0: none)
    lockstep_timeout_s: float | None = None  # default: the board's command timeout
    wait_companion_s: float = 0.0  # lockstep: hold at t=0 until a companion heartbeats (0: do not)


@dataclass
class RunStats:
    ticks: int = 0
    wall_s: float = 0.0
    lockstep_waits: int = 0
    lockstep_timeouts: int = 0
    messages_out: int = 0
    messages_in: Counter = field(default_factory=Counter)
    handler_errors: int = 0
    realtime_slips: int = 0


class AnswersOwed:
    """Lockstep: the cues a companion has not answered yet. It answers each cue with one
    MANUAL_CONTROL, however late; counting them matches a late answer to its own cue, so the
    next barrier still waits for the next one instead of passing on the late one (which would
    put every later command one step late for the rest of the run).

    A companion that lost or skipped a cue stays one answer short for good: each barrier then
    gets the answer to its own cue and still times out. After WRITE_OFF_AFTER such barriers in
    a row the missing answers are written off."""

    WRITE_OFF_AFTER = 3

    def __init__(self) -> None:
        self.owed = 0
        self._short_barriers = 0  # barriers in a row that ended owed answers although some came
        self._answers_this_barrier = 0

    def cued(self) -> None:
        self.owed += 1

    def answered(self) -> None:
        self._answers_this_barrier += 1
        self.owed = max(0, self.owed - 1)  # answers nobody was cued for pay nothing in advance

    def settled(self) -> bool:
        return self.owed == 0

    def barrier_started(self) -> None:
        self._answers_this_barrier = 0

    def barrier_ended(self) -> None:
        if self.settled() or not self._answers_this_barrier:
            self._short_barriers = 0  # in step, or a companion that is only late
            return
        self._short_barriers += 1
        if self._short_barriers >= self.WRITE_OFF_AFTER:
            self.forget()

    def forget(self) -> None:
        self.owed = 0
        self._short_barriers = 0


class SimRunner:
    def __init__(
        self,
        sim: Simulation,
        endpoints: list[MavEndpoint],
        config: RunnerConfig,
        tlog: TlogWriter | None = None,
        peripherals: Link | None = None,
        out=sys.stdout,
    ):
        self.sim = sim
        self.endpoints = endpoints
        self.cfg = config
        self.tlog = tlog
        self.peripherals = peripherals
        self.out = out
        self.stats = RunStats()
        self._stop = False
        self._wall0 = time.monotonic()
        # The tlog's clock. Signatures keep the endpoints' own, the wall clock: a receiver judges a
        # new stream by its clock (at most a minute behind), and simulated time runs behind it in
        # lockstep (from 2026-01-01) and at --speedup below 1.
        self._utc0_us = LOCKSTEP_EPOCH_UNIX_US if config.lockstep else time.time_ns() // 1000
        self._answers = AnswersOwed()

    # --- clock --------------------------------------------------------------------------
    def utc_us(self) -> int:
        return self._utc0_us + self.sim.time_us

    def stop(self, *_args) -> None:
        self._stop = True

    # --- I/O ----------------------------------------------------------------------------
    def _flush_outbox(self) -> None:
        outbox = self.sim.take_outbox()
        if not outbox:
            return
        eps = self.endpoints
        tlog = self.tlog
        ts = self.utc_us()
        for item in outbox:
            first = None
            if item.link is None:
                for ep in eps:
                    b = ep.send(item.msg)
                    if first is None:
                        first = b
            elif 0 <= item.link < len(eps):
                first = eps[item.link].send(item.msg)
            if tlog is not None:
                if first is None and eps:
                    continue  # addressed to a link that is not ours (the internal RTK link)
                tlog.write(ts, first if first is not None else _pack_unsent(item.msg))
        self.stats.messages_out += len(outbox)

    def _flush_peripherals(self) -> None:
        records = self.sim.take_peripherals()
        if self.peripherals is None:
            return
        for r in records:
            if isinstance(r, LidarScan):
                self.peripherals.send(encode_lidar(r))
            elif isinstance(r, CameraFrame):
                self.peripherals.send(encode_camera(r))
        # Scans and frames cost ray casting and rendering: produce them only while someone listens.
        self.peripherals.recv()  # accepts new clients, reads (and ignores) anything they send
        listening = bool(getattr(self.peripherals, "clients", True))
        self.sim.lidar_enabled = self.sim.config.lidar and listening
        self.sim.camera_enabled = self.sim.camera is not None and listening

    def _read_links(self, limit: int | None = None) -> None:
        board = self.sim.board
        ts = self.utc_us()
        for idx, ep in enumerate(self.endpoints):
            for r in ep.receive(limit):
                if self.tlog is not None:
                    self.tlog.write(ts, r.frame)
                t = r.msg.get_type()
                self.stats.messages_in[t] += 1
                if t == "MANUAL_CONTROL":
                    self._answers.answered()
                try:
                    board.handle(r.msg, idx)
                except Exception as e:  # a message the firmware chokes on must not stop the vehicle
                    self.stats.handler_errors += 1
                    if self.stats.handler_errors <= 5:
                        print(f"offroad sim: {t} from {r.source} not handled: {e!r}", file=sys.stderr)

    def _update_link_health(self) -> None:
        lh = self.sim.board.link_health
        dropped = received = 0
        uns = bad = rep = 0
        for ep in self.endpoints:
            d = ep.dropped()
            uns += d.get("unsigned_rejected", 0)
            bad += d.get("bad_signature", 0)
            rep += d.get("replayed", 0)
            dropped += sum(v for k, v in d.items() if k != "garbage_bytes")
            received += ep.rx_messages
        lh.dropped, lh.received, lh.signing_rejected = dropped, received, (uns, bad, rep)

    def _companion_active(self) -> bool:
        """A companion is attached: an on-board computer's HEARTBEAT, or anyone's MANUAL_CONTROL,
        is recent (in simulated time)."""
        board = self.sim.board
        cmd_us = board.params.cmd_timeout_s * 1e6
        hb_us = board.params.hb_timeout_s * 1e6
        return any(
            board.now_us - p.last_command_us <= cmd_us
            or (p.mav_type == ONBOARD_CONTROLLER and board.now_us - p.last_heartbeat_us <= hb_us)
            for p in board.peers.values()
        )

    def _wait_for_companion(self) -> bool:
        """Lockstep start: hold simulated time at zero until an on-board computer heartbeats."""
        deadline = time.monotonic() + self.cfg.wait_companion_s
        links = [ep.link for ep in self.endpoints]
        while not self._stop and time.monotonic() < deadline:
            self._read_links()
            if any(p.mav_type == ONBOARD_CONTROLLER for p in self.sim.board.peers.values()):
                return True
            wait_readable(links, 0.05)
        return False

    def _lockstep_barrier(self) -> None:
        """Wait until every cue sent to the companion so far has its answer, or the timeout."""
        answers = self._answers
        answers.barrier_started()
        self._read_links()
        if not self._companion_active():
            answers.forget()  # a companion that went away owes nothing
            return
        if not answers.settled():
            self.stats.lockstep_waits += 1
            if self._wait_for_answers():
                self.stats.lockstep_timeouts += 1
        answers.barrier_ended()

    def _wait_for_answers(self) -> bool:
        """Read the links until no answer is owed; True if the timeout came first."""
        timeout = self.cfg.lockstep_timeout_s or self.sim.board.params.cmd_timeout_s
        deadline = time.monotonic() + timeout
        links = [ep.link for ep in self.endpoints]
        while not self._answers.settled() and not self._stop:
            left = deadline - time.monotonic()
            if left <= 0:
                return True
            wait_readable(links, min(left, 0.05))
            self._read_links()
        return False

    def _send_cue(self) -> None:
        sim = self.sim
        if self.cfg.lockstep and self._companion_active():
            self._answers.cued()
        # In lockstep, the step cue: stamped with the boundary it announces, like the frame taken there.
        sim.board.outbox.append(Outgoing(sim.board.system_time(self.utc_us(), sim.time_us // 1000)))

    # --- main loop ----------------------------------------------------------------------
    def run(self) -> RunStats:
        sim, cfg = self.sim, self.cfg
        end_tick = None if cfg.duration_s is None else int(round(cfg.duration_s * TICK_HZ))
        status_every = int(cfg.status_period_s * TICK_HZ) if cfg.status_period_s > 0 else 0
        links = [ep.link for ep in self.endpoints]
        if cfg.lockstep and cfg.wait_companion_s > 0 and sim.tick_count == 0:
            if not self._wait_for_companion() and self.out is not None:
                print(f"offroad sim: no companion heartbeat within {cfg.wait_companion_s:g} s; running without", file=self.out)
        self._wall0 = time.monotonic()
        t0_tick = sim.tick_count
        while not self._stop and (end_tick is None or sim.tick_count < end_tick):
            k = sim.tick_count
            at_step = k % sim.ticks_per_step == 0
            if cfg.lockstep:
                if at_step:
                    self._lockstep_barrier()
            else:
                self._read_links(REALTIME_READ_SLICE)
            if k % TICK_HZ == 0:
                self._update_link_health()
            sim.tick()
            if sim.tick_count % (sim.ticks_per_step if cfg.lockstep else TICK_HZ) == 0:
                self._send_cue()
            self._flush_outbox()
            if cfg.lockstep and (sim.peripheral_out or at_step):
                self._flush_peripherals()
            if status_every and k % status_every == 0:
                self._status_line()
            if not cfg.lockstep:
                # Pace against the wall clock; sleep in select() so input wakes us early.
                due = self._wall0 + (sim.tick_count - t0_tick) / (TICK_HZ * cfg.speedup)
                left = due - time.monotonic()
                while left > 0:  # input wakes the wait early: handle a slice of it, then wait on
                    wait_readable(links, left)
                    left = due - time.monotonic()
                    if left > 0:
                        self._read_links(REALTIME_READ_SLICE)
                        left = due - time.monotonic()
                if left < -0.1:
                    # The CPU fell behind: let simulated time slip rather than race to catch up,
                    # which would burst every stream at many times its rate.
                    self._wall0 -= left
                    self.stats.realtime_slips += 1
                # A frame taken at the end of the tick is stamped with the tick's end: it leaves
                # when the wall clock gets there, not a tick early.
                if sim.peripheral_out or at_step:
                    self._flush_peripherals()
        self.stats.ticks = sim.tick_count - t0_tick
        self.stats.wall_s = time.monotonic() - self._wall0
        if self.tlog is not None:
            self.tlog.flush()
        return self.stats

    def _status_line(self) -> None:
        if self.out is None:
            return
        sim = self.sim
        st, v, gps = sim.board.state, sim.vehicle.s, sim.gps
        print(
            f"[sim {sim.time_s:8.1f} s] mode {st.mode.name:<9} {'armed' if st.armed else 'disarmed':<8} "
            f"pos {v.north_m:7.2f} {v.east_m:7.2f} yaw {v.yaw_rad * 57.2958:6.1f} speed {v.speed_mps:4.2f} "
            f"fix {gps.mode} class {sim.true_class()} collisions {sim.collisions}"
            + (f" FAILSAFE({st.failsafe})" if st.failsafe else ""),
            file=self.out,
            flush=True,
        )

    def report(self) -> dict:
        sim, s = self.sim, self.stats
        return {
            "world": sim.world.name,
            "seed": sim.config.seed,
            "mode": "lockstep" if self.cfg.lockstep else f"realtime x{self.cfg.speedup:g}",
            "sim_time_s": round(sim.time_s, 3),
            "wall_time_s": round(s.wall_s, 3),
            "speed_x": round(s.ticks / TICK_HZ / s.wall_s, 2) if s.wall_s > 0 else None,
            "messages_out": s.messages_out,
            "messages_in": dict(s.messages_in),
            "lockstep_waits": s.lockstep_waits,
            "lockstep_timeouts": s.lockstep_timeouts,
            "handler_errors": s.handler_errors,
            "realtime_slips": s.realtime_slips,
            "collisions": sim.collisions,
            "resets": sim.reset_count,
            "distance_m": round(sim.vehicle.s.odometer_m, 2),
            "drive": dict(sim.board.drive_stats),
            "links": [ep.report() for ep in self.endpoints],
            "events": [{"time_s": t / 1e6, "text": text} for t, _sev, text in sim.board.events[-200:]],
        }


def _pack_unsent(msg) -> bytes:
    from protocol.dialect import mavlink
    from protocol.ids import BOARD_COMPONENT_ID, VEHICLE_SYSTEM_ID

    m = _pack_unsent.__dict__.setdefault("mav", mavlink.MAVLink(None, VEHICLE_SYSTEM_ID, BOARD_COMPONENT_ID))
    b = msg.pack(m)
    m.seq = (m.seq + 1) & 0xFF
    return b


def install_signal_handlers(runner: SimRunner) -> None:
    signal.signal(signal.SIGINT, runner.stop)
    signal.signal(signal.SIGTERM, runner.stop)


def write_report(path: str, report: dict) -> None:
    with open(path, "w") as f:
        json.dump(report, f, indent=2)
