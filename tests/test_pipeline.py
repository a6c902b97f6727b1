"""The whole pipeline as its users run it: `offroad reproduce` (every stage, the report, a rerun
that continues where the state file says) and `offroad demo` (the README's main command), on
minimal sizes. The full-size runs are the ones the closing numbers come from."""

from __future__ import annotations

import dataclasses
import json
import shutil
import subprocess

import numpy as np
import onnx
import pytest
import torch
from conftest import offroad_cmd, offroad_in_process

from tools.log.summary import episode_return
from tools.obstacle_anticipation import main as anticipation_main
from tools.obstacle_anticipation import select, still
from tools.path_regret import main as regret_main
from tools.turn_accuracy import bin_masks, parse_bins
from tools.turn_accuracy import main as turn_main
from trainer.dataset import heading_change_deg, open_dataset
from trainer.reproduce import (
    _failure_words,
    _paired_words,
    _time_line,
    _training_line,
    default_train_jobs,
    paired_difference,
    reproduce,
    train_threads,
)


def run(*args, timeout=900):
    return subprocess.run(offroad_cmd(*args), capture_output=True, text=True, timeout=timeout)


def test_returns_are_compared_episode_by_episode():
    def eps(returns, starts=None):
        return [{"seed": 7 + i, "start": list(st), "return": r} for i, (r, st) in enumerate(zip(returns, starts or [(i, 0.0, 1.0) for i in range(len(returns))]))]

    # A start pose that every policy does well or badly from moves both: the difference is steady.
    a, b = eps([900, 300, 1000, 200]), eps([850, 240, 960, 150])
    d = paired_difference(a, b)
    assert d == {"mean": pytest.approx(50.0), "se": pytest.approx(np.std([50, 60, 40, 50], ddof=1) / 2), "episodes": 4}
    assert _paired_words(d) == f"+50 ± {d['se']:.0f}"
    # Paired by seed and start, not by place in the list; episodes without a partner are left out.
    d = paired_difference(eps([900, 300, 1000]), list(reversed(eps([850, 240, 960, 150]))))
    assert d["episodes"] == 3 and d["mean"] == pytest.approx(50.0)
    close = paired_difference(eps([500, 700, 400]), eps([520, 640, 470]))
    assert close["mean"] == pytest.approx(-10.0) and _paired_words(close).endswith("(within 2 standard errors)")
    one = paired_difference(eps([500]), eps([400]))
    assert one == {"mean": 100.0, "se": None, "episodes": 1} and _paired_words(one) == "+100 (one episode: no standard error)"
    assert _paired_words(paired_difference(eps([500]), eps([400], [(9.0, 9.0, 0.0)]))) == "(no episodes in common)"


def test_episodes_that_never_engaged_are_said_beside_table_i():
    from trainer.reproduce import POLICIES, WORLDS, _not_engaged_line

    results = {(p, w): {"totals": {"not_engaged": 0}} for p in POLICIES for w in WORLDS}
    assert _not_engaged_line(results) == []
    results[("ground", "test")]["totals"]["not_engaged"] = 2
    del results[("air", "train")]["totals"]["not_engaged"]  # an evaluation from before it was counted
    assert _not_engaged_line(results) == ["**Episodes that never engaged** (the board never took COMPANION mode; each counted as return 0): "
                                          "ground in test 2.", ""]


def test_a_stage_made_from_one_to_be_done_again_is_done_again(tmp_path):
    from trainer.reproduce import STAGE_NEEDS, Stage

    (tmp_path / "state.json").write_text(json.dumps({"done": {n: {"at_unix_s": 1.0} for n in STAGE_NEEDS}}))
    assert Stage(tmp_path, print).forget_stale() == []  # a whole run: nothing
    state = json.loads((tmp_path / "state.json").read_text())
    del state["done"]["train-air"], state["done"]["dataset"]  # by hand, to do them again
    (tmp_path / "state.json").write_text(json.dumps(state))
    for v in ("fusion", "ground", "air"):
        (tmp_path / "runs" / v / "checkpoints").mkdir(parents=True)
        (tmp_path / "runs" / v / "checkpoints" / "step_00000020.pt").write_bytes(b"finished")
    st = Stage(tmp_path, print)
    assert st.forget_stale() == ["train-fusion", "train-ground", "export-fusion", "export-ground", "export-air"] + [
        f"eval-{p}-{w}" for p in ("fusion", "ground", "air") for w in ("train", "test")]
    # The trainings made stale start anew (their finished checkpoints set aside, kept); the one
    # whose mark was deleted by hand resumes from its own, as an interrupted one does.
    for v in ("fusion", "ground"):
        assert not (tmp_path / "runs" / v / "checkpoints").exists()
        assert [p.read_bytes() for p in (tmp_path / "runs" / v).glob("checkpoints.replaced-*/step_*.pt")] == [b"finished"]
    assert (tmp_path / "runs" / "air" / "checkpoints" / "step_00000020.pt").exists()
    kept = json.loads((tmp_path / "state.json").read_text())["done"]  # and the file says so
    assert sorted(kept) == ["collect", "eval-random-test", "eval-random-train", "label", "maps"]
    del kept["maps"]  # made again as they were: nothing after them is done again
    (tmp_path / "state.json").write_text(json.dumps({"done": kept}))
    assert Stage(tmp_path, print).forget_stale() == []


def test_failures_and_run_time_in_words():
    # what failed of itself is named; what was not started because it needed it is counted
    said = _failure_words({"train-ground": "exit 2", "export-ground": "not started: needs train-ground",
                           "eval-ground-test#0": "not started: needs export-ground"})
    assert said == "training ground (exit 2) failed; rerun to resume it from its last checkpoint (2 task(s) that needed it not started)"
    said = _failure_words({"eval-fusion-test#1": "EvalError: no map", "export-air": "exit 1"})
    assert said == "evaluating fusion in test (part 2) (EvalError: no map), exporting air (exit 1) failed; rerun to resume them"
    # the trainings' and evaluations' spans from their marks, and how much of the evaluations ran beside a training
    done = {"collect": {"at_unix_s": 1300.0, "wall_s": 300.0}}
    done |= {f"train-{v}": {"started_unix_s": 1400.0 + 60 * i, "at_unix_s": 1400.0 + 600 * (i + 1)} for i, v in enumerate(("fusion", "ground", "air"))}
    done |= {f"eval-{p}-{w}": {"started_unix_s": 2000.0, "at_unix_s": 3400.0 - 100 * i} for i, (p, w) in enumerate(
        (p, w) for p in ("fusion", "ground", "air", "random") for w in ("train", "test"))}
    assert _time_line(done) == ["Run time: the trainings took 30.0 min from the first start to the last end, the evaluations 23.3 "
                                "(20.0 of it beside a training); 40.0 min from the collection's start to the last evaluation's end.", ""]
    taken = done | {"collect": {"at_unix_s": 1900.0, "wall_s": 300.0, "from": "runs/small"}}  # --data-from: not this run's collection
    assert _time_line(taken)[0].endswith("(20.0 of it beside a training).")
    del done["eval-air-test"]["started_unix_s"]  # marked before the marks kept their start: nothing said
    assert _time_line(done) == []


def test_reproduce_every_stage_then_continue_from_the_state_file(tmp_path, capfd, monkeypatch):
    out = tmp_path / "smoke"
    weighted = ("--class-weights", "1,1,1,2", "--mirror", "0.5", "--ema-decay", "0.9")
    r = run("reproduce", "--out", str(out), "--profile", "smoke", *weighted)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    if default_train_jobs() > 1:  # the three models trained at once, each in a process of its own
        assert f"train-fusion, train-ground, train-air ... ({default_train_jobs()} at a time" in r.stdout
        assert all(f"[reproduce] train-{v}: done" in r.stdout for v in ("fusion", "ground", "air"))
    report = (out / "report.md").read_text()
    threads = train_threads(default_train_jobs())  # each training's, from the trainings at once
    marks = json.loads((out / "state.json").read_text())["done"]
    assert all(marks[f"train-{v}"]["torch_threads"] == threads and marks[f"train-{v}"]["device"] == "cpu" for v in ("fusion", "ground", "air"))
    assert "Trained on cpu, " in report
    line = next(ln for ln in report.splitlines() if ln.startswith("| test | fusion | "))  # where the collisions stood
    driven, collisions, places, sides, seen = line.split(" | ")[6:11]
    assert 0 <= sum(map(float, driven.split(" / "))) <= 100, line  # % of steps under canopy / in grass
    assert sum(map(int, places.split(" / "))) == int(collisions.split("/")[0]), line
    assert sum(map(int, sides.split(" / "))) == int(collisions.split("/")[0]), line  # ahead / to the side
    assert sum(map(int, seen.split(" / "))) == int(collisions.split("/")[0]), line  # seen coming / not
    assert "Table I" in report and "| test (paper) |" in report and "majority class" in report
    assert "test fusion − ground " in report and json.loads((out / "report.json").read_text())["paired_return_difference"]["test"]["air-random"]["episodes"] == 1
    for png in ("horizon_accuracy.png", "terrain_shares_test.png", "terrain_shares_train.png", "eval/trajectories-fusion-test.png"):
        assert (out / png).read_bytes()[:4] == b"\x89PNG", png
    for v in ("fusion", "ground", "air"):
        assert (out / "models" / f"{v}.onnx").stat().st_size > 100_000
        best = json.loads((out / "runs" / v / "val_accuracy.json").read_text())["best"]
        row = next(line for line in report.splitlines() if line.startswith(f"| {v} | ") and "%" in line)
        assert row.endswith(f"| {best['step']:,} |"), row  # the report's accuracy is the exported checkpoint's
        recall = json.loads((out / "report.json").read_text())["class_recall"][v]
        assert len(recall) == 4 and (recall[-1] is None or f"| {100 * recall[-1]:.1f}% | {best['step']:,} |" in row), row
        cfg = json.loads((out / "runs" / v / "config.json").read_text())
        assert cfg["model"]["view_dropout"] == (0.3 if v == "fusion" else 0.0)  # the profile's, fusion only
        assert cfg["model"]["state_fc_size"] == (512 if v == "fusion" else 256)  # likewise
        assert cfg["train"]["class_weights"] == "1,1,1,2" and cfg["train"]["mirror"] == 0.5  # all three
        assert cfg["train"]["ema_decay"] == 0.9 and "ema_model" in torch.load(out / "runs" / v / "checkpoints" / "best.pt",
                                                                                 weights_only=False)
    assert ("fusion trained with view dropout 0.3; fusion's state layer 512 wide (ground's and air's 256); all three trained with a share 0.5 of their samples mirrored left-right; "
            "all three validated and exported as the moving average of their weights (decay 0.9 per step); "
            "all three trained with class weights 1,1,1,2") in report
    # The profile's aerial patch (the paper's simulated aerial camera): cut at collection, named
    # by the dataset, carried by the models that see it, and what their evaluations cut.
    from onboard.aerial import PATCHES
    from onboard.infer.session import parse_metadata

    sim = PATCHES["sim"].to_meta()
    assert "aerial patches 30 m x 16.875 m centred on the vehicle" in report
    assert json.loads(next((out / "data" / "drives").iterdir()).joinpath("meta.json").read_text())["aerial_patch"] == sim
    for v in ("fusion", "air", "ground"):
        props = {p.key: p.value for p in onnx.load(str(out / "models" / f"{v}.onnx")).metadata_props}
        patch = parse_metadata(v, props).aerial_patch
        assert (patch is None) if v == "ground" else (patch.to_meta() == sim), v
    episode = next((out / "eval" / "fusion-test-episodes").iterdir())
    assert json.loads((episode / "meta.json").read_text())["aerial_patch"] == sim
    # the held-class yardstick: each validation window's own label against the labels of its horizon
    _, val, info = open_dataset(out / "data", progress=False)
    h = info.horizon
    windows = [(dw.labels[j], dw.labels[j + 1 : j + 1 + h], heading_change_deg(dw, int(j), h) >= 45.0)
               for dw in val.drives for j in dw.starts if dw.labels[j] >= 0]
    assert windows and "| current class held |" in report
    rep = json.loads((out / "report.json").read_text())
    assert rep["current_class_held"] == pytest.approx([np.mean([fut[i] == now for now, fut, _ in windows]) for i in range(h)])
    turning = [(now, fut) for now, fut, turn in windows if turn]
    assert rep["current_class_held_turn"] == (pytest.approx([np.mean([fut[i] == now for now, fut in turning]) for i in range(h)])
                                              if turning else None)
    # accuracy by heading change (tools/turn_accuracy): its range from 45 degrees is the training's turning windows
    assert turn_main([str(out), "--bins", "0,45,180", "--json", str(out / "turns.json"), "--png", str(out / "turns.png")]) == 0
    turns = json.loads((out / "turns.json").read_text())
    for v in ("fusion", "ground", "air"):
        doc = json.loads((out / "runs" / v / "val_accuracy.json").read_text())
        ev = next(e for e in doc["evaluations"] if e["step"] == doc["best"]["step"])
        assert turns["windows"][1] == ev["turn_windows"] and turns["windows"][0] <= ev["straight_windows"], (turns, v)  # no heading: neither
        if ev["turn_windows"]:
            assert turns["accuracy"][v][1] == pytest.approx(np.mean(ev["turn_horizon_accuracy"]), abs=1e-4), v
    assert (out / "turns.png").read_bytes()[:4] == b"\x89PNG"
    # obstacle probabilities on approach (tools/obstacle_anticipation): every validation window in one of its sets or neither
    assert anticipation_main([str(out), "--json", str(out / "ahead.json"), "--png", str(out / "ahead.png")]) == 0
    ahead = json.loads((out / "ahead.json").read_text())
    labels_h, _, _ = val.horizon_labels()
    speeds = val.start_speeds()
    meets = (labels_h == 3).any(1)
    assert ahead["approach_windows"] == int((meets & (speeds >= 0.5) & (labels_h[:, 0] != 3)).sum())
    assert ahead["standing_windows"] == int((meets & (speeds < 0.5)).sum())
    assert ahead["clear_windows"] == min(1000, int((~meets & (speeds >= 0.5)).sum()))
    assert set(ahead["models"]) == {"fusion", "ground", "air"} and (out / "ahead.png").read_bytes()[:4] == b"\x89PNG"
    # the planner's choice among K paths against the world's truth (tools/path_regret)
    assert regret_main([str(out), "--windows", "12", "--k", "16", "--json", str(out / "regret.json"), "--png", str(out / "regret.png")]) == 0
    regret = json.loads((out / "regret.json").read_text())
    assert regret["world"] == "train" and 0 < regret["all"]["windows"] <= 12 and regret["open"]["windows"] <= regret["all"]["windows"]
    for v in ("fusion", "ground", "air"):
        part = regret["all"][v]
        assert 0.0 <= part["regret"] <= 3 * h and regret["all"]["collision_best"] <= part["collision_share"] <= 1.0, v
    assert regret["all"]["random_regret"] >= 0.0 and (out / "regret.png").read_bytes()[:4] == b"\x89PNG"
    # ... with the share of each range whose path ends outside the ground camera's 90 degree view
    ends = val.path_end_bearings()
    assert np.nanmax(ends) <= 180.0
    change = np.array([heading_change_deg(val.drives[d], int(j), h) for d, j in val.index])
    for k, in_range in enumerate((change < 45.0, change >= 45.0)):
        if in_range.any():
            assert turns["path_ends_outside_ground_view"][k] == pytest.approx(float((ends[in_range] > 45.0).mean()), abs=1e-4)
    # ... and by what hides each window's path: the items' own `hidden` bits
    items = [val[i] for i in range(len(val))]
    assert val.path_hidden().tolist() == [it["hidden"] for it in items]
    for place, is_place in {"open": lambda b: b == 0, "grass": lambda b: b >= 0 and b & 1, "canopy": lambda b: b >= 0 and b & 2}.items():
        part = turns["places"][place]
        assert part["windows"][1] == sum(1 for it in items if it["turn"] and is_place(it["hidden"])), place
        assert [y is None for y in part["accuracy"]["fusion"]] == [n == 0 for n in part["windows"]], place
    # each episode's return recomputed from its drive log (the evaluation issue's point 4)
    for f in (out / "eval").glob("*.json"):
        for ep in json.loads(f.read_text())["episodes"]:
            assert episode_return(ep["log"], 4)["return"] == ep["return"], (f, ep["episode"])
    # A rerun does only what the state file lacks, and what was made from that. Here one of two
    # trainings at once fails (its run folder holds another variant's newer checkpoint), beside
    # two evaluations done again: the other training's mark is kept, the exports and evaluations
    # of both models are done again rather than taken from before, the error names the training
    # that failed, the evaluations drive the same episodes as before (each is seeded and in
    # lockstep, whichever worker drives it), and a second rerun resumes the failed training from
    # its last checkpoint of its own, on the threads it started on, to the weights it had.
    was = {n: json.loads((out / "eval" / f"{n}.json").read_text())["episodes"] for n in ("fusion-test", "random-test")}
    state = json.loads((out / "state.json").read_text())
    for name in ("train-ground", "train-air", "eval-fusion-test", "eval-random-test", "report"):
        del state["done"][name]
    (out / "state.json").write_text(json.dumps(state))
    ground = out / "runs" / "ground" / "checkpoints"
    finished = torch.load(ground / "step_00000020.pt", weights_only=False)["model"]
    (ground / "step_00000020.pt").unlink()
    shutil.copy(sorted((out / "runs" / "air" / "checkpoints").glob("step_*.pt"))[-1], ground / "step_99999999.pt")
    same = dict(class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, torch_threads=threads)
    capfd.readouterr()
    with pytest.raises(RuntimeError, match=r"training ground \(exit 2\) failed; rerun to resume it"):
        reproduce(out, "smoke", train_jobs=2, **same)
    said = capfd.readouterr().out
    assert "[reproduce] train-fusion: done already" in said and "[reproduce] eval-fusion-train: done already" in said
    assert "[reproduce] eval-random-test ..." in said and "[reproduce] eval-fusion-test ..." in said
    assert ("[reproduce] export-ground, export-air, eval-ground-train, eval-ground-test, eval-air-train, eval-air-test: "
            "made from a stage to be done again, so done again too") in said
    done = json.loads((out / "state.json").read_text())["done"]
    assert "train-ground" not in done and done["train-air"]["jobs"] == 2 and done["train-fusion"] == marks["train-fusion"]
    assert "eval-fusion-test" in done and "eval-random-test" in done
    assert done["export-air"]["at_unix_s"] > marks["export-air"]["at_unix_s"] and "eval-air-test" in done
    assert not {"export-ground", "eval-ground-train", "eval-ground-test"} & done.keys()  # not started: ground failed
    for n, episodes in was.items():
        now = json.loads((out / "eval" / f"{n}.json").read_text())["episodes"]
        assert [(e["return"], e["track"]) for e in episodes] == [(e["return"], e["track"]) for e in now], n
    (ground / "step_99999999.pt").unlink()
    reproduce(out, "smoke", train_jobs=2, **same)
    assert f"resumed from {ground / 'step_00000010.pt'} at step 10" in capfd.readouterr().err
    done = json.loads((out / "state.json").read_text())["done"]
    assert done["train-ground"]["jobs"] == 1 and "report" in done  # the report written again, once all is done
    resumed = torch.load(ground / "step_00000020.pt", weights_only=False)["model"]
    assert all(torch.equal(finished[k], resumed[k]) for k in finished)
    # and a folder that holds another profile's run is refused before any work: once through the
    # command's main() (exit 2, the message), the rest through reproduce() (the same check)
    capfd.readouterr()
    code, _, err = offroad_in_process(capfd, "reproduce", "--out", str(out), "--profile", "small")
    assert code == 2 and "holds a 'smoke' run" in err
    for kwargs, message in ((dict(label_source="truth", class_weights="1,1,1,2", mirror=0.5), "labelled by 'imu'"),
                            (dict(mirror=0.5), "trained with class weights 1,1,1,2"),
                            (dict(class_weights="1,1,1,2"), "trained with --mirror 0.5: pass it"),
                            (dict(class_weights="1,1,1,2", mirror=0.5, view_dropout=0.0), "trains with --view-dropout 0.3: pass it"),
                            (dict(class_weights="1,1,1,2", mirror=0.5, fusion_state_fc=256), "has --fusion-state-fc 512: pass it"),
                            (dict(class_weights="1,1,1,2", mirror=0.5), "trained with --ema-decay 0.9: pass it"),
                            (dict(class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, min_start_speed=0.5),
                             "trained with --min-start-speed 0: pass it"),
                            (dict(class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, collect_proximity_stop=False),
                             "collected with the proximity stop on: pass --proximity-stop on")):
        with pytest.raises(ValueError, match=message):
            reproduce(out, "smoke", **kwargs)
    with pytest.raises(ValueError, match="needs 4 positive weights"):
        reproduce(tmp_path / "new", "smoke", class_weights="1,1,4")
    with pytest.raises(ValueError, match="from 0 to 1"):
        reproduce(tmp_path / "new", "smoke", mirror=2.0)
    with pytest.raises(ValueError, match="from 0 to below 1"):
        reproduce(tmp_path / "new", "smoke", view_dropout=1.0)
    with pytest.raises(ValueError, match="the width of a layer, at least 1"):
        reproduce(tmp_path / "new", "smoke", fusion_state_fc=0)
    with pytest.raises(ValueError, match="--ema-decay must be in"):
        reproduce(tmp_path / "new", "smoke", ema_decay=1.0)
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    with pytest.raises(ValueError, match="this torch has no CUDA"):
        reproduce(tmp_path / "new", "smoke", device="cuda")
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    monkeypatch.setattr(torch.cuda, "device_count", lambda: 1)
    with pytest.raises(ValueError, match="has 1 CUDA device"):
        reproduce(tmp_path / "new", "smoke", device="cuda:5")
    monkeypatch.undo()
    assert not (tmp_path / "new" / "data").exists()
    # --data-from: a second run on the first's data. Its training, export and evaluation stages are
    # the first run's here (linked, as done), so only the data are taken and the report written.
    second = tmp_path / "second"
    second.mkdir()
    done = json.loads((out / "state.json").read_text())["done"]
    (second / "state.json").write_text(json.dumps({"done": {k: v for k, v in done.items() if k not in ("maps", "collect", "label", "dataset", "report")}}))
    for name in ("runs", "models", "eval"):
        (second / name).symlink_to(out / name, target_is_directory=True)
    reproduce(second, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, data_from=out)
    assert (second / "data").resolve() == (out / "data").resolve() and (second / "maps").is_symlink()
    state = json.loads((second / "state.json").read_text())["done"]
    assert state["collect"]["from"] == str(out.resolve()) and state["label"]["agreement"] == done["label"]["agreement"]
    assert f"taken from {out.resolve()} (`--data-from`)" in (second / "report.md").read_text()
    reproduce(second, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, data_from=out)  # continuing it takes nothing again
    for kwargs, message in ((dict(seed=2), r"seed 1 \(this run's 2\)"),
                            (dict(collect_proximity_stop=False), r"collect_proximity_stop True \(this run's False\)"),
                            (dict(label_source="truth"), r"label_source imu \(this run's truth\)")):
        with pytest.raises(ValueError, match=message):
            reproduce(tmp_path / "third", "smoke", data_from=out, **kwargs)
    with pytest.raises(ValueError, match="not a reproduce folder"):
        reproduce(tmp_path / "third", "smoke", data_from=tmp_path / "nothing")
    assert not (tmp_path / "third").exists()
    with pytest.raises(ValueError, match="the run's own folder"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, data_from=out)
    with pytest.raises(ValueError, match="has data of its own"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, data_from=second)
    # A run made of another version of a world (an edited world file, a changed generator) is
    # refused, continued or taken; one from before the maps recorded their worlds is continued
    # with a warning, and not taken.
    state_file = (out / "state.json").read_text()
    tampered = json.loads(state_file)
    assert set(tampered["done"]["maps"]["worlds"]) == {"train", "test"}
    tampered["done"]["maps"]["worlds"]["test"] = "another"
    (out / "state.json").write_text(json.dumps(tampered))
    with pytest.raises(ValueError, match="other versions of the worlds test than today's: use another --out"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9)
    with pytest.raises(ValueError, match="other versions of the worlds test than today's: collect this run's data anew"):
        reproduce(tmp_path / "fourth", "smoke", data_from=out)
    del tampered["done"]["maps"]["worlds"]
    (out / "state.json").write_text(json.dumps(tampered))
    with pytest.raises(ValueError, match="do not record which worlds"):
        reproduce(tmp_path / "fourth", "smoke", data_from=out)
    capfd.readouterr()
    reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9)
    assert "continuing without that check" in capfd.readouterr().out
    (out / "state.json").write_text(state_file)
    # another planner sampler for the evaluations: refused on evaluations planned with another
    # (the profile left as it was), done with --redo-eval; a run continued without it keeps its own
    with pytest.raises(ValueError, match="planned with --sampler uniform: pass it"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, sampler="held")
    assert json.loads((out / "profile.json").read_text())["sampler"] == "uniform"
    # --redo-eval evaluates every model again, the evaluations before kept beside
    capfd.readouterr()
    reproduce(out, "smoke", redo_eval=True, class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, sampler="held")
    said = capfd.readouterr().out
    assert "[reproduce] train-fusion: done already" in said and all(f"[reproduce] eval-{p}-{w} ..." in said
                                                                    for p in ("fusion", "random") for w in ("train", "test"))
    (before,) = out.glob("eval-before-*")
    assert len(list(before.glob("*.json"))) == 8  # 4 policies x 2 worlds
    assert json.loads((before / "fusion-test.json").read_text())["config"]["sampler"] == "uniform"
    planned = json.loads((out / "eval" / "fusion-test.json").read_text())["config"]["sampler"]
    assert planned == "held" and "drawn by the 'held' sampler" in (out / "report.md").read_text()
    marks = json.loads((out / "state.json").read_text())["done"]
    assert marks["eval-ground-train"]["sampler"] == "held" and "sampler" not in marks["eval-random-train"]  # random plans nothing
    assert "redo_eval_at" not in json.loads((out / "state.json").read_text())
    # Evaluating again interrupted (air in test not done yet) and run again with --redo-eval: it
    # goes on with what it evaluated rather than set that aside too.
    state = json.loads((out / "state.json").read_text())
    state["redo_eval_at"] = 1.0
    del state["done"]["eval-air-test"], state["done"]["report"]
    (out / "state.json").write_text(json.dumps(state))
    (out / "eval" / "air-test.json").unlink()
    capfd.readouterr()
    reproduce(out, "smoke", redo_eval=True, class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, sampler="held")
    said = capfd.readouterr().out
    assert "[reproduce] eval-fusion-test: done already" in said and "[reproduce] eval-air-test ..." in said
    assert len(list(out.glob("eval-before-*"))) == 1 and (out / "eval" / "air-test.json").exists()
    assert "redo_eval_at" not in json.loads((out / "state.json").read_text())
    reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9)
    assert json.loads((out / "profile.json").read_text())["sampler"] == "held"
    with pytest.raises(ValueError, match="planned with --sampler held: pass it"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, sampler="uniform")
    with pytest.raises(ValueError, match="--sampler must be one of uniform, held"):
        reproduce(tmp_path / "new", "smoke", sampler="zigzag")
    # the aerial patch is the collection's: a continued run keeps its own, another is refused
    with pytest.raises(ValueError, match="collected with --aerial-patch sim: pass it"):
        reproduce(out, "smoke", class_weights="1,1,1,2", mirror=0.5, ema_decay=0.9, aerial_patch="field")
    with pytest.raises(ValueError, match="unknown aerial patch"):
        reproduce(tmp_path / "new", "smoke", aerial_patch="wide")
    assert not (tmp_path / "new").exists()


def test_training_line_says_how_each_model_trained():
    two = {"device": "cpu", "jobs": 2, "torch_threads": 1}
    assert _training_line({f"train-{v}": two for v in ("fusion", "ground", "air")}) == ["Trained on cpu, 2 at a time, 1 torch thread each.", ""]
    one = {"device": "cuda", "jobs": 1, "torch_threads": 2}
    assert _training_line({"train-fusion": two, "train-ground": two, "train-air": one}) == [
        "Trained: fusion on cpu, 2 at a time, 1 torch thread each; ground on cpu, 2 at a time, 1 torch thread each; "
        "air on cuda, one at a time, 2 torch threads.", ""]
    old = {"at_unix_s": 1.0}  # marked before the marks said it
    assert _training_line({"train-fusion": old, "train-ground": old, "train-air": old}) == []
    assert "; air not recorded." in _training_line({"train-fusion": one, "train-ground": one, "train-air": old})[0]


def test_demo_end_to_end(tmp_path):
    out = tmp_path / "demo"
    r = run("demo", "--out", str(out), "--samples", "600", "--train-steps", "10", "--episodes", "1", "--episode-s", "6", "--k", "32")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "5/5 writing the report" in r.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["returns"]) == {"fusion", "random"} and summary["max_return_per_episode"] == 3 * 36
    assert len(summary["validation_accuracy"]["per_step"]) == 12
    for png in ("trajectories.png", "terrain_shares.png", "planned_paths.png"):  # the last drawn with the model's step
        assert (out / png).read_bytes()[:4] == b"\x89PNG", png
    assert "no planned-path figure" not in r.stdout and "| fusion |" in (out / "report.md").read_text()
    ep = json.loads((out / "eval" / "fusion.json").read_text())["episodes"][0]
    assert episode_return(ep["log"], 4)["return"] == ep["return"]


def test_obstacle_anticipation_takes_the_approaches_and_holds_the_newest_frame(tmp_path):
    labels = np.array([[0, 0, 3, 3], [3, 3, 3, 3], [0, 0, 0, 0], [0, 3, 3, 3], [0, 0, 0, 3], [3, 3, 0, 0]])
    speed = np.array([2.0, 0.0, 2.0, 0.2, np.nan, 2.0])
    approach, first, standing, clear = select(labels, speed, obstacle=3, moving_mps=0.5)
    # moving and meeting the obstacle after the first step; standing with one; moving without; unknown speed in none
    assert approach.tolist() == [0] and first.tolist() == [2] and standing.tolist() == [1, 3] and clear.tolist() == [2]
    frames = torch.arange(8, dtype=torch.uint8).reshape(2, 4, 1, 1, 1).expand(2, 4, 3, 2, 2)
    held = still(frames)
    assert held.shape == frames.shape and all(torch.equal(held[:, k], frames[:, -1]) for k in range(4))
    assert anticipation_main([str(tmp_path)]) == 2  # not a reproduce folder: said, no traceback
    for part in ("data", "runs"):
        (tmp_path / "run" / part).mkdir(parents=True)
    (tmp_path / "file").write_text("")
    assert anticipation_main([str(tmp_path / "run"), "--json", str(tmp_path / "file" / "out.json")]) == 2  # before any scoring


def test_turn_ranges_hold_each_window_once_the_last_edge_included(tmp_path):
    turn = np.array([0.0, 44.9, 45.0, 179.9, 180.0, np.nan])
    masks = bin_masks(turn, parse_bins("0,45,180"))
    assert [m.tolist() for m in masks] == [[True, True, False, False, False, False], [False, False, True, True, True, False]]
    for bad in ("45,0", "0", "0,200", "-5,90"):
        with pytest.raises(ValueError, match="--bins must rise"):
            parse_bins(bad)
    assert turn_main([str(tmp_path)]) == 2  # not a reproduce folder: said, no traceback


def test_reproduce_reports_an_os_error_and_stops(tmp_path, monkeypatch, capsys):
    """A full disk mid-run (collection, training) is a message and exit 2, not a traceback;
    the stages done are kept, so a rerun continues once there is room."""
    import errno

    import trainer.reproduce as rp

    def full(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(rp, "reproduce", full)
    assert rp.main(["--out", str(tmp_path / "run"), "--profile", "smoke"]) == 2
    assert "offroad reproduce: [Errno 28] No space left on device" in capsys.readouterr().err


def test_min_start_speed_goes_to_every_training(tmp_path):
    """--min-start-speed: all three models train on the windows moving at their start; a
    speed below 0 is refused before any work."""
    from trainer.reproduce import PROFILES, train_args

    prof = dataclasses.replace(PROFILES["smoke"], min_start_speed=0.5)
    for v in ("fusion", "ground", "air"):
        args = train_args(tmp_path, v, prof, seed=1)
        assert args[args.index("--min-start-speed-mps") + 1] == "0.5", (v, args)
    assert "--min-start-speed-mps" not in train_args(tmp_path, "fusion", PROFILES["smoke"], seed=1)
    with pytest.raises(ValueError, match="a speed in m/s, 0 or more"):
        reproduce(tmp_path / "new", "smoke", min_start_speed=-0.5)
    assert not (tmp_path / "new").exists()


def test_path_readout_goes_to_the_models_that_see_the_aerial_view_and_binds_the_run(tmp_path):
    """--path-readout R: fusion and air train with it, ground-only (no aerial view) without; a
    run made with it is continued only with it, checked before any work."""
    from trainer.reproduce import PROFILES, train_args

    prof = dataclasses.replace(PROFILES["smoke"], path_readout=8)
    for v in ("fusion", "ground", "air"):
        args = train_args(tmp_path, v, prof, seed=1)
        assert (args[args.index("--path-readout") + 1] == "8") if v != "ground" else "--path-readout" not in args, (v, args)
    assert "--path-readout" not in train_args(tmp_path, "fusion", PROFILES["smoke"], seed=1)
    with pytest.raises(ValueError, match="a count of channels"):
        reproduce(tmp_path / "new", "smoke", path_readout=-1)
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "profile.json").write_text(json.dumps({"name": "smoke", "seed": 1, **dataclasses.asdict(prof)}))
    with pytest.raises(ValueError, match="fusion and air models have --path-readout 8: pass it"):
        reproduce(run_dir, "smoke")
    assert sorted(p.name for p in run_dir.iterdir()) == ["profile.json"]
