"""The on-board daemon: one process, one loop. It reads the board's MAVLink and the camera (and
Lidar), runs the Pilot for every frame, sends heartbeats and commands, watches the deadline,
and records the drive.

Realtime: a step's command must go out before the next frame is due; a late plan keeps the
last command for at most one more step, then the daemon brakes (and says so). Lockstep (with
`offroad sim --lockstep`): a frame is planned once the board's SYSTEM_TIME cue for its step
has arrived (so all telemetry up to the frame is in), and exactly one command answers it.
"""

from __future__ import annotations

import signal
import sys
import time
from dataclasses import dataclass, field, replace

from onboard import events as ev
from onboard.camera.source import Frame
from onboard.camera.steps import StepFrames
from onboard.clock import BoardClock
from onboard.estimator.estimator import Estimator, EstimatorConfig
from onboard.holdfile import Hold, HoldFileError, hold_now, load_hold, save_hold
from onboard.pilot import Engage, Pilot, PilotConfig
from onboard.recorder.drivelog import DriveLogWriter
from protocol import ids
from protocol.endpoint import MavEndpoint
from protocol.links import open_link, wait_readable
from protocol.signing import SigningConfig

LOCKSTEP_EPOCH_UNIX_US = 1767225600 * 1_000_000  # the emulator's lockstep origin (2026-01-01)


@dataclass
class DaemonConfig:
    link: str = "udpout:127.0.0.1:14551"
    peripherals: str = "tcp:127.0.0.1:5770"
    camera: str = "stream"  # "stream": from the peripheral stream; else an OpenCV device index or pipeline
    lockstep: bool = False
    duration_s: float | None = None  # of board time, from the first telemetry
    heartbeat_period_s: float = 0.5
    control_period_s: float = 1.0 / 6.0
    camera_stale_s: float = 0.5
    signing: SigningConfig | None = None
    status_period_s: float = 5.0
    board_lost_s: float = 3.0  # no telemetry this long: BOARD_LOST (and, in lockstep, the run is over)
    lockstep_end_s: float = 0.5  # lockstep: the emulator closed the peripheral stream and sent nothing this long: its run is over
    pilot: PilotConfig = field(default_factory=PilotConfig)
    estimator: EstimatorConfig = field(default_factory=EstimatorConfig)
    # Where the pilot's hold is kept across restarts (onboard/holdfile.py); None: not kept.
    # Realtime only: a lockstep emulator starts as a board just powered up.
    state_file: str | None = None


class Daemon:
    def __init__(self, config: DaemonConfig, planner=None, aerial_map=None, recorder: DriveLogWriter | None = None,
                 model_inputs: tuple[str, ...] = ("ground", "aerial"), out=sys.stdout):
        self.cfg = config
        self.out = out
        self.recorder = recorder
        self.ep = MavEndpoint(open_link(config.link), ids.VEHICLE_SYSTEM_ID, ids.ONBOARD_COMPONENT_ID, config.signing)
        self.clock = BoardClock()
        self.camera = self._open_camera()
        pilot_cfg = replace(config.pilot, control_period_s=config.control_period_s)
        if not config.lockstep and pilot_cfg.plan_deadline_s is None:  # a plan that late is not driven
            pilot_cfg = replace(pilot_cfg, plan_deadline_s=2 * config.control_period_s)
        self.pilot = Pilot(pilot_cfg, Estimator(config.estimator), planner, aerial_map, recorder, model_inputs)
        self._stop = False
        self._queue: list[Frame] = []  # frames not yet planned (realtime keeps only the newest)
        # Realtime: one frame a control step from a camera that may run faster.
        self.steps = StepFrames(config.control_period_s)
        self._cue_ms = -1
        self._first_board_us: int | None = None
        self._last_cmd_host = None
        self._repeated = False
        self._last_hb_host = 0.0
        self._steps_since_hb = 0
        self._camera_stale_reported = False
        self._last_status_host = time.monotonic()
        self._last_board_host: float | None = None
        self._board_lost = False
        self._last_scan_seq = -1
        self.skipped_frames = 0
        self.late_steps = 0
        self.ended = "running"  # why the loop ended, for the report
        self._state_file = None if config.lockstep else config.state_file
        self._kept_why: str | None = None  # the hold the state file says
        self._hold_retry_at = 0.0  # after a failed write of the state file
        self._take_hold_from_before()

    # --- the hold across restarts -----------------------------------------------------
    def _take_hold_from_before(self) -> None:
        if self._state_file is None:
            return
        try:
            before = load_hold(self._state_file)
        except HoldFileError as e:  # what it said is unknown: held, as the safe guess
            before = Hold("unknown", str(e), 0.0)
        if before is None:
            return
        self._kept_why = before.why
        self.pilot.hold_from_before(before.why, f"held since the last run ({before.text}): mode switch to MANUAL, then AUTO, to drive")

    def _keep_hold(self) -> None:
        """Write the pilot's hold when it changes, so that a restart keeps it."""
        why = self.pilot.held_why
        if self._state_file is None or why == self._kept_why or self.pilot.state == Engage.RECORD_ONLY:
            return  # (a run that never drives leaves a hold as it found it)
        now = time.monotonic()
        if now < self._hold_retry_at:
            return
        try:
            save_hold(self._state_file, None if why is None else hold_now(why, self.pilot.held_text))
            self._kept_why = why
            self.pilot._clear(ev.Kind.HOLD_NOT_KEPT, "the state file is written again")
        except OSError as e:  # a full disk, say: said once, tried again every second
            self._hold_retry_at = now + 1.0
            text = ("the hold will not outlive a restart" if why is not None
                    else "a restart would still be held (the state file still says so)")
            self.pilot._event(ev.Kind.HOLD_NOT_KEPT, ev.WARNING, f"{text}: {e.strerror or e}", once=True)

    def _open_camera(self):
        if self.cfg.camera == "stream":
            from onboard.camera.stream import PeripheralStreamSource

            return PeripheralStreamSource(self.cfg.peripherals, stale_after_s=self.cfg.camera_stale_s)
        from onboard.camera.opencv import OpenCvSource

        device = int(self.cfg.camera) if self.cfg.camera.isdigit() else self.cfg.camera
        return OpenCvSource(device, self.clock.board_us, stale_after_s=self.cfg.camera_stale_s)

    def stop(self, *_args) -> None:
        self._stop = True

    # --- clock --------------------------------------------------------------------------
    def unix_us(self) -> int:
        if self.cfg.lockstep:
            return LOCKSTEP_EPOCH_UNIX_US + self.pilot.est.now_us
        return time.time_ns() // 1000

    # --- I/O ----------------------------------------------------------------------------
    def _send(self, msg) -> None:
        buf = self.ep.send(msg)
        if self.recorder is not None:
            self.recorder.telemetry(self.unix_us(), buf)

    def _flush(self) -> None:
        for m in self.pilot.take_outbox():
            self._send(m)

    def _read_board(self) -> None:
        for r in self.ep.receive():
            if self.recorder is not None:
                self.recorder.telemetry(self.unix_us(), r.frame)  # everything on the link is logged
            if not ids.from_board(r.msg):
                continue  # a ground station's or another vehicle's: neither telemetry nor a cue
            self._last_board_host = time.monotonic()
            if self._board_lost:
                self._board_lost = False
                self.pilot._event(ev.Kind.RECOVERED, ev.INFO, "board telemetry back")
                self.pilot.on_board_back()
            t = r.msg.get_type()
            if t == "SYSTEM_TIME":
                self._cue_ms = max(self._cue_ms, int(r.msg.time_boot_ms))
            elif t == "HIGHRES_IMU":
                self.clock.observe(time.monotonic(), int(r.msg.time_usec))
            self.pilot.on_message(r.msg)
        if self._first_board_us is None and self.pilot.est.now_us:
            self._first_board_us = self.pilot.est.now_us

    def _read_camera(self) -> None:
        frames = self.camera.poll()
        if frames:
            if self.cfg.lockstep:
                self._queue.extend(frames)  # every frame of a lockstep run is one step: answer each
            else:
                for f in frames:
                    if self.steps.take(f):  # it starts a step: it replaces one not yet planned
                        self.skipped_frames += len(self._queue)
                        self._queue = [f]
        scan_fn = getattr(self.camera, "latest_scan", None)
        scan = scan_fn() if scan_fn else None
        if scan is not None and scan.seq != self._last_scan_seq:
            self._last_scan_seq = scan.seq
            self.pilot.on_scan(scan)

    def _heartbeat(self) -> None:
        self._send(self.pilot.heartbeat())
        self._last_hb_host = time.monotonic()

    # --- the loop -----------------------------------------------------------------------
    def run(self) -> dict:
        cfg = self.cfg
        period = cfg.control_period_s
        links = [self.ep.link]
        self._heartbeat()
        self.ended = "stopped"  # by a signal, unless one of the ends below comes first
        while not self._stop:
            now = time.monotonic()
            if cfg.duration_s is not None and self._first_board_us is not None and \
                    (self.pilot.est.now_us - self._first_board_us) * 1e-6 >= cfg.duration_s - period:
                self.ended = "duration"
                break
            if cfg.lockstep and self._emulator_done(now):
                # the emulator's run is over (it closes its stream as it exits): an end, not a lost board
                self.ended = "emulator_done"
                break
            if self._last_board_host is not None and now - self._last_board_host > cfg.board_lost_s:
                if not self._board_lost:
                    self._board_lost = True
                    self.pilot._event(ev.Kind.BOARD_LOST, ev.CRITICAL, f"no telemetry from the board for {cfg.board_lost_s:g} s")
                if cfg.lockstep:
                    self.ended = "board_lost"
                    break  # a lockstep run ends when the emulator does
            if not cfg.lockstep and now - self._last_hb_host >= cfg.heartbeat_period_s:
                self._heartbeat()
            self._read_board()
            self._keep_hold()
            self._read_camera()
            frame = self._queue[0] if self._queue else None
            if frame is not None and (not cfg.lockstep or self._cue_ms >= frame.time_usec // 1000):
                self._queue.pop(0)
                if cfg.lockstep:
                    if self._steps_since_hb % 3 == 0:
                        self._heartbeat()  # heartbeats on the step cue keep lockstep runs deterministic
                    self._steps_since_hb += 1
                t0 = time.monotonic()
                self.pilot.on_frame(frame)
                self._flush()
                self._last_cmd_host = time.monotonic()
                self._repeated = False
                if not cfg.lockstep and self._last_cmd_host - t0 > period:
                    self.late_steps += 1
                self._camera_stale_reported = False
            elif not cfg.lockstep:
                self._watchdog(now, period)
            self._flush()
            if self.recorder is not None:
                self.recorder.flush_if_due()
            if cfg.status_period_s and now - self._last_status_host >= cfg.status_period_s:
                self._last_status_host = now
                self._status_line()
            if not self._queue or (cfg.lockstep and self._cue_ms < self._queue[0].time_usec // 1000):
                wait_readable(links + self._camera_links(), 0.02)
        return self.report()

    def _emulator_done(self, now: float) -> bool:
        """Lockstep: the peripheral stream closed by the emulator, no telemetry for
        lockstep_end_s and every frame answered, what came since the last look included."""
        def quiet() -> bool:
            return self._last_board_host is not None and now - self._last_board_host > self.cfg.lockstep_end_s

        if not (getattr(self.camera, "closed_by_server", False) and quiet()):
            return False
        self._read_board()
        self._read_camera()
        return not self._queue and quiet()

    def _camera_links(self) -> list:
        sock = getattr(self.camera, "link", None)
        return [sock] if sock is not None and hasattr(sock, "filenos") else []

    def _watchdog(self, now: float, period: float) -> None:
        """No new command for a step: repeat the last once; for two: brake. In shadow mode
        nothing is sent, but the events say what would have braked (a stalled camera, a late plan)."""
        p = self.pilot
        if (p.state == Engage.RECORD_ONLY and not p.shadow) or self._last_cmd_host is None:
            return
        idle = now - self._last_cmd_host
        if idle > 2 * period:
            p.brake_command()
            self._last_cmd_host = now - period  # brake again every step while nothing comes
            self.late_steps += 1
            stale = bool(getattr(self.camera, "stale", False))
            if stale and not self._camera_stale_reported:
                self._camera_stale_reported = True
                p._event(ev.Kind.STALE_CAMERA, ev.WARNING, "braking: the camera stopped")
            elif not stale:
                p._event(ev.Kind.PLAN_LATE, ev.WARNING, "braking: no plan for two steps", once=True)
        elif idle > period * 1.2 and not self._repeated:
            p.repeat_command()
            self._repeated = True

    def _status_line(self) -> None:
        if self.out is None:
            return
        p, st = self.pilot, self.pilot.est.status()
        print(f"[onboard {p.est.now_us / 1e6:8.1f} s] {p.state.value:<10} steps {p.steps} brakes {p.brakes} "
              f"pose sigma {st.pos_sigma_m:.3f} m gps {'ok' if st.gps_aiding else 'LOST'} skipped {self.skipped_frames} "
              f"late {self.late_steps}", file=self.out, flush=True)

    def report(self) -> dict:
        p = self.pilot
        cam = self.camera.status() if hasattr(self.camera, "status") else None
        return {
            "board_time_s": round(p.est.now_us / 1e6, 3),
            "ended": self.ended,
            "state": p.state.value,
            "steps": p.steps,
            "brake_steps": p.brakes,
            "skipped_frames": self.skipped_frames,
            "frames_between_steps": self.steps.between,
            "camera_interval_s": self.steps.frame_interval_s,
            "late_steps": self.late_steps,
            "camera": None if cam is None else {"stale": cam.stale, **cam.stats.__dict__},
            "events": [e.as_record() for e in p.events[-100:]],
            "link": self.ep.report(),
            "estimator": {"crosscheck_samples": p.est.check.samples, "crosscheck_within": p.est.check.within,
                          "rejected_inputs": p.est.ekf.rejected_inputs},
        }

    def close(self) -> None:
        try:
            self.pilot.stop_commands()
            self._flush()  # the brake and the HOLD first: the state file's fsyncs may take a while
            self._hold_retry_at = 0.0  # the last chance to keep it: not put off by a failed write before
            self._keep_hold()  # a restart finds the pilot held by this stop, not by a failsafe
            self._flush()  # (a hold_not_kept said)
        except Exception as e:  # noqa: BLE001 - a link already gone: the board's own failsafe brakes
            print(f"offroad onboard: the stop's brake was not sent: {e}", file=sys.stderr)
        self.ep.close()
        self.camera.close()


def install_signal_handlers(daemon: Daemon) -> None:
    signal.signal(signal.SIGINT, daemon.stop)
    signal.signal(signal.SIGTERM, daemon.stop)
