"""The task runner under `offroad reproduce` (trainer/schedule.py): real spawned processes,
short sleeps standing in for trainings and evaluations, and the times each task ran."""

from __future__ import annotations

import os
import signal
import sys
import time

import pytest

from trainer.schedule import Task, run_tasks


def nap(row: int, seconds: float) -> dict:
    t0 = time.time()
    time.sleep(seconds)
    return {"row": row, "start": t0, "end": time.time(), "pid": os.getpid()}


def fail(row: int) -> dict:
    raise ValueError("no such model")


def die(row: int) -> dict:
    os.kill(os.getpid(), signal.SIGKILL)  # as the kernel's OOM killer would
    return {}


def run(tasks, cores, limits=None):
    results = {}

    def on_done(t, res):
        results[t.name] = res
        return None

    return run_tasks(tasks, cores, limits, on_done=on_done), results


def overlap(a: dict, b: dict) -> bool:
    return a["start"] < b["end"] and b["start"] < a["end"]


def test_a_task_starts_when_what_it_needs_is_done_on_the_core_left_free():
    # "evaluate" needs "short" only: it runs beside "long" rather than after it
    failed, r = run([Task("long", nap, (3.0,)), Task("short", nap, (0.2,)), Task("evaluate", nap, (0.2,), needs=("short",))], cores=2)
    assert failed == {}
    assert r["evaluate"]["start"] >= r["short"]["end"] and r["evaluate"]["end"] < r["long"]["end"]
    assert overlap(r["long"], r["evaluate"]) and r["evaluate"]["row"] != r["long"]["row"]
    assert len({x["pid"] for x in r.values()}) == 3 or sys.version_info < (3, 11)  # a fresh process per task


def test_group_limit_and_strict_priority():
    # at most one "train" at a time, though two cores are free
    failed, r = run([Task(f"train-{i}", nap, (0.3,), group="train") for i in range(3)], cores=2, limits={"train": 1})
    assert failed == {}
    assert not any(overlap(r[f"train-{i}"], r[f"train-{j}"]) for i in range(3) for j in range(i))
    # a task wider than the cores left holds back those after it: "wide" starts before "small"
    failed, r = run([Task("first", nap, (0.4,)), Task("wide", nap, (0.3,), cores=2), Task("small", nap, (0.1,))], cores=2)
    assert failed == {}
    assert r["wide"]["start"] >= r["first"]["end"] and r["small"]["start"] >= r["wide"]["end"] - 0.05
    # a task wider than the whole share takes all of it and still runs
    failed, r = run([Task("huge", nap, (0.1,), cores=8)], cores=2)
    assert failed == {} and "huge" in r


def test_a_failure_stops_what_needs_it_and_nothing_else():
    failed, r = run([Task("bad", fail), Task("after-bad", nap, (0.1,), needs=("bad",)), Task("other", nap, (0.1,))], cores=2)
    assert failed == {"bad": "ValueError: no such model", "after-bad": "not started: needs bad"}
    assert set(r) == {"other"}
    # on_done's verdict is the task's: an exit code that says it failed
    failed = run_tasks([Task("exit", nap, (0.0,)), Task("then", nap, (0.0,), needs=("exit",))], 1,
                       on_done=lambda t, res: "exit 2" if t.name == "exit" else None)
    assert failed == {"exit": "exit 2", "then": "not started: needs exit"}
    with pytest.raises(ValueError, match="unique"):
        run_tasks([Task("a", nap, (0.0,)), Task("a", nap, (0.0,))], 1)


def test_a_worker_killed_fails_its_task_and_the_run_ends():
    t0 = time.monotonic()
    failed, r = run([Task("killed", die), Task("waiting", nap, (0.1,), needs=("killed",)), Task("beside", nap, (2.0,))], cores=2)
    assert "killed" in failed and failed["waiting"].startswith("not started")
    assert time.monotonic() - t0 < 60  # no hang on a broken pool
