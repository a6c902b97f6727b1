"""`offroad sim`: the emulated vehicle (board firmware, sensors, world) on real links.

    offroad sim --world train --seed 1 --link udpin:0.0.0.0:14551 --lockstep --duration 300
    mavproxy.py --master=udpin:127.0.0.1:14550      # watch it (the default ground-station link)

docs/sim.md lists the links, clock modes, faults, and how a companion arms and engages.
"""

from __future__ import annotations

import argparse
import json
import sys

from firmware_sim.faults import FaultSpecError, parse_fault
from firmware_sim.runner import RunnerConfig, SimRunner, install_signal_handlers, write_report
from firmware_sim.simulation import SimConfig, Simulation
from firmware_sim.vehicle import VehicleParams
from firmware_sim.world import WorldError, load_world
from protocol import ids
from protocol.argtypes import check_output_file, non_negative_float, positive_float
from protocol.endpoint import MavEndpoint
from protocol.links import LinkError, open_link
from protocol.signing import KeyFileError, SigningConfig, load_key
from protocol.tlog import TlogWriter

DEFAULT_GCS = "udpout:127.0.0.1:14550"
DEFAULT_PERIPHERALS = "tcpin:127.0.0.1:5770"


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="offroad sim", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--world", default="train", help="train, test, or a world file (.json) [train]")
    ap.add_argument("--seed", type=int, default=0, help="seed of every random process of the run [0]")
    ap.add_argument("--link", action="append", default=[], metavar="URL",
                    help="a MAVLink link for a companion or tool: udpin:/udpout:/tcp:/tcpin:HOST:PORT or /dev/DEVICE[,BAUD] (repeatable)")
    ap.add_argument("--gcs", default=DEFAULT_GCS, metavar="URL", help=f"ground-station link [{DEFAULT_GCS}]")
    ap.add_argument("--no-gcs", action="store_true", help="do not open the ground-station link")
    ap.add_argument("--peripherals", default=DEFAULT_PERIPHERALS, metavar="URL",
                    help=f"where the camera and Lidar stream is served [{DEFAULT_PERIPHERALS}]")
    ap.add_argument("--no-peripherals", action="store_true", help="do not serve the peripheral stream")
    ap.add_argument("--camera-hz", type=positive_float, default=None, metavar="HZ",
                    help="camera frames a second, a whole multiple of the 6 Hz control rate (realtime; a real camera's 30) [6]")
    clock = ap.add_mutually_exclusive_group()
    clock.add_argument("--lockstep", action="store_true", help="simulated time, as fast as the CPU allows; deterministic")
    clock.add_argument("--speedup", type=positive_float, default=1.0, metavar="N", help="realtime, N times the wall clock [1]")
    ap.add_argument("--wait-companion", type=non_negative_float, default=0.0, metavar="S",
                    help="lockstep: hold simulated time at zero until an on-board computer heartbeats (up to S wall seconds)")
    ap.add_argument("--duration", type=positive_float, default=None, metavar="S", help="stop after S simulated seconds")
    ap.add_argument("--signing-key", metavar="FILE", help="MAVLink 2 signing key (64 hex digits, 32 bytes, or a passphrase)")
    ap.add_argument("--require-signing", action="store_true", help="drop every unsigned or badly signed message")
    ap.add_argument("--tlog", metavar="FILE", help="write every message sent and received to this tlog")
    ap.add_argument("--drive", choices=("explore", "none"), default="none",
                    help="explore: the exploration driver holds the remote; none: the remote lies idle [none]")
    ap.add_argument("--on-collision", choices=("stop", "reset"), default=None,
                    help="after a collision: stay stopped, or move to a new free pose after 1 s [reset with --drive explore, else stop]")
    ap.add_argument("--cruise-speed", type=positive_float, default=2.0, metavar="MPS", help="speed at full throttle [2.0]")
    ap.add_argument("--start", metavar="N,E,YAW_DEG", help="start pose (default: a random free pose)")
    ap.add_argument("--fault", action="append", default=[], metavar="SPEC",
                    help="inject a fault, e.g. gps-glitch:at=60,for=3,north=10 (see docs/sim.md; repeatable)")
    ap.add_argument("--no-base-station", action="store_true", help="no RTK corrections (GPS stays at a plain 3D fix)")
    ap.add_argument("--no-truth", action="store_true", help="do not send the emulator's OFFROAD_TRUTH messages")
    ap.add_argument("--report", metavar="FILE", help="write the end-of-run report (JSON) here")
    ap.add_argument("--status-period", type=non_negative_float, default=5.0, metavar="S", help="console status line every S simulated seconds (0: off)")
    ap.add_argument("--write-survey", metavar="DIR", help="write the aerial survey of --world (SURVEY.png, LANDMARKS.csv) to DIR and exit")
    return ap


def _parse_start(text: str | None) -> tuple[float, float, float] | None:
    if text is None:
        return None
    try:
        n, e, yaw = (float(v) for v in text.split(","))
    except ValueError as err:
        raise ValueError(f"--start wants N,E,YAW_DEG, got {text!r}") from err
    import math

    return n, e, math.radians(yaw)


def _write_survey(args) -> int:
    from firmware_sim.survey import write_survey

    try:
        world = load_world(args.world)
        paths = write_survey(world, args.write_survey)
    except (WorldError, OSError) as e:
        print(f"offroad sim: {e}", file=sys.stderr)
        return 2
    h = world.home
    print(f"offroad sim: wrote {paths['image']} and {paths['landmarks']} (world {world.name}, home {h.lat_deg:.7f},{h.lon_deg:.7f})")
    return 0


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.write_survey:
        return _write_survey(args)
    endpoints: list[MavEndpoint] = []
    peripherals = None
    try:
        world = load_world(args.world)
        faults = tuple(parse_fault(f) for f in args.fault)
        signing = None
        if args.signing_key:
            signing = SigningConfig(load_key(args.signing_key), require=args.require_signing)
        elif args.require_signing:
            raise KeyFileError("--require-signing needs --signing-key")
        if args.lockstep and args.camera_hz is not None and args.camera_hz != SimConfig.control_rate_hz:
            raise ValueError("--camera-hz: a lockstep companion answers every frame, so lockstep takes one a control step")
        start = _parse_start(args.start)
        if start is not None and not world.contains(start[0], start[1], 1.0):
            raise ValueError(f"--start {args.start} is outside world {world.name!r}")
        urls = list(args.link) + ([] if args.no_gcs else [args.gcs])
        for url in urls:
            endpoints.append(MavEndpoint(open_link(url), ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID, signing))
        for path, flag in ((args.report, "--report"), (args.tlog, "--tlog")):
            if path:
                check_output_file(path, flag)
        peripherals = None if args.no_peripherals else open_link(args.peripherals)
        on_collision = args.on_collision or ("reset" if args.drive == "explore" else "stop")
        config = SimConfig(
            world=args.world, seed=args.seed, drive=args.drive, on_collision=on_collision,
            base_station=not args.no_base_station, truth=not args.no_truth, faults=faults, start_pose=start,
            vehicle=VehicleParams(cruise_speed_mps=args.cruise_speed), lidar=peripherals is not None, camera=peripherals is not None,
            camera_rate_hz=args.camera_hz,
        )
        sim = Simulation(config, world=world)  # a world without a free pose says so here
        tlog = TlogWriter(args.tlog) if args.tlog else None
    except (WorldError, FaultSpecError, KeyFileError, LinkError, ValueError, OSError) as e:
        for ep in endpoints:
            ep.close()
        if peripherals is not None:
            peripherals.close()
        print(f"offroad sim: {e}", file=sys.stderr)
        return 2

    runner = SimRunner(
        sim, endpoints, RunnerConfig(
            lockstep=args.lockstep, speedup=args.speedup, duration_s=args.duration, status_period_s=args.status_period,
            wait_companion_s=args.wait_companion,
        ),
        tlog=tlog, peripherals=peripherals,
    )
    install_signal_handlers(runner)
    print(
        f"offroad sim: world {world.name} seed {args.seed}, {'lockstep' if args.lockstep else f'realtime x{args.speedup:g}'}; "
        f"links {', '.join(urls) or 'none'}; peripherals {'off' if peripherals is None else args.peripherals}"
        + (f"; signing {'required' if args.require_signing else 'on'}" if signing else ""),
        flush=True,
    )
    try:
        runner.run()
    finally:
        if tlog is not None:
            tlog.close()
        report = runner.report()
        if args.report:
            write_report(args.report, report)
        for ep in endpoints:
            ep.close()
        if peripherals is not None:
            peripherals.close()
    summary = {k: report[k] for k in ("sim_time_s", "wall_time_s", "speed_x", "collisions", "distance_m")}
    summary["dropped"] = {ep["link"]: ep["dropped"] for ep in report["links"] if ep["dropped"]}
    print("offroad sim: done " + json.dumps(summary), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
