"""`offroad collect`: exploration data from the emulated vehicle (the paper's off-policy data).

The exploration driver holds the remote (a held random steering, resampled at Gaussian
intervals, with small noise each step); the on-board stack runs in record-only mode: it
estimates the pose, cuts the aerial patch for every frame, forwards the Lidar to the board (so
the board's proximity stop works) and writes a drive log per episode. An episode ends after a
collision, after being stuck (stopped by an obstacle) for a few seconds, or after `episode_s`;
the vehicle is then carried to a new free pose, as off-policy data collection does.
`--proximity-stop off` turns the board's stop off, as in the paper's simulation (its episodes
ended at collisions), so the data hold the drives into obstacles rather than stops before them.

    offroad collect --world train --seed 1 --samples 20000 --out runs/data/train [--workers 2]

The aerial map of the world (the survey aligned with `offroad align`) is made once in
OUT/map unless --map gives one.
"""

from __future__ import annotations

import argparse
import functools
import json
import multiprocessing as mp
import os
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from firmware_sim.board.params import BoardParams
from firmware_sim.explore import ExploreParams
from firmware_sim.simulation import SimConfig
from firmware_sim.vehicle import VehicleParams
from firmware_sim.world import WorldError, load_world
from onboard.aerial import AerialMap, AerialMapError, load_map
from onboard.aerial.patch import PATCHES, PatchSpec, patch_spec
from onboard.estimator.estimator import Estimator
from onboard.pilot import Pilot, PilotConfig
from onboard.recorder.drivelog import DriveLogWriter
from protocol.argtypes import non_negative_float, positive_float
from trainer import children
from trainer.rollout import Rollout


@dataclass(frozen=True)
class CollectConfig:
    world: str = "train"
    seed: int = 1
    samples: int = 20000  # control steps recorded (one camera frame each), over all workers
    out: str = "runs/data/train"
    workers: int = 1
    map_dir: str | None = None
    episode_s: float = 300.0
    stuck_s: float = 3.0
    cruise_speed_mps: float = 2.0
    hold_mean_s: float = ExploreParams.hold_mean_s  # exploration: how long a random steering is held
    hold_std_s: float = ExploreParams.hold_std_s
    proximity_stop: bool = True  # the board brakes for an obstacle BoardParams.proximity_stop_m (1 m) ahead along its path
    aerial_patch: str = "field"  # the aerial patch's geometry (onboard.aerial.PATCHES); each drive's meta.json records it


def world_digest_of(world_name: str) -> str:
    """What a world is (its file and what the generator makes of it), to tell whether maps and
    drives were made of the same world."""
    from firmware_sim.appearance import world_digest

    return world_digest(load_world(world_name))


def ensure_map(world_name: str, folder: Path) -> Path:
    """The world's aerial survey, aligned from its landmarks, as the vehicle would have it. A map
    made of another version of the world (an edited world file, a changed generator), or one
    that does not say what it was made of, is made again: its landmarks and obstacles moved. So
    is one whose mosaic reaches another distance beyond the world than the survey's MARGIN_M
    (older maps: 4 m, where a wide aerial patch cut near the fence would run off it)."""
    from firmware_sim.survey import MARGIN_M, write_survey
    from tools import align

    georef, stamp = folder / "georef.json", folder / "world.json"
    digest = world_digest_of(world_name)
    if georef.exists():
        try:
            made = json.loads(stamp.read_text())
            made_of, margin = made.get("world_digest"), made.get("margin_m", 4.0)  # 4 m: maps from before it was kept
        except (OSError, ValueError, AttributeError):
            made_of, margin = None, None
        if made_of == digest and margin == MARGIN_M:
            return folder
        why = (f"reaches {margin} m beyond the world, not {MARGIN_M} m (the widest aerial patch's corners)" if made_of == digest
               else f"made of {'another version of' if made_of else 'an unrecorded version of'} world {world_name}")
        print(f"{folder}: {why}: making it again", file=sys.stderr)

    survey = folder / "survey"
    written = write_survey(load_world(world_name), survey)
    code = align.main(["--image", written["image"], "--landmarks", written["landmarks"], "--out", str(folder)])
    if code != 0:
        raise RuntimeError(f"aligning the survey of {world_name} failed")
    stamp.write_text(json.dumps({"world": world_name, "world_digest": digest, "margin_m": MARGIN_M}) + "\n")
    return folder


def map_of(map_dir: str | Path) -> AerialMap:
    """load_map, kept for the next check or evaluation of the same map in this process (a
    reproduce worker runs several, and the image takes half a second to decode). It is keyed by
    its files' names, sizes and times, so a map written again is read again; its image is
    read-only, as every user shares it."""
    p = Path(map_dir).resolve()
    folder = p if p.is_dir() else p.parent  # a map's folder, or its georef.json
    stats = ((f.name, f.stat()) for f in sorted(folder.iterdir()) if f.is_file()) if folder.is_dir() else ()
    files = tuple((name, st.st_size, st.st_mtime_ns) for name, st in stats)
    return _map_of(str(p), files)


@functools.lru_cache(maxsize=2)  # both worlds' maps: a worker evaluates in train and in test
def _map_of(path: str, files: tuple) -> AerialMap:
    amap = load_map(path)
    amap.image.flags.writeable = False
    return amap


def check_map_reach(map_dir: str | Path, world_name: str, patch: PatchSpec) -> None:
    """A map given by hand must hold data up to `patch.reach_m` beyond the world's fence, all round:
    the vehicle brakes (aerial_off_map) wherever its patch runs off the map, so a short map would
    bias an evaluation and cost collection its windows near the fence. Raises AerialMapError
    naming a point it lacks."""
    world = load_world(world_name)
    amap = map_of(map_dir).in_frame(world.home)
    r = patch.reach_m
    n, e = np.meshgrid(np.arange(world.north_min_m - r, world.north_max_m + r + 1e-9, 1.0),
                       np.arange(world.east_min_m - r, world.east_max_m + r + 1e-9, 1.0), indexing="ij")
    dn = np.maximum.reduce([world.north_min_m - n, np.zeros_like(n), n - world.north_max_m])
    de = np.maximum.reduce([world.east_min_m - e, np.zeros_like(e), e - world.east_max_m])
    near = np.hypot(dn, de) <= r  # within the patch's reach of a pose inside the fence
    ne1 = np.stack([n[near], e[near], np.ones(int(near.sum()))])
    x, y = np.rint(amap.ned_to_pixel @ ne1).astype(np.int64)
    inside = (x >= 0) & (x < amap.width_px) & (y >= 0) & (y < amap.height_px)
    covered = inside.copy()
    covered[inside] = amap.image[y[inside], x[inside], 3] > 127  # as the patch cutter counts a pixel on the map
    if not covered.all():
        i = int(np.flatnonzero(~covered)[0])
        raise AerialMapError(
            f"aerial map {map_dir} does not reach {r:.1f} m beyond world {world_name}'s fence, where the "
            f"{patch.width_m:g} m x {patch.length_m:g} m aerial patch's corner can be (no data at north {ne1[0, i]:.0f} m, "
            f"east {ne1[1, i]:.0f} m, {100 * (~covered).mean():.0f}% of that area): the vehicle would brake there; "
            f"leave out --map to make the world's survey")


def _worker(cfg: CollectConfig, worker: int, quota: int, map_dir: str, progress) -> dict:
    import cv2

    if cfg.workers > 1:
        cv2.setNumThreads(1)  # one core per worker: OpenCV's own threads would fight the other workers

    amap = load_map(map_dir)
    patch = patch_spec(cfg.aerial_patch)
    world = load_world(cfg.world)
    seed = cfg.seed * 1000 + worker
    board = BoardParams() if cfg.proximity_stop else BoardParams(proximity_stop_m=0.0)
    sim_cfg = SimConfig(world=cfg.world, seed=seed, drive="explore", on_collision="stop", board=board,
                        vehicle=VehicleParams(cruise_speed_mps=cfg.cruise_speed_mps),
                        explore=ExploreParams(hold_mean_s=cfg.hold_mean_s, hold_std_s=cfg.hold_std_s))
    out = Path(cfg.out) / "drives"
    recorded, episode = 0, 0
    stats = {"episodes": 0, "collisions": 0, "stuck": 0, "timeouts": 0}
    rollout = None
    while recorded < quota:
        folder = out / f"w{worker}-e{episode:04d}"
        rec = DriveLogWriter(folder, {"source": "sim", "world": cfg.world, "seed": seed, "worker": worker, "episode": episode,
                                      "aerial_map": str(Path(map_dir).resolve()), "aerial_patch": patch.to_meta(),
                                      "policy": "explore"},
                             fsync_period_s=None)  # an emulated drive fears no power cut: no fsync thread
        pilot = Pilot(PilotConfig(engage=False, patch=patch), Estimator(), planner=None, aerial_map=amap, recorder=rec)
        if rollout is None:
            rollout = Rollout(sim_cfg, pilot, rec, world=world)
        else:
            rollout.pilot, rollout.recorder = pilot, rec
            rollout.sim.reset_pose()
        t_start, stopped_since, end = rollout.sim.time_s, None, "timeout"
        n = 0
        while recorded + n < quota:
            truth = rollout.step()
            n += 1
            if n % 30 == 0:
                progress.put(30)
            if truth.collided:
                end = "collision"
                for _ in range(6):  # a second against the obstacle: the collision's aftermath is data too
                    rollout.step()
                    n += 1
                break
            t = rollout.sim.time_s
            if truth.speed_mps < 0.05 and t - t_start > 5.0:
                stopped_since = t if stopped_since is None else stopped_since
                if t - stopped_since >= cfg.stuck_s:
                    end = "stuck"
                    break
            else:
                stopped_since = None
            if t - t_start >= cfg.episode_s:
                break
        progress.put(n % 30)
        recorded += n
        rec.close({"end": end, "steps": n})
        rec.raise_if_failed()
        stats["episodes"] += 1
        stats[{"collision": "collisions", "stuck": "stuck", "timeout": "timeouts"}[end]] += 1
        episode += 1
    return {"worker": worker, "samples": recorded, **stats, "wall_s": rollout.wall_s if rollout else {}}


def collect(cfg: CollectConfig, progress_bar: bool = True) -> dict:
    from tqdm import tqdm

    load_world(cfg.world)  # a bad world name fails here, before any work
    patch = patch_spec(cfg.aerial_patch)  # and so does an unknown aerial patch
    if cfg.map_dir:
        check_map_reach(cfg.map_dir, cfg.world, patch)  # and a map given by hand that falls short of the fence
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    if (out / "drives").exists() and any((out / "drives").iterdir()):
        raise FileExistsError(f"{out / 'drives'} already holds drives: collect into a new folder")
    map_dir = str(Path(cfg.map_dir) if cfg.map_dir else ensure_map(cfg.world, out / "map"))
    t0 = time.monotonic()
    quotas = [cfg.samples // cfg.workers + (1 if w < cfg.samples % cfg.workers else 0) for w in range(cfg.workers)]
    ctx = mp.get_context("spawn" if cfg.workers > 1 else "fork")
    if cfg.workers > 1:
        for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(var, "1")  # inherited by the spawned workers
    with children.manager(ctx) as manager:
        queue = manager.Queue()
        with tqdm(total=cfg.samples, desc=f"collecting {cfg.world}", unit="sample", disable=not progress_bar, mininterval=1.0) as bar:
            if cfg.workers == 1:
                import threading

                done = threading.Event()
                results: list = []
                failed: list[BaseException] = []

                def run() -> None:
                    try:
                        results.append(_worker(cfg, 0, quotas[0], map_dir, queue))
                    except BaseException as e:  # noqa: BLE001 - handed to the caller below, not lost in the thread
                        failed.append(e)
                    finally:
                        done.set()

                th = threading.Thread(target=run, daemon=True)
                th.start()
                while not done.is_set() or not queue.empty():
                    try:
                        bar.update(queue.get(timeout=0.5))
                    except Exception:
                        pass
                th.join()
                if failed:
                    raise failed[0]
            else:
                calls = [(cfg, w, q, map_dir, queue) for w, q in enumerate(quotas)]
                try:
                    results = children.run_parts(ctx, _worker, calls, queue, bar.update)
                except children.WorkerDied as e:
                    raise RuntimeError(f"collection: {e}; the drives written before it are in {out / 'drives'}: collect "
                                       "again into a new folder (with fewer --workers if the machine ran out of memory)") from None
    summary = {"config": asdict(cfg), "map": map_dir, "wall_s": round(time.monotonic() - t0, 1), "workers": results,
               "samples": sum(r["samples"] for r in results), "episodes": sum(r["episodes"] for r in results)}
    (out / "collect.json").write_text(json.dumps(summary, indent=2, default=str) + "\n")
    return summary


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad collect", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--world", default="train")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--samples", type=int, default=20000, help="control steps to record, over all workers [20000]")
    ap.add_argument("--out", required=True, help="new folder: drives/, map/ and collect.json go there")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--map", help="an aligned aerial map to use instead of making one")
    ap.add_argument("--episode-s", type=positive_float, default=300.0)
    ap.add_argument("--cruise-speed", type=positive_float, default=2.0)
    ap.add_argument("--hold-mean-s", type=positive_float, default=CollectConfig.hold_mean_s,
                    help=f"mean time a random steering is held [{CollectConfig.hold_mean_s}]")
    ap.add_argument("--hold-std-s", type=non_negative_float, default=CollectConfig.hold_std_s,
                    help=f"its standard deviation [{CollectConfig.hold_std_s}]")
    ap.add_argument("--proximity-stop", choices=("on", "off"), default="on",
                    help="the board's stop for an obstacle 1 m ahead along the path (PRX_STOP_DIST); off: drives end in "
                         "collisions, as in the paper's simulation [on]")
    ap.add_argument("--aerial-patch", choices=tuple(PATCHES), default="field",
                    help="the aerial patch cut for every frame: field = the SPEC's 12 m x 9 m, 1.5 m ahead; sim = the "
                         "paper's simulated aerial camera, 30 m x 16.9 m centred on the vehicle (docs/aerial-map.md) [field]")
    args = ap.parse_args(argv)
    if args.samples < 1 or args.workers < 1:
        print("offroad collect: --samples and --workers must be positive", file=sys.stderr)
        return 2
    if args.hold_mean_s <= 0 or args.hold_std_s < 0:
        print("offroad collect: --hold-mean-s must be positive and --hold-std-s not negative", file=sys.stderr)
        return 2
    cfg = CollectConfig(args.world, args.seed, args.samples, args.out, args.workers, args.map, args.episode_s,
                        cruise_speed_mps=args.cruise_speed, hold_mean_s=args.hold_mean_s, hold_std_s=args.hold_std_s,
                        proximity_stop=args.proximity_stop == "on", aerial_patch=args.aerial_patch)
    try:
        summary = collect(cfg)
    except (WorldError, AerialMapError, FileExistsError, OSError, RuntimeError) as e:
        print(f"offroad collect: {e}", file=sys.stderr)
        return 2
    print(json.dumps({k: summary[k] for k in ("samples", "episodes", "wall_s", "map")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
