"""A disk cache for the rasters the emulator derives from a world and would otherwise rebuild
in every process it starts (the appearance and the orthophoto: seconds each, the same bytes
every time).

Entries are content-addressed: the key hashes what a raster is made from (the world's own
rasters and objects, the builder's parameters, the source of the modules that build it, the
numpy and OpenCV versions), so a change to any of them makes a new entry and an old one is never
read by mistake. An entry is written to a temporary file and renamed into place, so processes
starting together (collection or evaluation workers) share it safely. An entry that does not
read back (cut off, corrupt, other arrays) is rebuilt and rewritten, with a warning.

    OFFROAD_CACHE_DIR=/path   where entries live (default: $XDG_CACHE_HOME/offroad or ~/.cache/offroad)
    OFFROAD_CACHE_DIR=off     no cache: build every time
"""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

ENV = "OFFROAD_CACHE_DIR"
FORMAT = b"offroad-raster-cache 1"


def cache_dir() -> Path | None:
    """The cache folder, or None where the cache is off."""
    value = os.environ.get(ENV)
    if value is not None:
        return None if value.strip().lower() in ("", "off", "0", "none") else Path(value)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "offroad"


def key(*parts: bytes | str | np.ndarray) -> str:
    """A hex digest over the parts, in order (arrays by dtype, shape and bytes)."""
    h = hashlib.sha256(FORMAT)
    h.update(f"numpy {np.__version__} opencv {cv2.__version__}".encode())
    for p in parts:
        if isinstance(p, np.ndarray):
            h.update(f"{p.dtype.str}{p.shape}".encode())
            p = np.ascontiguousarray(p).tobytes()
        elif isinstance(p, str):
            p = p.encode()
        h.update(len(p).to_bytes(8, "little"))
        h.update(p)
    return h.hexdigest()


def source_of(*modules: str) -> bytes:
    """The source text of the named modules (their builders' code goes into a key)."""
    out = b""
    for name in modules:
        out += Path(sys.modules[name].__file__).read_bytes()
    return out


def cached_arrays(kind: str, digest: str, names: tuple[str, ...], build: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays `names` stored under (kind, digest), or build() stored there and returned."""
    folder = cache_dir()
    if folder is None:
        return build()
    path = folder / f"{kind}-{digest[:32]}.npz"
    if path.exists():
        stored = _read(path)
        if stored is not None and set(stored) == set(names):
            return stored
        if stored is not None:
            print(f"offroad cache: {path} holds {sorted(stored)}, not {sorted(names)}; rebuilding it", file=sys.stderr)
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
    except OSError as e:  # a read-only or full disk costs the time, not the run
        print(f"offroad cache: cannot write {path} ({e}); going on without it", file=sys.stderr)
    return arrays


def _read(path: Path) -> dict[str, np.ndarray] | None:
    try:
        with np.load(path, allow_pickle=False) as z:
            return {name: z[name] for name in z.files}
    except Exception as e:  # a cut-off or corrupt entry: rebuild it
        print(f"offroad cache: {path} does not read back ({e}); rebuilding it", file=sys.stderr)
        return None
