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
