"""`offroad eval`: on-policy episodes in the paper's units (its Table I and terrain percentages).

Each episode starts the emulated vehicle at a random free pose of the world (seeded by the
episode's number) and runs the real on-board stack against the emulated board in lockstep
(trainer/rollout.py): the Pilot engages the board itself, then drives with the model's planner
(or the random policy) until the first collision or `episode_s` of driving. Per control step the
reward is r = |C| - 1 - y, y the true class under the vehicle (the obstacle class on a
collision); the return is their sum. The pre-emptive obstacle stops (the board's proximity stop
and the on-board Lidar stop) are off, as in the paper's simulation: an obstacle the policy does
not avoid is a collision that ends the episode. Every episode is also a drive log, so
`offroad log summary` recomputes its return.

    offroad eval --model fusion.onnx --world test --episodes 30 --json runs/eval/fusion-test.json --plots runs/eval/plots
    offroad eval --policy random --world test --episodes 30 --json runs/eval/random-test.json
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import sys
import time
from collections import Counter, deque
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from firmware_sim.board.params import BoardParams
from firmware_sim.sensors.camera import CameraParams
from firmware_sim.simulation import SimConfig
from firmware_sim.vehicle import VehicleParams
from firmware_sim.world import CLASS_NAMES, WorldError, load_world
from onboard.aerial.patch import PatchSpec
from onboard.estimator.estimator import Estimator
from onboard.obstacles import StopConfig
from onboard.pilot import Engage, Pilot, PilotConfig, model_speed_mps, speed_fits
from onboard.plan import PlanResult
from onboard.plan.config import SAMPLERS
from onboard.recorder.drivelog import DriveLogWriter
from protocol.argtypes import non_negative_float, positive_float, positive_int
from trainer import children
from trainer.cores import usable_cores
from trainer.rollout import Rollout

# The paper's Table I (simulation average on-policy return, +- one standard deviation).
PAPER_TABLE_I = {
    "train": {"fusion": (1768.4, 496.1), "ground": (1527.8, 644.7), "air": (618.5, 460.4), "random": (178.5, 189.6)},
    "test": {"fusion": (2026.3, 253.2), "ground": (1621.4, 531.2), "air": (576.8, 441.6), "random": (155.7, 127.7)},
}
PAPER_TEST_SHARES = {"fusion_smooth": 0.90, "fusion_rough": 0.0183, "ground_rough": 0.1122}


class EvalError(ValueError):
    """A configuration that cannot be evaluated; said before any episode runs."""


@dataclass(frozen=True)
class EvalConfig:
    model: str | None = None
    policy: str = "model"  # "model" or "random"
    world: str = "test"
    episodes: int = 30
    episode_s: float = 120.0  # of driving, from the moment the board is engaged
    engage_timeout_s: float = 30.0
    seed: int = 0
    workers: int = 1
    k: int = 1024
    sampler: str = "uniform"
    class_costs: tuple[float, ...] | None = None  # the planner's cost per class (onboard.plan.PlannerConfig); None: the SPEC's
    tail_steps: float = 0.0  # the planner's value of a clear horizon end (onboard.plan.PlannerConfig); 0: the SPEC's
    horizon: int = 12  # the model must have this horizon
    map_dir: str | None = None
    logs_dir: str | None = None  # one drive log per episode here (None: no logs)
    proximity_stop: bool = False
    cruise_speed_mps: float = 2.0


class RandomPolicy:
    """The paper's random baseline: a uniform steering action at every step."""

    def __init__(self, horizon: int, seed: int):
        self.horizon = horizon
        self.rng = np.random.default_rng(seed)

    def reset(self, seed: int) -> None:
        """A stream per episode, as the planner's: an episode's actions do not depend on which
        episodes the same process ran before it."""
        self.rng = np.random.default_rng(seed)

    def plan(self, ground, aerial) -> PlanResult:
        seq = self.rng.uniform(-1.0, 1.0, self.horizon).astype(np.float32)
        return PlanResult(float(seq[0]), seq, 0.0, {}, [], 0, 1, {"total_ms": 0.0})


def check(cfg: EvalConfig) -> dict:
    """Everything that can be wrong before the episodes start, with a clear message."""
    if cfg.policy not in ("model", "random"):
        raise EvalError(f"policy must be 'model' or 'random', not {cfg.policy!r}")
    if cfg.episodes < 1 or cfg.workers < 1:
        raise EvalError("--episodes and --workers must be positive")
    try:
        load_world(cfg.world)
    except WorldError as e:
        raise EvalError(str(e)) from e
    info: dict = {"variant": "random", "class_names": list(CLASS_NAMES), "horizon": cfg.horizon}
    if cfg.policy == "model":
        if not cfg.model:
            raise EvalError("--model MODEL.onnx is needed (or --policy random)")
        from onboard.infer import InferConfig, ModelError, ModelExpectation, ModelSession

        expect = ModelExpectation(class_names=tuple(CLASS_NAMES), horizon=cfg.horizon, control_period_s=1.0 / SimConfig.control_rate_hz,
                                  steer_max_rad=VehicleParams().max_steer_rad)
        try:
            s = ModelSession(InferConfig(cfg.model, expect=expect, warmup_runs=0))
        except ModelError as e:
            raise EvalError(f"{e} (the emulator's classes are {', '.join(CLASS_NAMES)}, its control rate {SimConfig.control_rate_hz:g} Hz; "
                            f"the evaluation's horizon is {cfg.horizon})") from e
        info = {"variant": s.info.variant, "class_names": list(s.info.class_names), "horizon": s.info.horizon, "path": cfg.model}
        speed = model_speed_mps(s.info.step_m, 1.0 / SimConfig.control_rate_hz)
        if speed is not None and not speed_fits(cfg.cruise_speed_mps, speed):
            raise EvalError(f"the model learnt steps of {s.info.step_m:.3g} m, {speed:.2f} m/s at {SimConfig.control_rate_hz:g} Hz; "
                            f"at a cruise speed of {cfg.cruise_speed_mps:g} m/s the vehicle would brake at every step (--cruise-speed)")
        if cfg.map_dir:  # every model's pilot cuts (and records) patches from a map given
            from onboard.aerial import AerialMapError
            from trainer.collect import check_map_reach

            try:
                check_map_reach(cfg.map_dir, cfg.world, s.info.aerial_patch or PatchSpec())
            except AerialMapError as e:
                raise EvalError(str(e)) from e
        from onboard.plan import PlannerConfig

        try:  # the planner's settings, checked as the episodes will build them
            PlannerConfig(k=cfg.k, sampler=cfg.sampler, class_costs=cfg.class_costs, tail_steps=cfg.tail_steps)
        except ValueError as e:
            raise EvalError(f"planner: {e}") from e
        if cfg.class_costs is not None:
            if len(cfg.class_costs) != len(CLASS_NAMES):
                raise EvalError(f"--class-costs needs {len(CLASS_NAMES)} costs, one per class ({', '.join(CLASS_NAMES)})")
            info["class_costs"] = list(cfg.class_costs)
        if cfg.tail_steps:
            info["tail_steps"] = cfg.tail_steps
    for folder in filter(None, [cfg.logs_dir]):
        ensure_writable(Path(folder))
    return info


def ensure_writable(folder: Path) -> None:
    """Make the folder and prove a file can be written in it, or raise EvalError saying why."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / ".offroad-write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as e:
        raise EvalError(f"cannot write to {folder}: {e.strerror or e}") from e


@dataclass(frozen=True)
class Driver:
    """What an episode drives with: the planner (or the random policy), the images it takes, the
    aerial patch it learnt from, the speed its steps were driven at, and its description for
    the drive log (the daemon's: its step and steering scale, which `offroad log plot` draws
    the planned paths with)."""

    planner: object
    inputs: tuple = ()
    patch: PatchSpec = PatchSpec()
    speed_mps: float | None = None
    meta: dict | None = None


def _driver(cfg: EvalConfig, threads: int, seed: int) -> Driver:
    if cfg.policy == "random":
        return Driver(RandomPolicy(cfg.horizon, seed))
    from onboard.infer import InferConfig, ModelSession
    from onboard.plan import Planner, PlannerConfig

    s = ModelSession(InferConfig(cfg.model, intra_op_threads=threads, warmup_k=cfg.k))
    planner = Planner(s, PlannerConfig(k=cfg.k, sampler=cfg.sampler, seed=seed, class_costs=cfg.class_costs,
                                       tail_steps=cfg.tail_steps))
    return Driver(planner, s.info.image_inputs, s.info.aerial_patch or PatchSpec(),
                  model_speed_mps(s.info.step_m, 1.0 / SimConfig.control_rate_hz), s.describe())


PLACES = ("canopy", "grass", "open")  # World.place: which view is blind where the vehicle stands
# A contact further round than this from the heading (seen from the footprint's centre) was
# beside the vehicle rather than in front of its camera: swept into while turning.
VIEW_HALF_DEG = CameraParams.hfov_deg / 2


def place_steps(world, track) -> dict[str, int]:
    """Steps of an episode's track under canopy, in tall grass and in the open."""
    counts = Counter(world.place(n, e) for n, e, _ in track)
    return {k: int(counts[k]) for k in PLACES}


def plan_obstacle_p(plan: dict | None) -> float | None:
    """The highest probability of an obstacle the model gave any step of the sequence the
    planner chose (None for the random policy, which predicts nothing)."""
    if not plan or not plan.get("calls") or not plan.get("obstacle_p"):
        return None
    return float(max(plan["obstacle_p"]))


SEEN_P = 0.5  # a collision seen coming: its chosen path predicted more likely blocked than not


def seen_coming(obstacle_p: float | None) -> bool | None:
    """A collision the model saw coming: in its last second the planner chose a path the model
    predicted an obstacle on (every way it could steer looked blocked: cornered); otherwise the
    path it chose looked clear."""
    return None if obstacle_p is None else bool(obstacle_p >= SEEN_P)


def run_episode(cfg: EvalConfig, episode: int, driver: Driver, amap, world) -> dict:
    seed = cfg.seed * 100_000 + episode
    board = BoardParams()
    if not cfg.proximity_stop:
        board.proximity_stop_m = 0.0
    sim_cfg = SimConfig(world=cfg.world, seed=seed, drive="none", on_collision="stop", board=board,
                        vehicle=VehicleParams(cruise_speed_mps=cfg.cruise_speed_mps))
    rec = None
    if cfg.logs_dir:
        rec = DriveLogWriter(Path(cfg.logs_dir) / f"ep{episode:04d}", {"source": "sim", "world": cfg.world, "seed": seed, "episode": episode,
                                                                         "policy": cfg.policy, "model": driver.meta, "aerial_map": cfg.map_dir,
                                                                         "aerial_patch": driver.patch.to_meta()},
                            fsync_period_s=None)  # an emulated drive fears no power cut: no fsync thread
    stop = StopConfig() if cfg.proximity_stop else StopConfig(stop_distance_m=-1.0)
    pilot = Pilot(PilotConfig(stop=stop, patch=driver.patch, model_speed_mps=driver.speed_mps), Estimator(), driver.planner, amap, rec,
                  driver.inputs)
    if hasattr(driver.planner, "reset"):
        driver.planner.reset(seed)
    ro = Rollout(sim_cfg, pilot, rec, world=world)
    c = len(CLASS_NAMES)
    max_steps = int(round(cfg.episode_s * sim_cfg.control_rate_hz))
    engage_steps = int(cfg.engage_timeout_s * sim_cfg.control_rate_hz)
    counts = np.zeros(c, dtype=int)
    ret, steps, collided, waited = 0, 0, False, 0
    track = []
    t0 = time.perf_counter()
    start = (ro.sim.vehicle.s.north_m, ro.sim.vehicle.s.east_m, ro.sim.vehicle.s.yaw_rad)
    odo0 = None
    last_second: deque[float | None] = deque(maxlen=int(round(sim_cfg.control_rate_hz)))  # each step's plan's obstacle p
    while steps < max_steps:
        truth = ro.step()
        if pilot.state != Engage.ENGAGED:
            waited += 1
            if waited > engage_steps:
                break
            continue
        if odo0 is None:
            odo0 = ro.sim.vehicle.s.odometer_m
        y = c - 1 if truth.collided else min(truth.terrain_class, c - 1)
        ret += c - 1 - y
        counts[y] += 1
        steps += 1
        track.append((round(truth.north_m, 2), round(truth.east_m, 2), int(y)))
        if truth.collided:  # (this step's plan was made on a frame from after the contact)
            collided = True
            break
        last_second.append(plan_obstacle_p(ro.last_result.plan if ro.last_result is not None else None))
    distance = ro.sim.vehicle.s.odometer_m - (odo0 or 0.0)
    collided_with = ro.sim.collided_with() if collided else None
    collided_where = ro.sim.collided_where() if collided else None
    collided_bearing = ro.sim.collided_bearing_deg() if collided else None
    planned = [p for p in last_second if p is not None]
    obstacle_p = round(max(planned), 4) if collided and planned else None
    if rec is not None:
        rec.close({"return": int(ret), "steps": steps, "collided": collided})
        rec.raise_if_failed()
    shares = counts / max(1, steps)
    return {
        "episode": episode, "seed": seed, "start": [round(v, 3) for v in start], "engaged": steps > 0,
        "return": int(ret), "steps": steps, "collided": collided, "collided_with": collided_with,
        "collided_where": collided_where, "collided_bearing_deg": collided_bearing,
        # the highest obstacle probability on the paths the planner chose in the second before the collision
        "collided_obstacle_p": obstacle_p, "collided_seen_coming": seen_coming(obstacle_p),
        "distance_m": round(distance, 2),
        "class_steps": {CLASS_NAMES[i]: int(counts[i]) for i in range(c)},
        "class_shares": {CLASS_NAMES[i]: round(float(shares[i]), 4) for i in range(c)},
        "place_steps": place_steps(world, track),
        "wall_s": round(time.perf_counter() - t0, 2), "track": track,
        "log": str(Path(cfg.logs_dir) / f"ep{episode:04d}") if cfg.logs_dir else None,
    }


def _load_map(cfg: EvalConfig):
    if cfg.policy == "random" or not cfg.map_dir:
        return None
    from trainer.collect import map_of

    return map_of(cfg.map_dir)


def episode_parts(episodes: int, parts: int) -> list[list[int]]:
    """The episodes shared out among `parts` processes, every parts-th to each; which process
    drives an episode changes nothing of it (each is seeded by its number, in lockstep)."""
    parts = min(parts, episodes)
    return [list(range(w, episodes, parts)) for w in range(parts)]


def run_part(cfg: EvalConfig, episodes: list[int], threads: int, done=lambda n: None) -> list[dict]:
    """Some of an evaluation's episodes, in this process, on `threads` ONNX Runtime threads;
    `done` (a queue's put, or a progress bar's update) after each."""
    world = load_world(cfg.world)
    driver = _driver(cfg, threads, cfg.seed)
    amap = _load_map(cfg)
    out = []
    for ep in episodes:
        out.append(run_episode(cfg, ep, driver, amap, world))
        done(1)
    return out


def default_map_dir(world: str, logs_dir: str | None) -> Path:
    """Where an evaluation without --map keeps the world's aerial map: beside its logs, named
    after the world (a world file by its stem: its path would nest folders). The map records the
    world's digest, so two world files of one name cannot share it (ensure_map remakes it)."""
    label = Path(world).stem if world.endswith(".json") else world
    return Path(logs_dir or "runs/maps").parent / f"map-{label}"


def evaluate(cfg: EvalConfig, progress: bool = True) -> dict:
    from tqdm import tqdm

    info = check(cfg)
    if info["variant"] in ("fusion", "air") and not cfg.map_dir:  # the session checked the inputs match it
        from trainer.collect import ensure_map

        cfg = replace(cfg, map_dir=str(ensure_map(cfg.world, default_map_dir(cfg.world, cfg.logs_dir))))
    t0 = time.monotonic()
    chunks = episode_parts(cfg.episodes, cfg.workers)
    workers = len(chunks)
    threads = max(1, usable_cores() // workers)
    bar = tqdm(total=cfg.episodes, desc=f"eval {info['variant']} in {cfg.world}", unit="episode", disable=not progress)
    if workers == 1:
        episodes = run_part(cfg, chunks[0], threads, bar.update)
    else:
        ctx = mp.get_context("spawn")
        with children.manager(ctx) as manager:
            q = manager.Queue()
            try:
                parts = children.run_parts(ctx, run_part, [(cfg, ch, threads, q.put) for ch in chunks], q, bar.update)
            except children.WorkerDied as e:
                bar.close()
                raise EvalError(f"{e}; nothing of this evaluation is kept: run it again (with fewer --workers if the "
                                "machine ran out of memory)") from None
            episodes = [e for part in parts for e in part]
    bar.close()
    return result_of(cfg, info, episodes, time.monotonic() - t0)


def result_of(cfg: EvalConfig, info: dict, episodes: list[dict], wall_s: float) -> dict:
    """An evaluation's JSON: its configuration, the model's, the totals and every episode in order."""
    episodes = sorted(episodes, key=lambda e: e["episode"])
    return {"config": asdict(cfg), "model": info, "totals": totals(episodes, int(round(cfg.episode_s * SimConfig.control_rate_hz))), "episodes": episodes,
            "wall_s": round(wall_s, 1)}


def contact_sides(episodes: list[dict]) -> dict[str, int] | None:
    """Collisions ahead of the vehicle (within the camera's half field of view of the heading)
    and to its side; a collision whose bearing is not known counts in neither."""
    hit = [e for e in episodes if e["collided"]]
    if not all("collided_bearing_deg" in e for e in hit):
        return None
    bearings = [abs(e["collided_bearing_deg"]) for e in hit if e["collided_bearing_deg"] is not None]
    return {"ahead": sum(b <= VIEW_HALF_DEG for b in bearings), "side": sum(b > VIEW_HALF_DEG for b in bearings)}


def collisions_seen(episodes: list[dict]) -> dict[str, int] | None:
    """Collisions the model saw coming (cornered) and those it did not (seen_coming); a collision
    without a plan in the second before it (the random policy's, one in the first step) counts
    in neither; None for episodes from before it was kept."""
    hit = [e for e in episodes if e["collided"]]
    if not all("collided_seen_coming" in e for e in hit):
        return None
    return {"seen": sum(e["collided_seen_coming"] is True for e in hit), "unseen": sum(e["collided_seen_coming"] is False for e in hit)}


def totals(episodes: list[dict], max_steps: int = 720) -> dict:
    returns = np.array([e["return"] for e in episodes], dtype=float)
    steps = sum(e["steps"] for e in episodes)
    class_steps = {c: sum(e["class_steps"][c] for e in episodes) for c in CLASS_NAMES}
    places = {k: sum(e["place_steps"][k] for e in episodes) for k in PLACES} if all("place_steps" in e for e in episodes) else None
    return {
        "episodes": len(episodes),
        "return_mean": round(float(returns.mean()), 1),
        "return_std": round(float(returns.std()), 1),
        "max_return_per_episode": (len(CLASS_NAMES) - 1) * max_steps,
        "class_shares": {c: round(class_steps[c] / max(1, steps), 4) for c in CLASS_NAMES},
        "collisions": int(sum(e["collided"] for e in episodes)),
        # what the episodes ran into: tree, bush, boulder, or the world's edge
        "collisions_with": dict(sorted(Counter(e["collided_with"] for e in episodes if e.get("collided_with")).items())),
        # where it stood: under canopy (hidden from the aerial image), in tall grass (from the camera), in the open
        "collisions_where": dict(sorted(Counter(e["collided_where"] for e in episodes if e.get("collided_where")).items())),
        # ahead (within the camera's view) or to the side (swept into while turning); None for episodes from before it was kept
        "collisions_ahead_side": contact_sides(episodes),
        # seen coming (the path chosen in the second before was predicted blocked: cornered) or not
        "collisions_seen_unseen": collisions_seen(episodes),
        # where it drove, as a share of steps (None for episodes from before it was kept)
        "place_shares": {k: round(places[k] / max(1, steps), 4) for k in PLACES} if places is not None else None,
        "distance_m_mean": round(float(np.mean([e["distance_m"] for e in episodes])), 1),
        "steps": int(steps),
        "not_engaged": int(sum(not e["engaged"] for e in episodes)),
    }


# ------------------------------------------------------------------------------------------
# Plots: trajectories over the aerial map coloured by terrain (Fig. 5, 7); terrain shares per model
# ------------------------------------------------------------------------------------------
COLOURS = ["#3a9a3a", "#d0a030", "#c03a2a", "#222222"]


def plot_trajectories(result: dict, path: Path, max_episodes: int = 12) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    world = load_world(result["config"]["world"])
    fig, ax = plt.subplots(figsize=(7, 7), dpi=110)
    _world_background(ax, world, result["config"].get("map_dir"))
    for e in result["episodes"][:max_episodes]:
        if len(e["track"]) < 2:
            continue
        tr = np.array(e["track"], dtype=float)
        pts = tr[:, [1, 0]]
        ax.plot(pts[:, 0], pts[:, 1], color="black", lw=3.2, zorder=2)
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        ax.add_collection(LineCollection(segs, colors=[COLOURS[int(c)] for c in tr[1:, 2]], lw=2.0, zorder=3))
        ax.plot(*pts[0], "o", color="white", mec="black", zorder=4)
        if e["collided"]:
            ax.plot(*pts[-1], "x", color="red", ms=9, mew=2.5, zorder=5)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    t = result["totals"]
    ax.set_title(f"{result['model']['variant']} in '{world.name}': return {t['return_mean']:.0f} ± {t['return_std']:.0f}")
    handles = [plt.Line2D([], [], color=COLOURS[i], lw=3, label=CLASS_NAMES[i]) for i in range(4)]
    ax.legend(handles=handles, loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _world_background(ax, world, map_dir: str | None) -> None:
    extent = (world.east_min_m, world.east_max_m, world.north_min_m, world.north_max_m)
    if map_dir:
        try:
            from tools.log.plots import map_background

            img, extent, _ = map_background(map_dir, (world.home.lat_deg, world.home.lon_deg), extent, max_px=720)
            ax.imshow(img, extent=extent, interpolation="bilinear")
            return
        except Exception:
            pass  # the class map below is the fallback
    img = np.array([[160, 215, 160], [235, 215, 160], [230, 160, 150], [90, 90, 90]], dtype=np.uint8)[world.terrain[::-1]]
    ax.imshow(img, extent=extent, interpolation="nearest")


def plot_shares(results: dict[str, dict], path: Path, title: str = "terrain traversed on policy") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(results)
    fig, ax = plt.subplots(figsize=(1.6 * len(names) + 3, 4), dpi=110)
    x = np.arange(len(names))
    width = 0.8 / len(CLASS_NAMES)
    for i, c in enumerate(CLASS_NAMES):
        vals = [100 * results[n]["totals"]["class_shares"][c] for n in names]
        ax.bar(x + (i - 1.5) * width, vals, width, color=COLOURS[i], label=c)
    ax.set_xticks(x, names)
    ax.set_ylabel("% of steps")
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad eval", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    who = ap.add_mutually_exclusive_group(required=True)
    who.add_argument("--model", help="the model (.onnx)")
    who.add_argument("--policy", choices=("random",), help="a baseline instead of a model")
    ap.add_argument("--world", default="test")
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--episode-s", type=positive_float, default=120.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--k", type=positive_int, default=1024, help="sequences per planning step [1024]")
    ap.add_argument("--sampler", default="uniform", choices=SAMPLERS)
    ap.add_argument("--class-costs", help="the planner's cost per class, e.g. 0,1,2,9 [the SPEC's 0,1,2,3]")
    ap.add_argument("--tail-steps", type=non_negative_float, default=0.0, metavar="N",
                    help="the planner's value of a horizon that ends clear of obstacles, in steps on the smoothest class "
                         "(onboard.plan.PlannerConfig.tail_steps) [0: the SPEC's objective]")
    ap.add_argument("--horizon", type=positive_int, default=12, help="the horizon the model must have [12]")
    ap.add_argument("--map", help="the world's aligned aerial map (made if not given)")
    ap.add_argument("--cruise-speed", type=positive_float, default=2.0, metavar="MPS",
                    help="the vehicle's speed at full throttle [2.0]; a model whose steps are another length is refused")
    ap.add_argument("--json", required=True, help="results here (per episode and in total)")
    ap.add_argument("--plots", help="folder for the trajectory and terrain-share plots")
    ap.add_argument("--logs", help="one drive log per episode in this folder [next to --json]")
    ap.add_argument("--no-logs", action="store_true")
    args = ap.parse_args(argv)
    out = Path(args.json)
    from onboard.plan.config import parse_class_costs

    try:
        costs = parse_class_costs(args.class_costs)
    except ValueError as e:
        print(f"offroad eval: {e}", file=sys.stderr)
        return 2
    logs = None if args.no_logs else (args.logs or str(out.with_suffix("")) + "-episodes")
    cfg = EvalConfig(model=args.model, policy="random" if args.policy else "model", world=args.world, episodes=args.episodes,
                     episode_s=args.episode_s, seed=args.seed, workers=args.workers, k=args.k, sampler=args.sampler,
                     class_costs=costs, tail_steps=args.tail_steps, horizon=args.horizon, map_dir=args.map, logs_dir=logs, cruise_speed_mps=args.cruise_speed)
    try:
        ensure_writable(out.parent)
        if out.is_dir():
            raise EvalError(f"--json {out}: is a folder, not a file")
        if args.plots:
            ensure_writable(Path(args.plots))
        if logs and Path(logs).exists() and any(Path(logs).iterdir()):
            raise EvalError(f"{logs} already holds episodes: give another --json or --logs")
        result = evaluate(cfg)
    except EvalError as e:
        print(f"offroad eval: {e}", file=sys.stderr)
        return 2
    out.write_text(json.dumps(result, indent=1) + "\n")
    if args.plots:
        p = Path(args.plots)
        plot_trajectories(result, p / f"trajectories-{result['model']['variant']}-{cfg.world}.png")
        plot_shares({result["model"]["variant"]: result}, p / f"shares-{result['model']['variant']}-{cfg.world}.png")
    t = result["totals"]
    print(json.dumps({"variant": result["model"]["variant"], "world": cfg.world, **{k: t[k] for k in
                      ("episodes", "return_mean", "return_std", "class_shares", "place_shares", "collisions", "collisions_ahead_side", "distance_m_mean",
                       "not_engaged")}}))
    if t["not_engaged"]:
        print(f"offroad eval: {t['not_engaged']} of {t['episodes']} episodes never engaged (the board never took COMPANION mode); "
              f"each counts as return 0 in return_mean: see their drive logs", file=sys.stderr)
    return 0 if math.isfinite(t["return_mean"]) else 1


if __name__ == "__main__":
    sys.exit(main())
