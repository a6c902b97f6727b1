"""tools/paired_evals.py: evaluations pooled over runs and compared over the same starts."""

from __future__ import annotations

import json
import math

import pytest

from tools.paired_evals import main


def write_eval(path, world, seed, returns, collided=(), steps=None):
    eps = [{"episode": i, "seed": seed * 100_000 + i, "return": r, "collided": i in collided,
            "class_steps": steps or {"smooth": 3, "rough": 1}} for i, r in enumerate(returns)]
    path.write_text(json.dumps({"config": {"world": world, "seed": seed}, "episodes": eps}))
    return str(path)


def test_pooled_runs_are_compared_start_by_start(tmp_path, capsys):
    a1 = write_eval(tmp_path / "a1.json", "test", 1, [100, 200], collided={1})
    a2 = write_eval(tmp_path / "a2.json", "test", 2, [300])
    b1 = write_eval(tmp_path / "b1.json", "test", 1, [50, 230], steps={"smooth": 1, "rough": 1})
    b2 = write_eval(tmp_path / "b2.json", "test", 2, [200], steps={"smooth": 1, "rough": 1})
    out = tmp_path / "cmp.json"
    assert main([f"a={a1},{a2}", f"b={b2},{b1}", "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    assert res["episodes"] == 3 and res["policies"]["a"]["return_mean"] == 200.0
    assert res["policies"]["a"]["return_se"] == pytest.approx(100 / math.sqrt(3), abs=0.05)
    assert res["policies"]["a"]["collisions"] == 1 and res["policies"]["b"]["class_shares"] == {"smooth": 0.5, "rough": 0.5}
    d = [50, -30, 100]  # a - b at the same starts, whatever the files' order
    mean = sum(d) / 3
    se = math.sqrt(sum((x - mean) ** 2 for x in d) / 2 / 3)
    assert res["pairs"]["a-b"] == {"mean": round(mean, 1), "se": round(se, 1)}
    assert "a-b: +40 ± " in capsys.readouterr().out


def test_what_cannot_be_paired_is_refused_with_the_reason(tmp_path, capsys):
    a = write_eval(tmp_path / "a.json", "test", 1, [1, 2])
    short = write_eval(tmp_path / "short.json", "test", 1, [1])
    other_world = write_eval(tmp_path / "w.json", "train", 1, [1, 2])
    (tmp_path / "torn.json").write_text('{"config": ')
    for args, said in (([f"a={a}", f"b={short}"], "drove other starts"), ([f"a={a}", f"b={other_world}"], "different worlds"),
                       ([f"a={a},{a}"], "twice"), ([f"a={tmp_path / 'torn.json'}"], "not an offroad eval JSON"),
                       (["a"], "NAME=EVAL.json")):
        assert main(args) == 2
        assert said in capsys.readouterr().err, args
