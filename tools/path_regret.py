"""How well does each model rank the paths the planner chooses between, against the emulator's truth?

Validation accuracy scores a model along the one path the exploration drove; on policy the
planner compares K paths, most of which turn away from it, and keeps the one the model likes
best. This scores that choice. For each of `--windows` validation windows of a reproduce run
that start moving (evenly spread), it draws K uniform steering sequences (the same ones for
every model), drives each along the planner's kinematic path (the model's step length, its
steering scale, the vehicle's wheelbase) from the window's on-board pose in the collection's
world, and reads the true cost of every step as the emulator judges it: the class under the
footprint's centre, the obstacle class where the footprint touches an obstacle, and the obstacle
class for every step after (a collision ends the drive). Then, per
model (its exported .onnx, through ONNX Runtime as the planner calls it):

- `regret`: the true cost of the path the model's score picks, minus the cheapest of the K;
- `random_regret`: the same for a path picked at random (the mean over the K), the baseline;
- `collision_share`: how often the picked path meets an obstacle, against `collision_best`
  (how often every one of the K does) and `collision_random`;
- `rank_correlation`: Spearman's correlation between the model's scores and minus the true
  costs, averaged over the windows.

Each is also given for the windows that start in the open (neither view blinded where the
vehicle stands), with the count of windows; and `in_view`: the regret when the choice is only
among the paths that end inside the ground camera's horizontal view (firmware_sim's
CameraParams: its field of view and where it sits), against the cheapest of those.

    python -m tools.path_regret runs/paper-moving [--windows 300] [--k 256] [--json OUT] [--png OUT]

The kinematic path is the planner's model of where a sequence goes, not the emulator's
dynamics; paths are scored on the world's ground truth, which no model sees.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from protocol.argtypes import positive_int
from tools.run_models import score_run, write_outputs

VARIANTS = ("fusion", "ground", "air")


def path_points(actions: np.ndarray, north_m: float, east_m: float, yaw_rad: float, step_m: float,
                steer_max_rad: float, wheelbase_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """actions [K, H] -> the north, east and heading of the reference point at the end of each
    step [K, H]: trainer.model.TerrainModel.path_grid's path at its initial step length and turn
    (the model may learn both)."""
    heading = np.cumsum(np.tan(actions * steer_max_rad) * (step_m / wheelbase_m), axis=1)  # + right
    forward = np.cumsum(np.cos(heading), axis=1) * step_m
    right = np.cumsum(np.sin(heading), axis=1) * step_m
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return north_m + forward * c - right * s, east_m + forward * s + right * c, yaw_rad + heading


def true_classes(vehicle, north: np.ndarray, east: np.ndarray, heading: np.ndarray, obstacle: int) -> np.ndarray:
    """[K, H] poses of the reference point -> [K, H] the true class of each step as the emulator
    gives it (firmware_sim.vehicle.Vehicle: the class under the footprint's centre, the obstacle
    class where the footprint touches an obstacle or the fence), the obstacle class from the
    first contact on."""
    k, h = north.shape
    c = vehicle.p.centre_offset_m
    cls = np.empty((k, h), np.int64)
    for i in range(k):
        for t in range(h):
            n, e, y = float(north[i, t]), float(east[i, t]), float(heading[i, t])
            hit = vehicle.collision(n, e, y) is not None
            cls[i, t] = obstacle if hit else vehicle.world.terrain_at(n + c * math.cos(y), e + c * math.sin(y))
    return np.where(np.maximum.accumulate(cls == obstacle, axis=1), obstacle, cls)


def ends_in_view(north: np.ndarray, east: np.ndarray, north_m: float, east_m: float, yaw_rad: float,
                 forward_m: float, half_fov_deg: float) -> np.ndarray:
    """[K, H] path points -> [K] whether each path's last point lies within half_fov_deg of the
    heading, seen from a camera forward_m ahead of the reference point at the start."""
    cn, ce = north_m + forward_m * math.cos(yaw_rad), east_m + forward_m * math.sin(yaw_rad)
    bearing = np.arctan2(east[:, -1] - ce, north[:, -1] - cn) - yaw_rad
    return np.abs(np.degrees(np.remainder(bearing + math.pi, 2 * math.pi) - math.pi)) <= half_fov_deg


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    """Spearman's rank correlation (tied values share their mean rank); NaN where one side is constant."""
    from scipy.stats import spearmanr

    if np.ptp(a) == 0 or np.ptp(b) == 0:
        return float("nan")
    return float(spearmanr(a, b).statistic)


def window_poses(val, idx: np.ndarray) -> list[tuple[float, float, float] | None]:
    """The on-board pose (north, east, yaw) at the sample of each window, None where unknown."""
    from onboard.recorder.drivelog import DriveLog

    by_drive: dict[int, list[int]] = {}
    for n, i in enumerate(idx):
        by_drive.setdefault(int(val.index[i][0]), []).append(n)
    out: list[tuple[float, float, float] | None] = [None] * len(idx)
    for d, ns in by_drive.items():
        dw = val.drives[d]
        log = DriveLog(dw.folder)
        try:
            entries = log.store.entries
            steps = {s["seq"]: s for s in log.steps()}
            for n in ns:
                pose = steps.get(entries[int(dw.camera[int(val.index[idx[n]][1])])].seq, {}).get("pose")
                if pose is not None and all(math.isfinite(float(v)) for v in pose[:3]):
                    out[n] = (float(pose[0]), float(pose[1]), float(pose[2]))
        finally:
            log.close()
    return out


def _view(item: dict, name: str, inputs: tuple[str, ...]) -> np.ndarray | None:
    """A window's frames [M, 3, H, W] uint8 -> the model's input, as the planner builds it; None
    for a view the model does not take."""
    from onboard.infer import stack_frames

    return stack_frames(item[name], channels_last=False) if name in inputs else None


def path_regret(out: Path, windows: int = 300, k: int = 256, seed: int = 0, progress: bool = True) -> dict:
    from firmware_sim.sensors.camera import CameraParams
    from firmware_sim.vehicle import Vehicle
    from firmware_sim.world import load_world
    from onboard.infer import InferConfig, ModelError, ModelSession
    from onboard.plan import objective, samplers
    from trainer.dataset import open_dataset

    missing = [v for v in VARIANTS if not (out / "models" / f"{v}.onnx").is_file()]
    if missing:
        raise ValueError(f"{out}/models has no {', '.join(missing)}.onnx (export first)")
    _, val, info = open_dataset(out / "data", progress=progress)
    worlds = {json.loads((dw.folder / "meta.json").read_text()).get("world") for dw in val.drives}
    if len(worlds) != 1 or None in worlds:
        raise ValueError(f"the validation drives come from worlds {sorted(map(str, worlds))}: one world is needed")
    world_name = worlds.pop()
    world = load_world(world_name)
    moving = np.flatnonzero(val.start_speeds() >= 0.5)
    idx = moving[np.linspace(0, len(moving) - 1, min(windows, len(moving))).astype(int)] if len(moving) else moving
    poses = window_poses(val, idx)
    keep = [n for n, p in enumerate(poses) if p is not None and world.contains(p[0], p[1])]
    idx, poses = idx[keep], [poses[n] for n in keep]
    if not len(idx):
        raise ValueError(f"{out}: no validation window that starts moving has a known pose in {world_name}")
    try:
        sessions = {v: ModelSession(InferConfig(str(out / "models" / f"{v}.onnx"), intra_op_threads=2, warmup_k=k)) for v in VARIANTS}
    except ModelError as e:
        raise ValueError(str(e)) from e
    meta = sessions["fusion"].info
    if any((s.info.horizon, s.info.class_names) != (meta.horizon, meta.class_names) for s in sessions.values()):
        raise ValueError(f"{out}/models: the three models differ in horizon or classes")
    vehicle = Vehicle(world)
    # one prediction step: the model's step length, or a control step at the vehicle's cruise speed
    step_m = meta.step_m or vehicle.p.cruise_speed_mps * meta.control_period_s
    obstacle = len(meta.class_names) - 1
    camera = CameraParams()
    rng = np.random.default_rng(seed)
    rows = []
    it = range(len(idx))
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="path regret", unit="window", file=sys.stderr)
    for n in it:
        item = val[int(idx[n])]
        north, east, yaw = poses[n]
        actions = samplers.uniform(rng, k, meta.horizon)
        pn, pe, ph = path_points(actions, north, east, yaw, step_m, meta.steer_max_rad, vehicle.p.wheelbase_m)
        cls = true_classes(vehicle, pn, pe, ph, obstacle)
        cost, collide = cls.sum(axis=1), (cls == obstacle).any(axis=1)
        seen = ends_in_view(pn, pe, north, east, yaw, camera.forward_m, camera.hfov_deg / 2)
        row = {"open": world.place(north, east) == "open", "random_regret": float(cost.mean() - cost.min()),
               "collision_best": bool(collide.all()), "collision_random": float(collide.mean()),
               "in_view_share": float(seen.mean()),
               "random_regret_in_view": float(cost[seen].mean() - cost[seen].min()) if seen.sum() > 1 else None}
        for v, sess in sessions.items():
            ins = sess.info.image_inputs
            score = objective(sess.run(_view(item, "ground", ins), _view(item, "aerial", ins), actions))
            pick = int(np.argmax(score))
            in_view = None
            if seen.sum() > 1:
                j = np.flatnonzero(seen)
                in_view = float(cost[j[int(np.argmax(score[j]))]] - cost[j].min())
            row[v] = {"regret": float(cost[pick] - cost.min()), "collide": bool(collide[pick]),
                      "rank": spearman(score, -cost.astype(np.float64)), "regret_in_view": in_view}
        rows.append(row)
    return {"run": str(out), "world": world_name, "k": k, "seed": seed, "step_m": step_m, "horizon": meta.horizon,
            "dataset_hash": info.dataset_hash, "all": summarise(rows), "open": summarise([r for r in rows if r["open"]])}


def summarise(rows: list[dict]) -> dict:
    def mean(x) -> float | None:
        x = [v for v in x if v is not None and math.isfinite(v)]
        return round(float(np.mean(x)), 4) if x else None

    out: dict = {"windows": len(rows), "random_regret": mean(r["random_regret"] for r in rows),
                 "collision_best": mean(float(r["collision_best"]) for r in rows),
                 "collision_random": mean(r["collision_random"] for r in rows),
                 "in_view_share": mean(r["in_view_share"] for r in rows),
                 "random_regret_in_view": mean(r["random_regret_in_view"] for r in rows)}
    for v in VARIANTS:
        out[v] = {"regret": mean(r[v]["regret"] for r in rows), "collision_share": mean(float(r[v]["collide"]) for r in rows),
                  "rank_correlation": mean(r[v]["rank"] for r in rows), "regret_in_view": mean(r[v]["regret_in_view"] for r in rows)}
    return out


def plot(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    names = [*VARIANTS, "random"]
    for ax, part in zip(axes, ("all", "open")):
        r = result[part]
        vals = [r[v]["regret"] for v in VARIANTS] + [r["random_regret"]]
        ax.bar(names, [0 if v is None else v for v in vals], color=["#1b9e77", "#d95f02", "#7570b3", "#999999"])
        ax.set_title(f"{part} ({r['windows']} windows)")
        ax.set_ylabel("true cost of the pick - the best of K")
    fig.suptitle(f"path regret, K = {result['k']}: {result['run']}")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.path_regret", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a reproduce folder (its data/ and models/)")
    ap.add_argument("--windows", type=positive_int, default=300, help="moving validation windows, evenly spread [300]")
    ap.add_argument("--k", type=positive_int, default=256, help="steering sequences per window [256]")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", help="write the result here")
    ap.add_argument("--png", help="plot the regrets here")
    args = ap.parse_args(argv)
    if args.k < 2:
        print("python -m tools.path_regret: --k must be 2 or more (a choice among paths)", file=sys.stderr)
        return 2
    result = score_run("python -m tools.path_regret", args.run, {"--json": args.json, "--png": args.png},
                       lambda: path_regret(args.run, args.windows, args.k, args.seed))
    if result is None:
        return 1
    for part in ("all", "open"):
        r = result[part]
        print(f"{part}: {r['windows']} windows; random pick regret {r['random_regret']} ({r['random_regret_in_view']} in view, "
              f"{r['in_view_share']} of the paths), every path collides {r['collision_best']}, a random one {r['collision_random']}")
        for v in VARIANTS:
            m = r[v]
            print(f"  {v}: regret {m['regret']} ({m['regret_in_view']} among the paths that end in the camera's view), "
                  f"picks a colliding path {m['collision_share']}, rank correlation {m['rank_correlation']}")
    write_outputs(result, args.json, args.png, plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
