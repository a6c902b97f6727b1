"""Run a run's stages as cores come free (`offroad reproduce`): each task takes its cores from
the process's share and starts once the tasks it needs are done, so an evaluation runs beside
the training still going instead of after it, and no core idles while there is work ready.

Tasks run in spawned worker processes (torch's thread pools do not survive a fork), highest
priority first (the order given); a task that does not fit the free cores holds back those after
it, so a training is not kept waiting behind a queue of short tasks. A task marked `fresh` (a
training: its memory and thread pools go with its process) gets a process of its own; the others
take a worker that an earlier task left idle, which has its imports, and its caches of worlds
and maps, done already (2 to 3 s a task). A process that dies (the OOM killer) fails the task it
ran only, and is not used again. The main process keeps the books: `on_start` and `on_done` run
there, in the order things happen.
"""

from __future__ import annotations

import multiprocessing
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
    needs: tuple[str, ...] = ()  # tasks that must have succeeded first; a name not in the run was done before it
    group: str | None = None  # at most limits[group] of a group run at once
    fresh: bool = False  # run in a process of its own, ended with the task (not a worker another task left)

    def __post_init__(self) -> None:
        if self.cores < 1:
            raise ValueError(f"task {self.name}: cores must be at least 1, not {self.cores}")


def run_tasks(tasks: list[Task], cores: int, limits: dict[str, int] | None = None,
              on_start: Callable[[Task], None] | None = None,
              on_done: Callable[[Task, Any], str | None] | None = None) -> dict[str, str]:
    """Run every task, each as soon as what it needs is done and its cores are free; returns the
    tasks that failed, each with why. `row` (the first argument each task gets) is a terminal
    line no other running task has, for its progress bar. `on_done(task, result)` returns None
    for success or why the result is a failure; a task that raised (or whose process died)
    failed, and a task that needs a failed one is not started. The others go on either way."""
    limits = limits or {}
    names = {t.name for t in tasks}
    if len(names) != len(tasks):
        raise ValueError("task names must be unique")
    pending = list(tasks)
    ok: set[str] = set()
    failed: dict[str, str] = {}
    running: dict[Future, tuple[Task, int, ProcessPoolExecutor]] = {}
    idle: list[ProcessPoolExecutor] = []  # workers whose last task was not fresh, free for the next
    spawn = multiprocessing.get_context("spawn")
    try:
        while pending or running:
            dropped = True
            while dropped:  # down the whole chain of what needs a failed task
                drop = [t for t in pending if any(n in failed for n in t.needs)]
                for t in drop:
                    pending.remove(t)
                    failed[t.name] = "not started: needs " + ", ".join(n for n in t.needs if n in failed)
                dropped = bool(drop)
            free = cores - sum(min(t.cores, cores) for t, _, _ in running.values())
            for t in list(pending):
                if any(n in names and n not in ok for n in t.needs):
                    continue
                if t.group in limits and sum(rt.group == t.group for rt, _, _ in running.values()) >= limits[t.group]:
                    continue
                if min(t.cores, cores) > free:
                    break  # strict priority: nothing after it starts first
                row = min(set(range(len(running) + 1)) - {r for _, r, _ in running.values()})
                # one worker per executor: a worker that dies breaks its own pool only; the
                # initializer ends the worker with this process (kill -9 of the run)
                fut = None
                while idle and not t.fresh and fut is None:
                    ex = idle.pop()
                    try:
                        fut = ex.submit(t.fn, row, *t.args)
                    except (BrokenProcessPool, RuntimeError):  # it died while idle (the OOM killer): a new one
                        ex.shutdown(wait=False)
                if fut is None:
                    ex = ProcessPoolExecutor(max_workers=1, mp_context=spawn, initializer=stop_with_parent)
                    fut = ex.submit(t.fn, row, *t.args)
                running[fut] = (t, row, ex)
                pending.remove(t)
                free -= min(t.cores, cores)
                if on_start:
                    on_start(t)
            if not running:  # what is left can never start: the tasks need each other
                failed.update({t.name: "not started: needs a task that needs it" for t in pending})
                break
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                t, _, ex = running.pop(fut)
                try:
                    res = fut.result()
                except BrokenProcessPool:
                    why = "its process died (killed, or out of memory)"
                except BaseException as e:  # the task's own error as it raised it, SystemExit included
                    why = f"{type(e).__name__}: {e}"
                else:
                    try:
                        why = on_done(t, res) if on_done else None
                    except Exception as e:  # keeping its result failed (a full disk): the task is not done
                        why = f"its result not kept ({type(e).__name__}: {e})"
                if why is None:
                    ok.add(t.name)
                else:
                    failed[t.name] = why
                # kept while tasks that may take it wait; a worker a task failed in is not trusted with another
                if why is None and not t.fresh and sum(not p.fresh for p in pending) > len(idle):
                    idle.append(ex)
                else:
                    ex.shutdown(wait=True)  # reaped now
    finally:
        for _, _, ex in running.values():  # interrupted (Ctrl-C): the workers got the signal too
            ex.shutdown(wait=False, cancel_futures=True)
        for ex in idle:
            ex.shutdown(wait=True)
    return failed
