"""The disk cache of the emulator's world rasters (firmware_sim/cache.py): a second process reads
what the first built (and builds nothing), every input of the rasters is in the key, a corrupt or
foreign entry is rebuilt, a cache that cannot be written costs nothing but time, and it can be
turned off."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from firmware_sim import appearance as appearance_module
from firmware_sim import survey as survey_module
from firmware_sim.appearance import Sun, appearance_digest, build_appearance, cached_appearance, world_digest
from firmware_sim.survey import build_ortho, cached_ortho
from firmware_sim.world import Landmark, Obstacle, world_from_spec

SPEC = {
    "name": "cached", "size_north_m": 32, "size_east_m": 32, "resolution_m": 0.1, "layout_seed": 5,
    "terrain": {"patch_scale_m": 6.0, "smooth_fraction": 0.3, "rough_fraction": 0.2},
    "landmarks": 0,
}
RASTERS = ("detail_amp", "detail", "grass", "leaf", "bark", "stone")


def small_world(**changes):
    w = world_from_spec(SPEC)
    obstacles = [Obstacle("tree", 3.0, 2.0, 0.3, 6.0, 2.0), Obstacle("bush", -4.0, 1.0, 0.5, 0.8), Obstacle("boulder", 5.0, -6.0, 0.6, 0.9)]
    return dataclasses.replace(w, **({"obstacles": obstacles} | changes))


def identical(x: np.ndarray, y: np.ndarray) -> bool:
    return x.dtype == y.dtype and x.shape == y.shape and np.array_equal(x, y)


def same_appearance(a, b) -> bool:
    return (len(a.ground) == len(b.ground) and all(identical(x, y) for x, y in zip(a.ground, b.ground))
            and all(identical(getattr(a, n), getattr(b, n)) for n in RASTERS)
            and a.looks == b.looks and a.sun == b.sun and (a.res_m, a.north_min_m, a.east_min_m) == (b.res_m, b.north_min_m, b.east_min_m))


def same_ortho(o, r) -> bool:
    return identical(o.rgb, r.rgb) and identical(o.half, r.half) and (o.res_m, o.north_min_m, o.east_min_m) == (r.res_m, r.north_min_m, r.east_min_m)


def no_building(monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("built, though the cache holds it")

    monkeypatch.setattr(appearance_module, "build_appearance", refuse)
    monkeypatch.setattr(survey_module, "build_ortho", refuse)


def test_a_second_reader_gets_what_the_first_built(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(tmp_path))
    w = small_world()
    fresh = build_appearance(w)
    ref = build_ortho(w, fresh)
    assert len(fresh.looks) == 3
    assert same_appearance(cached_appearance(w), fresh) and same_ortho(cached_ortho(w), ref)  # built and stored
    assert len(list(tmp_path.glob("appearance-*.npz"))) == 1 and len(list(tmp_path.glob("ortho-*.npz"))) == 1
    capsys.readouterr()
    no_building(monkeypatch)
    assert same_appearance(cached_appearance(w), fresh) and same_ortho(cached_ortho(w), ref)  # read back
    assert capsys.readouterr().err == ""
    with pytest.raises(AssertionError, match="built"):  # another world is not in it
        cached_appearance(small_world(obstacles=[Obstacle("tree", 3.5, 2.0, 0.3, 6.0, 2.0)]))


def test_every_input_of_the_rasters_is_in_the_key():
    w = small_world()
    base = world_digest(w)

    def flipped(a: np.ndarray) -> np.ndarray:
        b = a.copy()
        b[10, 10] = not b[10, 10] if b.dtype == bool else (b[10, 10] + 1) % 3
        return b

    others = [small_world(terrain=flipped(w.terrain)), small_world(grass=flipped(w.grass)), small_world(canopy=flipped(w.canopy)),
              small_world(obstacles=w.obstacles[:2]), small_world(landmarks=[Landmark("L1", 1.0, 2.0)]),
              small_world(spec=w.spec | {"layout_seed": 6}), small_world(north_min_m=w.north_min_m + 1.0),
              small_world(resolution_m=0.11)]
    digests = [world_digest(o) for o in others]
    assert base not in digests and len(set(digests)) == len(digests)
    assert world_digest(small_world()) == base  # and only those
    app = appearance_digest(w, 0.05, Sun())
    assert app != appearance_digest(w, 0.06, Sun()) and app != appearance_digest(w, 0.05, Sun(azimuth_deg=150.0))


def test_a_corrupt_or_foreign_entry_is_rebuilt_with_a_warning(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(tmp_path))
    w = small_world()
    fresh = build_appearance(w)
    cached_appearance(w)
    (entry,) = tmp_path.glob("appearance-*.npz")
    good = entry.read_bytes()
    entry.write_bytes(good[: len(good) // 3])  # cut off mid-write
    capsys.readouterr()
    assert same_appearance(cached_appearance(w), fresh)
    assert "does not read back" in capsys.readouterr().err
    assert entry.read_bytes() == good  # rewritten whole
    with np.load(entry) as z:
        arrays = {n: z[n] for n in z.files}
    for bad in ({"detail": np.zeros(3)}, arrays | {"looks": arrays["looks"][:, :9]}, arrays | {"detail": arrays["detail"].astype(np.float64)}):
        np.savez(entry, **bad)  # readable, but not this appearance
        assert same_appearance(cached_appearance(w), fresh)
        assert "rebuilding it" in capsys.readouterr().err
        assert entry.read_bytes() == good


def test_a_cache_that_cannot_be_written_costs_only_time(tmp_path, monkeypatch, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(blocker / "cache"))
    w = small_world()
    assert same_appearance(cached_appearance(w), build_appearance(w))
    assert "cannot write" in capsys.readouterr().err


def test_off_builds_every_time_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", "off")
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.chdir(tmp_path)
    w = small_world()
    fresh = build_appearance(w)
    assert same_appearance(cached_appearance(w), fresh) and same_ortho(cached_ortho(w), build_ortho(w, fresh))
    assert list(tmp_path.rglob("*")) == []


def test_the_folder_is_kept_under_its_budget_least_recently_used_first(tmp_path, monkeypatch, capsys):
    import os

    from firmware_sim.cache import STALE_TMP_S, cached_arrays, prune

    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(tmp_path))
    layout = {"a": ("float64", (None,))}
    big = {"a": np.zeros(50_000)}  # 400 kB an entry
    for i, name in enumerate(("c-oldest", "a-used", "b-newer")):  # name order is not the order of use
        cached_arrays("t", lambda n=name: n, layout, lambda: big)
        os.utime(tmp_path / f"t-{name}.npz", (1000.0 + i, 1000.0 + i))  # written in this order, long ago
    cached_arrays("t", lambda: "a-used", layout, lambda: pytest.fail("built, though the cache holds it"))  # read: used now
    stale, fresh = tmp_path / ".t-killed.npz", tmp_path / ".t-writing.npz"
    for f, age_s in ((stale, STALE_TMP_S + 60), (fresh, 10)):
        f.write_bytes(b"partial")
        os.utime(f, (os.path.getmtime(tmp_path / "t-a-used.npz") - age_s,) * 2)
    monkeypatch.setenv("OFFROAD_CACHE_MAX_MB", "1.0")  # room for two entries
    cached_arrays("t", lambda: "new", layout, lambda: big)
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == [".t-writing.npz", "t-a-used.npz", "t-new.npz"], left  # the two least recently used went, and the dead temporary
    monkeypatch.setenv("OFFROAD_CACHE_MAX_MB", "0")
    assert prune(tmp_path, keep=tmp_path / "t-new.npz") == [tmp_path / "t-a-used.npz"]  # never the entry just written
    monkeypatch.setenv("OFFROAD_CACHE_MAX_MB", "lots")
    assert prune(tmp_path) == [] and "not a size in MB" in capsys.readouterr().err
