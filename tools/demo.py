"""`offroad demo`: the emulated vehicle, end to end, on this machine.

It runs the emulator (board firmware, sensors, world) in lockstep with the exploration driver
on the remote, through the same MAVLink bytes a ground station would see, and writes a short
report: the trajectory over the world coloured by the terrain under the vehicle, the terrain
shares, collisions, and the board estimator's accuracy against the emulator's truth.

    offroad demo [--world train] [--seconds 120] [--out runs/demo]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from firmware_sim.simulation import SimConfig, Simulation
from firmware_sim.world import CLASS_NAMES, WorldError, load_world
from protocol import ids
from protocol.endpoint import MavEndpoint
from protocol.links import MemoryLink
from protocol.tlog import TlogWriter
from tools.log.estimator import analyse

CLASS_COLOURS = np.array([[70, 170, 70], [200, 170, 60], [190, 60, 50], [30, 30, 30]], dtype=np.uint8)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad demo", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--world", default="train")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated seconds of driving [120]")
    ap.add_argument("--out", default="runs/demo", help="report folder [runs/demo]")
    args = ap.parse_args(argv)
    out = Path(args.out)
    try:
        world = load_world(args.world)
        out.mkdir(parents=True, exist_ok=True)
        (out / ".write-test").write_text("")
        (out / ".write-test").unlink()
    except (WorldError, OSError) as e:
        print(f"offroad demo: {e}", file=sys.stderr)
        return 2

    from tqdm import tqdm

    sim = Simulation(SimConfig(world=args.world, seed=args.seed, drive="explore", on_collision="reset", lidar=False, camera=False), world=world)
    # What the board says goes out as MAVLink bytes on an in-memory link, and into a tlog.
    a, b = MemoryLink.pair("demo")
    board_ep = MavEndpoint(a, ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID)
    gcs = MavEndpoint(b, ids.GCS_SYSTEM_ID, ids.GCS_COMPONENT_ID)
    tlog = TlogWriter(out / "telemetry.tlog")
    track: list[tuple[float, float, int]] = []
    steps = int(args.seconds * sim.config.control_rate_hz)
    t0 = time.monotonic()
    print(f"offroad demo: world {world.name}, {args.seconds:g} s of exploration in lockstep -> {out}", flush=True)
    for _ in tqdm(range(steps), desc="driving", unit="step", mininterval=0.5):
        for _ in range(sim.ticks_per_step):
            sim.tick()
            for item in sim.take_outbox():
                tlog.write(1_767_225_600_000_000 + sim.time_us, board_ep.send(item.msg))
        gcs.receive()  # a ground station's view: decoded, as MAVProxy would
        s = sim.vehicle.s
        track.append((s.north_m, s.east_m, sim.true_class()))
    tlog.close()
    wall = time.monotonic() - t0

    classes = np.array([c for _, _, c in track])
    shares = {CLASS_NAMES[c]: round(float(np.mean(classes == c)), 4) for c in range(4)}
    est = analyse(str(out / "telemetry.tlog"))
    summary = {
        "world": world.name,
        "seed": args.seed,
        "simulated_s": args.seconds,
        "wall_s": round(wall, 1),
        "speed_x": round(args.seconds / wall, 1),
        "distance_m": round(sim.vehicle.s.odometer_m, 1),
        "collisions": sim.collisions,
        "terrain_shares": shares,
        "estimator_rtk_fixed": est["by_fix"].get("rtk_fixed"),
        "messages_received_by_ground_station": gcs.rx_messages,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot_track(world, track, out / "trajectory.png")
    print(json.dumps(summary, indent=2))
    print(f"offroad demo: wrote {out / 'trajectory.png'}, {out / 'summary.json'}, {out / 'telemetry.tlog'}")
    return 0


def plot_track(world, track, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    # The map pale, the path in full colour with a dark edge, so the path stands out.
    img = CLASS_COLOURS[world.terrain[::-1]].astype(np.float32)
    img = img * np.where(world.canopy[::-1, :, None], 0.6, 1.0)
    img = (0.45 * img + 0.55 * 255).astype(np.uint8)
    extent = (world.east_min_m, world.east_max_m, world.north_min_m, world.north_max_m)
    fig, ax = plt.subplots(figsize=(7, 7), dpi=110)
    ax.imshow(img, extent=extent, interpolation="nearest")
    tr = np.array(track)
    jumps = np.where(np.hypot(np.diff(tr[:, 0]), np.diff(tr[:, 1])) > 2.0)[0] + 1  # resets after collisions
    for seg in np.split(tr, jumps):
        if len(seg) < 2:
            continue
        pts = seg[:, [1, 0]]
        ax.plot(pts[:, 0], pts[:, 1], color="black", lw=4.0, solid_capstyle="round", zorder=2)
        lines = LineCollection(np.stack([pts[:-1], pts[1:]], axis=1), colors=CLASS_COLOURS[seg[1:, 2].astype(int)] / 255.0, lw=2.4, zorder=3)
        ax.add_collection(lines)
        ax.plot(*pts[0], marker="o", color="white", mec="black", zorder=4)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"exploration in world '{world.name}' (darker: tree canopy)")
    handles = [plt.Line2D([], [], marker="s", ls="", color=CLASS_COLOURS[c] / 255.0, label=CLASS_NAMES[c]) for c in range(4)]
    ax.legend(handles=handles, loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
