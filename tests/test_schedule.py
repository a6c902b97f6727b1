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


RUNNER = """
import multiprocessing as mp
import os
import sys
import time
from pathlib import Path

from trainer import children
from trainer.schedule import Task, run_tasks


def long_task(row, pid_file):
    Path(pid_file).write_text(str(os.getpid()))
    time.sleep(120)
    return 0


if __name__ == "__main__":
    kind, pid_file = sys.argv[1:]
    if kind == "task":  # offroad reproduce's trainings, exports and evaluations
        run_tasks([Task("long", long_task, (pid_file,))], 1)
    else:  # offroad collect's and offroad eval's workers, and the manager of their progress queue
        ctx = mp.get_context("spawn")
        with children.manager(ctx) as m, ctx.Pool(1, initializer=children.stop_with_parent) as pool:
            m.Queue()
            pool.apply_async(long_task, (0, pid_file + ".worker"))
            while not Path(pid_file + ".worker").exists():
                time.sleep(0.05)
            Path(pid_file).write_text(f"{Path(pid_file + '.worker').read_text()} {m._process.pid}")
            time.sleep(120)
"""


def alive(pid: int) -> bool:
    try:
        state = next(ln for ln in open(f"/proc/{pid}/status") if ln.startswith("State:"))
    except (FileNotFoundError, ProcessLookupError):
        return False
    return "Z" not in state.split()[1]  # a zombie has ended; only its parent's wait is left


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads /proc")
@pytest.mark.parametrize("kind", ["task", "pool"])
def test_workers_end_when_the_process_that_started_them_is_killed(tmp_path, kind):
    import subprocess

    script, pid_file = tmp_path / "runner.py", tmp_path / "worker.pid"
    script.write_text(RUNNER)
    run = subprocess.Popen([sys.executable, str(script), kind, str(pid_file)], cwd=os.path.dirname(os.path.dirname(__file__)))
    pids: list[int] = []
    try:
        deadline = time.monotonic() + 60
        while not pid_file.exists() or not pid_file.read_text():
            assert time.monotonic() < deadline and run.poll() is None, "the workers never started"
            time.sleep(0.1)
        pids = [int(p) for p in pid_file.read_text().split()]
        assert len(pids) == (1 if kind == "task" else 2) and all(map(alive, pids))
        run.kill()  # SIGKILL: the run cleans up nothing of its own
        run.wait()
        deadline = time.monotonic() + 10
        while any(map(alive, pids)) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(map(alive, pids)), "a worker outlived the process that started it"
    finally:
        run.kill()
        for pid in filter(alive, pids):
            os.kill(pid, signal.SIGKILL)
