"""The disk cache of the emulator's world rasters (firmware_sim/cache.py): what it reads back is
what a fresh build gives, a changed world is a new entry, a corrupt entry is rebuilt, and the
cache can be turned off."""

from __future__ import annotations

import dataclasses

import numpy as np

from firmware_sim.appearance import build_appearance, cached_appearance
from firmware_sim.survey import build_ortho, cached_ortho
from firmware_sim.world import Obstacle, world_from_spec

SPEC = {
    "name": "cached", "size_north_m": 32, "size_east_m": 32, "resolution_m": 0.1, "layout_seed": 5,
    "terrain": {"patch_scale_m": 6.0, "smooth_fraction": 0.3, "rough_fraction": 0.2},
    "landmarks": 0,
}


def small_world(**changes):
    w = world_from_spec(SPEC)
    obstacles = [Obstacle("tree", 3.0, 2.0, 0.3, 6.0, 2.0), Obstacle("bush", -4.0, 1.0, 0.5, 0.8), Obstacle("boulder", 5.0, -6.0, 0.6, 0.9)]
    return dataclasses.replace(w, **({"obstacles": obstacles} | changes))


def same_appearance(a, b) -> bool:
    rasters = ("detail_amp", "detail", "grass", "leaf", "bark", "stone")
    return (len(a.ground) == len(b.ground) and all(np.array_equal(x, y) for x, y in zip(a.ground, b.ground))
            and all(np.array_equal(getattr(a, n), getattr(b, n)) for n in rasters)
            and a.looks == b.looks and a.sun == b.sun and (a.res_m, a.north_min_m, a.east_min_m) == (b.res_m, b.north_min_m, b.east_min_m))


def test_what_it_reads_back_is_what_a_build_gives(tmp_path, monkeypatch):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(tmp_path))
    w = small_world()
    built = cached_appearance(w)
    (entry,) = tmp_path.glob("appearance-*.npz")
    read = cached_appearance(w)
    fresh = build_appearance(w)
    assert len(fresh.looks) == 3 and same_appearance(built, fresh) and same_appearance(read, fresh)
    o, ref = cached_ortho(w), build_ortho(w, fresh)
    (ortho_entry,) = tmp_path.glob("ortho-*.npz")
    o = cached_ortho(w)  # from the entry
    assert np.array_equal(o.rgb, ref.rgb) and np.array_equal(o.half, ref.half)
    assert (o.res_m, o.north_min_m, o.east_min_m) == (ref.res_m, ref.north_min_m, ref.east_min_m)
    # another obstacle is another world: its own entry, its own looks
    moved = small_world(obstacles=[Obstacle("tree", 3.5, 2.0, 0.3, 6.0, 2.0)])
    other = cached_appearance(moved)
    assert len(list(tmp_path.glob("appearance-*.npz"))) == 2 and len(other.looks) == 1
    assert same_appearance(other, build_appearance(moved))


def test_a_corrupt_entry_is_rebuilt_with_a_warning(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", str(tmp_path))
    w = small_world()
    cached_appearance(w)
    (entry,) = tmp_path.glob("appearance-*.npz")
    good = entry.read_bytes()
    entry.write_bytes(good[: len(good) // 3])  # cut off mid-write
    capsys.readouterr()
    again = cached_appearance(w)
    assert "does not read back" in capsys.readouterr().err
    assert same_appearance(again, build_appearance(w))
    assert entry.read_bytes() == good  # rewritten whole
    np.savez(entry, detail=np.zeros(3))  # readable, but not an appearance
    again = cached_appearance(w)
    assert "rebuilding it" in capsys.readouterr().err and same_appearance(again, build_appearance(w))


def test_off_builds_every_time_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("OFFROAD_CACHE_DIR", "off")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("HOME", str(tmp_path))
    w = small_world()
    assert same_appearance(cached_appearance(w), build_appearance(w))
    assert list(tmp_path.rglob("*.npz")) == []
