"""A disk cache for the rasters the emulator derives from a world and would otherwise rebuild
in every process it starts (the appearance and the orthophoto: seconds each, the same bytes
every time on one machine).

Entries are content-addressed: the key hashes what a raster is made from (the world's own
rasters and objects, the builder's parameters, the source of the modules that build it as they
were when the process imported them, the numpy and OpenCV versions and the CPU architecture), so
a change to any of them makes a new entry and an old one is not read by mistake. An entry is
written to a temporary file and renamed into place, so processes starting together (collection
or evaluation workers) share it safely. An entry that does not read back (cut off, corrupt,
other arrays) is rebuilt and rewritten, with a warning; a cache that cannot be written costs the
time, never the run. The folder is kept under a size budget: after each write the entries read
least recently are deleted until the rest fit (a read marks an entry used), and temporaries
that a killed process left behind are removed once they are an hour old.

    OFFROAD_CACHE_DIR=/path   where entries live (default: $XDG_CACHE_HOME/offroad or ~/.cache/offroad)
    OFFROAD_CACHE_DIR=off     no cache: build every time (also "", "0", "none")
    OFFROAD_CACHE_MAX_MB=N    the size budget in MB (default 2000; an entry is 65-170 MB)
"""

from __future__ import annotations

import hashlib
import os
import platform
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

ENV = "OFFROAD_CACHE_DIR"
OFF = ("", "off", "0", "none")
FORMAT = b"offroad-raster-cache 2"
MAX_MB_ENV = "OFFROAD_CACHE_MAX_MB"
DEFAULT_MAX_MB = 2000.0  # 11 to 30 entries: both worlds of a few code versions
STALE_TMP_S = 3600.0  # a temporary this old belongs to no live writer (one is written in seconds)


def cache_dir() -> Path | None:
    """The cache folder, or None where the cache is off (or there is no home to put it in)."""
    value = os.environ.get(ENV)
    if value is not None:
        return None if value.strip().lower() in OFF else Path(value).expanduser()
    base = os.environ.get("XDG_CACHE_HOME")
    if not base:
        try:
            base = str(Path.home() / ".cache")
        except RuntimeError:  # no HOME and no passwd entry (a container under an arbitrary uid)
            return None
    return Path(base) / "offroad"


def code_digest(*files: str) -> bytes | None:
    """A digest of source files, to be taken when their module is imported: the code a process
    runs, not what is on disk by the time it builds. None where a file cannot be read (the
    cache is then not used for what they build)."""
    h = hashlib.sha256()
    try:
        for f in files:
            h.update(Path(f).read_bytes())
    except OSError:
        return None
    return h.digest()


def key(*parts: bytes | str | np.ndarray) -> str:
    """A hex digest over the parts, in order (arrays by dtype, shape and bytes)."""
    h = hashlib.sha256(FORMAT)
    h.update(f"numpy {np.__version__} opencv {cv2.__version__} {platform.machine()}".encode())
    for p in parts:
        if isinstance(p, np.ndarray):
            h.update(f"{p.dtype.str}{p.shape}".encode())
            p = np.ascontiguousarray(p).tobytes()
        elif isinstance(p, str):
            p = p.encode()
        h.update(len(p).to_bytes(8, "little"))
        h.update(p)
    return h.hexdigest()


Layout = dict[str, tuple[str, tuple[int | None, ...]]]  # array name -> (dtype, shape; None: any length)


def cached_arrays(kind: str, digest: Callable[[], str | None], layout: Layout,
                  build: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays of `layout` stored under (kind, digest()), or build() stored there and returned.
    digest() is only taken where the cache is on; None from it means build without the cache."""
    folder = cache_dir()
    d = digest() if folder is not None else None
    if d is None:
        return build()
    path = folder / f"{kind}-{d[:32]}.npz"
    stored = _read(path, layout)
    if stored is not None:
        return stored
    arrays = build()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{kind}-", suffix=".npz", dir=folder)
        try:
            with os.fdopen(fd, "wb") as f:
                np.savez(f, **arrays)
            os.chmod(tmp, 0o644)  # mkstemp's 0600 would keep a shared cache folder to one user
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    except OSError as e:
        print(f"offroad cache: cannot write {path} ({e}); going on without it", file=sys.stderr)
        return arrays
    prune(folder, keep=path)
    return arrays


def max_bytes() -> float:
    """The folder's size budget in bytes: OFFROAD_CACHE_MAX_MB, or DEFAULT_MAX_MB where unset or not a size."""
    value = os.environ.get(MAX_MB_ENV)
    try:
        mb = float(value) if value is not None else DEFAULT_MAX_MB
    except ValueError:
        mb = -1.0
    if not mb >= 0:  # also NaN
        print(f"offroad cache: {MAX_MB_ENV}={value!r} is not a size in MB; using {DEFAULT_MAX_MB:g}", file=sys.stderr)
        mb = DEFAULT_MAX_MB
    return mb * 1e6


def prune(folder: Path, keep: Path | None = None, now_s: float | None = None) -> list[Path]:
    """Delete the least recently used entries until the folder fits max_bytes() (never `keep`,
    the entry just written), and temporaries older than STALE_TMP_S; returns what was deleted.
    Another process may be deleting too: a file already gone is not an error."""
    now_s = time.time() if now_s is None else now_s
    entries, removed = [], []
    try:
        listing = list(os.scandir(folder))
    except OSError:
        return removed
    for e in listing:
        try:
            st = e.stat(follow_symlinks=False)
        except OSError:
            continue
        if not e.is_file(follow_symlinks=False) or not e.name.endswith(".npz"):
            continue
        if e.name.startswith("."):
            if now_s - st.st_mtime > STALE_TMP_S:
                if _delete(Path(e.path)) == "deleted":
                    removed.append(Path(e.path))
            continue
        entries.append((st.st_mtime, st.st_size, Path(e.path)))
    budget = max_bytes()
    total = sum(size for _, size, _ in entries)
    for _, size, path in sorted(entries):  # oldest use first
        if total <= budget:
            break
        if keep is not None and path == keep:
            continue
        state = _delete(path)
        if state != "kept":  # another process pruning at the same time may have deleted it first: gone either way
            total -= size
        if state == "deleted":
            removed.append(path)
    return removed


def _delete(path: Path) -> str:
    """'deleted', 'absent' (already gone) or 'kept' (it could not be deleted)."""
    try:
        path.unlink()
    except FileNotFoundError:
        return "absent"
    except OSError as e:
        print(f"offroad cache: cannot delete {path} ({e})", file=sys.stderr)
        return "kept"
    return "deleted"


def _read(path: Path, layout: Layout) -> dict[str, np.ndarray] | None:
    try:
        os.utime(path)  # used now, before the (long) read: pruning deletes the least recently used entries first
    except FileNotFoundError:
        return None
    except OSError:
        pass  # a read-only cache (or another user's entry) still serves
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {name: z[name] for name in z.files}
    except FileNotFoundError:
        return None
    except Exception as e:  # cut off, corrupt or unreadable: rebuild it
        print(f"offroad cache: {path} does not read back ({e}); rebuilding it", file=sys.stderr)
        return None
    def fits(a: np.ndarray, dtype: str, shape: tuple[int | None, ...]) -> bool:
        return a.dtype == np.dtype(dtype) and a.ndim == len(shape) and all(w is None or n == w for n, w in zip(a.shape, shape))

    if set(arrays) != set(layout) or not all(fits(arrays[n], *layout[n]) for n in layout):
        found = {n: f"{a.dtype}{a.shape}" for n, a in arrays.items()}
        print(f"offroad cache: {path} holds {found}, not {layout}; rebuilding it", file=sys.stderr)
        return None
    return arrays
