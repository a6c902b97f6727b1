"""`offroad demo`: the emulated vehicle, end to end, on this machine in a few minutes.

1. the emulated vehicle explores the `train` world with the exploration driver on its remote,
   the on-board stack recording (drive logs with camera, aerial patches, Lidar, telemetry);
2. self-supervised labels from its IMU and Lidar;
3. a small fusion model trained on them (or `--model` to skip 1-3);
4. the model drives on policy in the `test` world through the real on-board stack and the
   emulated board, beside the random policy;
5. a short report (report.md, summary.json) with plots: the trajectories over the aerial map,
   the terrain shares, the per-horizon accuracy, and the planner's predicted paths.

    offroad demo [--out runs/demo] [--model MODEL.onnx] [--samples 6000] [--train-steps 2000]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

from protocol.argtypes import positive_float, positive_int
from trainer.cores import usable_cores


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad demo", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="runs/demo", help="the demo's folder [runs/demo]")
    ap.add_argument("--model", help="drive this model instead of training one")
    ap.add_argument("--samples", type=positive_int, default=6000, help="exploration steps to record [6000: 1000 s of driving]")
    ap.add_argument("--train-steps", type=positive_int, default=2000)
    ap.add_argument("--episodes", type=positive_int, default=4)
    ap.add_argument("--episode-s", type=positive_float, default=60.0)
    ap.add_argument("--k", type=positive_int, default=256, help="sequences per planning step [256]")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    out = Path(args.out)
    from trainer.evaluate import EvalConfig, EvalError, check, ensure_writable

    try:
        ensure_writable(out)
        if args.model:  # a model that cannot drive the emulator is refused before the maps are made
            check(EvalConfig(model=args.model, world="test", episodes=args.episodes, episode_s=args.episode_s, k=args.k))
    except EvalError as e:
        print(f"offroad demo: {e}", file=sys.stderr)
        return 2
    from trainer.label import LabelError

    try:
        return _run(args, out)
    except (EvalError, LabelError, ValueError, RuntimeError, OSError) as e:  # said, not a traceback; the folder keeps what was done
        print(f"offroad demo: {e}", file=sys.stderr)
        return 1


def _run(args, out: Path) -> int:
    t0 = time.monotonic()
    timings: dict[str, float] = {}
    cores = usable_cores()  # collection and evaluation run one worker per core
    # The sizes and the small profile's training recipe (view dropout, half the samples mirrored,
    # fusion's 512-wide state layer): at 2,400 samples and 800 steps without the recipe the fusion
    # model drove 42% of its steps on rough ground against the random policy's 20%; at 6,000 and
    # 2,000 with it 8% against 21% (4 episodes, return 760 against 452), and with the wider state
    # layer 14% (return 819 against 452, 1 collision of 4 against 4).
    from trainer.reproduce import PROFILES

    recipe = PROFILES["small"]

    def say(text: str) -> None:
        print(f"[demo {time.monotonic() - t0:6.1f} s] {text}", flush=True)

    from trainer.collect import CollectConfig, collect, ensure_map

    say("making the aerial maps (survey + alignment from the landmarks)")
    maps = {w: ensure_map(w, out / "maps" / w) for w in ("train", "test")}
    train_info = None
    if args.model:
        model = Path(args.model)
    else:
        from onboard.recorder.drivelog import find_drives
        from trainer import export as ex_mod
        from trainer import train as tr_mod
        from trainer.label import LabelConfig, label_drives

        data = out / "data"
        if data.exists():
            shutil.rmtree(data)
        say(f"1/5 exploring the train world: {args.samples} control steps")
        t = time.monotonic()
        col = collect(CollectConfig(world="train", seed=args.seed, samples=args.samples, out=str(data), workers=cores, map_dir=str(maps["train"])))
        timings["collect_s"] = round(time.monotonic() - t, 1)
        say(f"   {col['samples']} samples in {col['episodes']} episodes")
        say("2/5 labelling from the IMU and Lidar")
        t = time.monotonic()
        rep = label_drives(find_drives(data), LabelConfig(), out / "labels")
        timings["label_s"] = round(time.monotonic() - t, 1)
        if rep.agreement:
            say(f"   labels agree with the emulator's truth on {100 * rep.agreement['non_obstacle_agreement']:.1f}% of steps")
        say(f"3/5 training a fusion model: {args.train_steps} steps")
        t = time.monotonic()
        run = out / "run"
        if run.exists():
            shutil.rmtree(run)
        code = tr_mod.main(["--data", str(data), "--run-dir", str(run), "--variant", "fusion", "--max-steps", str(args.train_steps),
                            "--eval-every", str(max(100, args.train_steps // 4)), "--checkpoint-every", str(max(100, args.train_steps // 4)),
                            "--seed", str(args.seed), "--view-dropout", str(recipe.view_dropout), "--mirror", str(recipe.mirror),
                            "--state-fc-size", str(recipe.fusion_state_fc)])
        if code != 0:
            print("offroad demo: training failed", file=sys.stderr)
            return 1
        model = out / "fusion.onnx"
        code = ex_mod.main([str(run), "--out", str(model), "--parity-windows", "50", "--no-parity-k4096"])
        if code != 0:
            print("offroad demo: export failed", file=sys.stderr)
            return 1
        timings["train_s"] = round(time.monotonic() - t, 1)
        from trainer.train import exported_evaluation

        train_info = exported_evaluation(run)
    from trainer.evaluate import EvalConfig, evaluate, plot_shares, plot_trajectories

    results = {}
    for name, policy, path in (("fusion", "model", str(model)), ("random", "random", None)):
        say(f"4/5 driving on policy in the test world: {name}, {args.episodes} episodes of up to {args.episode_s:g} s")
        t = time.monotonic()
        logs = out / "eval" / f"{name}-episodes"
        if logs.exists():
            shutil.rmtree(logs)
        results[name] = evaluate(EvalConfig(model=path, policy=policy, world="test", episodes=args.episodes, episode_s=args.episode_s,
                                            seed=args.seed, k=args.k, map_dir=str(maps["test"]), logs_dir=str(logs), workers=cores))
        timings[f"eval_{name}_s"] = round(time.monotonic() - t, 1)
        (out / "eval" / f"{name}.json").write_text(json.dumps(results[name], indent=1) + "\n")
    say("5/5 writing the report")
    plot_trajectories(results["fusion"], out / "trajectories.png")
    plot_shares(results, out / "terrain_shares.png", "terrain traversed on policy, test world")
    plan_plot = None
    try:
        from tools.log.plots import path_model, plot_plans
        from tools.log.summary import read_drive

        first = read_drive(sorted((out / "eval" / "fusion-episodes").glob("ep*"))[0])
        plan_plot = out / "planned_paths.png"
        plot_plans(first, plan_plot, steps=4, model=path_model(first.meta))
    except Exception as e:  # the report stands without this figure
        say(f"   (no planned-path figure: {e})")
        plan_plot = None
    if train_info and (out / "run" / "val_accuracy.png").exists():
        shutil.copy(out / "run" / "val_accuracy.png", out / "horizon_accuracy.png")
    summary = {
        "model": str(model),
        "returns": {n: {k: r["totals"][k] for k in ("return_mean", "return_std", "class_shares", "collisions", "distance_m_mean")}
                    for n, r in results.items()},
        "max_return_per_episode": results["fusion"]["totals"]["max_return_per_episode"],
        "validation_accuracy": None if train_info is None else {"mean": train_info["val_accuracy"], "per_step": train_info["horizon_accuracy"]},
        "timings_s": timings,
        "wall_s": round(time.monotonic() - t0, 1),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    lines = ["# offroad demo", "", f"Model: `{model}`" + ("" if args.model else f" (trained here on {args.samples} exploration steps, "
             f"{args.train_steps} training steps)"), "", "| policy | return (mean ± std) | smooth | medium | rough | collisions |", "|---|---|---|---|---|---|"]
    for n, r in results.items():
        t = r["totals"]
        s = t["class_shares"]
        lines.append(f"| {n} | {t['return_mean']:.0f} ± {t['return_std']:.0f} | {100 * s['smooth']:.0f}% | {100 * s['medium']:.0f}% | "
                     f"{100 * s['rough']:.0f}% | {t['collisions']}/{t['episodes']} |")
    lines += ["", f"(At most {summary['max_return_per_episode']} per episode of {args.episode_s:g} s.) A demo-sized model is small: "
              "`offroad reproduce --profile small|paper` runs the full experiment.", "", "![trajectories](trajectories.png)",
              "![terrain shares](terrain_shares.png)"]
    if plan_plot:
        lines.append("![the planner's predicted paths, coloured by score](planned_paths.png)")
    if train_info:
        lines.append("![validation accuracy over the horizon](horizon_accuracy.png)")
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[:4 + len(results) + 2]))
    say(f"done: {out / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
