"""The on-board computer's decisions, with no I/O of its own: what the daemon (onboard/daemon.py)
runs for each message, scan and frame, and what data collection and evaluation run in-process.

For every camera frame (a control step): the pose at the frame's timestamp from the estimator,
the stack of the last M frames, the aerial patch at that pose, one batched planning call, and
MANUAL_CONTROL with the first action of the best sequence. Any input that is stale or invalid
makes the step a brake command and a typed event instead: the vehicle never drives on bad data.
Lidar scans go to the board as OBSTACLE_DISTANCE and stop the vehicle for an obstacle ahead.
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from onboard import events as ev
from onboard.aerial.patch import Patch, PatchCutter, PatchSpec
from onboard.camera.source import Frame
from onboard.camera.stack import FrameStacker
from onboard.estimator.estimator import Estimator
from onboard.obstacles import StopConfig, VehicleGeometry, obstacle_ahead, obstacle_distance, points_in_vehicle_frame
from protocol import ids
from protocol.dialect import mavlink
from protocol.peripheral import PeripheralFormatError, check_lidar_meta
from protocol.statustext import TextIds, statustext_messages

COMPANION = int(ids.CustomMode.COMPANION)


class Engage(str, Enum):
    WAITING = "waiting"  # for the board, a position estimate, a full frame stack
    ARMING = "arming"
    ENGAGING = "engaging"
    ENGAGED = "engaged"
    HELD = "held"  # the board left COMPANION (failsafe, override): braking, not re-engaging
    RECORD_ONLY = "record_only"


@dataclass(frozen=True)
class PilotConfig:
    throttle: float = 1.0  # fraction of cruise speed while driving (the paper's constant throttle)
    history: int = 4
    image_hw: tuple[int, int] = (72, 128)
    geometry: VehicleGeometry = field(default_factory=VehicleGeometry)
    stop: StopConfig = field(default_factory=StopConfig)
    # Arm the board and take COMPANION mode once everything is ready. False with a model: shadow
    # mode, every step planned and recorded (reason "shadow:" and what it would have done:
    # "plan", "obstacle_avoid", "obstacle_stop"), nothing armed, engaged or commanded.
    engage: bool = True
    reengage_after_failsafe: bool = False  # a person decides after a failsafe, unless told otherwise
    max_frame_age_s: float = 0.3  # a frame this much older than the newest telemetry is stale
    # Frames of the stack further apart than this describe another motion than the model's
    # history of consecutive control steps (a camera that stalled and came back): two frames
    # lost in a row at 6 Hz (0.5 s) still pass, with room for the timestamps' jitter.
    max_stack_gap_s: float = 0.58
    # The model's step: the stack's frames are one control period apart (a faster camera's
    # frames between the steps are not planned, onboard/camera/steps.py); frames of the stack
    # less than half of it apart are another motion too.
    control_period_s: float = 1.0 / 6.0
    retry_period_s: float = 1.0  # between arming / engaging attempts
    record_patches: bool = True
    # The aerial patch's geometry: the model's (its metadata), or the SPEC's for collection.
    patch: PatchSpec = field(default_factory=PatchSpec)
    # The speed at which the control steps are as long as the model's (its step_m over the
    # control period); the pilot brakes while the board's CRUISE_SPEED x throttle differs by
    # more than speed_tolerance of it. None: not checked (a model that does not say).
    model_speed_mps: float | None = None
    speed_tolerance: float = 0.15
    # Realtime: a plan done this long after its frame arrived is not driven, the step brakes
    # (the daemon's deadline: two control periods). None: not judged (lockstep, in-process).
    plan_deadline_s: float | None = None


@dataclass
class StepResult:
    time_usec: int
    seq: int
    steer: float
    throttle: float
    braking: bool
    reason: str  # "plan", or why the step brakes
    plan: dict | None = None
    timings_ms: dict = field(default_factory=dict)


class Pilot:
    def __init__(self, config: PilotConfig, estimator: Estimator, planner=None, aerial_map=None, recorder=None,
                 model_inputs: tuple[str, ...] = ("ground", "aerial")):
        self.cfg = config
        self.est = estimator
        self.planner = planner  # onboard.plan.Planner, or None: record only
        self.aerial_map = aerial_map  # onboard.aerial.AerialMap, or None
        self.cutter = None  # made once the board's home is known (the map is put in its frame)
        self._cutter_home = None  # the home it was made for
        self.recorder = recorder  # onboard.recorder.DriveLogWriter, or None
        self.needs_aerial = planner is not None and "aerial" in model_inputs
        self.needs_ground = planner is not None and "ground" in model_inputs
        self.stacker = FrameStacker(config.history, config.image_hw, step_s=config.control_period_s)
        # The patch cut at each frame the stacker holds, None where the frame had no pose: the
        # same frames, in the same order, as the ground stack (both views describe one instant).
        self.aerial_history: deque[Patch | None] = deque(maxlen=config.history)
        self.outbox: list = []  # MAVLink messages for the board
        self.events: list[ev.StatusEvent] = []
        self.state = Engage.RECORD_ONLY if planner is None or not config.engage else Engage.WAITING
        self.held_why: str | None = None  # while HELD: one of onboard.holdfile.WHYS (the daemon keeps it across restarts)
        self.held_text = ""
        self._manual_since_hold = False  # the remote's mode switch seen in MANUAL since the pilot was held
        self.board_mode: int | None = None
        self.board_armed = False
        self._origin_asked_us = -(1 << 62)  # board time of the last request for HOME_POSITION and MAG_DEC
        self._companion_accepted = False  # ENGAGING: the board acknowledged COMPANION
        self.board_seen = False
        self.last_scan = None  # the newest usable scan
        self.lidar_heard = False  # any scan came, usable or not
        self.last_command: tuple[float, float] | None = None  # steer, throttle
        self._next_try_us = 0
        self._active_events: set[ev.Kind] = set()
        self._text_ids = TextIds()  # a text longer than one STATUSTEXT goes in chunks
        self._events_logged = 0
        self.steps = 0
        self.brakes = 0
        self.board_cruise_mps: float | None = None  # the board's CRUISE_SPEED, once it answers
        self._cruise_asked_us = -(1 << 62)

    # --- events --------------------------------------------------------------------------
    def _event(self, kind: ev.Kind, severity: int, text: str, once: bool = False, **data) -> None:
        """Record a typed event (and send it as STATUSTEXT). `once`: until the condition clears."""
        if once:
            if kind in self._active_events:
                return
            self._active_events.add(kind)
        if self.shadow:
            text = "shadow: " + text  # what it would have done: nothing here is sent to the board
        e = ev.StatusEvent(self.est.now_us, kind, severity, text, data)
        self.events.append(e)
        self.outbox.extend(statustext_messages(severity, "OBC: " + text, self._text_ids))

    def _clear(self, kind: ev.Kind, text: str) -> None:
        if kind in self._active_events:
            self._active_events.discard(kind)
            self._event(ev.Kind.RECOVERED, ev.INFO, text)

    # --- inputs --------------------------------------------------------------------------
    def on_message(self, msg) -> None:
        """A MAVLink message from the board."""
        if not ids.from_board(msg):
            return
        restarts = self.est.counts["restarts"]
        self.est.handle(msg)
        if self.est.counts["restarts"] > restarts and self.est.home is None:
            self._ask_for_origin()  # the board restarted: its home and declination are asked again
        t = msg.get_type()
        if t == "HEARTBEAT":
            first = not self.board_seen
            self.board_seen = True
            was_armed, self.board_armed = self.board_armed, bool(msg.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
            prev, self.board_mode = self.board_mode, int(msg.custom_mode)
            if self.state in (Engage.ENGAGED, Engage.ENGAGING) and was_armed and not self.board_armed:
                # A person disarmed it (the remote's arm switch): the board stays in COMPANION,
                # and re-arming must not drive off on the plans that come after.
                self._hold("override", ev.Kind.DISENGAGED, "board disarmed while driving (a person stopped it)")
            if first:
                self._ask_for_origin()
                if self.cfg.model_speed_mps is not None:
                    self.outbox.append(_cruise_speed_request())
                if self.state == Engage.WAITING and self.board_mode == int(ids.CustomMode.HOLD) \
                        and not self.cfg.reengage_after_failsafe:
                    # The board holds a failsafe from before this start (the daemon before it
                    # died, say): a restart must not drive off by itself.
                    self._hold("failsafe", ev.Kind.BOARD_FAILSAFE, "board is in HOLD (a failsafe): not engaging")
            # ENGAGED, or ENGAGING with COMPANION accepted (its COMMAND_ACK) before a heartbeat
            # showed it: either way the board was the pilot's, and leaving COMPANION now is the
            # failsafe or a person (the sticks moved at once), never a cue to ask again.
            taken = self.state == Engage.ENGAGED or (self.state == Engage.ENGAGING and self._companion_accepted)
            if taken and self.board_mode != COMPANION:
                failsafe = self.board_mode == int(ids.CustomMode.HOLD)
                text = f"board left COMPANION mode ({'failsafe' if failsafe else 'the remote took over'})"
                if failsafe and self.cfg.reengage_after_failsafe:
                    self.state = Engage.WAITING
                    self._event(ev.Kind.BOARD_FAILSAFE, ev.WARNING, text)
                else:
                    self._hold("failsafe" if failsafe else "override", ev.Kind.BOARD_FAILSAFE if failsafe else ev.Kind.DISENGAGED, text)
            elif self.state == Engage.ENGAGING and self.board_mode == COMPANION and prev != COMPANION:
                self.state = Engage.ENGAGED
                self._event(ev.Kind.ENGAGED, ev.INFO, "engaged: driving")
        elif t == "COMMAND_ACK" and msg.command == mavlink.MAV_CMD_DO_SET_MODE and self.state == Engage.ENGAGING \
                and msg.target_component == ids.ONBOARD_COMPONENT_ID:
            self._companion_accepted = msg.result == mavlink.MAV_RESULT_ACCEPTED
        elif t == "RC_CHANNELS" and msg.chancount >= ids.RC_MODE:  # a remote heard (none: 0 channels)
            self._on_mode_switch(int(getattr(msg, f"chan{ids.RC_MODE}_raw")))
        elif t == "PARAM_VALUE" and ids.param_name(msg) == CRUISE_SPEED_PARAM and math.isfinite(msg.param_value):
            if self.board_cruise_mps is None:  # "waiting for it" is over: a mismatch says so anew
                self._clear(ev.Kind.SPEED_MISMATCH, f"board's {CRUISE_SPEED_PARAM} {msg.param_value:.2f} m/s")
            self.board_cruise_mps = float(msg.param_value)  # also when a person sets it: the check follows
        for note in self.est.pop_notices():
            self._event(ev.Kind.ESTIMATOR_DISAGREES if "disagrees" in note else ev.Kind.ESTIMATOR, ev.NOTICE, note)

    def _on_mode_switch(self, pwm_us: int) -> None:
        """The remote's mode switch (RC channel 5), as the board reports it: put in MANUAL (low)
        after the pilot was held, then in AUTO (high), it hands the driving back. A switch left
        in AUTO hands nothing back by itself (after a restart, say). A ground station's override
        of the channel counts as a person's hand on it."""
        if pwm_us == 0 or pwm_us == 0xFFFF:  # channel unused
            return
        if pwm_us < MODE_SWITCH_MANUAL_US:
            self._manual_since_hold = True
        elif pwm_us > MODE_SWITCH_AUTO_US and self.state == Engage.HELD and self._manual_since_hold:
            self.state, self.held_why, self.held_text = Engage.WAITING, None, ""
            self._next_try_us = 0
            self._event(ev.Kind.HANDED_BACK, ev.INFO, "the remote's mode switch handed the driving back: engaging")

    def _hold(self, why: str, kind: ev.Kind, text: str) -> None:
        """Brake from now on and take COMPANION no more: a person decides, by moving the remote's
        mode switch to MANUAL and then AUTO (or restarting the daemon with --clear-hold)."""
        self.state, self.held_why, self.held_text = Engage.HELD, why, text
        self._manual_since_hold = False  # the switch must be seen in MANUAL from now on to hand back
        self._event(kind, ev.WARNING, text)

    def hold_from_before(self, why: str, text: str) -> None:
        """The daemon before this one was held (its state file says why): so is this one, even
        on a board in MANUAL, which a power-up leaves it in too."""
        if self.state == Engage.WAITING and not (why == "failsafe" and self.cfg.reengage_after_failsafe):
            self._hold(why, ev.Kind.DISENGAGED if why in ("override", "stopped") else ev.Kind.BOARD_FAILSAFE, text)

    def _ask_for_origin(self) -> None:
        """What the estimator needs from the board: the local origin and the declination."""
        self._origin_asked_us = self.est.now_us
        self.outbox.append(mavlink.MAVLink_command_long_message(
            ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, mavlink.MAV_CMD_REQUEST_MESSAGE, 0,
            mavlink.MAVLINK_MSG_ID_HOME_POSITION, 0, 0, 0, 0, 0, 0))
        self.outbox.append(mavlink.MAVLink_param_request_read_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, b"MAG_DEC", -1))

    def on_board_back(self) -> None:
        """The board's telemetry came back after a silence (it may have rebooted): what it said of
        its parameters is asked again before driving on it."""
        if self.cfg.model_speed_mps is not None:
            self.board_cruise_mps = None
            self._cruise_asked_us = -(1 << 62)

    def on_scan(self, scan) -> None:
        self.lidar_heard = True  # a Lidar is fitted: from now on the stop needs its scans
        try:
            check_lidar_meta(scan.angle_min_rad, scan.angle_increment_rad, scan.range_min_m, scan.range_max_m, len(scan.ranges_m))
        except PeripheralFormatError as e:  # dropped: the steps brake once the last good scan is too old
            self._event(ev.Kind.LIDAR_INVALID, ev.WARNING, f"Lidar scan {scan.seq} dropped: {e}", once=True)
            return
        self._clear(ev.Kind.LIDAR_INVALID, "Lidar scans valid again")
        self.last_scan = scan
        self.outbox.append(obstacle_distance(scan, scan.time_usec))
        if self.recorder is not None:
            self.recorder.lidar(scan)

    # --- the control step ----------------------------------------------------------------
    def on_frame(self, frame: Frame) -> StepResult:
        """One control step for the newest camera frame."""
        self.steps += 1
        if self.recorder is not None:
            self.recorder.camera(_as_camera_frame(frame))
        t = frame.time_usec
        if self.board_seen and (self.est.home is None or self.est.declination_rad is None) \
                and t - self._origin_asked_us >= self.cfg.retry_period_s * 1e6:
            self._ask_for_origin()  # the answer was lost (a radio, a UART error): asked until it comes
        try:
            restarted = self.stacker.push(frame)
        except ValueError as e:  # another camera mode than the model's: nothing to plan on
            result = StepResult(t, frame.seq, 0.0, 0.0, True, "camera_invalid")
            self._event(ev.Kind.CAMERA_INVALID, ev.WARNING, f"braking: {e}", once=True)
            self._command(result)
            if self.recorder is not None:
                self.recorder.step(frame.seq, t, self._step_record(result, None, None))
            return result
        self._clear(ev.Kind.CAMERA_INVALID, "camera frames fit again")
        if restarted:  # the camera restarted: so does the patches' history
            self.aerial_history.clear()
        pose = self.est.pose_at(t)
        status = self.est.status(max(t, self.est.now_us))  # stale also when frames come on and the IMU does not
        if self.aerial_map is not None and self.est.home is not None and self.est.home != self._cutter_home:
            # The map put in the board's local frame, again when its home moves (the estimator
            # then starts in the new frame): patches of the old frame would be cut elsewhere.
            self.cutter = PatchCutter(self.aerial_map.in_frame(self.est.home), self.cfg.patch)
            self._cutter_home = self.est.home
            self.aerial_history.clear()
        patch = None
        if pose is not None and self.cutter is not None:
            patch = self.cutter.cut(pose.north_m, pose.east_m, pose.yaw_rad, t, pose.pos_sigma_m)
            if self.recorder is not None and self.cfg.record_patches:
                self.recorder.aerial(frame.seq, t, patch.image, flags=0 if patch.complete else 1)
        self.aerial_history.append(patch)
        result = self._decide(frame, pose, status, patch)
        self._command(result)
        if self.recorder is not None:
            self.recorder.step(frame.seq, t, self._step_record(result, pose, patch))
        return result

    def _decide(self, frame: Frame, pose, status, patch) -> StepResult:
        t, seq = frame.time_usec, frame.seq

        def brake(reason: str, kind: ev.Kind | None = None, text: str = "") -> StepResult:
            if kind is not None:
                self._event(kind, ev.WARNING, text or reason, once=True)
            return StepResult(t, seq, 0.0, 0.0, True, reason)

        failed = getattr(self.recorder, "failed", None)
        if failed:  # a drive that cannot be recorded is not driven (a full disk, a failing card)
            doing = "braking: " if self.state != Engage.RECORD_ONLY else ""
            return brake("recorder_failure", ev.Kind.RECORDER_FAILURE, f"{doing}the drive log stopped: {failed}")
        if self.planner is None:
            return StepResult(t, seq, 0.0, 0.0, True, "record_only")
        if status.initialized and status.fresh and not status.gps_aiding:
            return brake("gps_lost", ev.Kind.GPS_LOST, "braking: GPS lost")
        self._clear(ev.Kind.GPS_LOST, "GPS back")
        if not status.usable:
            why = ("no estimate yet" if not status.initialized else "estimate stale" if not status.fresh
                   else f"pose sigma {status.pos_sigma_m:.2f} m" if status.pos_sigma_m > self.est.cfg.max_pos_sigma_m
                   else f"heading sigma {status.yaw_sigma_deg:.0f} deg" + ("" if self.est.declination_rad is not None
                                                                          else " (no MAG_DEC from the board yet)"))
            return brake("pose_invalid", ev.Kind.POSE_INVALID, f"braking: {why}")
        self._clear(ev.Kind.POSE_INVALID, "pose valid again")
        if pose is None:
            return brake("stale_pose", ev.Kind.STALE_POSE, "braking: no pose for the frame's time")
        self._clear(ev.Kind.STALE_POSE, "pose for frames again")
        age_s = (self.est.now_us - t) * 1e-6
        if age_s > self.cfg.max_frame_age_s:
            return brake("stale_camera", ev.Kind.STALE_CAMERA, f"braking: camera frame {age_s:.2f} s old")
        self._clear(ev.Kind.STALE_CAMERA, "camera fresh again")
        stack = self.stacker.stack()
        if stack is None:
            return brake("warming_up")
        if not stack.consecutive:
            self._event(ev.Kind.FRAMES_DROPPED, ev.NOTICE, f"frames dropped before {seq}", once=True)
        else:
            self._active_events.discard(ev.Kind.FRAMES_DROPPED)
        gap_s = stack.max_gap_s
        if gap_s > self.cfg.max_stack_gap_s:
            return brake("stack_gap", ev.Kind.STACK_GAP,
                         f"braking: frames of the stack {gap_s:.2f} s apart (at most {self.cfg.max_stack_gap_s:.2f} s)")
        if stack.min_gap_s < 0.5 * self.cfg.control_period_s:
            return brake("stack_gap", ev.Kind.STACK_GAP, f"braking: frames of the stack {stack.min_gap_s:.3f} s apart "
                         f"(the model's steps are {self.cfg.control_period_s:.3f} s)")
        self._clear(ev.Kind.STACK_GAP, "frame stack whole again")
        aerial = None
        if self.needs_aerial:
            if patch is None:
                return brake("no_aerial_map", ev.Kind.AERIAL_OFF_MAP, "braking: no aerial map for the model")
            if not patch.complete:
                return brake("aerial_off_map", ev.Kind.AERIAL_OFF_MAP, f"braking: aerial map covers {patch.coverage:.0%} of the patch")
            history = list(self.aerial_history)
            if len(history) < self.cfg.history or any(p is None for p in history):
                return brake("warming_up")  # a frame of the stack had no pose: wait until it leaves
            if not all(p.complete for p in history):
                return brake("aerial_off_map", ev.Kind.AERIAL_OFF_MAP, "braking: an earlier patch of the stack ran off the aerial map")
            aerial = _stack_images([p.image for p in history])
            self._clear(ev.Kind.AERIAL_OFF_MAP, "aerial map covers the vehicle again")
        mismatch = self._speed_mismatch(t)
        if mismatch is not None:
            return brake(*mismatch)
        if self.state == Engage.HELD:
            return StepResult(t, seq, 0.0, 0.0, True, "held")  # a person decides after a failsafe or override
        if self.state not in (Engage.ENGAGED, Engage.RECORD_ONLY):
            self._engage(t)
            return StepResult(t, seq, 0.0, 0.0, True, f"not_engaged:{self.state.value}")
        try:
            plan = self.planner.plan(stack.tensor if self.needs_ground else None, aerial)
        except Exception as e:  # any failure of the model is a reason to stop, never to crash
            return brake("model_failure", ev.Kind.MODEL_FAILURE, f"braking: model failed: {type(e).__name__}: {e}"[:120])
        if not math.isfinite(plan.action):
            return brake("model_failure", ev.Kind.MODEL_FAILURE, "braking: the model gave a non-finite plan")
        self._clear(ev.Kind.MODEL_FAILURE, "model working again")
        if self.cfg.plan_deadline_s is not None:
            late_s = time.monotonic() - frame.received_s
            if late_s > self.cfg.plan_deadline_s:
                return brake("plan_late", ev.Kind.PLAN_LATE,
                             f"braking: the plan came {late_s:.2f} s after its frame (deadline {self.cfg.plan_deadline_s:.2f} s)")
            self._clear(ev.Kind.PLAN_LATE, "plans in time again")
        steer = float(max(-1.0, min(1.0, plan.action)))
        throttle = self.cfg.throttle
        reason = "plan"
        scan = self.last_scan
        # A scan from the frame's time, give or take max_age_s (one from another clock, a board
        # that restarted, is neither).
        fresh = scan is not None and abs(t - scan.time_usec) * 1e-6 <= self.cfg.stop.max_age_s
        if self.lidar_heard and self.cfg.stop.stop_distance_m > 0 and not fresh:
            # The Lidar was there and went silent, or sends nothing usable: the stop cannot see.
            age = "none usable" if scan is None else f"the last usable {(t - scan.time_usec) * 1e-6:.2f} s from the frame"
            return brake("lidar_stale", ev.Kind.LIDAR_STALE, f"braking: no fresh Lidar scan ({age})")
        self._clear(ev.Kind.LIDAR_STALE, "Lidar scans again")
        if fresh:
            pts = points_in_vehicle_frame(scan, self.cfg.geometry)  # once for every steering checked
            d = obstacle_ahead(pts, steer, self.cfg.geometry, self.cfg.stop)
            if d is not None:
                # The best plan's path is blocked: steer the best-scored candidate whose path is
                # clear, and brake only when none is (else the vehicle waits before the obstacle
                # for as long as the model keeps preferring that way).
                clear = next((a for a in plan.alternatives
                              if a != steer and obstacle_ahead(pts, a, self.cfg.geometry, self.cfg.stop) is None), None)
                if clear is None:
                    throttle, reason = 0.0, "obstacle_stop"
                    self._event(ev.Kind.OBSTACLE_STOP, ev.WARNING, f"stopping: obstacle {d:.2f} m ahead", once=True)
                else:
                    steer, reason = clear, "obstacle_avoid"
                    self._clear(ev.Kind.OBSTACLE_STOP, "path clear")
            else:
                self._clear(ev.Kind.OBSTACLE_STOP, "path clear")
        if self.state == Engage.RECORD_ONLY:  # engage=False: what it would drive, recorded, never sent
            return StepResult(t, seq, steer, 0.0, True, f"shadow:{reason}", plan.to_log(), plan.timings_ms)
        return StepResult(t, seq, steer, throttle, throttle <= 0.0, reason, plan.to_log(), plan.timings_ms)

    def _speed_mismatch(self, t: int) -> tuple | None:
        """(reason, event kind, text) while the board's speed makes control steps of another
        length than the model's; None when they agree or the model does not say."""
        want = self.cfg.model_speed_mps
        if want is None:
            return None
        if self.board_cruise_mps is None:
            if t - self._cruise_asked_us >= self.cfg.retry_period_s * 1e6:
                self._cruise_asked_us = t
                self.outbox.append(_cruise_speed_request())
            return "speed_unknown", ev.Kind.SPEED_MISMATCH, f"braking: waiting for the board's {CRUISE_SPEED_PARAM}"
        speed = self.board_cruise_mps * self.cfg.throttle
        if not speed_fits(speed, want, self.cfg.speed_tolerance):
            return ("speed_mismatch", ev.Kind.SPEED_MISMATCH,
                    f"braking: the model's steps are driven at {want:.2f} m/s; the board's {CRUISE_SPEED_PARAM} "
                    f"{self.board_cruise_mps:.2f} m/s x throttle {self.cfg.throttle:.2f} drives {speed:.2f}")
        self._clear(ev.Kind.SPEED_MISMATCH, f"speed {speed:.2f} m/s fits the model's steps")
        return None

    # --- engaging ------------------------------------------------------------------------
    def _engage(self, now_us: int) -> None:
        if now_us < self._next_try_us or not self.board_seen:
            return
        self._next_try_us = now_us + int(self.cfg.retry_period_s * 1e6)
        if not self.board_armed:
            self.state = Engage.ARMING
            self.outbox.append(mavlink.MAVLink_command_long_message(
                ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0))
        elif self.board_mode != COMPANION:
            if self.state == Engage.ENGAGING and self._companion_accepted:
                return  # accepted: its heartbeat will show COMPANION (asking again would forget that)
            self.state, self._companion_accepted = Engage.ENGAGING, False
            self.outbox.append(mavlink.MAVLink_command_long_message(
                ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, mavlink.MAV_CMD_DO_SET_MODE, 0,
                mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, COMPANION, 0, 0, 0, 0, 0))
        else:
            self.state = Engage.ENGAGED
            self._event(ev.Kind.ENGAGED, ev.INFO, "engaged: driving")

    # --- outputs -------------------------------------------------------------------------
    def _command(self, r: StepResult) -> None:
        if self.state == Engage.RECORD_ONLY:
            return
        if r.braking:
            self.brakes += 1
        self.last_command = (r.steer, r.throttle)
        self.outbox.append(manual_control(r.steer, r.throttle))

    @property
    def shadow(self) -> bool:
        """Shadow mode (engage=False with a model): every step planned and recorded, nothing sent."""
        return self.state == Engage.RECORD_ONLY and self.planner is not None

    def brake_command(self) -> None:
        """Send a brake command now (the daemon's deadline and staleness watchdogs)."""
        if self.state == Engage.RECORD_ONLY:
            return
        self.last_command = (0.0, 0.0)
        self.brakes += 1
        self.outbox.append(manual_control(0.0, 0.0))

    def stop_commands(self) -> None:
        """The daemon stops (SIGTERM, --duration): brake now and, if driving, put the board in
        HOLD, rather than leave it on the last command until its failsafe. A person decides what
        comes next: the pilot is held ("stopped", which the daemon's state file keeps), so a
        daemon started later is held too, also one told to re-engage after a failsafe."""
        if self.state == Engage.RECORD_ONLY:
            return
        self.brake_command()
        # HOLD only for a board that is the pilot's: not one a person drives in MANUAL (the
        # pilot engaging, refused COMPANION while the sticks are moved)
        if self.state in (Engage.ENGAGED, Engage.ENGAGING) and (self.board_mode == COMPANION or self._companion_accepted):
            self.outbox.append(mavlink.MAVLink_command_long_message(
                ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, mavlink.MAV_CMD_DO_SET_MODE, 0,
                mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, int(ids.CustomMode.HOLD), 0, 0, 0, 0, 0))
            self._hold("stopped", ev.Kind.DISENGAGED, "stopped while driving: board put in HOLD")

    def repeat_command(self) -> None:
        if self.state != Engage.RECORD_ONLY and self.last_command is not None:
            self.outbox.append(manual_control(*self.last_command))

    def heartbeat(self):
        return mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavlink.MAV_AUTOPILOT_INVALID, 0, 0,
                                                 mavlink.MAV_STATE_ACTIVE, 3)

    def _step_record(self, r: StepResult, pose, patch) -> dict:
        rec = {
            "t_us": r.time_usec, "seq": r.seq, "steer": round(r.steer, 5), "throttle": r.throttle, "braking": r.braking,
            "reason": r.reason, "state": self.state.value,
        }
        if pose is not None:
            rec["pose"] = [round(pose.north_m, 4), round(pose.east_m, 4), round(pose.yaw_rad, 5), round(pose.pos_sigma_m, 4)]
        if patch is not None:
            rec["aerial_coverage"] = round(patch.coverage, 4)
        if r.plan is not None:
            rec["plan"] = r.plan
        if len(self.events) > self._events_logged:
            rec["events"] = [e.as_record() for e in self.events[self._events_logged :]]
            self._events_logged = len(self.events)
        return rec

    def take_outbox(self) -> list:
        out, self.outbox = self.outbox, []
        return out


def model_speed_mps(step_m: float | None, control_period_s: float) -> float | None:
    """The speed at which control steps of `control_period_s` are as long as a model's steps
    (PilotConfig.model_speed_mps); None for a model that does not say how long they are."""
    return None if step_m is None else step_m / control_period_s


def speed_fits(speed_mps: float, model_speed_mps: float, tolerance: float = PilotConfig.speed_tolerance) -> bool:
    return abs(speed_mps - model_speed_mps) <= tolerance * model_speed_mps


# The remote's mode switch (RC_MODE), in microseconds: above AUTO the companion may drive.
MODE_SWITCH_AUTO_US = 1700
MODE_SWITCH_MANUAL_US = 1300

CRUISE_SPEED_PARAM = "CRUISE_SPEED"  # the board's speed at full throttle, m/s (as ArduPilot Rover's)


def _cruise_speed_request():
    return mavlink.MAVLink_param_request_read_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, CRUISE_SPEED_PARAM.encode(), -1)


def manual_control(steer: float, throttle: float):
    return mavlink.MAVLink_manual_control_message(
        ids.VEHICLE_SYSTEM_ID, 0, int(round(max(-1.0, min(1.0, steer)) * ids.MANUAL_CONTROL_STEER_SCALE)),
        int(round(max(0.0, min(1.0, throttle)) * ids.MANUAL_CONTROL_THROTTLE_SCALE)), 0, 0,
    )


def _stack_images(images: list[np.ndarray]) -> np.ndarray:
    """HxWx3 uint8 images, oldest first -> float32 [3M, H, W] in [0, 1] (the model contract)."""
    return np.concatenate([np.moveaxis(im, 2, 0) for im in images], axis=0).astype(np.float32) * np.float32(1 / 255.0)


def _as_camera_frame(frame: Frame):
    from protocol.peripheral import CameraFrame

    return CameraFrame(0, frame.seq, frame.time_usec, frame.image)
