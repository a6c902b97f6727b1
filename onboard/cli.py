"""`offroad onboard`: the on-board computer's daemon.

    offroad onboard --model MODEL.onnx --map MAP_DIR [--link udpout:127.0.0.1:14551]
                    [--peripherals tcp:127.0.0.1:5770 | --camera 0 | --camera 'nvarguscamerasrc ! ...']
                    [--lockstep] [--log-dir runs/drives] [--k 4096] [--sampler uniform]
    offroad onboard --record-only ...      # data collection: record, forward Lidar, never drive

docs/onboard.md covers deployment on a Jetson (providers, systemd, the serial link).
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

from onboard.daemon import Daemon, DaemonConfig, install_signal_handlers
from onboard.pilot import PilotConfig, model_speed_mps
from protocol.argtypes import check_output_file, fraction, non_negative_float, positive_float, positive_int

DEFAULT_LINK = "udpout:127.0.0.1:14551"


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="offroad onboard", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--link", default=DEFAULT_LINK, help=f"MAVLink link to the board [{DEFAULT_LINK}]; a UART is /dev/ttyTHS1,921600")
    ap.add_argument("--peripherals", default="tcp:127.0.0.1:5770", help="the camera and Lidar stream [tcp:127.0.0.1:5770]")
    ap.add_argument("--camera", default="stream", help="stream (the peripheral stream), an OpenCV device index, or a GStreamer pipeline")
    ap.add_argument("--model", help="the terrain model (.onnx, SPEC model contract)")
    ap.add_argument("--map", help="the aligned aerial map folder (offroad align); needed by fusion and air models")
    ap.add_argument("--record-only", action="store_true", help="never drive: record, and forward Lidar to the board")
    ap.add_argument("--lockstep", action="store_true", help="the board is `offroad sim --lockstep`: answer every frame's step")
    ap.add_argument("--duration", type=positive_float, metavar="S", help="stop after S seconds of board time")
    ap.add_argument("--log-dir", default="runs/drives", help="drive logs go in a new folder here [runs/drives]; 'none' records nothing")
    ap.add_argument("--k", type=positive_int, default=4096, help="sequences scored per step [4096]")
    ap.add_argument("--sampler", default="uniform", choices=("uniform", "held", "cem", "mppi"))
    ap.add_argument("--seed", type=int, default=0, help="the planner's random stream")
    ap.add_argument("--class-costs", help="the planner's cost per class, e.g. 0,1,2,9 [the SPEC's: the class index]")
    ap.add_argument("--tail-steps", type=non_negative_float, default=0.0, metavar="N",
                    help="the planner's value of a horizon that ends clear of obstacles, in steps on the smoothest class [0: the SPEC's]")
    ap.add_argument("--providers", default="cpu", help="ONNX Runtime providers in order of preference: tensorrt,cuda,cpu [cpu]")
    ap.add_argument("--threads", type=int, default=2, help="intra-op threads of the model [2]")
    ap.add_argument("--trt-cache", default="", help="TensorRT engine cache folder (engines take minutes to build on a Jetson)")
    ap.add_argument("--trt-fp32", action="store_true", help="TensorRT in fp32 instead of fp16")
    ap.add_argument("--classes", help="refuse a model whose class list differs (comma-separated)")
    ap.add_argument("--horizon", type=int, help="refuse a model with another horizon")
    ap.add_argument("--throttle", type=fraction, default=1.0, help="fraction of cruise speed while driving [1.0]")
    ap.add_argument("--no-engage", action="store_true", help="shadow mode: plan and record every step, never arm, engage or command")
    ap.add_argument("--reengage-after-failsafe", action="store_true", help="take COMPANION again after a board failsafe")
    ap.add_argument("--state-file", help="where the pilot's hold is kept across restarts [LOG_DIR/pilot-state.json]; 'none' keeps none")
    ap.add_argument("--clear-hold", action="store_true", help="forget a hold kept from an earlier run (a person checked the vehicle)")
    ap.add_argument("--signing-key", help="MAVLink 2 signing key file")
    ap.add_argument("--require-signing", action="store_true")
    ap.add_argument("--report", help="write the end-of-run report (JSON) here")
    ap.add_argument("--status-period", type=non_negative_float, default=5.0)
    return ap


def load_model(args):
    """(planner, the model's ModelInfo, its description for the log) or raises a ModelError with a clear reason."""
    from onboard.daemon import DaemonConfig
    from onboard.infer import InferConfig, ModelExpectation, ModelSession, TensorRTOptions
    from onboard.plan import Planner, PlannerConfig
    from onboard.plan.config import parse_class_costs

    expect = ModelExpectation(
        class_names=tuple(args.classes.split(",")) if args.classes else None,
        horizon=args.horizon,
        control_period_s=DaemonConfig.control_period_s,
        steer_max_rad=PilotConfig().geometry.max_steer_rad,
    )
    providers = tuple(p.strip() for p in args.providers.split(",") if p.strip())
    trt = TensorRTOptions(fp16=not args.trt_fp32, engine_cache_dir=args.trt_cache, k_opt=args.k, k_max=max(args.k, 4096))
    session = ModelSession(InferConfig(args.model, expect=expect, providers=providers, intra_op_threads=args.threads,
                                       warmup_k=args.k, tensorrt=trt))
    planner = Planner(session, PlannerConfig(k=args.k, sampler=args.sampler, seed=args.seed, class_costs=parse_class_costs(args.class_costs),
                                             tail_steps=args.tail_steps))
    return planner, session.info, session.describe()


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from onboard.aerial import AerialMapError, PatchSpec, load_map
    from onboard.camera.source import CameraError
    from onboard.holdfile import save_hold
    from onboard.infer import ModelError
    from onboard.recorder.drivelog import DriveLogError, DriveLogWriter
    from protocol.links import LinkError
    from protocol.signing import KeyFileError, SigningConfig, load_key

    planner, inputs, model_meta, amap, speed, recorder = None, ("ground", "aerial"), None, None, None, None
    # The model's aerial patch, at its image size (record only: the SPEC's, which a dataset of
    # these drives then has).
    patch = PatchSpec()
    try:
        if not args.record_only:
            if not args.model:
                raise ValueError("--model is required (or --record-only)")
            planner, info, model_meta = load_model(args)
            inputs, patch = info.image_inputs, info.aerial_patch or patch
            # the speed at which a control step is as long as the model's steps (the pilot
            # brakes while the board's CRUISE_SPEED x --throttle is another)
            speed = model_speed_mps(info.step_m, DaemonConfig.control_period_s)
            if "aerial" in inputs and not args.map:
                raise ValueError(f"the {model_meta['variant']} model needs the aerial map: --map MAP_DIR")
        if args.map:
            amap = load_map(args.map)
        signing = None
        if args.signing_key:
            signing = SigningConfig(load_key(args.signing_key), require=args.require_signing)
        elif args.require_signing:
            raise KeyFileError("--require-signing needs --signing-key")
        if args.report:
            check_output_file(args.report, "--report")
        recorder = None
        if args.log_dir != "none":
            folder = Path(args.log_dir) / time.strftime("%Y%m%d-%H%M%S")
            recorder = DriveLogWriter(folder, {"source": "onboard", "lockstep": args.lockstep, "model": model_meta,
                                               "aerial_map": str(Path(args.map).resolve()) if args.map else None,
                                               "aerial_patch": patch.to_meta(),
                                               "link": args.link, "camera": args.camera})
        state_file = args.state_file or (None if args.log_dir == "none" else str(Path(args.log_dir) / "pilot-state.json"))
        state_file = None if state_file == "none" else state_file
        if state_file is not None and args.clear_hold:
            save_hold(state_file, None)
        cfg = DaemonConfig(link=args.link, peripherals=args.peripherals, camera=args.camera, lockstep=args.lockstep,
                           duration_s=args.duration, signing=signing, status_period_s=args.status_period, state_file=state_file,
                           pilot=PilotConfig(throttle=args.throttle, engage=not args.no_engage,
                                             reengage_after_failsafe=args.reengage_after_failsafe,
                                             patch=patch, model_speed_mps=speed))
        daemon = Daemon(cfg, planner, amap, recorder, inputs)
    except (ModelError, AerialMapError, DriveLogError, LinkError, KeyFileError, CameraError, ValueError, OSError) as e:
        if recorder is not None:  # nothing was recorded: leave no empty drive behind
            recorder.close()
            shutil.rmtree(recorder.folder, ignore_errors=True)
        print(f"offroad onboard: {e}", file=sys.stderr)
        return 2
    install_signal_handlers(daemon)
    mode = "record only" if planner is None else model_meta["variant"] + " model" + (", shadow mode (never commands)" if args.no_engage else "")
    print(f"offroad onboard: {mode}, link {args.link}, "
          f"camera {args.camera}{', lockstep' if args.lockstep else ''}"
          + (f", drive log {recorder.folder}" if recorder else ""), flush=True)
    report = {}
    try:
        report = daemon.run()
    finally:
        daemon.close()
        if recorder is not None:
            recorder.close(summary={k: report.get(k) for k in ("steps", "brake_steps", "skipped_frames", "late_steps")})
        if args.report:
            Path(args.report).write_text(json.dumps(report, indent=2, default=str) + "\n")
    print("offroad onboard: done " + json.dumps({k: report.get(k) for k in ("board_time_s", "ended", "steps", "brake_steps", "late_steps")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
