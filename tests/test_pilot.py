"""The Pilot's pairing of the two views: the aerial patches it plans on are those of the frames
in the ground stack, one for one, even after a frame without a pose."""

from __future__ import annotations

import numpy as np
import pytest


def test_the_aerial_stack_is_cut_at_the_ground_stacks_frames(model_and_map):
    from firmware_sim.simulation import SimConfig
    from onboard.aerial import load_map
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig, _stack_images
    from onboard.plan import Planner, PlannerConfig
    from trainer.rollout import Rollout

    model, map_dir = model_and_map
    sess = ModelSession(InferConfig(str(model), warmup_k=16))
    est = Estimator()
    seen = []  # per planning call: the ground stack's frame times, the aerial tensor given, the one expected
    pose_at = est.pose_at

    class Checked:
        """The real planner, and a check of what the Pilot gives it."""

        def __init__(self, planner):
            self.planner = planner

        def plan(self, ground, aerial):
            times = pilot.stacker.stack().times_usec
            remember(times[-1])  # the frame being planned on: its patch is cut now
            assert all(t in cut for t in times), "planned on a stack holding a frame without a pose"
            seen.append((times, aerial, _stack_images([cut[t] for t in times])))
            return self.planner.plan(ground, aerial)

    pilot = Pilot(PilotConfig(), est, Checked(Planner(sess, PlannerConfig(k=16))), load_map(map_dir), None, sess.info.image_inputs)
    reasons = []  # every step's
    cut = {}  # frame time -> the patch at the pose the estimator gave for it when the frame came
    on_frame = pilot.on_frame

    def remember(t):
        pose = est.pose_at(t)
        if pose is not None and pilot.cutter is not None and t not in cut:
            cut[t] = pilot.cutter.cut(pose.north_m, pose.east_m, pose.yaw_rad).image

    def checked_on_frame(frame):
        reasons.append(on_frame(frame).reason)
        remember(frame.time_usec)

    pilot.on_frame = checked_on_frame
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False), pilot)
    for _ in range(400):
        ro.step()
        if pilot.state.value == "engaged" and len(seen) >= 3:
            break
    assert len(seen) >= 3, reasons[-5:]
    # One frame for which the pose history has no pose (a gap in telemetry): that step brakes,
    # and so do the next three, until the frame has left the stack.
    missing = {}
    est.pose_at = lambda t: None if missing.setdefault("t", t) == t else pose_at(t)
    before = len(seen)
    for _ in range(6):
        ro.step()
    assert reasons[-6:] == ["stale_pose"] + ["warming_up"] * 3 + ["plan"] * 2, reasons[-6:]
    assert len(seen) == before + 2 and missing["t"] not in cut
    for times, aerial, want in seen:
        assert np.array_equal(aerial, want), times


def test_only_this_vehicles_board_is_heard():
    from onboard.estimator.estimator import Estimator
    from onboard.pilot import Pilot, PilotConfig
    from protocol import ids
    from protocol.dialect import mavlink

    def heartbeat_from(system: int, component: int):
        hb = mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GROUND_ROVER, mavlink.MAV_AUTOPILOT_GENERIC,
                                               mavlink.MAV_MODE_FLAG_SAFETY_ARMED, int(ids.CustomMode.COMPANION), 0, 3)
        return mavlink.MAVLink(None).decode(bytearray(hb.pack(mavlink.MAVLink(None, system, component))))

    pilot = Pilot(PilotConfig(), Estimator())
    for system, component in ((2, ids.BOARD_COMPONENT_ID), (ids.GCS_SYSTEM_ID, ids.GCS_COMPONENT_ID), (ids.VEHICLE_SYSTEM_ID, 42)):
        pilot.on_message(heartbeat_from(system, component))
        assert not pilot.board_seen and pilot.board_mode is None and not pilot.outbox, (system, component)
    pilot.on_message(heartbeat_from(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID))
    assert pilot.board_seen and pilot.board_armed and pilot.board_mode == int(ids.CustomMode.COMPANION)


def test_the_pilot_drives_only_at_the_speed_its_models_steps_were_driven(tmp_path):
    """A model whose steps are 1/3 m long, on a board whose CRUISE_SPEED drives 0.5 m per control
    step: every step brakes (speed_mismatch), with one event, until a person sets CRUISE_SPEED to
    2 m/s; then it engages and the vehicle drives at that speed."""
    from firmware_sim.simulation import SimConfig
    from firmware_sim.vehicle import VehicleParams
    from onboard import events as ev
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from protocol.dialect import mavlink
    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel
    from trainer.rollout import Rollout

    cfg = ModelConfig(variant="ground", step_m=2.0 / 6)
    export_onnx(TerrainModel(cfg).eval(), cfg, tmp_path / "m.onnx", parity_ks=(1,))
    sess = ModelSession(InferConfig(str(tmp_path / "m.onnx"), warmup_k=16))
    assert sess.info.step_m == 2.0 / 6  # repr round-trips
    pilot = Pilot(PilotConfig(model_speed_mps=sess.info.step_m * 6), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None,
                  sess.info.image_inputs)
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False, vehicle=VehicleParams(cruise_speed_mps=3.0)), pilot)
    reasons = []  # every step's
    on_frame = pilot.on_frame
    pilot.on_frame = lambda frame: reasons.append(on_frame(frame).reason)
    for _ in range(60):
        ro.step()
    assert pilot.board_cruise_mps == 3.0 and pilot.state.value == "waiting"
    assert reasons[-30:] == ["speed_mismatch"] * 30, reasons[-30:]
    said = [e for e in pilot.events if e.kind == ev.Kind.SPEED_MISMATCH]
    assert len(said) == 1 and "3.00 m/s" in said[0].text and "2.00 m/s" in said[0].text, said
    pilot.outbox.append(mavlink.MAVLink_param_set_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, b"CRUISE_SPEED", 2.0,
                                                          mavlink.MAV_PARAM_TYPE_REAL32))
    speeds = [ro.step().speed_mps for _ in range(90)]
    assert pilot.board_cruise_mps == 2.0 and pilot.state.value == "engaged"
    assert any(e.kind == ev.Kind.RECOVERED and "fits" in e.text for e in pilot.events)
    assert 1.8 < max(speeds) <= 2.05, max(speeds)  # the board's speed controller, below the vehicle's 3 m/s
    # The board's telemetry came back after a silence: its CRUISE_SPEED is asked again, and
    # the steps brake until it answers.
    pilot.on_board_back()
    for _ in range(3):
        ro.step()
    assert reasons[-3:] == ["speed_unknown", "plan", "plan"], reasons[-3:]
    assert any(e.kind == ev.Kind.RECOVERED and "CRUISE_SPEED 2.00 m/s" in e.text for e in pilot.events)


def test_a_cruise_speed_past_the_vehicles_top_speed_is_held_and_the_pilot_brakes(tmp_path):
    """A model of 2 m/s steps on a vehicle whose top speed is 1.1 m/s: CRUISE_SPEED set to 2 m/s
    would pass the pilot's check while the vehicle drove 1.1 m/s. The board holds it at 1.1 m/s
    and its PARAM_VALUE says so, with a STATUSTEXT warning: the pilot brakes for the mismatch.
    The top speed itself as a float32 (1.1000000238) is taken without a warning."""
    from firmware_sim.simulation import SimConfig
    from firmware_sim.vehicle import VehicleParams
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from protocol.dialect import mavlink
    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel
    from trainer.rollout import Rollout

    cfg = ModelConfig(variant="ground", step_m=2.0 / 6)
    export_onnx(TerrainModel(cfg).eval(), cfg, tmp_path / "m.onnx", parity_ks=(1,))
    sess = ModelSession(InferConfig(str(tmp_path / "m.onnx"), warmup_k=16))
    pilot = Pilot(PilotConfig(model_speed_mps=2.0), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None, sess.info.image_inputs)
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False, vehicle=VehicleParams(cruise_speed_mps=1.1)), pilot)
    reasons = []
    on_frame = pilot.on_frame
    pilot.on_frame = lambda frame: reasons.append(on_frame(frame).reason)
    pilot.outbox.append(mavlink.MAVLink_param_set_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, b"CRUISE_SPEED", 2.0,
                                                          mavlink.MAV_PARAM_TYPE_REAL32))
    speeds = [ro.step().speed_mps for _ in range(60)]
    assert pilot.board_cruise_mps == pytest.approx(1.1) and reasons[-30:] == ["speed_mismatch"] * 30, (pilot.board_cruise_mps, reasons[-30:])
    assert max(speeds) < 0.05 and ro.sim.board.params.cruise_speed_mps == 1.1
    pilot.outbox.append(mavlink.MAVLink_param_set_message(ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, b"CRUISE_SPEED", 1.1,
                                                          mavlink.MAV_PARAM_TYPE_REAL32))
    for _ in range(6):
        ro.step()
    said = [(sev, text) for _, sev, text in ro.sim.board.events if "CRUISE_SPEED" in text]
    assert said == [(mavlink.MAV_SEVERITY_WARNING, "param CRUISE_SPEED = 2 out of range: held at 1.1"),
                    (mavlink.MAV_SEVERITY_INFO, "param CRUISE_SPEED = 1.1")], said
