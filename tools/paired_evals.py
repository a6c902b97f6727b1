"""Policies' evaluations pooled over several `offroad eval` runs and compared over the same starts.

Thirty episodes tell two policies apart only when they differ by a few hundred in return (a
reproduce report's paired differences come with standard errors of about 150). More episodes
from other start poses (`offroad eval --seed N`) can be pooled with a report's: each episode's
start is its seed (`--seed` x 100,000 + its number), so two policies driven from the same seeds
are compared episode by episode. This prints, per policy, its episodes, mean return ± standard
error, collisions and terrain shares over all steps; and for each neighbouring pair of policies
in the order given, the mean of the paired differences in return ± its standard error.

    python -m tools.paired_evals fusion=runs/p/eval/fusion-test.json,more/fusion-test-seed2.json \\
        ground=runs/p/eval/ground-test.json,more/ground-test-seed2.json [air=...] [--json OUT]

Every policy must have driven the same starts in the same world (the pairing needs them).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from protocol.argtypes import check_output_file


def _mean_se(values: list[float]) -> tuple[float, float]:
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return mean, sd / math.sqrt(n)


def load_policy(spec: str) -> tuple[str, str, dict[int, dict]]:
    """NAME=A.json,B.json -> (name, world, {episode seed: episode})."""
    name, sep, files = spec.partition("=")
    if not sep or not name or not files:
        raise ValueError(f"{spec!r}: give NAME=EVAL.json[,EVAL.json...]")
    world, episodes = None, {}
    for f in files.split(","):
        try:
            doc = json.loads(Path(f).read_text())
            w, eps = doc["config"]["world"], doc["episodes"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise ValueError(f"{f}: not an offroad eval JSON ({type(e).__name__}: {e})") from None
        if world is not None and w != world:
            raise ValueError(f"{name}: {f} is of world {w!r}, the others of {world!r}")
        world = w
        for e in eps:
            if e["seed"] in episodes:
                raise ValueError(f"{name}: the start of seed {e['seed']} twice ({f} repeats an evaluation)")
            episodes[e["seed"]] = e
    return name, world, episodes


def compare(policies: list[tuple[str, str, dict[int, dict]]]) -> dict:
    worlds = {w for _, w, _ in policies}
    if len(worlds) != 1:
        raise ValueError(f"the policies were driven in different worlds: {sorted(worlds)}")
    starts = set(policies[0][2])
    for name, _, eps in policies[1:]:
        if set(eps) != starts:
            raise ValueError(f"{name} drove other starts than {policies[0][0]} ({len(set(eps) ^ starts)} differ): "
                             "pool the same seeds' evaluations for every policy")
    order = sorted(starts)
    out = {"world": worlds.pop(), "episodes": len(order), "policies": {}, "pairs": {}}
    for name, _, eps in policies:
        mean, se = _mean_se([eps[s]["return"] for s in order])
        steps: dict[str, int] = {}
        for s in order:
            for c, k in eps[s]["class_steps"].items():
                steps[c] = steps.get(c, 0) + k
        total = sum(steps.values())
        out["policies"][name] = {"return_mean": round(mean, 1), "return_se": round(se, 1),
                                 "collisions": sum(bool(eps[s]["collided"]) for s in order),
                                 "class_shares": {c: round(k / total, 5) if total else None for c, k in steps.items()}}
    for (a, _, ea), (b, _, eb) in zip(policies, policies[1:]):
        mean, se = _mean_se([ea[s]["return"] - eb[s]["return"] for s in order])
        out["pairs"][f"{a}-{b}"] = {"mean": round(mean, 1), "se": round(se, 1)}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.paired_evals", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("policy", nargs="+", help="NAME=EVAL.json[,EVAL.json...], in the order to compare")
    ap.add_argument("--json", help="write the comparison here too")
    args = ap.parse_args(argv)
    try:
        if args.json:
            check_output_file(args.json, "--json")
        res = compare([load_policy(p) for p in args.policy])
    except ValueError as e:
        print(f"paired_evals: {e}", file=sys.stderr)
        return 2
    print(f"{res['world']}: {res['episodes']} starts driven by every policy")
    for name, p in res["policies"].items():
        shares = "  ".join(f"{c} {100 * v:.2f}%" for c, v in p["class_shares"].items() if v is not None)
        print(f"  {name}: return {p['return_mean']:.0f} ± {p['return_se']:.0f}, {p['collisions']} collisions; {shares}")
    for pair, d in res["pairs"].items():
        print(f"  {pair}: {d['mean']:+.0f} ± {d['se']:.0f} (paired)")
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
