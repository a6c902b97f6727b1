"""Several reproduce runs of one profile side by side: does Table I's order hold from run to run?

At the small profile's size one run's order of fusion and ground-only is within its noise (each
run's report gives the paired difference of two policies over its start poses with its standard
error). Runs at other seeds are independent draws of the whole experiment (collection, labels,
training, evaluation), so over them this says, per world and per neighbouring pair of Table I:
each run's paired difference, in how many runs it is positive, and their mean with the standard
error of that mean from the spread between runs (which holds the training's variance as well
as the episodes').

    python -m tools.seeds docs/results/small docs/results/small-seed2 ... [--json OUT] [--png OUT]

Reads each folder's report.json (offroad reproduce); the runs must share a profile.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
from pathlib import Path

from protocol.argtypes import check_output_file

POLICIES = ("fusion", "ground", "air", "random")
PAIRS = tuple(f"{a}-{b}" for a, b in zip(POLICIES, POLICIES[1:]))
WORLDS = ("test", "train")


class SeedsError(ValueError):
    pass


def load_runs(folders: list[Path]) -> list[dict]:
    runs = []
    for f in folders:
        try:
            r = json.loads((Path(f) / "report.json").read_text())
        except (OSError, ValueError) as e:
            raise SeedsError(f"{f}: no readable report.json ({e})") from e
        if not isinstance(r, dict) or not all(w in r.get("paired_return_difference", {}) and w in r.get("table_i", {}) for w in WORLDS):
            raise SeedsError(f"{f}: report.json lacks Table I or the paired differences of both worlds")
        runs.append({"run": str(f), **r})
    resolved = [Path(f).resolve() for f in folders]
    if len(set(resolved)) != len(resolved):
        raise SeedsError("a run is given twice: each run must count once")
    profiles = {r.get("profile") for r in runs}
    if len(profiles) > 1:
        raise SeedsError(f"the runs are of different profiles: {sorted(map(str, profiles))}")
    return runs


def _mean_se(values: list[float]) -> tuple[float, float]:
    """The mean, and its standard error from the spread (NaN from one value)."""
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else math.nan
    return statistics.fmean(values), se


def summarize(runs: list[dict]) -> dict:
    """Per world: each pair's per-run paired differences, how many are positive, their mean and
    its standard error between runs; each policy's mean return per run; and in how many runs
    the whole order, and fusion > ground > random, holds."""
    out = {"profile": runs[0].get("profile"), "runs": [r["run"] for r in runs], "worlds": {}}
    for w in WORLDS:
        pairs = {}
        for p in PAIRS:
            diffs = [r["paired_return_difference"][w][p]["mean"] for r in runs]
            mean, se = _mean_se(diffs)
            pairs[p] = {"per_run": diffs, "per_run_se": [r["paired_return_difference"][w][p]["se"] for r in runs],
                        "positive": sum(d > 0 for d in diffs), "mean": round(mean, 1), "se_between_runs": round(se, 1)}
        returns = {p: [r["table_i"][w][p] for r in runs] for p in POLICIES}
        order = [all(r["table_i"][w][a] > r["table_i"][w][b] for a, b in zip(POLICIES, POLICIES[1:])) for r in runs]
        fgr = [r["table_i"][w]["fusion"] > r["table_i"][w]["ground"] > r["table_i"][w]["random"] for r in runs]
        out["worlds"][w] = {"pairs": pairs, "returns": returns,
                            "return_mean": {p: round(sum(v) / len(v), 1) for p, v in returns.items()},
                            "order_holds": sum(order), "fusion_ground_random_holds": sum(fgr)}
    return out


def words(s: dict) -> list[str]:
    n = len(s["runs"])
    lines = []
    for w, d in s["worlds"].items():
        parts = [f"{p} {v['mean']:+.0f} ± {v['se_between_runs']:.0f} (positive in {v['positive']} of {n})" for p, v in d["pairs"].items()]
        lines.append(f"{w}: " + "; ".join(parts) + f"; fusion > ground > random in {d['fusion_ground_random_holds']} of {n} runs, "
                     f"the whole order in {d['order_holds']}")
    return lines


def plot(s: dict, png: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(WORLDS), figsize=(5.5 * len(WORLDS), 4), sharey=True)
    for ax, (w, d) in zip(axes, s["worlds"].items()):
        for k, v in enumerate(d["pairs"].values()):
            n = len(v["per_run"])
            xs = [k + (i - (n - 1) / 2) * 0.08 for i in range(n)]
            ax.errorbar(xs, v["per_run"], yerr=v["per_run_se"], fmt="o", color="#7a7a7a", ms=4, capsize=2,
                        label="each run (± its SE)" if k == 0 else None)
            ax.errorbar([k + 0.35], [v["mean"]], yerr=[0 if math.isnan(v["se_between_runs"]) else v["se_between_runs"]],
                        fmt="s", color="#c03a2a", ms=6, capsize=3, label="mean of the runs (± SE between runs)" if k == 0 else None)
        ax.axhline(0, color="black", lw=0.8)
        ax.set_xticks(range(len(PAIRS)), [p.replace("-", " − ") for p in PAIRS])
        ax.set_title(f"{w}: paired return difference")
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("return difference over the same start poses")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.suptitle(f"{s['profile']} profile, {len(s['runs'])} runs")
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.seeds", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=Path, help="reproduce output folders (each with report.json)")
    ap.add_argument("--json", type=Path, help="write the summary here")
    ap.add_argument("--png", type=Path, help="plot the paired differences here")
    args = ap.parse_args(argv)
    try:
        for path, flag in ((args.json, "--json"), (args.png, "--png")):
            if path:
                check_output_file(str(path), flag)
        s = summarize(load_runs(args.runs))
        print("\n".join(words(s)))
        if args.json:
            args.json.write_text(json.dumps(s, indent=2) + "\n")
        if args.png:
            plot(s, args.png)
    except (SeedsError, ValueError, OSError) as e:
        print(f"tools.seeds: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
