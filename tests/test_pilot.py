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


def _engaged_rollout(model_file, pilot_config=None, **sim):
    """A ground model's pilot on the emulated board, stepped until it drives."""
    from firmware_sim.simulation import SimConfig
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from trainer.rollout import Rollout

    sess = ModelSession(InferConfig(str(model_file), warmup_k=16, warmup_runs=0))
    pilot = Pilot(pilot_config or PilotConfig(), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None, sess.info.image_inputs)
    ro = Rollout(SimConfig(world="train", seed=3, **{"lidar": False, **sim}), pilot)
    reasons = []
    on_frame = pilot.on_frame

    def noted(frame):
        r = on_frame(frame)
        reasons.append(r.reason)
        return r

    pilot.on_frame = noted
    for _ in range(200):
        ro.step()
        if pilot.state.value == "engaged" and reasons[-3:] == ["plan"] * 3:
            return ro, pilot, reasons
    raise AssertionError(f"never drove: {reasons[-5:]}")


@pytest.fixture(scope="module")
def ground_model(tmp_path_factory):
    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel

    path = tmp_path_factory.mktemp("ground") / "m.onnx"
    cfg = ModelConfig(variant="ground")
    export_onnx(TerrainModel(cfg).eval(), cfg, path, parity_ks=(1,))
    return path


def _sent(pilot) -> list:
    """What the pilot sends from now on, by message type (its outbox as the rollout takes it)."""
    sent = []
    take = pilot.take_outbox

    def recording():
        out = take()
        sent.extend(out)
        return out

    pilot.take_outbox = recording
    return sent


def test_after_a_failsafe_or_the_remote_taking_over_the_pilot_brakes_and_does_not_take_control_again(ground_model):
    """The board leaves COMPANION: by its failsafe (here the pilot's commands stop reaching it for
    a second) or because the remote's sticks moved. Either way every step after brakes and the
    pilot never asks for COMPANION again, also once the sticks are centred; a pilot started on a
    board that holds a failsafe does not engage either, unless told to re-engage after one."""
    from onboard import events as ev
    from onboard.estimator.estimator import Estimator
    from onboard.pilot import Pilot, PilotConfig
    from protocol import ids
    from protocol.dialect import mavlink

    def set_modes(sent):
        return [m for m in sent if m.get_type() == "COMMAND_LONG" and m.command == mavlink.MAV_CMD_DO_SET_MODE]

    ro, pilot, reasons = _engaged_rollout(ground_model)
    take = pilot.take_outbox
    pilot.take_outbox = lambda: (take(), [])[1]  # the link to the board breaks for a second
    for _ in range(6):
        ro.step()
    pilot.take_outbox = take
    sent = _sent(pilot)
    speeds = [ro.step().speed_mps for _ in range(60)]
    assert ro.sim.board.state.mode == ids.CustomMode.HOLD and pilot.state.value == "held"
    assert reasons[-50:] == ["held"] * 50 and max(speeds[-30:]) < 0.05, reasons[-52:]
    assert not set_modes(sent) and any(e.kind == ev.Kind.BOARD_FAILSAFE for e in pilot.events)
    # The daemon restarted (systemd) on the board that holds the failsafe: it stays held.
    ro.pilot = fresh = Pilot(PilotConfig(), Estimator(), pilot.planner, None, None, ("ground",))
    sent = _sent(fresh)
    for _ in range(60):
        ro.step()
    assert fresh.state.value == "held" and not set_modes(sent) and ro.sim.board.state.mode == ids.CustomMode.HOLD
    assert any(e.kind == ev.Kind.BOARD_FAILSAFE and "HOLD" in e.text for e in fresh.events)
    # Told to re-engage after a failsafe, it does.
    ro.pilot = told = Pilot(PilotConfig(reengage_after_failsafe=True), Estimator(), pilot.planner, None, None, ("ground",))
    for _ in range(90):
        ro.step()
    assert told.state.value == "engaged" and ro.sim.board.state.mode == ids.CustomMode.COMPANION
    # The remote's sticks move: the person drives. Centred again, the pilot still keeps off.
    ro.sim._idle_remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US + 400
    for _ in range(3):
        ro.step()
    ro.sim._idle_remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US
    sent = _sent(told)
    for _ in range(60):
        ro.step()
    assert ro.sim.board.state.mode == ids.CustomMode.MANUAL and told.state.value == "held" and not set_modes(sent)
    assert any(e.kind == ev.Kind.DISENGAGED for e in told.events)


def test_a_plan_past_its_deadline_is_not_driven(ground_model):
    from dataclasses import replace

    from onboard import events as ev
    from onboard.pilot import PilotConfig

    ro, pilot, reasons = _engaged_rollout(ground_model, PilotConfig(plan_deadline_s=10.0))
    pilot.cfg = replace(pilot.cfg, plan_deadline_s=1e-6)  # every plan now comes too late
    results = []
    for _ in range(12):
        ro.step()
        results.append(ro.last_result)
    assert [r.reason for r in results] == ["plan_late"] * 12 and all(r.braking and r.throttle == 0.0 for r in results)
    assert sum(e.kind == ev.Kind.PLAN_LATE for e in pilot.events) == 1
    pilot.cfg = replace(pilot.cfg, plan_deadline_s=10.0)
    ro.step()
    assert reasons[-1] == "plan" and any(e.kind == ev.Kind.RECOVERED and "in time" in e.text for e in pilot.events)


def test_a_model_answering_nan_is_refused_at_load_and_braked_on_in_flight(ground_model, tmp_path):
    """A model whose probabilities are NaN: refused when the session warms up; with no warm-up,
    every step it plans brakes as a model failure (a NaN score would otherwise win the argmax at
    random and the vehicle drive on it)."""
    import onnx
    from onnx import helper

    from onboard.infer import InferConfig, ModelContractError, ModelSession

    model = onnx.load(str(ground_model))
    graph = model.graph
    out = graph.output[0].name
    nan = helper.make_tensor("nan_value", onnx.TensorProto.FLOAT, [], [float("nan")])
    graph.initializer.append(nan)
    for node in graph.node:  # the softmax's output feeds a multiplication by NaN
        node.output[:] = [o + "_raw" if o == out else o for o in node.output]
    graph.node.append(helper.make_node("Mul", [out + "_raw", "nan_value"], [out]))
    bad = tmp_path / "nan.onnx"
    onnx.save(model, str(bad))
    with pytest.raises(ModelContractError, match="at warm-up.*non-finite"):
        ModelSession(InferConfig(str(bad), warmup_k=16))
    ro, pilot, reasons = _engaged_rollout(ground_model)
    sess = ModelSession(InferConfig(str(bad), warmup_k=16, warmup_runs=0))
    pilot.planner.scorer = sess
    speeds = [ro.step().speed_mps for _ in range(30)]
    assert reasons[-30:] == ["model_failure"] * 30 and speeds[-1] < 0.05, reasons[-30:]
    assert any("non-finite" in e.text for e in pilot.events)


def test_a_lidar_that_goes_silent_or_sends_what_cannot_be_a_scan_stops_the_vehicle(ground_model):
    from dataclasses import replace

    from onboard import events as ev

    ro, pilot, reasons = _engaged_rollout(ground_model, lidar=True)
    good = pilot.last_scan
    for bad in (replace(good, range_max_m=float("nan")), replace(good, range_max_m=1e4), replace(good, angle_increment_rad=0.0),
                replace(good, ranges_m=good.ranges_m[:1])):
        pilot.on_scan(bad)  # dropped, with one event: no crash, the good scan stays the last
    assert pilot.last_scan is good and sum(e.kind == ev.Kind.LIDAR_INVALID for e in pilot.events) == 1
    ro.sim.lidar_enabled = False
    for _ in range(6):
        ro.step()
    assert reasons[-3:] == ["lidar_stale"] * 3, reasons[-6:]
    ro.sim.lidar_enabled = True
    for _ in range(2):
        ro.step()
    assert reasons[-1] in ("plan", "obstacle_avoid", "obstacle_stop") and any(
        e.kind == ev.Kind.RECOVERED and "Lidar" in e.text for e in pilot.events)
    # A Lidar whose every scan is refused: the stop is blind from the start, so every step
    # brakes, with one event of each kind (no flapping between refused scans and steps).
    ro2, pilot2, reasons2 = _engaged_rollout(ground_model)
    scans = [replace(good, seq=good.seq + i, time_usec=ro2.sim.time_us, range_max_m=1e4) for i in range(12)]
    for scan in scans:
        pilot2.on_scan(scan)
        ro2.step()
    assert reasons2[-12:] == ["lidar_stale"] * 12, reasons2[-12:]
    kinds = [e.kind for e in pilot2.events]
    since = kinds[kinds.index(ev.Kind.LIDAR_INVALID):]
    assert since.count(ev.Kind.LIDAR_INVALID) == 1 and since.count(ev.Kind.LIDAR_STALE) == 1 and ev.Kind.RECOVERED not in since


def test_a_frame_of_another_size_brakes_and_says_so(ground_model):
    from onboard import events as ev
    from onboard.camera.source import Frame

    ro, pilot, reasons = _engaged_rollout(ground_model)
    last = pilot.stacker.stack()
    r = pilot.on_frame(Frame(last.seqs[-1] + 1, last.time_usec + 1, np.zeros((480, 640, 3), np.uint8), 0.0))
    assert r.reason == "camera_invalid" and r.braking and pilot.outbox[-1].z == 0
    assert any(e.kind == ev.Kind.CAMERA_INVALID and "480" in e.text for e in pilot.events)


def test_a_camera_that_stalls_and_comes_back_brakes_until_its_stack_is_whole_again(ground_model):
    """The camera sends nothing for 0.67 s, then goes on with the next sequence number: no frame
    counts as dropped, yet the stack's frames are not the consecutive control steps the model
    takes, so every step that holds the gap brakes."""
    from onboard import events as ev

    ro, pilot, reasons = _engaged_rollout(ground_model)
    ro.sim.camera_enabled = False
    for _ in range(4):
        pilot.brake_command()  # as the daemon's watchdog does while no frame comes
        ro.step()
    ro.sim.camera_enabled = True
    for _ in range(4):
        ro.step()
    assert reasons[-4:] == ["stack_gap"] * 3 + ["plan"], reasons[-6:]
    assert pilot.stacker.stack().consecutive
    kinds = [e.kind for e in pilot.events]
    assert kinds.count(ev.Kind.STACK_GAP) == 1 and any(e.kind == ev.Kind.RECOVERED and "stack" in e.text for e in pilot.events)


def test_a_hold_is_kept_across_daemon_restarts_and_handed_back_by_the_remotes_mode_switch(ground_model, tmp_path):
    """The remote takes over and the pilot is held. The daemon restarts (systemd) and finds the
    board in MANUAL, as after a power-up: its state file keeps it held. Moving the remote's
    mode switch from MANUAL to AUTO hands the driving back."""
    import json

    from conftest import free_port

    from firmware_sim.simulation import SimConfig
    from onboard import events as ev
    from onboard.daemon import Daemon, DaemonConfig
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from protocol.dialect import mavlink
    from trainer.rollout import Rollout

    sess = ModelSession(InferConfig(str(ground_model), warmup_k=16, warmup_runs=0))
    planner = Planner(sess, PlannerConfig(k=16))
    state = tmp_path / "pilot-state.json"

    def daemon(**kw) -> Daemon:
        cfg = DaemonConfig(link=f"udpout:127.0.0.1:{free_port()}", peripherals=f"tcp:127.0.0.1:{free_port(1)}",
                           state_file=str(state), status_period_s=0, **kw)
        return Daemon(cfg, planner, None, None, ("ground",), out=None)

    def set_modes(sent):
        return [m for m in sent if m.get_type() == "COMMAND_LONG" and m.command == mavlink.MAV_CMD_DO_SET_MODE]

    first = daemon()
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False), first.pilot)
    for _ in range(120):
        ro.step()
        if first.pilot.state.value == "engaged":
            break
    for _ in range(5):  # driving
        ro.step()
    assert first.pilot.state.value == "engaged"
    ro.sim._idle_remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US + 400  # the person drives
    for _ in range(3):
        ro.step()
    ro.sim._idle_remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US
    ro.step()
    first._keep_hold()  # what the daemon's loop does after reading the board
    assert first.pilot.state.value == "held" and json.loads(state.read_text())["why"] == "override"
    first.close()

    second = daemon()  # restarted: the board is in MANUAL, as after a power-up
    assert second.pilot.state.value == "held"
    assert any(e.kind == ev.Kind.DISENGAGED and "since the last run" in e.text for e in second.pilot.events)
    ro.pilot = second.pilot
    sent = _sent(second.pilot)
    results = [ro.step() for _ in range(30)]
    assert ro.sim.board.state.mode == ids.CustomMode.MANUAL and not set_modes(sent) and ro.last_result.reason == "held"
    assert max(r.speed_mps for r in results[-10:]) < 0.05
    ro.sim._idle_remote[ids.RC_MODE - 1] = ids.RC_MAX_US  # the mode switch to AUTO: driving handed back
    for _ in range(60):
        ro.step()
        second._keep_hold()
        if second.pilot.state.value == "engaged":
            break
    assert second.pilot.state.value == "engaged" and ro.sim.board.state.mode == ids.CustomMode.COMPANION
    assert any(e.kind == ev.Kind.HANDED_BACK for e in second.pilot.events)
    assert json.loads(state.read_text()) == {"held": False}
    second.close()  # stopped while driving: the board is put in HOLD, and the pilot held
    assert json.loads(state.read_text())["why"] == "stopped"

    # Started again, told to re-engage after a failsafe: that HOLD was the stop's, not a
    # failsafe's, so a person still decides.
    third = daemon(pilot=PilotConfig(reengage_after_failsafe=True))
    assert third.pilot.state.value == "held" and third.pilot.held_why == "stopped"
    ro.pilot = third.pilot
    sent = _sent(third.pilot)
    for _ in range(20):
        ro.step()
    assert third.pilot.state.value == "held" and not set_modes(sent) and ro.last_result.reason == "held"
    third.close()

    # A lockstep daemon drives an emulator that starts as a board just powered up: no hold kept.
    state.write_text(json.dumps({"held": True, "why": "override", "text": "x", "at_unix_s": 0}))
    lock = daemon(lockstep=True)
    assert lock.pilot.state.value == "waiting"
    lock.close()
    state.write_text("{not json")  # a state file that cannot be read: held, the safe guess
    bad = daemon()
    assert bad.pilot.state.value == "held" and bad.pilot.held_why == "unknown"
    bad.close()
    # A state file that cannot be written (here beneath a plain file; a full disk alike): said,
    # and this run stays held.
    (tmp_path / "plain").write_text("")
    state = tmp_path / "plain" / "pilot-state.json"
    unkept = daemon()
    unkept.pilot._hold("override", ev.Kind.DISENGAGED, "test")
    unkept._keep_hold()
    assert unkept.pilot.state.value == "held" and any(e.kind == ev.Kind.HOLD_NOT_KEPT for e in unkept.pilot.events)
    unkept.close()


def test_a_drive_log_that_cannot_be_written_brakes_the_vehicle(ground_model, tmp_path):
    """The disk fills mid-drive: the recorder stops recording (it never raises into the loop)
    and every step after brakes, said once."""
    import errno

    from onboard import events as ev
    from onboard.recorder.drivelog import DriveLog, DriveLogWriter

    ro, pilot, reasons = _engaged_rollout(ground_model)
    rec = pilot.recorder = DriveLogWriter(tmp_path / "drive", {"source": "test"}, fsync_period_s=None)
    for _ in range(3):
        ro.step()
    assert reasons[-1] == "plan"

    class FullDisk:  # the store's data file, at the OS edge: the disk is full
        def __init__(self, f):
            self.f = f

        def write(self, _data):
            raise OSError(errno.ENOSPC, "No space left on device")

        def __getattr__(self, name):
            return getattr(self.f, name)

    rec.store._data = FullDisk(rec.store._data)
    speeds = [ro.step().speed_mps for _ in range(20)]
    assert reasons[-19:] == ["recorder_failure"] * 19 and speeds[-1] < 0.05, reasons[-20:]
    assert "No space left on device" in rec.failed
    assert sum(e.kind == ev.Kind.RECORDER_FAILURE for e in pilot.events) == 1
    rec.store._data = rec.store._data.f
    rec.close()
    log = DriveLog(tmp_path / "drive")
    assert [s["reason"] for s in log.steps()][:3] == ["plan"] * 3  # what was written before stays
    log.close()


def test_no_engage_with_a_model_is_shadow_mode_it_plans_and_records_but_never_commands(ground_model):
    from firmware_sim.simulation import SimConfig
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from trainer.rollout import Rollout

    sess = ModelSession(InferConfig(str(ground_model), warmup_k=16, warmup_runs=0))
    pilot = Pilot(PilotConfig(engage=False), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None, ("ground",))
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False), pilot)
    sent = _sent(pilot)
    results = []
    for _ in range(60):
        ro.step()
        results.append(ro.last_result)
    from protocol.dialect import mavlink

    commands = [m for m in sent if m.get_type() == "MANUAL_CONTROL" or (
        m.get_type() == "COMMAND_LONG" and m.command in (mavlink.MAV_CMD_COMPONENT_ARM_DISARM, mavlink.MAV_CMD_DO_SET_MODE))]
    assert not commands and not ro.sim.board.state.armed and ro.sim.board.state.mode == ids.CustomMode.MANUAL
    shadow = [r for r in results if r is not None and r.reason.startswith("shadow:")]
    assert len(shadow) > 30 and all(r.plan is not None and r.braking for r in shadow)
    assert pilot.state.value == "record_only"
    # What it says is marked as a shadow's, so that no one watching takes it for a real brake.
    from dataclasses import replace

    pilot.cfg = replace(pilot.cfg, plan_deadline_s=1e-6)
    ro.step()
    late = [e for e in pilot.events if e.kind.value == "plan_late"]
    assert ro.last_result.reason == "plan_late" and len(late) == 1 and late[0].text.startswith("shadow: braking:")
    assert any(m.get_type() == "STATUSTEXT" and m.text.startswith("OBC: shadow: braking:") for m in sent)
    # The daemon's watchdog runs in shadow mode too: a camera that stops is said, nothing is sent.
    import time

    from conftest import free_port

    from onboard.daemon import Daemon, DaemonConfig

    d = Daemon(DaemonConfig(link=f"udpout:127.0.0.1:{free_port()}", peripherals=f"tcp:127.0.0.1:{free_port(1)}",
                            status_period_s=0, pilot=PilotConfig(engage=False)), Planner(sess, PlannerConfig(k=16)),
               None, None, ("ground",), out=None)
    sent = _sent(d.pilot)
    d.camera.stale_after_s = 0.0  # no frame since it opened: stale
    d._last_cmd_host = time.monotonic() - 1.0
    d._watchdog(time.monotonic(), 1 / 6)
    said = [e.text for e in d.pilot.events if e.kind.value == "stale_camera"]
    assert said == ["shadow: braking: the camera stopped"] and d.late_steps == 1
    assert not [m for m in sent if m.get_type() == "MANUAL_CONTROL"]
    d.close()


def test_a_disarm_while_driving_holds_the_pilot_and_a_stop_puts_the_board_in_hold(ground_model):
    """A person flips the remote's arm switch down while the pilot drives: the board brakes and
    stays in COMPANION, so on re-arming it would drive off on the next plans; the pilot is held
    instead (the remote's mode switch hands back). And a daemon that stops (SIGTERM) brakes and
    puts the board in HOLD rather than leave it on its last command until the failsafe."""
    from onboard import events as ev
    from protocol import ids

    ro, pilot, reasons = _engaged_rollout(ground_model)
    arm = ro.sim._idle_remote
    arm[ids.RC_ARM - 1] = 2000  # the switch up, as the person left it
    for _ in range(6):
        ro.step()
    assert pilot.state.value == "engaged" and ro.sim.board.state.armed
    arm[ids.RC_ARM - 1] = 1000  # down: disarmed
    for _ in range(12):
        ro.step()
    arm[ids.RC_ARM - 1] = 2000  # up again: armed, still in COMPANION
    speeds = [ro.step().speed_mps for _ in range(36)]
    assert ro.sim.board.state.armed and ro.sim.board.state.mode == ids.CustomMode.COMPANION
    assert pilot.state.value == "held" and pilot.held_why == "override" and max(speeds[-18:]) < 0.05, (reasons[-20:], speeds)
    assert any(e.kind == ev.Kind.DISENGAGED and "disarmed" in e.text for e in pilot.events)
    # A fresh pilot that drives, then the daemon stops.
    ro2, pilot2, _ = _engaged_rollout(ground_model)
    assert pilot2.state.value == "engaged" and ro2.sim.vehicle.s.speed_mps > 0.5
    pilot2.stop_commands()
    pilot2.on_frame = lambda frame: None  # the daemon is gone: nothing more from it
    stop_msgs = pilot2.take_outbox()
    pilot2.take_outbox = lambda: []
    for m in stop_msgs:
        ro2.obc_ep.send(m)
    speeds = [ro2.step().speed_mps for _ in range(18)]
    assert ro2.sim.board.state.mode == ids.CustomMode.HOLD and max(speeds[-6:]) == 0.0
    assert ro2.sim.board.drive_stats["failsafes"] == 0  # held by command, not by the failsafe


def test_a_lost_mag_dec_is_asked_again_and_the_pilot_brakes_until_the_heading_is_known(ground_model):
    """The board's answer with MAG_DEC is lost (a radio, a UART error): without the declination
    the compass is not fused and a vehicle at rest has no heading (57 degrees of sigma), so its
    aerial patch would be cut turned. The pilot brakes (pose_invalid, saying why) and asks again
    until the answer comes, then drives."""
    from firmware_sim.simulation import SimConfig
    from onboard import events as ev
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from trainer.rollout import Rollout

    sess = ModelSession(InferConfig(str(ground_model), warmup_k=16, warmup_runs=0))
    pilot = Pilot(PilotConfig(), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None, sess.info.image_inputs)
    on_message, lost = pilot.on_message, []

    def lossy(msg):
        if msg.get_type() == "PARAM_VALUE" and ids.param_name(msg) == "MAG_DEC" and not lost:
            lost.append(msg)  # the first answer never arrives
            return
        on_message(msg)

    pilot.on_message = lossy
    sent = _sent(pilot)
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False), pilot)
    reasons, for_heading = [], 0
    for _ in range(240):
        ro.step()
        r, st = ro.last_result, pilot.est.status()
        reasons.append(None if r is None else r.reason)
        # braked for the heading alone: the position is good enough to drive on
        for_heading += r is not None and r.reason == "pose_invalid" and st.pos_sigma_m <= pilot.est.cfg.max_pos_sigma_m
        if pilot.state.value == "engaged" and reasons[-3:] == ["plan"] * 3:
            break
    assert lost and pilot.est.declination_rad is not None and pilot.state.value == "engaged", reasons[-5:]
    assert for_heading > 0 and any(e.kind == ev.Kind.POSE_INVALID for e in pilot.events)
    asks = [m for m in sent if m.get_type() == "PARAM_REQUEST_READ" and m.param_id.rstrip("\x00") == "MAG_DEC"]
    assert len(asks) >= 2, len(asks)


def test_the_remote_taking_over_while_the_pilot_engages_holds_it(ground_model):
    """The board accepts COMPANION and the person moves the sticks before its next heartbeat
    shows the mode: the pilot, still engaging, learns of the acceptance from the COMMAND_ACK,
    so the board back in MANUAL is the remote taking over, not a cue to ask again."""
    from firmware_sim.simulation import SimConfig
    from onboard.estimator.estimator import Estimator
    from onboard.infer import InferConfig, ModelSession
    from onboard.pilot import Pilot, PilotConfig
    from onboard.plan import Planner, PlannerConfig
    from protocol import ids
    from protocol.dialect import mavlink
    from trainer.rollout import Rollout

    sess = ModelSession(InferConfig(str(ground_model), warmup_k=16, warmup_runs=0))
    pilot = Pilot(PilotConfig(), Estimator(), Planner(sess, PlannerConfig(k=16)), None, None, sess.info.image_inputs)
    ro = Rollout(SimConfig(world="train", seed=3, lidar=False), pilot)
    for _ in range(300):
        ro.step()
        if pilot.state.value == "engaging" and ro.sim.board.state.mode == ids.CustomMode.COMPANION:
            break
    assert pilot.state.value == "engaging" and ro.sim.board.state.mode == ids.CustomMode.COMPANION
    remote = ro.sim._idle_remote
    remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US + 400  # at once, before the next heartbeat
    ro.step()
    remote[ids.RC_STEERING - 1] = ids.RC_NEUTRAL_US
    sent = _sent(pilot)
    for _ in range(60):
        ro.step()
    asks = [m for m in sent if m.get_type() == "COMMAND_LONG" and m.command == mavlink.MAV_CMD_DO_SET_MODE]
    assert pilot.state.value == "held" and pilot.held_why == "override" and not asks
    assert ro.sim.board.state.mode == ids.CustomMode.MANUAL


def test_a_stop_while_a_person_drives_leaves_the_board_in_their_hands():
    """Engaging but refused COMPANION (the remote's sticks are moved: a person drives in
    MANUAL): a daemon that stops then brakes its own commands but puts no HOLD on that board."""
    from onboard.estimator.estimator import Estimator
    from onboard.pilot import Engage, Pilot, PilotConfig
    from protocol import ids

    pilot = Pilot(PilotConfig(), Estimator(), planner=object(), model_inputs=("ground",))
    pilot.state, pilot.board_mode = Engage.ENGAGING, int(ids.CustomMode.MANUAL)
    pilot.stop_commands()
    assert [m.get_type() for m in pilot.take_outbox()] == ["MANUAL_CONTROL"]
    assert pilot.state == Engage.ENGAGING
    pilot.board_mode = int(ids.CustomMode.COMPANION)  # the pilot's board: HOLD as well, and held
    pilot.stop_commands()
    assert [m.get_type() for m in pilot.take_outbox()] == ["MANUAL_CONTROL", "COMMAND_LONG", "STATUSTEXT"]
    assert pilot.state == Engage.HELD and pilot.held_why == "stopped"
