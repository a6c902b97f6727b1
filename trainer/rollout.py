"""The real on-board stack against the emulated board, in one process, in lockstep.

Data collection and evaluation run many episodes; starting two processes per episode would
cost more than the episode. Here the board and the on-board Pilot still exchange real MAVLink
bytes (over an in-memory link pair, through the same endpoints, framing and decoding as UDP),
and the Pilot gets the emulator's camera frames and Lidar scans as the peripheral stream
would deliver them. Per control step: the emulator advances to the step's boundary, the
on-board side reads everything up to it, plans on the boundary's frame, and its command is
on the board before the next tick (the same order as `offroad sim --lockstep`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from firmware_sim.simulation import SimConfig, Simulation
from onboard.camera.source import Frame
from onboard.pilot import Pilot
from protocol import ids
from protocol.endpoint import MavEndpoint
from protocol.links import MemoryLink
from protocol.peripheral import CameraFrame, LidarScan

LOCKSTEP_EPOCH_UNIX_US = 1767225600 * 1_000_000


@dataclass
class StepTruth:
    """What the emulator knows of a step (never shown to the Pilot): for rewards and checks."""

    time_us: int
    terrain_class: int
    collided: bool
    north_m: float
    east_m: float
    speed_mps: float
    reset_count: int


class Rollout:
    def __init__(self, sim_config: SimConfig, pilot: Pilot, recorder=None, world=None):
        self.sim = Simulation(sim_config, world=world)
        self.pilot = pilot
        self.recorder = recorder
        a, b = MemoryLink.pair("rollout")
        clock = lambda: LOCKSTEP_EPOCH_UNIX_US + self.sim.time_us  # noqa: E731
        self.board_ep = MavEndpoint(a, ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, clock_utc_us=clock)
        self.obc_ep = MavEndpoint(b, ids.VEHICLE_SYSTEM_ID, ids.ONBOARD_COMPONENT_ID, clock_utc_us=clock)
        self.steps = 0
        self.wall_s = {"sim": 0.0, "onboard": 0.0}
        self.last_result = None  # the pilot's decision for this step's frame (onboard.pilot.StepResult), None without one

    def _unix_us(self) -> int:
        return LOCKSTEP_EPOCH_UNIX_US + self.sim.time_us

    def step(self) -> StepTruth:
        sim, pilot, rec = self.sim, self.pilot, self.recorder
        t0 = time.perf_counter()
        frame = None
        scans = []
        for _ in range(sim.ticks_per_step):
            sim.tick()
            for item in sim.take_outbox():
                buf = self.board_ep.send(item.msg)
                if rec is not None:
                    rec.telemetry(self._unix_us(), buf)
            for r in sim.take_peripherals():
                if isinstance(r, CameraFrame):
                    frame = r
                elif isinstance(r, LidarScan):
                    scans.append(r)
        t1 = time.perf_counter()
        # The on-board side: telemetry first (the pose history must reach the frame's time).
        for r in self.obc_ep.receive():
            pilot.on_message(r.msg)
        for s in scans:
            pilot.on_scan(s)
        if self.steps % 3 == 0:
            pilot.outbox.insert(0, pilot.heartbeat())
        self.last_result = None
        if frame is not None:
            self.last_result = pilot.on_frame(Frame(frame.seq, frame.time_usec, frame.image, time.monotonic(), "emulator"))
        for m in pilot.take_outbox():
            buf = self.obc_ep.send(m)
            if rec is not None:
                rec.telemetry(self._unix_us(), buf)
        t2 = time.perf_counter()
        for r in self.board_ep.receive():
            sim.board.handle(r.msg, 0)
        self.wall_s["sim"] += (t1 - t0) + (time.perf_counter() - t2)
        self.wall_s["onboard"] += t2 - t1
        self.steps += 1
        v = sim.vehicle.s
        return StepTruth(sim.time_us, sim.true_class(), v.collided, v.north_m, v.east_m, v.speed_mps, sim.reset_count)
