"""Run a run's stages as cores come free (`offroad reproduce`): each task takes its cores from
the process's share and starts once the tasks it needs are done, so an evaluation runs beside
the training still going instead of after it, and no core idles while there is work ready.

Tasks run in spawned processes (torch's thread pools do not survive a fork), highest priority
first (the order given); a task that does not fit the free cores holds back those after it, so
a training is not kept waiting behind a queue of short tasks. The main process keeps the books:
`on_start` and `on_done` run there, in the order things happen.
"""

from __future__ import annotations

import multiprocessing
import sys
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any

from trainer.children import stop_with_parent


@dataclass(frozen=True)
class Task:
    name: str
    fn: Callable[..., Any]  # module-level (it is pickled to a spawned process), called fn(row, *args)
    args: tuple = ()
    cores: int = 1  # of the share it takes while it runs (a task wider than the share takes all of it)
    needs: tuple[str, ...] = ()  # tasks that must have succeeded first (names not in the run: done before)
    group: str | None = None  # at most limits[group] of a group run at once


def _run(fn: Callable[..., Any], row: int, *args: Any) -> Any:
    stop_with_parent()  # a run killed outright leaves no task of it running
    return fn(row, *args)


def run_tasks(tasks: list[Task], cores: int, limits: dict[str, int] | None = None,
              on_start: Callable[[Task], None] | None = None,
              on_done: Callable[[Task, Any], str | None] | None = None) -> dict[str, str]:
    """Run every task, each as soon as what it needs is done and its cores are free; returns the
    tasks that failed, each with why. `row` (the first argument each task gets) is a terminal
    line no other running task has, for its progress bar. `on_done(task, result)` returns None
    for success or why the result is a failure; a task that raised failed with its exception,
    and a task that needs a failed one is not started. The others go on either way."""
    limits = limits or {}
    names = {t.name for t in tasks}
    if len(names) != len(tasks):
        raise ValueError("task names must be unique")
    pending = list(tasks)
    ok: set[str] = set()
    failed: dict[str, str] = {}
    running: dict[Future, tuple[Task, int]] = {}
    broken = False
    # A fresh process per task (where Python has it: 3.11): a training's memory and thread pools
    # go with it, and an evaluation does not start on what a training left.
    fresh = {"max_tasks_per_child": 1} if sys.version_info >= (3, 11) else {}
    with ProcessPoolExecutor(max_workers=max(1, min(cores, len(tasks))), mp_context=multiprocessing.get_context("spawn"), **fresh) as pool:
        while pending or running:
            for t in [t for t in pending if any(n in failed for n in t.needs)]:
                pending.remove(t)
                failed[t.name] = "not started: needs " + ", ".join(n for n in t.needs if n in failed)
            free = cores - sum(min(t.cores, cores) for t, _ in running.values())
            for t in list(pending):
                if any(n in names and n not in ok for n in t.needs):
                    continue
                if t.group in limits and sum(rt.group == t.group for rt, _ in running.values()) >= limits[t.group]:
                    continue
                if min(t.cores, cores) > free:
                    break  # strict priority: nothing after it starts first
                row = min(set(range(len(running) + 1)) - {r for _, r in running.values()})
                try:
                    fut = pool.submit(_run, t.fn, row, *t.args)
                except BrokenProcessPool:
                    broken = True  # a worker died: what runs fails below, the rest is not started
                    break
                pending.remove(t)
                running[fut] = (t, row)
                free -= min(t.cores, cores)
                if on_start:
                    on_start(t)
            if not running:  # what is left cannot start: the pool broke, or the tasks need each other
                why = "a worker process died" if broken else "needs a task that needs it"
                failed.update({t.name: f"not started: {why}" for t in pending})
                break
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                t, _ = running.pop(fut)
                try:
                    why = on_done(t, fut.result()) if on_done else None
                except BrokenProcessPool as e:
                    why = f"its process died ({e})"
                except Exception as e:  # the task's own error, as it raised it
                    why = f"{type(e).__name__}: {e}"
                if why is None:
                    ok.add(t.name)
                else:
                    failed[t.name] = why
    return failed
