"""`offroad eval`: on-policy episodes, their returns recomputed from the drive logs, and the
refusals before any work (the evaluation issue's points 4 and 5)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import time
from pathlib import Path

import pytest
from conftest import offroad_cmd, offroad_in_process

from firmware_sim.simulation import SimConfig, Simulation
from firmware_sim.vehicle import VehicleParams
from firmware_sim.world import load_world
from onboard.recorder.drivelog import DriveLog
from tools.log.summary import episode_return
from trainer.evaluate import VIEW_HALF_DEG, collisions_seen, contact_sides, plan_obstacle_p, seen_coming


def run(*args, timeout=900):
    return subprocess.run(offroad_cmd(*args), capture_output=True, text=True, timeout=timeout)


def test_random_and_model_episodes_and_their_returns_from_the_logs(tmp_path, model_and_map):
    model, _ = model_and_map
    world = load_world("test")
    for name, who in (("random", ["--policy", "random"]), ("model", ["--model", str(model), "--k", "64"])):
        out = run("eval", *who, "--world", "test", "--episodes", "2", "--episode-s", "10", "--json", str(tmp_path / f"{name}.json"),
                  "--plots", str(tmp_path / "plots"))
        assert out.returncode == 0, out.stderr
        res = json.loads((tmp_path / f"{name}.json").read_text())
        assert res["totals"]["episodes"] == 2 and res["totals"]["max_return_per_episode"] == 3 * 60
        kinds = res["totals"]["collisions_with"]
        assert sum(kinds.values()) == res["totals"]["collisions"] and set(kinds) <= {"tree", "bush", "boulder", "edge"}
        places = res["totals"]["collisions_where"]
        assert sum(places.values()) == res["totals"]["collisions"] and set(places) <= {"canopy", "grass", "open"}
        assert sum(res["totals"]["collisions_ahead_side"].values()) == res["totals"]["collisions"]
        shares = res["totals"]["place_shares"]
        assert set(shares) == {"canopy", "grass", "open"} and sum(shares.values()) == pytest.approx(1.0, abs=1e-3)
        for ep in res["episodes"]:
            assert ep["engaged"] and 0 < ep["steps"] <= 60
            assert ep["steps"] == 60 or ep["collided"]
            assert (ep["collided_with"] is None) == (not ep["collided"]) == (ep["collided_where"] is None) == (ep["collided_bearing_deg"] is None)
            assert ep["collided_with"] != "tree" or ep["collided_where"] == "canopy"  # a trunk stands under its crown
            assert sum(ep["place_steps"].values()) == ep["steps"]
            assert ep["place_steps"]["canopy"] == sum(world.under_canopy(n, e) for n, e, _ in ep["track"])
            assert ep["place_steps"]["grass"] == sum(world.in_grass(n, e) and not world.under_canopy(n, e) for n, e, _ in ep["track"])
            again = episode_return(ep["log"], 4)
            # the drive log names the model as the daemon's do: with its step and steering scale
            logged = json.loads((Path(ep["log"]) / "meta.json").read_text())["model"]
            if name == "random":
                assert logged is None
            else:
                assert logged["path"] == os.path.abspath(model) and logged["variant"] == "fusion" and "step_m" in logged
                assert logged["steer_max_rad"] == pytest.approx(VehicleParams().max_steer_rad)
            assert again["return"] == ep["return"] and again["steps_counted"] == ep["steps"], (again, ep["return"], ep["steps"])
            # a collision the model saw coming: the plans of the second before it, as the drive log has them
            if name == "random" or not ep["collided"]:
                assert ep["collided_obstacle_p"] is None and ep["collided_seen_coming"] is None
            else:
                before = [r.get("plan") for r in DriveLog(ep["log"]).steps() if r["state"] == "engaged"][-7:-1]
                assert ep["collided_obstacle_p"] == round(max(max(p["obstacle_p"]) for p in before if p), 4)
                assert ep["collided_seen_coming"] == (ep["collided_obstacle_p"] >= 0.5)
        seen = res["totals"]["collisions_seen_unseen"]
        assert sum(seen.values()) == (0 if name == "random" else res["totals"]["collisions"])
    # two processes share the episodes out and give the same ones (each is seeded and in lockstep)
    out = run("eval", "--policy", "random", "--world", "test", "--episodes", "2", "--episode-s", "10", "--workers", "2",
              "--json", str(tmp_path / "random2.json"), "--logs", str(tmp_path / "logs2"))
    assert out.returncode == 0, out.stderr
    one, two = (json.loads((tmp_path / f).read_text())["episodes"] for f in ("random.json", "random2.json"))
    assert [(e["return"], e["steps"], e["collided"], e["track"]) for e in one] == [(e["return"], e["steps"], e["collided"], e["track"]) for e in two]
    assert (tmp_path / "plots" / "trajectories-random-test.png").stat().st_size > 10_000
    assert (tmp_path / "plots" / "shares-fusion-test.png").exists()


@pytest.mark.parametrize("case", ["classes", "horizon", "world", "unwritable", "costs", "short_map", "speed", "ground_no_map"])
def test_refused_before_any_work(tmp_path, model_and_map, case, capsys):
    from onboard_fixtures import export_random_model, short_map

    model, train_map = model_and_map
    args = ["--model", str(model), "--world", "test", "--json", str(tmp_path / "out" / "r.json")]
    if case == "classes":
        args[1] = str(export_random_model(tmp_path / "three.onnx", classes=("smooth", "rough", "obstacle")))
    elif case == "horizon":
        args[1] = str(export_random_model(tmp_path / "h16.onnx", horizon=16))
    elif case == "world":
        args[3] = "mars"
    elif case == "speed":  # its steps are a sixth of 2 m/s long: at 3 m/s every step would brake
        args[1] = str(export_random_model(tmp_path / "steps.onnx", step_m=2.0 / 6))
        args += ["--cruise-speed", "3"]
    elif case == "costs":
        args += ["--class-costs", "0,1,9"]
    elif case == "ground_no_map":  # a ground-only model needs no map, but one given is read (its pilot records patches)
        args[1] = str(export_random_model(tmp_path / "ground.onnx", variant="ground"))
        args += ["--map", str(tmp_path / "no-such-map")]
    elif case == "short_map":  # a map by hand that stops 5 m past the fence: the patch reaches 8.5 m
        args[3] = "train"
        args += ["--map", str(short_map(train_map, tmp_path / "short", "train", beyond_m=5.0))]
    else:
        blocker = tmp_path / "a-file"  # a folder that cannot be made, even by root
        blocker.write_text("")
        args[5] = str(blocker / "sub" / "r.json")
    t0 = time.monotonic()
    code, stdout, stderr = offroad_in_process(capsys, "eval", *args)
    assert code == 2, stdout + stderr
    assert time.monotonic() - t0 < 60  # said before the episodes
    expected = {"classes": "class", "horizon": "horizon", "world": "unknown world 'mars'", "unwritable": "cannot write",
                "costs": "--class-costs needs 4 costs", "short_map": "does not reach 8.5 m beyond world train's fence",
                "speed": "the model learnt steps of 0.333 m, 2.00 m/s at 6 Hz", "ground_no_map": "no-such-map"}[case]
    assert expected in stderr, stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())  # nothing written


def test_a_collision_says_which_view_hid_what_it_ran_into():
    sim = Simulation(SimConfig(world="train", seed=0, lidar=False, camera=False))
    w, s = sim.world, sim.vehicle.s
    assert sim.collided_where() is None  # nothing hit yet
    s.collided = True

    def first(kind, place):
        return next(i for i, o in enumerate(w.obstacles) if o.kind == kind and place(o.north_m, o.east_m))

    for index, where in ((first("tree", w.under_canopy), "canopy"),
                         (first("boulder", lambda n, e: not w.under_canopy(n, e) and not w.in_grass(n, e)), "open")):
        s.collided_with = index
        assert sim.collided_where() == where, (w.obstacles[index], where)
    s.collided_with = -2  # the fence: where the vehicle stands
    n, e = sim.vehicle.centre()
    assert sim.collided_where() == ("canopy" if w.under_canopy(n, e) else "grass" if w.in_grass(n, e) else "open")


def test_a_collision_says_where_round_the_vehicle_the_contact_was():
    sim = Simulation(SimConfig(world="train", seed=0, lidar=False, camera=False))
    w, s = sim.world, sim.vehicle.s
    assert sim.collided_bearing_deg() is None  # nothing hit yet
    s.collided, s.collided_with = True, 0
    o = w.obstacles[0]
    off = sim.vehicle.p.centre_offset_m
    for yaw_deg, bearing in ((0, 90.0), (90, 0.0), (180, -90.0), (-90, 180.0)):  # the obstacle 1 m east of the footprint's centre
        s.yaw_rad = math.radians(yaw_deg)
        s.north_m, s.east_m = o.north_m - off * math.cos(s.yaw_rad), o.east_m - 1.0 - off * math.sin(s.yaw_rad)
        got = sim.collided_bearing_deg()
        assert (abs(got) if bearing == 180.0 else got) == pytest.approx(bearing, abs=0.2), (yaw_deg, got)
    s.collided_with = -2  # the fence: the side the footprint crossed, each of the four
    for n, e, yaw_deg, bearing in ((w.north_max_m - 0.2, 0.0, 90, -90.0), (w.north_min_m + 0.2, 0.0, 90, 90.0),
                                   (0.0, w.east_max_m - 0.7, 90, 0.0), (0.0, w.east_min_m + 0.2, 0, -90.0)):
        s.north_m, s.east_m, s.yaw_rad = n, e, math.radians(yaw_deg)
        assert sim.vehicle.collision(n, e, s.yaw_rad) == -2 and sim.collided_bearing_deg() == pytest.approx(bearing, abs=0.1), (n, e)
    # near the north-east corner, nose against the east fence: the north one is nearer the
    # footprint's centre, but the east one is where it crossed
    s.north_m, s.east_m, s.yaw_rad = w.north_max_m - 0.3, w.east_max_m - 0.75, math.pi / 2
    assert sim.vehicle.collision(s.north_m, s.east_m, s.yaw_rad) == -2
    assert w.north_max_m - sim.vehicle.centre()[0] < w.east_max_m - sim.vehicle.centre()[1]
    assert sim.collided_bearing_deg() == pytest.approx(0.0, abs=0.1)
    s.collided_with = -1  # a collision with nothing known
    assert sim.collided_bearing_deg() is None


def test_collisions_count_ahead_within_the_cameras_half_view_and_beside_beyond_it():
    def ep(bearing, collided=True):
        return {"collided": collided, "collided_bearing_deg": bearing}

    eps = [ep(44.9), ep(45.0), ep(-45.1), ep(-90.0), ep(180.0), ep(None), ep(None, collided=False)]
    assert VIEW_HALF_DEG == 45.0 and contact_sides(eps) == {"ahead": 2, "side": 3}
    assert contact_sides([{"collided": True}]) is None  # an episode from before the bearing was kept


def test_a_collision_was_seen_coming_when_the_path_chosen_before_it_was_predicted_blocked():
    plan = {"score": -5.0, "sequence": [0.0] * 12, "calls": 1, "obstacle_p": [0.1] * 11 + [0.5]}
    assert plan_obstacle_p(plan) == 0.5 and seen_coming(0.5) is True and seen_coming(0.499) is False
    assert plan_obstacle_p(plan | {"calls": 0}) is None and plan_obstacle_p(None) is None  # the random policy: no prediction
    assert plan_obstacle_p(plan | {"obstacle_p": None}) is None and seen_coming(None) is None  # a plan from before it was kept

    def ep(seen, collided=True):
        return {"collided": collided, "collided_seen_coming": seen}

    assert collisions_seen([ep(True), ep(False), ep(False), ep(None), ep(None, collided=False)]) == {"seen": 1, "unseen": 2}
    assert collisions_seen([{"collided": True}]) is None  # an episode from before it was kept


def test_default_map_dir_is_named_after_the_world():
    from pathlib import Path

    from trainer.evaluate import default_map_dir

    assert default_map_dir("test", None) == Path("runs/map-test")
    # A world file's path names one folder beside the logs, not a tree of its directories.
    assert default_map_dir("/data/worlds/hills.json", "out/logs") == Path("out/map-hills")
    assert default_map_dir("worlds/hills.json", None) == Path("runs/map-hills")


@pytest.mark.parametrize("after_s", [0.0, 2.0])
def test_an_evaluation_worker_killed_outright_is_said_not_waited_for(tmp_path, after_s):
    """A worker process killed outright (the OOM killer) mid-evaluation: the evaluation ends at
    once with the reason instead of waiting for its lost episodes for ever. The worker started
    last is killed, at once (still starting: the one Python's process pool lost sight of) or
    once into its episodes."""
    import multiprocessing
    import signal
    import threading

    from trainer.evaluate import EvalConfig, EvalError, evaluate

    killed: list[int] = []

    def kill_a_worker() -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not killed:
            workers = [p for p in multiprocessing.active_children() if p.name.startswith("SpawnProcess")]
            if len(workers) == 2:
                time.sleep(after_s)
                newest = max(workers, key=lambda p: int(p.name.rsplit("-", 1)[1]))
                os.kill(newest.pid, signal.SIGKILL)
                killed.append(newest.pid)
            time.sleep(0.01)

    th = threading.Thread(target=kill_a_worker, daemon=True)
    th.start()
    t0 = time.monotonic()
    with pytest.raises(EvalError, match="worker process died"):
        # (random episodes end at their first collision, a few seconds: enough of them that the
        # kill comes long before the last)
        evaluate(EvalConfig(policy="random", world="test", episodes=400, episode_s=120.0, workers=2), progress=False)
    th.join(5)
    assert killed and time.monotonic() - t0 < 60
