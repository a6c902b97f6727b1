"""tools/path_regret's kinematic paths and their true classes, on the `train` world's own obstacles."""

import math

import numpy as np

from firmware_sim.vehicle import Vehicle
from firmware_sim.world import OBSTACLE, load_world
from tools.path_regret import ends_in_view, path_points, spearman, true_classes


def test_a_straight_path_runs_along_the_heading_and_a_right_turn_bends_right():
    straight = np.zeros((1, 12), np.float32)
    n, e, h = path_points(straight, 10.0, 20.0, math.pi / 2, 0.5, math.radians(30), 0.6)  # facing east
    assert np.allclose(n, 10.0) and np.allclose(e, 20.0 + 0.5 * np.arange(1, 13)) and np.allclose(h, math.pi / 2)
    n, e, h = path_points(np.full((1, 12), 0.5, np.float32), 0.0, 0.0, math.pi / 2, 0.5, math.radians(30), 0.6)
    assert n[0, 3] < -0.5 and e[0, 3] > 1.0  # facing east, bearing right: 2 m on, south-east of the start
    n, e, h = path_points(np.ones((1, 12), np.float32), 0.0, 0.0, 0.0, 0.5, math.radians(30), 0.6)  # facing north, full right
    assert np.allclose(np.diff(h[0]), math.tan(math.radians(30)) * 0.5 / 0.6, atol=1e-5)  # a circle of radius 1.04 m
    assert e[0, 2] > 0.5 and np.all(np.hypot(n[0], e[0] - 0.6 / math.tan(math.radians(30))) < 1.3)


def test_a_path_into_an_obstacle_is_the_obstacle_class_from_the_contact_on():
    world = load_world("train")
    vehicle = Vehicle(world)
    def clear_south(o, m: float) -> bool:  # nothing within 1 m of the points 3 m to 3 + m m south of it
        return all(world.clearance_m(o.north_m - o.radius_m - 3.0 - d, o.east_m) > 1.0 for d in np.arange(0.0, m + 0.01, 0.25))

    ob = next(o for o in world.obstacles if world.contains(o.north_m, o.east_m, 10.0) and clear_south(o, 5.0))
    start = (ob.north_m - ob.radius_m - 3.0, ob.east_m)  # 3 m south of it
    toward, away = [path_points(np.zeros((1, 12), np.float32), *start, yaw, 0.33, math.radians(30), vehicle.p.wheelbase_m)
                    for yaw in (0.0, math.pi)]
    cls = true_classes(vehicle, *toward, OBSTACLE)[0]
    hit = np.flatnonzero(cls == OBSTACLE)
    assert hit.size and np.all(cls[hit[0]:] == OBSTACLE) and hit[0] >= 4  # the bumper reaches it after about 2 m
    cls_away = true_classes(vehicle, *away, OBSTACLE)[0]
    assert not (cls_away == OBSTACLE).any()  # driving away from it, over ground clear of obstacles


def test_spearman_is_one_for_the_same_order_shares_ranks_in_ties_and_is_nan_for_a_constant():
    a = np.array([0.1, 0.5, 0.3, 0.9])
    assert spearman(a, a * 2 + 1) == 1.0 and spearman(a, -a) == -1.0 and math.isnan(spearman(a, np.ones(4)))
    # tied costs share their mean rank: neither +1 nor -1 whichever order the ties come in
    assert spearman(np.array([3.0, 2.0, 1.0, 0.0]), np.array([0.0, 0.0, 0.0, 1.0])) == -spearman(np.arange(4.0), np.array([0.0, 0.0, 0.0, 1.0]))
    assert abs(spearman(np.arange(4.0), np.array([0.0, 0.0, 0.0, 1.0]))) < 0.8


def test_a_straight_path_ends_in_the_cameras_view_and_a_hard_turn_leaves_it():
    acts = np.stack([np.zeros(12), np.ones(12), -np.ones(12)]).astype(np.float32)
    for yaw in (0.0, 2.0):  # whichever way the vehicle faces
        n, e, _ = path_points(acts, 5.0, -3.0, yaw, 0.33, math.radians(30), 0.6)
        assert ends_in_view(n, e, 5.0, -3.0, yaw, 0.7, 45.0).tolist() == [True, False, False], yaw
