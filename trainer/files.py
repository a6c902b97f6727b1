"""Outputs written whole or not at all (checkpoints, labels, the dataset's index), and a run's
checkpoints set aside for one that starts anew."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import BinaryIO

from onboard.recorder.drivelog import atomic_write as write_whole


def atomic_write(path: Path, write: Callable[[BinaryIO], object]) -> None:
    """onboard.recorder.drivelog.atomic_write, fsynced, into a folder made if missing: a kill at
    any instant leaves the old file or the new one, and torchrun's ranks building one index at
    once each rename a whole file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_whole(path, write, fsync=True)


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
