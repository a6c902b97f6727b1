import json
import math

import numpy as np
import pytest

from firmware_sim.world import OBSTACLE, WorldError, load_world, world_from_spec


def test_named_worlds_are_deterministic_and_differ():
    a, b = load_world("train"), load_world("test")
    spec = json.loads(json.dumps(a.spec))
    again = world_from_spec({**spec, "name": "train-copy"})
    assert np.array_equal(a.terrain, again.terrain)
    assert not np.array_equal(a.terrain, b.terrain)
    # The paper's test world has less tree cover.
    assert b.canopy.mean() < a.canopy.mean()


def test_world_has_every_class_grass_canopy_obstacles_and_landmarks():
    w = load_world("train")
    fr = w.class_fractions()
    assert all(fr[c] > 0.1 for c in ("smooth", "medium", "rough")) and fr["obstacle"] > 0
    assert 0.03 < w.grass.mean() < 0.4 and 0.03 < w.canopy.mean() < 0.4
    kinds = {o.kind for o in w.obstacles}
    assert kinds == {"tree", "bush", "boulder"}
    assert len(w.landmarks) >= 4


def test_obstacles_are_obstacle_class_and_free_poses_are_free():
    w = load_world("test")
    o = w.obstacles[0]
    assert w.terrain_at(o.north_m, o.east_m) == OBSTACLE
    rng = np.random.default_rng(0)
    for _ in range(50):
        n, e, yaw = w.sample_free_pose(rng)
        assert w.clearance_m(n, e) >= 2.0 and -math.pi <= yaw <= math.pi


def test_world_file_errors(tmp_path):
    with pytest.raises(WorldError, match="unknown world"):
        load_world("moon")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(WorldError, match="cannot read"):
        load_world(str(bad))
    small = tmp_path / "small.json"
    small.write_text(json.dumps({"size_north_m": 5, "size_east_m": 5}))
    with pytest.raises(WorldError, match="between"):
        load_world(str(small))


def test_custom_world_file(tmp_path):
    spec = {"name": "tiny", "size_north_m": 40, "size_east_m": 30, "layout_seed": 5, "scatter": {"boulders": 5}}
    p = tmp_path / "tiny.json"
    p.write_text(json.dumps(spec))
    w = load_world(str(p))
    assert w.terrain.shape == (400, 300) and w.name == "tiny"


def test_woods_have_trails_through_them_and_undergrowth_under_the_crowns():
    # No smooth patches of its own, so the smooth cells of the world without woods are its trails.
    spec = {"name": "woods", "size_north_m": 60, "size_east_m": 60, "layout_seed": 3,
            "terrain": {"smooth_fraction": 0.0, "rough_fraction": 0.2},
            "trails": {"count": 3, "width_m": [3.0, 3.0]},
            "grass": {"count": 2, "radius_m": [6, 8], "boulders": [2, 2]},
            "forests": {"count": 2, "radius_m": [12, 15], "trees": [40, 50], "undergrowth": [4, 4]}}
    trail = world_from_spec({**spec, "grass": {}, "forests": {}}).terrain == 0
    w = world_from_spec(spec)
    cut = trail & w.canopy & (w.terrain != OBSTACLE)
    assert cut.sum() > 1000  # a trail runs under the crowns (0.1 m cells)
    assert (w.terrain[cut] == 0).all()  # and stays smooth there
    assert all(w.contains(o.north_m, o.east_m, 1.0) for o in w.obstacles)  # none in the fence
    trees = [o for o in w.obstacles if o.kind == "tree"]  # all in the woods: no scatter here
    assert len(trees) > 40 and not any(trail[w.cell(o.north_m, o.east_m)] for o in trees)
    hidden_above = [o for o in w.obstacles if o.kind != "tree" and w.under_canopy(o.north_m, o.east_m)]
    in_grass = [o for o in w.obstacles if o.kind == "boulder" and w.in_grass(o.north_m, o.east_m)]
    assert len(hidden_above) >= 4 and len(in_grass) >= 2
    # Without the optional keys a wood is trees only and a stand is grass only.
    woods = {k: v for k, v in spec["forests"].items() if k != "undergrowth"}
    plain = world_from_spec({**spec, "grass": {"count": 2, "radius_m": [6, 8]}, "forests": woods})
    assert {o.kind for o in plain.obstacles} == {"tree"}
    for part, bad in (("forests", {**woods, "undergrowth": 3}), ("forests", {**woods, "undergrowth": [True, 2]}),
                      ("grass", {"count": 0, "boulders": [2, 1]}), ("grass", {"count": 1, "boulders": [0, 10**9]})):
        key = "undergrowth" if part == "forests" else "boulders"
        with pytest.raises(WorldError, match=rf"{part}.{key} must be \[min, max\]"):
            world_from_spec({**spec, part: bad})


def test_named_worlds_are_divided_into_grass_and_woods():
    train, test = load_world("train"), load_world("test")
    for w in (train, test):
        hidden_above = sum(1 for o in w.obstacles if o.kind != "tree" and w.under_canopy(o.north_m, o.east_m))
        assert w.grass.mean() > 0.15 and hidden_above >= 15
    assert train.canopy.mean() > 0.2 and 0.4 < test.canopy.mean() / train.canopy.mean() < 0.6


def test_a_woods_floor_is_medium_unless_the_world_keeps_it_open():
    """Under the crowns smooth ground becomes medium (woodland floor), off the trails; with
    forests.floor "open" the crowns close over the ground's own classes."""
    spec = {"name": "woods", "size_north_m": 60, "size_east_m": 60, "layout_seed": 3,
            "terrain": {"smooth_fraction": 0.6, "rough_fraction": 0.1},
            "forests": {"count": 2, "radius_m": [12, 15], "trees": [40, 50]}}
    medium = world_from_spec(spec)
    open_floor = world_from_spec({**spec, "forests": {**spec["forests"], "floor": "open"}})
    assert (medium.canopy == open_floor.canopy).all()  # the same woods, only their floor differs
    under = medium.canopy & (medium.terrain != OBSTACLE)
    assert (medium.terrain[under] == 0).mean() < 0.2 < 0.5 < (open_floor.terrain[under] == 0).mean()
    assert (medium.terrain[~medium.canopy] == open_floor.terrain[~medium.canopy]).all()
    with pytest.raises(WorldError, match="forests.floor"):
        world_from_spec({**spec, "forests": {**spec["forests"], "floor": "moss"}})
