"""The board's firmware: the logic of the vehicle's ARM microcontroller.

It sees only what a real board sees (IMU, magnetometer, GPS, wheel speed, the remote's radio,
and MAVLink) and drives only what a real board drives (steering servo, motor, brake). The
emulator calls `tick` at 240 Hz after feeding that tick's sensor samples, and sends what
`tick` queued in `outbox` to every link.

Modes (HEARTBEAT.custom_mode, protocol/ids.py): MANUAL (the remote drives), COMPANION (the
on-board computer drives with MANUAL_CONTROL), HOLD (braked). docs/mavlink.md has the sequence
a companion uses to arm and engage, and the failsafe rules.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from firmware_sim.base_station import RtcmReassembler, count_rtcm3_frames
from firmware_sim.board.ekf import BoardEkf, EkfParams
from firmware_sim.board.params import FIELD_BY_ID, PARAM_IDS, PARAM_RANGES, BoardParams
from firmware_sim.sensors.gps import GpsFix
from firmware_sim.vehicle import Actuation, VehicleParams
from protocol import ids
from protocol.dialect import mavlink as mav
from protocol.geo import Home
from protocol.ids import CustomMode
from protocol.statustext import TextIds, statustext_messages

TICK_HZ = 240
PREDICT_EVERY = 8
INT16_MAX = 32767  # MANUAL_CONTROL: an axis that is not given
# Telemetry periods in ticks (SPEC rates) and phase offsets that spread them over ticks.
SCHEDULE = {
    "imu": (4, 0),  # HIGHRES_IMU 60 Hz
    "predict": (8, 0),  # EKF prediction 30 Hz, from the integrated gyro
    "nav": (8, 1),  # ATTITUDE, LOCAL_POSITION_NED, GLOBAL_POSITION_INT 30 Hz
    "rc": (48, 2),  # RC_CHANNELS 5 Hz
    "est": (48, 26),  # ESTIMATOR_STATUS 5 Hz
    "sys": (240, 3),  # HEARTBEAT, SYS_STATUS 1 Hz
    "wheel": (8, 5),  # wheel-speed fusion 30 Hz
    "mag": (24, 7),  # compass heading fusion 10 Hz
    "home": (2400, 4),  # HOME_POSITION every 10 s (and on request)
    "odom": (24, 9),  # WHEEL_DISTANCE 10 Hz (the motor's hall sensors)
    "servo": (24, 11),  # SERVO_OUTPUT_RAW 10 Hz
}
SENSORS = (
    mav.MAV_SYS_STATUS_SENSOR_3D_GYRO
    | mav.MAV_SYS_STATUS_SENSOR_3D_ACCEL
    | mav.MAV_SYS_STATUS_SENSOR_3D_MAG
    | mav.MAV_SYS_STATUS_SENSOR_GPS
    | mav.MAV_SYS_STATUS_SENSOR_RC_RECEIVER
    | mav.MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS
    | mav.MAV_SYS_STATUS_AHRS
    | mav.MAV_SYS_STATUS_SENSOR_PROXIMITY
    | mav.MAV_SYS_STATUS_SENSOR_BATTERY
)


@dataclass
class Peer:
    """A MAVLink peer heard on some link."""

    system_id: int
    component_id: int
    mav_type: int = -1
    last_heartbeat_us: int = -(10**12)
    last_command_us: int = -(10**12)
    command: tuple[int, int, int, int] = (0, 0, 0, 0)  # MANUAL_CONTROL x, y, z, r
    link: int = 0


@dataclass
class LinkHealth:
    """What the emulator reports per link in SYS_STATUS (filled in by the runner)."""

    dropped: int = 0
    received: int = 0
    signing_rejected: tuple[int, int, int] = (0, 0, 0)  # unsigned, bad signature, replayed


@dataclass
class Outgoing:
    msg: object
    link: int | None = None  # None: every link


@dataclass
class BoardState:
    armed: bool = False
    mode: CustomMode = CustomMode.MANUAL
    failsafe: str = ""  # reason while latched, "" when clear
    controller: tuple[int, int] | None = None  # the peer that engaged COMPANION
    proximity_stop: bool = False
    rc_lost: bool = False
    override_active: bool = False


class Board:
    def __init__(self, home: Home, vehicle: VehicleParams, params: BoardParams | None = None,
                 ekf_params: EkfParams | None = None, system_id: int = ids.VEHICLE_SYSTEM_ID):
        self.home = home
        self.vehicle = vehicle  # the geometry the firmware is configured for
        self.params = params or BoardParams()
        self.ekf = BoardEkf(ekf_params or EkfParams())
        self.system_id = system_id
        self.state = BoardState()
        self.tick_count = 0
        self.now_us = 0
        self.outbox: list[Outgoing] = []
        self.peers: dict[tuple[int, int], Peer] = {}
        self.link_health = LinkHealth()
        self.events: list[tuple[int, int, str]] = []  # (time_us, severity, text), also sent as STATUSTEXT
        self.text_ids = TextIds()  # of its chunked texts (the emulator's SIM: ones go out as the board's too)
        # Sensor accumulators between HIGHRES_IMU samples.
        self._acc_sum = [0.0] * 6
        self._acc_n = 0
        self._pred_sum = [0.0] * 6
        self._pred_n = 0
        self._imu_last = (0.0, 0.0, -9.8, 0.0, 0.0, 0.0)
        self._mag = (0.2, 0.0, 0.5)
        self._wheel_speed = 0.0
        self.odometer_m = 0.0  # integrated wheel speed, reported in WHEEL_DISTANCE
        self._gps: GpsFix | None = None
        self._gps_pending: list[GpsFix] = []
        # Remote radio: the physical receiver's channels, and a ground station's override.
        self._rc_radio: list[int] | None = None
        self._rc_radio_us = -(10**12)
        self._rc_override: list[int] = [0] * 8
        self._rc_override_us = -(10**12)
        self.rejected_scans = 0  # OBSTACLE_DISTANCE whose angles are not numbers
        self._arm_switch: bool | None = None  # last position of the remote's arm switch
        self._arm_pending = False
        self._obstacles: tuple[float, float, list[int]] | None = None  # angle0, increment (deg), cm
        self._obstacles_us = -(10**12)
        self._obstacle_distance_max_cm = 0
        self._prox_clear_since_us: int | None = None
        self._rtcm = RtcmReassembler()
        self.rtcm_for_gps: list[int] = []  # valid RTCM3 frame counts for the receiver
        self.battery_used_mah = 0.0
        self.actuation = Actuation()
        self.commanded_steer = 0.0
        self.drive_stats = {"failsafes": 0, "overrides": 0, "proximity_stops": 0}

    # ====================================================================================
    # Sensor inputs (called by the emulator each tick before `tick`)
    # ====================================================================================
    def on_imu(self, sample: tuple[float, float, float, float, float, float]) -> None:
        s = self._acc_sum
        for k in range(6):
            s[k] += sample[k]
        self._acc_n += 1
        self._imu_last = sample

    def on_mag(self, mag: tuple[float, float, float]) -> None:
        self._mag = mag

    def on_wheel_speed(self, speed_mps: float) -> None:
        self._wheel_speed = speed_mps
        self.odometer_m += speed_mps / TICK_HZ

    def on_gps(self, fix: GpsFix) -> None:
        self._gps_pending.append(fix)

    def on_rc_radio(self, channels: list[int] | None) -> None:
        """The remote's receiver output this tick, or None without a radio signal."""
        if channels is not None:
            self._rc_radio = channels
            self._rc_radio_us = self.now_us

    # ====================================================================================
    # MAVLink input
    # ====================================================================================
    def handle(self, msg, link: int = 0) -> None:
        t = msg.get_type()
        src = (msg.get_srcSystem(), msg.get_srcComponent())
        if src == (self.system_id, ids.BOARD_COMPONENT_ID):
            return  # our own messages echoed back by a link
        peer = self.peers.get(src)
        if peer is None:
            peer = self.peers[src] = Peer(*src)
        peer.link = link
        if t == "HEARTBEAT":
            peer.mav_type = msg.type
            peer.last_heartbeat_us = self.now_us
        elif t == "MANUAL_CONTROL":
            # INT16_MAX marks an axis invalid (MAVLink): a command without its steering or its
            # throttle is none, so a companion that sends only those goes stale and is braked
            if msg.target in (0, self.system_id) and INT16_MAX not in (msg.y, msg.z):
                peer.command = (msg.x, msg.y, msg.z, msg.r)
                peer.last_command_us = self.now_us
        elif t == "COMMAND_LONG":
            if msg.target_system in (0, self.system_id) and msg.target_component in (0, ids.BOARD_COMPONENT_ID):
                self._command(msg, peer, link)
        elif t == "SET_MODE":
            if msg.target_system == self.system_id:
                self._set_mode(int(msg.custom_mode), peer, link, ack_command=None)
        elif t == "RC_CHANNELS_OVERRIDE":
            if msg.target_system in (0, self.system_id):
                if (self.now_us - self._rc_override_us) * 1e-6 > self.params.rc_override_timeout_s:
                    self._rc_override = [0] * 8  # an override that expired brings none of its channels back
                vals = [msg.chan1_raw, msg.chan2_raw, msg.chan3_raw, msg.chan4_raw,
                        msg.chan5_raw, msg.chan6_raw, msg.chan7_raw, msg.chan8_raw]
                for k, v in enumerate(vals):
                    if v == 0:
                        self._rc_override[k] = 0  # released back to the radio
                    elif v != 0xFFFF and 800 <= v <= 2200:
                        self._rc_override[k] = v
                self._rc_override_us = self.now_us
        elif t == "OBSTACLE_DISTANCE":
            # Only this vehicle's Lidar (another system's on a shared radio would clear or
            # block this one's path), and only a scan whose rays have angles.
            if src[0] != self.system_id:
                return
            inc = msg.increment_f if msg.increment_f > 0 else float(msg.increment)
            if not (math.isfinite(msg.angle_offset) and math.isfinite(inc)):
                self.rejected_scans += 1
                if self.rejected_scans == 1:
                    self._event(mav.MAV_SEVERITY_WARNING, "OBSTACLE_DISTANCE dropped: angles not finite")
                return
            self._obstacles = (float(msg.angle_offset), inc, list(msg.distances))
            self._obstacle_distance_max_cm = int(msg.max_distance)
            self._obstacles_us = self.now_us
        elif t == "GPS_RTCM_DATA":
            data = bytes(msg.data[: msg.len])
            blob = self._rtcm.add(msg.flags, data)
            if blob:
                self.rtcm_for_gps.append(count_rtcm3_frames(blob))
        elif t in ("PARAM_REQUEST_LIST", "PARAM_REQUEST_READ", "PARAM_SET") \
                and not (msg.target_system in (0, self.system_id) and msg.target_component in (0, ids.BOARD_COMPONENT_ID)):
            return  # another vehicle's parameters (a ground station on a shared radio)
        elif t == "PARAM_REQUEST_LIST":
            for k, name in enumerate(PARAM_IDS):
                self.outbox.append(Outgoing(self._param_value(name, k), link))
        elif t == "PARAM_REQUEST_READ":
            name = FIELD_BY_ID.get(msg.param_id)
            if name is None and 0 <= msg.param_index < len(PARAM_IDS):
                name = list(PARAM_IDS)[msg.param_index]
            if name is not None:
                self.outbox.append(Outgoing(self._param_value(name, list(PARAM_IDS).index(name)), link))
        elif t == "PARAM_SET":
            name = FIELD_BY_ID.get(msg.param_id)
            if name is not None:
                value = held = float(msg.param_value)
                top = self.vehicle.cruise_speed_mps
                lo, hi = PARAM_RANGES.get(name, (-math.inf, math.inf))
                if not math.isfinite(value) or not (name == "cruise_speed_mps" or lo <= value <= hi):
                    held = float(getattr(self.params, name))  # refused: the parameter keeps its value
                elif name == "cruise_speed_mps" and (value < 0.0 or value > top * (1 + 1e-6)):
                    # the speed controller cannot pass the motor's top speed: hold what it can drive (a
                    # float32 of the top speed itself, as a station writes back what it read, is no more)
                    held = min(max(value, 0.0), top)
                setattr(self.params, name, held)
                if name == "mag_declination_deg":
                    self._use_declination(held)
                # the PARAM_VALUE that answers says the value held, as the parameter protocol has it
                if held == value:
                    self._event(mav.MAV_SEVERITY_INFO, f"param {msg.param_id} = {value:g}")
                elif not math.isfinite(value):
                    self._event(mav.MAV_SEVERITY_WARNING, f"param {msg.param_id} = {value} refused: not a number")
                elif name == "cruise_speed_mps":
                    self._event(mav.MAV_SEVERITY_WARNING, f"param {msg.param_id} = {value:g} out of range: held at {held:g}")
                else:
                    self._event(mav.MAV_SEVERITY_WARNING, f"param {msg.param_id} = {value:g} refused: not in {lo:g}..{hi:g}")
                self.outbox.append(Outgoing(self._param_value(name, list(PARAM_IDS).index(name))))
        elif t == "MISSION_REQUEST_LIST":
            self.outbox.append(Outgoing(mav.MAVLink_mission_count_message(src[0], src[1], 0, msg.mission_type), link))
        elif t == "TIMESYNC":
            if msg.tc1 == 0:
                self.outbox.append(Outgoing(mav.MAVLink_timesync_message(tc1=self.now_us * 1000, ts1=msg.ts1), link))

    def _param_value(self, name: str, index: int):
        return mav.MAVLink_param_value_message(
            PARAM_IDS[name].encode(), float(getattr(self.params, name)), mav.MAV_PARAM_TYPE_REAL32, len(PARAM_IDS), index
        )

    def _ack(self, command: int, result: int, peer: Peer, link: int) -> None:
        self.outbox.append(Outgoing(mav.MAVLink_command_ack_message(command, result, 0, 0, peer.system_id, peer.component_id), link))

    def _command(self, msg, peer: Peer, link: int) -> None:
        c = msg.command
        # A parameter a command reads that is not a number is denied (MAVLink's NaN in one it does
        # not read is "unset": a disarm's force flag, say)
        reads = {mav.MAV_CMD_COMPONENT_ARM_DISARM: (msg.param1,), mav.MAV_CMD_DO_SET_MODE: (msg.param1, msg.param2),
                 mav.MAV_CMD_REQUEST_MESSAGE: (msg.param1,)}.get(c, ())
        if not all(math.isfinite(v) for v in reads):
            self._event(mav.MAV_SEVERITY_WARNING, f"command {c} denied: parameters not numbers")
            self._ack(c, mav.MAV_RESULT_DENIED, peer, link)
        elif c == mav.MAV_CMD_COMPONENT_ARM_DISARM:
            if msg.param1 not in (0.0, 1.0):  # junk is neither: it must not disarm a vehicle driving
                self._ack(c, mav.MAV_RESULT_DENIED, peer, link)
                return
            if msg.param1 == 1.0:
                if not self.ekf.initialized:
                    self._event(mav.MAV_SEVERITY_WARNING, "arming denied: no position estimate yet")
                    self._ack(c, mav.MAV_RESULT_DENIED, peer, link)
                    return
                if not self.state.armed:
                    self.state.armed = True
                    self._event(mav.MAV_SEVERITY_INFO, f"armed by {peer.system_id}/{peer.component_id}")
            elif self.state.armed:
                self.state.armed = False
                self._event(mav.MAV_SEVERITY_INFO, f"disarmed by {peer.system_id}/{peer.component_id}")
            self._ack(c, mav.MAV_RESULT_ACCEPTED, peer, link)
        elif c == mav.MAV_CMD_DO_SET_MODE:
            if not int(msg.param1) & mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
                self._ack(c, mav.MAV_RESULT_DENIED, peer, link)
                return
            self._set_mode(int(msg.param2), peer, link, ack_command=c)
        elif c == mav.MAV_CMD_REQUEST_MESSAGE and int(msg.param1) == mav.MAVLINK_MSG_ID_HOME_POSITION:
            self._ack(c, mav.MAV_RESULT_ACCEPTED, peer, link)
            self.outbox.append(Outgoing(self._home_position(), link))
        else:
            self._ack(c, mav.MAV_RESULT_UNSUPPORTED, peer, link)

    def _set_mode(self, custom: int, peer: Peer, link: int, ack_command: int | None) -> None:
        def ack(result: int) -> None:
            if ack_command is not None:
                self._ack(ack_command, result, peer, link)

        try:
            mode = CustomMode(custom)
        except ValueError:
            self._event(mav.MAV_SEVERITY_WARNING, f"mode {custom} unknown")
            ack(mav.MAV_RESULT_DENIED)
            return
        st = self.state
        if mode == CustomMode.COMPANION:
            reason = self._engage_refusal(peer)
            if reason:
                self._event(mav.MAV_SEVERITY_WARNING, f"COMPANION refused: {reason}")
                ack(mav.MAV_RESULT_DENIED)
                return
            if st.failsafe:
                self._event(mav.MAV_SEVERITY_NOTICE, f"failsafe cleared by re-engage ({st.failsafe})")
            st.failsafe = ""
            st.controller = (peer.system_id, peer.component_id)
            st.override_active = False
        if mode != st.mode:
            self._event(mav.MAV_SEVERITY_INFO, f"mode {st.mode.name} -> {mode.name}")
        st.mode = mode
        if mode == CustomMode.MANUAL:
            st.failsafe = ""
        ack(mav.MAV_RESULT_ACCEPTED)

    def commanded_by_companion(self) -> bool:
        """Some peer's MANUAL_CONTROL is fresh (within the command timeout)."""
        timeout_us = self.params.cmd_timeout_s * 1e6
        return any(self.now_us - p.last_command_us <= timeout_us for p in self.peers.values())

    def _engage_refusal(self, peer: Peer) -> str:
        p = self.params
        if not self.state.armed:
            return "not armed"
        if (self.now_us - peer.last_heartbeat_us) * 1e-6 > p.hb_timeout_s:
            return "no fresh HEARTBEAT from the requester"
        if (self.now_us - peer.last_command_us) * 1e-6 > p.cmd_timeout_s:
            return "no fresh MANUAL_CONTROL from the requester"
        if self._remote_deflected():
            return "remote sticks are not centred"
        return ""

    # ====================================================================================
    # The 240 Hz loop
    # ====================================================================================
    def reset_estimator(self) -> None:
        """Restart pose fusion (the emulator moved the vehicle, as carrying it would)."""
        self.ekf = BoardEkf(self.ekf.p)  # with its parameters, MAG_DEC as last set included

    def _use_declination(self, deg: float) -> None:
        # The compass heading is corrected by it from the next fusion on.
        self.ekf.p = dataclasses.replace(self.ekf.p, declination_rad=math.radians(deg))

    def tick(self, tick_count: int, now_us: int) -> None:
        self.tick_count = k = tick_count
        self.now_us = now_us
        dt = 1.0 / TICK_HZ
        ekf = self.ekf
        for fix in self._gps_pending:
            self._gps = fix
            if fix.fix_type >= 3:
                n, e, d = self.home.lla_to_ned(fix.lat_deg, fix.lon_deg, fix.alt_m)
                ekf.fuse_gps(now_us, fix.time_usec, n, e, fix.vel_n_mps, fix.vel_e_mps, fix.h_acc_m, fix.vel_acc_mps, d)
            self.outbox.append(Outgoing(self._gps_raw(fix)))
        self._gps_pending.clear()
        if k % 4 == 0 and self._acc_n:  # HIGHRES_IMU: the mean of the 240 Hz samples (anti-aliasing)
            n = self._acc_n
            avg = [v / n for v in self._acc_sum]
            self.outbox.append(Outgoing(self._highres_imu(avg)))
            ps = self._pred_sum
            for i in range(6):
                ps[i] += self._acc_sum[i]
            self._pred_n += n
            self._acc_sum = [0.0] * 6
            self._acc_n = 0
            if k % PREDICT_EVERY == 0:
                n = self._pred_n
                ekf.predict(now_us, n * dt, (ps[3] / n, ps[4] / n, ps[5] / n), (ps[0] / n, ps[1] / n, ps[2] / n))
                self._pred_sum = [0.0] * 6
                self._pred_n = 0
        if (k - SCHEDULE["wheel"][1]) % SCHEDULE["wheel"][0] == 0:
            ekf.fuse_wheel_speed(self._wheel_speed)
        if (k - SCHEDULE["mag"][1]) % SCHEDULE["mag"][0] == 0:
            ekf.fuse_mag(self._mag)
        for text in ekf.pop_events():
            self._event(mav.MAV_SEVERITY_WARNING if "reject" in text or "reset" in text else mav.MAV_SEVERITY_INFO, text)
        # Servo and motor outputs update at 60 Hz; the companion watchdog runs every tick.
        if k % 4 == 0 or (self.state.mode == CustomMode.COMPANION and self._companion_stale()):
            self._arbitrate()
        self.battery_used_mah += (0.2 + 8.0 * self.actuation.throttle * (not self.actuation.brake)) * dt / 3.6

        if (k - SCHEDULE["nav"][1]) % SCHEDULE["nav"][0] == 0:
            self.outbox.extend(self._nav_messages())
        if (k - SCHEDULE["servo"][1]) % SCHEDULE["servo"][0] == 0:
            self.outbox.append(Outgoing(self._servo_output()))
        if (k - SCHEDULE["rc"][1]) % SCHEDULE["rc"][0] == 0:
            self.outbox.append(Outgoing(self._rc_channels()))
        if (k - SCHEDULE["est"][1]) % SCHEDULE["est"][0] == 0:
            self.outbox.append(Outgoing(self._estimator_status()))
        if (k - SCHEDULE["sys"][1]) % SCHEDULE["sys"][0] == 0:
            self.outbox.append(Outgoing(self._heartbeat()))
            self.outbox.append(Outgoing(self._sys_status()))
        if (k - SCHEDULE["home"][1]) % SCHEDULE["home"][0] == 0:
            self.outbox.append(Outgoing(self._home_position()))
        if (k - SCHEDULE["odom"][1]) % SCHEDULE["odom"][0] == 0:
            self.outbox.append(Outgoing(mav.MAVLink_wheel_distance_message(now_us, 1, [self.odometer_m] + [0.0] * 15)))

    # --- who drives ---------------------------------------------------------------------
    def _remote_channels(self) -> list[int] | None:
        radio = self._rc_radio if (self.now_us - self._rc_radio_us) * 1e-6 <= self.params.rc_timeout_s else None
        if (self.now_us - self._rc_override_us) * 1e-6 <= self.params.rc_override_timeout_s and any(self._rc_override):
            base = list(radio) if radio is not None else [ids.RC_NEUTRAL_US] * 8
            for k, v in enumerate(self._rc_override):
                if v:
                    base[k] = v
            return base
        return radio

    def _remote_deflected(self) -> bool:
        ch = self._remote_channels()
        if ch is None:
            return False
        db = self.params.override_deadband_us
        return abs(ch[ids.RC_STEERING - 1] - ids.RC_NEUTRAL_US) > db or abs(ch[ids.RC_THROTTLE - 1] - ids.RC_NEUTRAL_US) > db

    def _arm_switch_update(self, ch: list[int] | None) -> None:
        if ch is None:
            return
        v = ch[ids.RC_ARM - 1]
        pos = True if v > 1700 else (False if v < 1300 else self._arm_switch)
        if pos != self._arm_switch:
            if self._arm_switch is not None or pos:
                self._arm_pending = bool(pos)
                if not pos and self.state.armed:
                    self.state.armed = False
                    self._event(mav.MAV_SEVERITY_INFO, "disarmed by the remote's switch")
            self._arm_switch = pos
        if self._arm_pending and not self.state.armed and self.ekf.initialized:
            self.state.armed = True
            self._arm_pending = False
            self._event(mav.MAV_SEVERITY_INFO, "armed by the remote's switch")

    def _companion_stale(self) -> bool:
        peer = self.peers.get(self.state.controller) if self.state.controller else None
        if peer is None:
            return True
        # ">=": the brake engages no later than the timeout after the newest command.
        return (self.now_us - peer.last_command_us) * 1e-6 >= self.params.cmd_timeout_s or (
            self.now_us - peer.last_heartbeat_us
        ) * 1e-6 >= self.params.hb_timeout_s

    def _arbitrate(self) -> None:
        st, p = self.state, self.params
        now = self.now_us
        ch = self._remote_channels()
        self._arm_switch_update(ch)
        if ch is None and not st.rc_lost:
            st.rc_lost = True
            self._event(mav.MAV_SEVERITY_WARNING, "remote signal lost")
        elif ch is not None and st.rc_lost:
            st.rc_lost = False
            self._event(mav.MAV_SEVERITY_INFO, "remote signal back")

        steer, throttle, brake = 0.0, 0.0, True
        if st.mode == CustomMode.COMPANION:
            peer = self.peers.get(st.controller) if st.controller else None
            cmd_age = (now - peer.last_command_us) * 1e-6 if peer else math.inf
            hb_age = (now - peer.last_heartbeat_us) * 1e-6 if peer else math.inf
            if self._remote_deflected():
                st.mode = CustomMode.MANUAL
                st.override_active = True
                self.drive_stats["overrides"] += 1
                self._event(mav.MAV_SEVERITY_WARNING, "REMOTE OVERRIDE: remote took control, mode MANUAL")
            elif cmd_age >= p.cmd_timeout_s or hb_age >= p.hb_timeout_s:
                what = f"MANUAL_CONTROL {cmd_age:.2f} s old" if cmd_age >= p.cmd_timeout_s else f"HEARTBEAT {hb_age:.2f} s old"
                st.failsafe = f"companion stale: {what}"
                st.mode = CustomMode.HOLD
                self.drive_stats["failsafes"] += 1
                self._event(mav.MAV_SEVERITY_CRITICAL, f"FAILSAFE: {st.failsafe}; braking")
            else:
                x, y, z, r = peer.command
                steer = max(-1.0, min(1.0, y / ids.MANUAL_CONTROL_STEER_SCALE))
                throttle = max(0.0, min(1.0, z / ids.MANUAL_CONTROL_THROTTLE_SCALE))
                brake = throttle <= 0.0
        if st.mode == CustomMode.MANUAL:
            if ch is None:
                steer, throttle, brake = 0.0, 0.0, True
            else:
                steer = max(-1.0, min(1.0, (ch[ids.RC_STEERING - 1] - ids.RC_NEUTRAL_US) / 500.0))
                thr = (ch[ids.RC_THROTTLE - 1] - ids.RC_NEUTRAL_US) / 500.0
                throttle = max(0.0, min(1.0, thr))
                brake = thr < -0.1
        if not st.armed or st.mode == CustomMode.HOLD:
            throttle, brake = 0.0, True
        self.commanded_steer = steer
        if self._proximity_blocked(steer):
            throttle, brake = 0.0, True
        # The speed controller: a throttle command is a fraction of CRUISE_SPEED; the motor's
        # output a fraction of the vehicle's top speed (the two are equal unless CRUISE_SPEED is
        # set, and PARAM_SET holds it at most at the top speed).
        top_mps = self.vehicle.cruise_speed_mps
        want_mps = throttle * max(0.0, p.cruise_speed_mps)
        if throttle > 0.0 and want_mps <= 0.0:
            brake = True  # asked to drive at 0 m/s (CRUISE_SPEED 0): the speed controller holds it still
        throttle = min(1.0, want_mps / top_mps) if top_mps > 0 else 0.0
        self.actuation = Actuation(steer=steer, throttle=throttle, brake=brake)

    def _proximity_blocked(self, steer: float) -> bool:
        st, p = self.state, self.params
        # PRX_STOP_DIST <= 0 turns the stop off (evaluation, collection without it): the corridor
        # test below would otherwise still brake for a return beside the front (along in -0.3..0)
        enabled = p.proximity_stop_m > 0.0
        fresh = enabled and self._obstacles is not None and (self.now_us - self._obstacles_us) * 1e-6 <= p.obstacle_timeout_s
        blocked = False
        nearest = math.inf
        if fresh:
            angle0, inc, dist = self._obstacles
            max_cm = self._obstacle_distance_max_cm
            vp = self.vehicle
            kappa = math.tan(steer * vp.max_steer_rad) / vp.wheelbase_m
            front, lidar_x = vp.front_reach_m, vp.lidar_forward_m
            half = vp.half_width_m + p.proximity_margin_m
            for k, d_cm in enumerate(dist):
                if d_cm == 0xFFFF or d_cm == 0 or d_cm > max_cm:
                    continue
                d = d_cm / 100.0
                a = math.radians(angle0 + k * inc)
                x, y = lidar_x + d * math.cos(a), d * math.sin(a)
                if abs(kappa) < 1e-3:
                    along, lateral = x - front, abs(y)
                else:
                    r = 1.0 / kappa  # turning centre at (0, r); r > 0 turning right
                    rho = math.hypot(x, y - r)
                    lateral = abs(rho - abs(r))
                    phi = math.atan2(x, (r - y) if r > 0 else (y - r))
                    along = abs(r) * phi - front
                if lateral < half and 0.0 < along + 0.3 and along < p.proximity_stop_m:
                    blocked = True
                    nearest = min(nearest, along)
        if blocked:
            self._prox_clear_since_us = None  # the path must be clear for 0.3 s on end to release
        if blocked and not st.proximity_stop:
            st.proximity_stop = True
            self.drive_stats["proximity_stops"] += 1
            self._event(mav.MAV_SEVERITY_WARNING, f"PROXIMITY STOP: obstacle {max(0.0, nearest):.2f} m ahead")
        elif not blocked and st.proximity_stop:
            # Hysteresis: the path must stay clear briefly before the stop releases.
            if self._prox_clear_since_us is None:
                self._prox_clear_since_us = self.now_us
            elif (self.now_us - self._prox_clear_since_us) * 1e-6 >= 0.3:
                st.proximity_stop = False
                self._event(mav.MAV_SEVERITY_INFO, "proximity stop released: path clear")
        return st.proximity_stop

    # --- events -------------------------------------------------------------------------
    def _event(self, severity: int, text: str) -> None:
        self.events.append((self.now_us, severity, text))
        self.outbox.extend(Outgoing(m) for m in statustext_messages(severity, text, self.text_ids))

    # --- telemetry ----------------------------------------------------------------------
    def _heartbeat(self):
        st = self.state
        base = mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
        if st.armed:
            base |= mav.MAV_MODE_FLAG_SAFETY_ARMED
        if st.mode == CustomMode.MANUAL:
            base |= mav.MAV_MODE_FLAG_MANUAL_INPUT_ENABLED
        elif st.mode == CustomMode.COMPANION:
            base |= mav.MAV_MODE_FLAG_GUIDED_ENABLED
        if st.failsafe:
            status = mav.MAV_STATE_CRITICAL
        else:
            status = mav.MAV_STATE_ACTIVE if st.armed else mav.MAV_STATE_STANDBY
        return mav.MAVLink_heartbeat_message(mav.MAV_TYPE_GROUND_ROVER, mav.MAV_AUTOPILOT_GENERIC, base, int(st.mode), status, 3)

    def system_time(self, utc_us: int, boot_ms: int):
        """SYSTEM_TIME: the emulator sends it at 1 Hz in realtime, and in lockstep at every control
        step boundary, as the cue that the board is waiting for that step's command."""
        return mav.MAVLink_system_time_message(utc_us, boot_ms)

    def _home_position(self):
        h = self.home
        return mav.MAVLink_home_position_message(
            int(round(h.lat_deg * 1e7)), int(round(h.lon_deg * 1e7)), int(round(h.alt_m * 1000)), 0.0, 0.0, 0.0,
            [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0, self.now_us,
        )

    def _sys_status(self):
        ekf = self.ekf
        health = SENSORS
        if self._gps is None or self._gps.fix_type < 3:
            health &= ~mav.MAV_SYS_STATUS_SENSOR_GPS
        if self.state.rc_lost:
            health &= ~mav.MAV_SYS_STATUS_SENSOR_RC_RECEIVER
        if not ekf.gps_aiding(self.now_us):
            health &= ~mav.MAV_SYS_STATUS_AHRS
        lh = self.link_health
        drop_rate = int(min(10000, 10000 * lh.dropped / max(1, lh.dropped + lh.received)))
        voltage_mv = int(max(19800, 25200 - 1.2 * self.battery_used_mah))
        remaining = int(max(0, 100 - self.battery_used_mah / 50))
        u16 = lambda v: int(min(v, 0xFFFF))  # noqa: E731 (counters saturate in the message)
        return mav.MAVLink_sys_status_message(
            onboard_control_sensors_present=SENSORS, onboard_control_sensors_enabled=SENSORS,
            onboard_control_sensors_health=health, load=250, voltage_battery=voltage_mv, current_battery=1500,
            battery_remaining=remaining, drop_rate_comm=drop_rate, errors_comm=u16(lh.dropped),
            errors_count1=u16(lh.signing_rejected[0]), errors_count2=u16(lh.signing_rejected[1]),
            errors_count3=u16(lh.signing_rejected[2]), errors_count4=0,
        )

    def _highres_imu(self, avg: list[float]):
        m = self._mag
        fields = 0x1FF | (1 << 12)  # accel, gyro, mag, temperature
        return mav.MAVLink_highres_imu_message(
            self.now_us, avg[0], avg[1], avg[2], avg[3], avg[4], avg[5], m[0], m[1], m[2], 1013.25, 0.0, 0.0, 30.0, fields, 0
        )

    def _nav_messages(self) -> list[Outgoing]:
        ekf = self.ekf
        ms = self.now_us // 1000
        att = Outgoing(mav.MAVLink_attitude_message(ms, ekf.roll, ekf.pitch, ekf.x[2], self._imu_last[3], self._imu_last[4], ekf.yaw_rate))
        if not ekf.initialized:
            return [att]  # no position before the estimator has an origin fix
        n, e, yaw, v, _ = ekf.x
        vn, ve = v * math.cos(yaw), v * math.sin(yaw)
        lat, lon, alt = self.home.ned_to_lla(n, e, ekf.z_m)
        hdg = int(math.degrees(yaw) % 360.0 * 100) % 36000
        return [
            att,
            Outgoing(mav.MAVLink_local_position_ned_message(ms, n, e, ekf.z_m, vn, ve, 0.0)),
            Outgoing(mav.MAVLink_global_position_int_message(
                ms, int(round(lat * 1e7)), int(round(lon * 1e7)), int(round(alt * 1000)), int(round(-ekf.z_m * 1000)),
                int(round(vn * 100)), int(round(ve * 100)), 0, hdg,
            )),
        ]

    def _servo_output(self):
        """What the board drives, whoever commands it: servo 1 steering, 3 motor, 4 brake (PWM us).
        Data collection reads the actions from it."""
        a = self.actuation
        return mav.MAVLink_servo_output_raw_message(
            self.now_us & 0xFFFFFFFF, 0, int(round(1500 + 500 * a.steer)), 1500,
            int(round(1500 + 500 * (0.0 if a.brake else a.throttle))), 2000 if a.brake else 1000, 0, 0, 0, 0,
        )

    def _gps_raw(self, f: GpsFix):
        speed = math.hypot(f.vel_n_mps, f.vel_e_mps)
        cog = int(math.degrees(math.atan2(f.vel_e_mps, f.vel_n_mps)) % 360 * 100) % 36000 if speed > 0.2 else 0xFFFF
        return mav.MAVLink_gps_raw_int_message(
            f.time_usec, f.fix_type, int(round(f.lat_deg * 1e7)), int(round(f.lon_deg * 1e7)), int(round(f.alt_m * 1000)),
            int(f.hdop * 100), int(f.hdop * 150), int(round(speed * 100)), cog, f.satellites,
            int(round(f.alt_m * 1000)), int(f.h_acc_m * 1000), int(f.v_acc_m * 1000), int(f.vel_acc_mps * 1000), 0, 0,
        )

    def _rc_channels(self):
        ch = self._remote_channels()
        chans = list(ch) if ch is not None else [0] * 8
        chans = (chans + [0] * 18)[:18]
        return mav.MAVLink_rc_channels_message(self.now_us // 1000, 8 if ch is not None else 0, *chans, 255 if ch is not None else 0)

    def _estimator_status(self):
        ekf = self.ekf
        flags = 0
        if ekf.initialized:
            flags |= mav.ESTIMATOR_ATTITUDE | mav.ESTIMATOR_VELOCITY_HORIZ | mav.ESTIMATOR_POS_HORIZ_REL | mav.ESTIMATOR_PRED_POS_HORIZ_REL
            if ekf.gps_aiding(self.now_us):
                flags |= mav.ESTIMATOR_POS_HORIZ_ABS | mav.ESTIMATOR_PRED_POS_HORIZ_ABS
            else:
                flags |= mav.ESTIMATOR_CONST_POS_MODE if ekf.horizontal_accuracy_m() > 5.0 else 0
        if ekf.gps_glitching:
            flags |= mav.ESTIMATOR_GPS_GLITCH
        return mav.MAVLink_estimator_status_message(
            self.now_us, flags, ekf.vel_test_ratio, ekf.pos_test_ratio, 0.0, ekf.mag_test_ratio, 0.0, 0.0,
            ekf.horizontal_accuracy_m(), 0.5,
        )
