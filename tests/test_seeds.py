"""tools.seeds: several reproduce runs' reports side by side."""

from __future__ import annotations

import json
import math

import pytest

from tools.seeds import PAIRS, SeedsError, load_runs, main, summarize


def report(folder, table, diffs, profile="small"):
    """A report.json of a run: Table I per world, and the paired differences (mean, se) per pair."""
    folder.mkdir(parents=True)
    paired = {w: {p: {"mean": m, "se": 50.0, "episodes": 20} for p, m in zip(PAIRS, diffs[w])} for w in ("test", "train")}
    (folder / "report.json").write_text(json.dumps({"profile": profile, "table_i": table, "paired_return_difference": paired}))
    return folder


def test_runs_side_by_side(tmp_path):
    order = {"fusion": 900, "ground": 800, "air": 700, "random": 200}
    swapped = {"fusion": 800, "ground": 900, "air": 700, "random": 200}
    a = report(tmp_path / "a", {"test": order, "train": order}, {"test": [100, 100, 500], "train": [100, 100, 500]})
    b = report(tmp_path / "b", {"test": swapped, "train": order}, {"test": [-40, 200, 500], "train": [60, 100, 500]})
    s = summarize(load_runs([a, b]))
    t = s["worlds"]["test"]
    fg = t["pairs"]["fusion-ground"]
    assert fg["per_run"] == [100, -40] and fg["positive"] == 1 and fg["mean"] == 30.0
    assert fg["se_between_runs"] == pytest.approx(70.0)  # sd 98.99 / sqrt(2)
    assert t["fusion_ground_random_holds"] == 1 and t["order_holds"] == 1 and s["worlds"]["train"]["order_holds"] == 2
    assert t["return_mean"] == {"fusion": 850.0, "ground": 850.0, "air": 700.0, "random": 200.0}
    one = summarize(load_runs([a]))["worlds"]["test"]["pairs"]["fusion-ground"]
    assert math.isnan(one["se_between_runs"])  # no spread from one run
    assert main([str(a), str(b), "--json", str(tmp_path / "s.json"), "--png", str(tmp_path / "s.png")]) == 0
    assert json.loads((tmp_path / "s.json").read_text())["worlds"]["test"]["pairs"]["fusion-ground"]["positive"] == 1
    assert (tmp_path / "s.png").stat().st_size > 10_000


def test_runs_that_cannot_be_compared_are_refused(tmp_path, capsys):
    order = {"fusion": 900, "ground": 800, "air": 700, "random": 200}
    a = report(tmp_path / "a", {"test": order, "train": order}, {"test": [1, 1, 1], "train": [1, 1, 1]})
    b = report(tmp_path / "b", {"test": order, "train": order}, {"test": [1, 1, 1], "train": [1, 1, 1]}, profile="paper")
    with pytest.raises(SeedsError, match="different profiles"):
        load_runs([a, b])
    assert main([str(a), str(tmp_path / "missing")]) == 2
    assert "no readable report.json" in capsys.readouterr().err
