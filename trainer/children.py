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
import traceback
from collections.abc import Callable, Sequence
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


class RemoteTraceback(Exception):
    """The traceback of an error raised in a worker process, as text (its cause, when re-raised here)."""

    def __str__(self) -> str:
        return "\n" + self.args[0]


def _run_part(fn: Callable, args: tuple, conn) -> None:
    """A worker's whole life: watch the parent, run its part, send back the result or the error."""
    stop_with_parent()
    try:
        msg = ("ok", fn(*args))
    except BaseException as e:  # noqa: BLE001 - sent to the parent, which raises it
        msg = ("error", e, traceback.format_exc())
    try:
        conn.send(msg)
    except Exception as e:  # an unpicklable result or error: its text, not nothing
        conn.send(("error", RuntimeError(f"a worker's {msg[0]} could not be sent back: {e}"), msg[-1] if msg[0] == "error" else ""))
    conn.close()


def run_parts(ctx, fn: Callable, calls: Sequence[tuple], progress: queue.Queue, on_progress: Callable[[int], object]) -> list:
    """fn(*args) for each of `calls`, each in a worker process of its own (children that end with
    this one), while what the workers put on `progress` (a manager's queue) goes to on_progress;
    the results in the order of `calls`. The first part to fail ends them all, with its error (a
    worker killed outright: WorkerDied). Each worker's exit is watched here, on its own sentinel:
    a Pool waits for a killed worker's lost part for ever, and Python's ProcessPoolExecutor
    misses a worker killed while it starts (it watches only the workers it had when last woken)."""
    procs, conns = [], []
    try:
        for args in calls:
            recv, send = ctx.Pipe(duplex=False)
            p = ctx.Process(target=_run_part, args=(fn, args, send))
            p.start()
            send.close()  # the worker holds the only sending end: its death reads as EOF here
            procs.append(p)
            conns.append(recv)
        results: list = [None] * len(calls)
        pending = set(range(len(calls)))
        while pending:
            multiprocessing.connection.wait([conns[i] for i in pending] + [procs[i].sentinel for i in pending], timeout=0.5)
            for i in sorted(pending):
                if conns[i].poll():  # (a result sent just before the worker exited is still read)
                    try:
                        msg = conns[i].recv()
                    except EOFError:
                        raise WorkerDied(f"a worker process died (exit code {procs[i].exitcode})") from None
                elif procs[i].exitcode is not None:
                    raise WorkerDied(f"a worker process died (exit code {procs[i].exitcode})")
                else:
                    continue
                if msg[0] == "error":
                    raise msg[1] from RemoteTraceback(msg[2])
                results[i] = msg[1]
                pending.discard(i)
            _drain(progress, on_progress)
        _drain(progress, on_progress)  # (each put is done before its worker sends its result)
        for p in procs:
            p.join(10)
            if p.exitcode is None:  # its result is in: a worker stuck in its exit is not waited for
                p.terminate()
                p.join(5)
    except BaseException:
        for p in procs:  # the others stop now: a failed part, Ctrl-C, a progress queue gone
            if p.exitcode is None:
                p.terminate()
        for p in procs:
            p.join(5)
        raise
    finally:
        for c in conns:
            c.close()
    return results


def _drain(progress: queue.Queue, on_progress: Callable[[int], object]) -> None:
    while True:
        try:
            item = progress.get_nowait()
        except queue.Empty:
            return
        on_progress(item)
