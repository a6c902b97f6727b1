"""Worker processes that end with the process that started them. A run killed outright (kill -9,
the OOM killer) runs no cleanup of its own, and its workers would go on: a collection still
writing drives into the folder a rerun has just emptied to start again, a training still writing
the checkpoints a rerun resumes from. Each worker (a pool's initializer, a task's first step)
watches its parent instead and exits when it goes."""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import threading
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
