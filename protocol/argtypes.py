"""Argument types for the command lines of every part: a count, a duration or a speed that makes
no sense is refused by argparse with the flag's name (exit 2) before any work starts."""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from pathlib import Path


def _number(text: str, kind: type):
    try:
        v = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite, not {text!r}")
    return v


def _ranged(kind: type, ok, must: str):
    """An argparse type: a finite `kind` for which ok(value) holds, else "must MUST"."""

    def parse(text: str):
        v = _number(text, kind)
        if not ok(v):
            raise argparse.ArgumentTypeError(f"must {must}, not {text!r}")
        return v

    return parse


positive_float = _ranged(float, lambda v: v > 0, "be more than 0")
non_negative_float = _ranged(float, lambda v: v >= 0, "not be negative")
positive_int = _ranged(int, lambda v: v >= 1, "be 1 or more")
non_negative_int = _ranged(int, lambda v: v >= 0, "not be negative")
fraction = _ranged(float, lambda v: 0 < v <= 1, "be in (0, 1]")  # a share that must not be none of it (a throttle)


def check_output_file(path: str, flag: str) -> None:
    """Raise ValueError, saying why, unless a file can be written at `path` (its folder is made):
    checked before the work whose result it will hold, not after."""
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{flag} {path}: is a folder, not a file")
    existing = next(a for a in (p.parent, *p.parent.parents) if a.exists() or a == Path(a.anchor or "."))
    if existing.exists() and not existing.is_dir():
        raise ValueError(f"{flag} {path}: {existing} is a file, so the folder cannot be made")
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"{flag} {path}: cannot make its folder ({e.strerror or e})") from None
    if p.exists() and not p.is_file():  # /dev/null and the like: opening a pipe to try it could block
        if not os.access(p, os.W_OK):
            raise ValueError(f"{flag} {path}: not writable")
        return
    # Tried, not asked of os.access: root passes os.access on a read-only mount or in /proc. The
    # folder too, where the file is: writers that replace a file make their new one beside it.
    try:
        fd, probe = tempfile.mkstemp(dir=p.parent, prefix=".offroad-write-test-")
        os.close(fd)
        os.unlink(probe)
        if p.exists():
            open(p, "ab").close()  # appends nothing: the file is left as it was
    except OSError as e:
        raise ValueError(f"{flag} {path}: not writable ({e.strerror or e})") from None
