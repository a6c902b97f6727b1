"""Outputs written whole or not at all (checkpoints, labels, the dataset's index), and a run's
checkpoints set aside for one that starts anew."""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import BinaryIO


def atomic_write(path: Path, write: Callable[[BinaryIO], object]) -> None:
    """Write via a temporary file of its own in the same directory, fsync, rename: a kill at any
    instant leaves the old file or the new one, never a partial one, and two processes writing
    the same file at once (torchrun's ranks building one index) each rename a whole file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes it private; these are ordinary outputs
        os.replace(tmp, path)
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)  # a full disk leaves no half-written temporary behind
        raise


def set_aside_checkpoints(run_dir: str | Path, after_step: int | None = None, also: Sequence[Path] = ()) -> Path | None:
    """A run started anew in a folder that holds another run's checkpoints (--no-auto-resume, or
    a reproduce stage done again on new data): they go to checkpoints.replaced-<time>/, kept, so
    that resuming, pruning and `export --checkpoint last` see this run's only (the other's newer
    steps would win by name). With `after_step` (a run resumed from an older checkpoint) only the
    regular checkpoints of later steps go, and the files in `also` (a best.pt of a later step:
    this module reads no checkpoint). Returns where they went (None: there were none)."""
    d = Path(run_dir) / "checkpoints"
    if not d.is_dir():
        return None
    if after_step is None:
        moving = list(d.iterdir())
    else:
        moving = [p for p in d.glob("step_*.pt") if p.stem.removeprefix("step_").isdigit()
                  and int(p.stem.removeprefix("step_")) > after_step] + [Path(p) for p in also if Path(p).exists()]
    if not moving:
        return None
    aside = d.with_name(f"checkpoints.replaced-{time.strftime('%Y%m%d-%H%M%S')}")
    n = 1
    while aside.exists():
        n += 1
        aside = d.with_name(f"checkpoints.replaced-{time.strftime('%Y%m%d-%H%M%S')}-{n}")
    if after_step is None:
        d.rename(aside)
    else:
        aside.mkdir()
        for p in moving:
            p.rename(aside / p.name)
    return aside
