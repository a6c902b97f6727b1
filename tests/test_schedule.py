"""The task runner under `offroad reproduce` (trainer/schedule.py): real spawned processes,
short sleeps standing in for trainings and evaluations, and the times and processes each task
ran in."""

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


def wait_for(row: int, path: str, timeout_s: float) -> dict:
    """Runs until `path` appears (another task makes it) or the timeout: whether they overlapped."""
    t0 = time.monotonic()
    while not os.path.exists(path):
        if time.monotonic() - t0 > timeout_s:
            return {"row": row, "saw_it": False, "pid": os.getpid()}
        time.sleep(0.05)
    return {"row": row, "saw_it": True, "pid": os.getpid()}


def touch(row: int, path: str) -> dict:
    open(path, "w").close()
    return {"row": row, "pid": os.getpid()}


def fail(row: int) -> dict:
    raise ValueError("no such model")


def say_pid(row: int, path: str) -> dict:
    with open(path, "w") as f:
        f.write(str(os.getpid()))
    return {"row": row, "pid": os.getpid()}


def fail_saying_pid(row: int, path: str) -> dict:
    say_pid(row, path)
    raise ValueError("no such model")


def kill_pid_in(row: int, path: str) -> dict:
    """Kills the process whose pid the file holds (a worker left idle), as the OOM killer would."""
    pid = int(open(path).read())
    os.kill(pid, signal.SIGKILL)
    while os.path.exists(f"/proc/{pid}") and "Z" not in open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]:
        time.sleep(0.01)
    time.sleep(0.5)  # the run notices the worker's end
    return {"row": row, "pid": os.getpid()}


def leave(row: int) -> dict:
    raise SystemExit(2)  # argparse's way out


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


def test_a_task_starts_when_what_it_needs_is_done_on_the_core_left_free(tmp_path):
    # "evaluate" needs "short" only: it runs beside "long", which waits for what it makes
    flag = str(tmp_path / "evaluated")
    failed, r = run([Task("long", wait_for, (flag, 120.0)), Task("short", nap, (0.1,)), Task("evaluate", touch, (flag,), needs=("short",))],
                    cores=2)
    assert failed == {} and r["long"]["saw_it"], r
    assert r["evaluate"]["row"] != r["long"]["row"]
    assert r["evaluate"]["pid"] == r["short"]["pid"] != r["long"]["pid"]  # the worker "short" left idle, taken again


def test_a_worker_is_taken_again_unless_its_task_was_fresh_or_failed(tmp_path):
    said = tmp_path / "pid"
    failed, r = run([Task("a", nap, (0.0,)), Task("b", nap, (0.0,), needs=("a",)), Task("train", nap, (0.0,), needs=("b",), fresh=True),
                     Task("c", nap, (0.0,), needs=("train",)), Task("bad", fail_saying_pid, (str(said),), needs=("c",)),
                     Task("d", nap, (0.0,), needs=("c",))], cores=1)
    assert failed == {"bad": "ValueError: no such model"}
    assert r["a"]["pid"] == r["b"]["pid"] == r["c"]["pid"]  # one worker, its imports done once
    assert r["train"]["pid"] != r["a"]["pid"]  # a process of its own, ended with it: not taken by c
    assert int(said.read_text()) == r["a"]["pid"] != r["d"]["pid"]  # the worker a task failed in is not taken again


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
    with pytest.raises(ValueError, match="cores must be at least 1"):
        Task("none", nap, (0.0,), cores=0)


def test_a_failure_stops_what_needs_it_and_nothing_else():
    failed, r = run([Task("bad", fail), Task("export", nap, (0.1,), needs=("bad",)), Task("evaluate", nap, (0.1,), needs=("export",)),
                     Task("other", nap, (0.1,))], cores=2)
    assert failed == {"bad": "ValueError: no such model", "export": "not started: needs bad", "evaluate": "not started: needs export"}
    assert set(r) == {"other"}
    # without on_done too, and a task that exits (SystemExit) is a failure, not the run's end
    failed = run_tasks([Task("bad", fail), Task("after", nap, (0.0,), needs=("bad",)), Task("exits", leave)], 2)
    assert failed == {"bad": "ValueError: no such model", "after": "not started: needs bad", "exits": "SystemExit: 2"}
    # on_done's verdict is the task's: an exit code that says it failed, or its result not kept;
    # the worker of a task that failed so is not taken again either
    pids = {}

    def verdict(t, res):
        pids[t.name] = res["pid"]
        if t.name == "full":
            raise OSError(28, "No space left on device")
        return "exit 2" if t.name == "exit" else None

    failed = run_tasks([Task("exit", nap, (0.0,)), Task("then", nap, (0.0,), needs=("exit",)), Task("full", nap, (0.0,))], 1,
                       on_done=verdict)
    assert failed == {"exit": "exit 2", "then": "not started: needs exit",
                      "full": "its result not kept (OSError: [Errno 28] No space left on device)"}
    assert pids["exit"] != pids["full"]
    with pytest.raises(ValueError, match="unique"):
        run_tasks([Task("a", nap, (0.0,)), Task("a", nap, (0.0,))], 1)


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads /proc")
def test_a_worker_that_died_while_idle_is_not_given_a_task(tmp_path):
    said = str(tmp_path / "pid")
    failed, r = run([Task("a", say_pid, (said,)), Task("kill", kill_pid_in, (said,), needs=("a",), fresh=True),
                     Task("b", nap, (0.0,), needs=("kill",))], cores=1)
    assert failed == {} and r["b"]["pid"] not in (r["a"]["pid"], r["kill"]["pid"])


def test_a_worker_killed_fails_its_own_task_only():
    failed, r = run([Task("killed", die), Task("waiting", nap, (0.1,), needs=("killed",)), Task("beside", nap, (2.0,))], cores=2)
    assert failed == {"killed": "its process died (killed, or out of memory)", "waiting": "not started: needs killed"}
    assert "beside" in r  # the task running beside it went on to its end


RUNNER = """
import multiprocessing as mp
import os
import sys
import time
from pathlib import Path

from trainer import children
from trainer.schedule import Task, run_tasks


def quick_task(row):
    return 0


def long_task(row, pid_file):
    Path(pid_file).write_text(str(os.getpid()))
    time.sleep(120)
    return 0


if __name__ == "__main__":
    kind, pid_file = sys.argv[1:]
    if kind == "task":  # offroad reproduce's trainings, exports and evaluations (one done before the kill)
        run_tasks([Task("quick", quick_task), Task("long", long_task, (pid_file,), needs=("quick",))], 2)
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


def children_of(pid: int) -> list[int]:
    """Every live process whose parent is `pid` (from /proc)."""
    kids = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                stat = open(f"/proc/{d}/stat").read()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid and alive(int(d)):
                kids.append(int(d))
    return kids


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
        named = [int(p) for p in pid_file.read_text().split()]
        pids = children_of(run.pid)  # the workers, the manager, the resource tracker: all of them
        assert len(named) == (1 if kind == "task" else 2) and set(named) <= set(pids) and all(map(alive, pids))
        run.kill()  # SIGKILL: the run cleans up nothing of its own
        run.wait()
        deadline = time.monotonic() + 10
        while any(map(alive, pids)) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(map(alive, pids)), "a process outlived the one that started it"
    finally:
        run.kill()
        for pid in filter(alive, pids):
            os.kill(pid, signal.SIGKILL)


def part(n: int, seconds: float, progress) -> int:
    """One part of a run_parts call: says it began, then fails (n = 0), is killed outright
    (n = -1) or naps."""
    progress.put(1)
    if n == 0:
        raise ValueError("part 0 fails")
    if n == -1:
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(seconds)
    return n


def test_run_parts_keeps_the_order_and_the_first_failure_ends_every_part():
    """The parts' results come in the order of the calls, progress drained as they run; a part
    that fails ends the others at once (no waiting out their minute), with its own error."""
    import multiprocessing

    from trainer import children

    ctx = multiprocessing.get_context("spawn")
    seen: list[int] = []
    with children.manager(ctx) as m:
        q = m.Queue()
        assert children.run_parts(ctx, part, [(2, 0.5, q), (1, 0.0, q)], q, seen.append) == [2, 1]
        assert seen == [1, 1]
        t0 = time.monotonic()
        with pytest.raises(ValueError, match="part 0 fails"):
            children.run_parts(ctx, part, [(1, 60.0, q), (0, 0.0, q)], q, seen.append)  # the second fails
        assert time.monotonic() - t0 < 30
        t0 = time.monotonic()
        with pytest.raises(children.WorkerDied, match="exit code -9"):
            children.run_parts(ctx, part, [(1, 60.0, q), (-1, 0.0, q)], q, seen.append)  # the second is killed
        assert time.monotonic() - t0 < 30
    deadline = time.monotonic() + 10  # the other part's worker terminated, not left napping
    while [p for p in multiprocessing.active_children() if p.name.startswith("SpawnProcess")] and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [p for p in multiprocessing.active_children() if p.name.startswith("SpawnProcess")]
