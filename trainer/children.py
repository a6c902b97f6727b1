"""Worker processes that end with the process that started them. A run killed outright (kill -9,
the OOM killer) runs no cleanup of its own, and its workers would go on: a collection still
writing drives into the folder a rerun has just emptied to start again, a training still writing
the checkpoints a rerun resumes from. Each worker (a pool's initializer, a task's first step)
watches its parent instead and exits when it goes."""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import queue
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.managers import SyncManager

EXIT_PARENT_GONE = 70  # EX_SOFTWARE: this process ended because the one that started it did


def stop_with_parent() -> None:
    """In a multiprocessing child (spawn or fork): exit as soon as the parent ends. Nothing is
    lost by it: drive logs are read back to their last whole record, and checkpoints are written
    whole or not at all."""
    parent = multiprocessing.parent_process()
    if parent is None:  # the main process: nothing to watch
        return

    def watch() -> None:
        multiprocessing.connection.wait([parent.sentinel])
        os._exit(EXIT_PARENT_GONE)

    threading.Thread(target=watch, name="stop-with-parent", daemon=True).start()


def manager(ctx) -> SyncManager:
    """A started multiprocessing manager (for a progress queue) whose server process also ends
    with this one; use it as ctx.Manager() is used (`with manager(ctx) as m:`)."""
    m = SyncManager(ctx=ctx)
    m.start(stop_with_parent)
    return m


class WorkerDied(RuntimeError):
    """A worker process ended without its result (killed outright: the OOM killer, kill -9)."""


def run_parts(ctx, fn: Callable, calls: Sequence[tuple], progress: queue.Queue, on_progress: Callable[[int], object]) -> list:
    """fn(*args) for each of `calls`, each in a worker process of its own (children that end with
    this one), while what the workers put on `progress` (a manager's queue) goes to on_progress;
    the results in the order of `calls`. The first part to fail ends them all, with its error (a
    worker killed outright: WorkerDied). An executor, not a Pool: a Pool would wait for a killed
    worker's lost part for ever."""
    pool = ProcessPoolExecutor(len(calls), mp_context=ctx, initializer=stop_with_parent)
    try:
        parts = [pool.submit(fn, *args) for args in calls]
        while not all(f.done() for f in parts) or not progress.empty():
            if any(f.done() and f.exception() is not None for f in parts):
                break  # no need to wait for the others' episodes
            try:
                on_progress(progress.get(timeout=0.5))
            except queue.Empty:
                pass
        # the first failure, not a wait on a part still running before it in the list
        failed = next((f.exception() for f in parts if f.done() and f.exception() is not None), None)
        if isinstance(failed, BrokenProcessPool):
            raise WorkerDied(f"a worker process died ({failed})") from None
        if failed is not None:
            raise failed
        results = [f.result() for f in parts]
    except BaseException:
        # The others stop now (a failed part, Ctrl-C, a progress queue gone). Python 3.14's
        # executor ends its running workers itself; before it there is no public way, so its
        # processes are terminated, found in its private table of them.
        if hasattr(pool, "terminate_workers"):
            pool.terminate_workers()
            raise
        workers = list(getattr(pool, "_processes", {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for w in workers:
            w.terminate()
        raise
    pool.shutdown()
    return results
