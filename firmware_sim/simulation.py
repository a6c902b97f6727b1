"""One emulated vehicle in one world: the physics, the sensors, the RTK base station and the
board's firmware, advanced together in 240 Hz ticks of simulated time.

The simulation has no I/O of its own. `offroad sim` (firmware_sim/runner.py) moves the board's
MAVLink to real links; in-process users (collection, evaluation, tests) call `tick`/`step`
and exchange messages with `board.handle` and `outbox`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from firmware_sim.base_station import BaseStation
from firmware_sim.board.ekf import EkfParams
from firmware_sim.board.firmware import SCHEDULE, TICK_HZ, Board, Outgoing
from firmware_sim.board.params import BoardParams
from firmware_sim.explore import ExploreDriver, ExploreParams, neutral_channels
from firmware_sim.faults import Fault, Faults
from firmware_sim.noise import NormalStream, UniformStream, spawn
from firmware_sim.sensors.gps import GpsParams, GpsReceiver
from firmware_sim.sensors.imu import Imu, ImuParams, specific_force_body
from firmware_sim.sensors.lidar import Lidar, LidarParams
from firmware_sim.sensors.magnetometer import Magnetometer, MagParams
from firmware_sim.suspension import Suspension, SuspensionParams
from firmware_sim.vehicle import Vehicle, VehicleParams, path_clearance_m
from firmware_sim.world import World, load_world
from protocol import ids
from protocol.dialect import mavlink as mav
from protocol.endpoint import MavEndpoint
from protocol.links import MemoryLink
from protocol.peripheral import FLAG_SYNTHETIC, LidarScan
from protocol.statustext import statustext_messages

DT_S = 1.0 / TICK_HZ


@dataclass
class SimConfig:
    world: str = "train"
    seed: int = 0
    control_rate_hz: float = 6.0
    drive: str = "none"  # "explore": the exploration driver holds the remote; "none": idle remote
    on_collision: str = "stop"  # "stop": stay against the obstacle; "reset": new free pose after 1 s
    base_station: bool = True
    truth: bool = True  # send OFFROAD_TRUTH (the emulator's ground truth)
    lidar: bool = True
    camera: bool = True  # render the ground camera at every control step boundary
    camera_size: tuple[int, int] = (72, 128)  # height, width
    # Frames a second; None: one a control step. A real camera runs faster (30 Hz), and the
    # companion takes one frame a control step from it; a lockstep companion answers every
    # frame, so lockstep needs the control rate.
    camera_rate_hz: float | None = None
    # The board's boot clock at the start: a board up this long already (its 32-bit microsecond
    # stamps, SERVO_OUTPUT_RAW's, wrap at 4,295 s). A whole number of control steps.
    start_time_s: float = 0.0
    faults: tuple[Fault, ...] = ()
    start_pose: tuple[float, float, float] | None = None  # north, east, yaw; None: random free pose
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    board: BoardParams = field(default_factory=BoardParams)
    imu: ImuParams = field(default_factory=ImuParams)
    mag: MagParams = field(default_factory=MagParams)
    gps: GpsParams = field(default_factory=GpsParams)
    lidar_params: LidarParams = field(default_factory=LidarParams)
    suspension: SuspensionParams = field(default_factory=SuspensionParams)
    explore: ExploreParams = field(default_factory=ExploreParams)

    def __post_init__(self) -> None:
        if self.drive not in ("explore", "none"):
            raise ValueError(f"drive must be 'explore' or 'none', not {self.drive!r}")
        if self.on_collision not in ("stop", "reset"):
            raise ValueError(f"on_collision must be 'stop' or 'reset', not {self.on_collision!r}")
        ratio = TICK_HZ / self.control_rate_hz
        if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(f"the control rate must divide the {TICK_HZ} Hz tick rate")
        if self.start_time_s < 0:
            raise ValueError("the start time must not be negative")
        if self.camera_rate_hz is not None:
            def whole(x: float) -> bool:
                return x >= 1 and abs(x - round(x)) < 1e-9

            if not (whole(self.camera_rate_hz / self.control_rate_hz) and whole(TICK_HZ / self.camera_rate_hz)):
                raise ValueError(f"the camera rate ({self.camera_rate_hz:g} Hz) must be a whole multiple of the control rate "
                                 f"({self.control_rate_hz:g} Hz) that divides the {TICK_HZ} Hz tick rate")


class Simulation:
    def __init__(self, config: SimConfig, world: World | None = None):
        self.config = c = config
        self.world = world if world is not None else load_world(c.world)
        self.ticks_per_step = int(round(TICK_HZ / c.control_rate_hz))
        self.ticks_per_frame = self.ticks_per_step if c.camera_rate_hz is None else int(round(TICK_HZ / c.camera_rate_hz))
        self.faults = Faults(tuple(c.faults))
        seed = c.seed
        self.vehicle = Vehicle(self.world, c.vehicle)
        self._pose_rng = spawn(seed, "pose")
        n0, e0, y0 = c.start_pose if c.start_pose is not None else self.world.sample_free_pose(self._pose_rng)
        self.vehicle.reset(n0, e0, y0)
        board_params = c.board
        board_params.cruise_speed_mps = c.vehicle.cruise_speed_mps
        board_params.mag_declination_deg = self.world.mag_declination_deg
        ekf = EkfParams(declination_rad=math.radians(self.world.mag_declination_deg))
        self.board = Board(self.world.home, c.vehicle, board_params, ekf)
        self.suspension = Suspension(c.suspension, DT_S, NormalStream(spawn(seed, "road")), UniformStream(spawn(seed, "bumps")))
        self.imu = Imu(c.imu, DT_S, NormalStream(spawn(seed, "imu")))
        self.mag = Magnetometer(self.world, c.mag, NormalStream(spawn(seed, "mag")))
        self.gps = GpsReceiver(self.world.home, c.gps, NormalStream(spawn(seed, "gps")), self.faults)
        self.lidar = Lidar(self.world, c.lidar_params, spawn(seed, "lidar"), c.vehicle.lidar_forward_m)
        self._wheel_noise = NormalStream(spawn(seed, "wheel"))
        self._wheel_scale = 1.0 + 0.01 * self._wheel_noise()
        self.explorer = ExploreDriver(spawn(seed, "explore"), c.explore) if c.drive == "explore" else None
        # The base station talks to the board over an in-memory MAVLink link: real bytes.
        self.base = BaseStation(spawn(seed, "base")) if c.base_station else None
        a, b = MemoryLink.pair("rtk")
        self._base_tx = MavEndpoint(a, ids.BASE_STATION_SYSTEM_ID, ids.BASE_STATION_COMPONENT_ID, clock_utc_us=lambda: 0)
        self._base_rx = MavEndpoint(b, ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, clock_utc_us=lambda: 0)
        self._gps_queue: list[tuple[int, object]] = []  # (deliver at tick, fix)
        self.tick_count = int(round(c.start_time_s * c.control_rate_hz)) * self.ticks_per_step
        self.reset_count = 0
        self.collisions = 0
        self._collided_at_tick: int | None = None
        self._lidar_every = max(1, int(round(TICK_HZ / c.lidar_params.rate_hz)))
        self._gps_every = max(1, int(round(TICK_HZ / c.gps.rate_hz)))
        self._gps_lag_ticks = int(round(c.gps.lag_s * TICK_HZ))
        self.lidar_seq = 0
        self.peripheral_out: list = []  # LidarScan (and camera frames) produced this tick
        self.sim_events: list[tuple[int, str]] = []
        self.lidar_enabled = c.lidar
        self._truth_braking = True
        self._clearance_m: float | None = None
        self.camera = None
        self.camera_seq = 0
        if c.camera:
            from firmware_sim.sensors.camera import CameraParams, GroundCamera  # the renderer loads textures: only when used

            self.camera = GroundCamera(self.world, spawn(seed, "camera"), height=c.camera_size[0], width=c.camera_size[1],
                                       params=CameraParams(forward_m=c.vehicle.lidar_forward_m))
        self.camera_enabled = self.camera is not None
        self._idle_remote = neutral_channels()
        # While the companion drives, the person with the remote lets go of the sticks but
        # leaves the arm switch up.
        self._released_remote = neutral_channels()
        self._released_remote[ids.RC_ARM - 1] = ids.RC_MAX_US

    # --- time ---------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return self.tick_count * DT_S

    @property
    def time_us(self) -> int:
        return (self.tick_count * 1_000_000) // TICK_HZ

    def at_control_step(self) -> bool:
        return self.tick_count % self.ticks_per_step == 0

    # --- truth --------------------------------------------------------------------------
    def truth_message(self):
        v = self.vehicle.s
        cn, ce = self.vehicle.centre()
        w = self.world
        i, j = w.cell(cn, ce)
        flags = 0
        if v.collided:
            flags |= mav.OFFROAD_TRUTH_COLLIDED
        if w.grass[i, j]:
            flags |= mav.OFFROAD_TRUTH_IN_TALL_GRASS
        if w.canopy[i, j]:
            flags |= mav.OFFROAD_TRUTH_UNDER_CANOPY
        if self.board.actuation.brake:
            flags |= mav.OFFROAD_TRUTH_BRAKING
        cls = 3 if v.collided or not w.contains(cn, ce) else int(w.terrain[i, j])
        # Along the path the vehicle is about to follow: the commanded steering (the servo gets there
        # in 0.2 s). Swept at every control step boundary and collision; 30 Hz samples between reuse it.
        if self.tick_count % self.ticks_per_step == 0 or v.collided or self._clearance_m is None:
            self._clearance_m = path_clearance_m(w, self.vehicle.p, v.north_m, v.east_m, v.yaw_rad,
                                                 self.board.actuation.steer * self.vehicle.p.max_steer_rad)
        ahead = self._clearance_m
        return mav.MAVLink_offroad_truth_message(
            self.time_us, v.north_m, v.east_m, v.yaw_rad, v.speed_mps, v.steer_rad, float(w.roughness[i, j]), ahead,
            self.reset_count & 0xFFFF, cls, flags,
        )

    def collided_with(self) -> str | None:
        """What the vehicle ran into: an obstacle's kind, "edge" for the world's fence, None if nothing."""
        s = self.vehicle.s
        if not s.collided:
            return None
        return "edge" if s.collided_with == -2 else self.world.obstacles[s.collided_with].kind if s.collided_with >= 0 else "unknown"

    def collided_where(self) -> str | None:
        """Where what the vehicle ran into stands: "canopy" (under a tree crown, hidden from the
        aerial image), "grass" (in tall grass, hidden from the ground camera) or "open"; the
        obstacle's centre, or the vehicle's at the world's fence. None if nothing."""
        s = self.vehicle.s
        if not s.collided:
            return None
        o = self.world.obstacles[s.collided_with] if s.collided_with >= 0 else None
        n, e = (o.north_m, o.east_m) if o is not None else self.vehicle.centre()  # off the map: its nearest cell
        return self.world.place(n, e)

    def collided_bearing_deg(self) -> float | None:
        """Where the contact was, seen from the footprint's centre: the bearing (degrees, right
        positive, -180..180) from the heading to the obstacle's centre, or towards the side of the
        world's fence the footprint crossed. None if nothing (or nothing known)."""
        s, p = self.vehicle.s, self.vehicle.p
        if not s.collided or s.collided_with == -1:
            return None
        n, e = self.vehicle.centre()
        if s.collided_with >= 0:
            o = self.world.obstacles[s.collided_with]
            to = math.atan2(o.east_m - e, o.north_m - n)
        else:
            # The side the footprint reaches furthest past: its gap less the footprint's reach
            # towards it (near a corner the nearest side to the centre may not be the one crossed).
            w, half_len = self.world, 0.5 * (p.front_reach_m + p.rear_overhang_m)
            gaps = {0.0: w.north_max_m - n, math.pi: n - w.north_min_m, math.pi / 2: w.east_max_m - e, -math.pi / 2: e - w.east_min_m}
            to = min(gaps, key=lambda d: gaps[d] - half_len * abs(math.cos(d - s.yaw_rad)) - p.half_width_m * abs(math.sin(d - s.yaw_rad)))
        return round(math.degrees(math.remainder(to - s.yaw_rad, 2 * math.pi)), 1)

    def true_class(self) -> int:
        if self.vehicle.s.collided:
            return 3
        return self.world.terrain_at(*self.vehicle.centre())

    # --- the tick -----------------------------------------------------------------------
    def tick(self) -> None:
        """Advance one 1/240 s tick: sample the sensors at t_k, run the board's firmware, then
        integrate the physics to t_k+1 with what the board commanded. The board's outgoing
        messages collect in board.outbox."""
        k = self.tick_count
        t_s = k * DT_S
        t_us = self.time_us
        veh, board, w = self.vehicle, self.board, self.world
        s = veh.s
        if s.collided and self.config.on_collision == "reset" and self._collided_at_tick is not None and k - self._collided_at_tick >= TICK_HZ:
            self.reset_pose()
            s = veh.s  # reset replaced the state object

        # Sensors. The ground under the vehicle's centre drives the suspension.
        cn, ce = veh.centre()
        i, j = w.cell(cn, ce)
        cls = int(w.terrain[i, j]) if w.contains(cn, ce) else 3
        acc_up = self.suspension.step(s.speed_mps, float(w.roughness[i, j]), cls)
        sus = self.suspension
        f = specific_force_body(s.accel_mps2, s.speed_mps * s.yaw_rate_rad_s, acc_up, sus.roll, sus.pitch)
        board.on_imu(self.imu.sample(f, (sus.roll_rate, sus.pitch_rate, s.yaw_rate_rad_s)))
        if k % 4 == 0:
            board.on_mag(self.mag.sample(s.north_m, s.east_m, s.yaw_rad, sus.pitch, sus.roll))
        board.on_wheel_speed(max(0.0, s.speed_mps * self._wheel_scale + 0.02 * self._wheel_noise()) if s.speed_mps > 0 else 0.0)
        if k % self._gps_every == 0:
            vn = s.speed_mps * math.cos(s.yaw_rad)
            ve = s.speed_mps * math.sin(s.yaw_rad)
            fix = self.gps.epoch(t_s, t_us, s.north_m, s.east_m, vn, ve, w.under_canopy(s.north_m, s.east_m))
            self._gps_queue.append((k + self._gps_lag_ticks, fix))
        while self._gps_queue and self._gps_queue[0][0] <= k:
            board.on_gps(self._gps_queue.pop(0)[1])
        if k % 4 == 0:  # the remote's receiver outputs a frame at 60 Hz
            board.on_rc_radio(self._remote_frame(t_s))
        if self.base is not None and k % TICK_HZ == 0 and not self.faults.rtcm_lost(t_s):
            for m in self.base.epoch_messages():
                self._base_tx.send(m)
            for r in self._base_rx.receive():
                board.handle(r.msg, link=-1)
        if board.rtcm_for_gps:
            self.gps.feed_corrections(t_s, sum(board.rtcm_for_gps))
            board.rtcm_for_gps.clear()
        if self.lidar_enabled and k % self._lidar_every == 0:
            ranges = self.lidar.scan(s.north_m, s.east_m, s.yaw_rad)
            lp = self.lidar
            self.peripheral_out.append(
                LidarScan(0, self.lidar_seq, t_us, lp.angle_min, lp.angle_inc, lp.p.range_min_m, lp.p.range_max_m, ranges, FLAG_SYNTHETIC)
            )
            self.lidar_seq += 1

        # Firmware, then the truth of this instant (also the moment the brake engages or lets go).
        board.tick(k, t_us)
        braking = board.actuation.brake
        if self.config.truth and ((k - SCHEDULE["nav"][1]) % SCHEDULE["nav"][0] == 0 or braking != self._truth_braking):
            board.outbox.append(Outgoing(self.truth_message()))
        self._truth_braking = braking

        # Physics over [t_k, t_k+1].
        was_collided = s.collided
        veh.step(DT_S, board.actuation)
        self.tick_count = k + 1
        if s.collided and not was_collided:
            self.collisions += 1
            self._collided_at_tick = k
            what = self.collided_with().replace("edge", "the world's edge")
            self._sim_event(f"SIM: collision with {what} at {s.north_m:.1f},{s.east_m:.1f}")
            if self.config.truth:
                board.outbox.append(Outgoing(self.truth_message()))
        if self.config.truth and self.tick_count % self.ticks_per_step == 0:
            # The truth at each control step boundary, the instant its frame is taken.
            board.outbox.append(Outgoing(self.truth_message()))
        if self.camera_enabled and self.tick_count % self.ticks_per_frame == 0:
            # The frame of a control step is taken at its boundary, before the companion's
            # command for that step is awaited (zero latency in lockstep); a faster camera's
            # frames between the boundaries too.
            self.peripheral_out.append(
                self.camera.capture(self.camera_seq, self.time_us, s.north_m, s.east_m, s.yaw_rad, sus.roll, sus.pitch)
            )
            self.camera_seq += 1

    def _remote_frame(self, t_s: float) -> list[int]:
        if self.explorer is None:
            return self._idle_remote
        if self._explorer_drives():
            return self.explorer.channels(t_s)
        self.explorer.update(t_s)  # keeps its schedule, so it takes the sticks back without a burst of steps
        return self._released_remote

    def _explorer_drives(self) -> bool:
        """The exploration driver holds the sticks in MANUAL while no companion commands: it
        lets go at a companion's first fresh MANUAL_CONTROL, so the companion can engage (the
        board refuses COMPANION while the sticks are deflected). A heartbeat alone (a companion
        that only records, as in data collection) leaves it driving."""
        board = self.board
        return board.state.mode == ids.CustomMode.MANUAL and not board.commanded_by_companion()

    def step(self) -> None:
        """Advance one control step (1/6 s by default)."""
        for _ in range(self.ticks_per_step):
            self.tick()

    def reset_pose(self, pose: tuple[float, float, float] | None = None) -> None:
        """Carry the vehicle to a new pose (a random free one by default), as after a collision."""
        n, e, y = pose if pose is not None else self.world.sample_free_pose(self._pose_rng)
        self.vehicle.reset(n, e, y)
        self._gps_queue.clear()  # fixes in flight were measured where the vehicle was
        self.board.reset_estimator()
        self.reset_count += 1
        self._collided_at_tick = None
        self._sim_event(f"SIM: vehicle moved to {n:.1f},{e:.1f} (reset {self.reset_count})")
        if self.config.truth:
            self.board.outbox.append(Outgoing(self.truth_message()))

    def _sim_event(self, text: str) -> None:
        self.sim_events.append((self.time_us, text))
        self.board.outbox.extend(Outgoing(m) for m in statustext_messages(mav.MAV_SEVERITY_NOTICE, text, self.board.text_ids))

    def take_outbox(self) -> list[Outgoing]:
        out = self.board.outbox
        self.board.outbox = []
        return out

    def take_peripherals(self) -> list:
        out = self.peripheral_out
        self.peripheral_out = []
        return out
