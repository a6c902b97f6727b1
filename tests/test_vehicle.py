import math

from firmware_sim.vehicle import Actuation, Vehicle, VehicleParams
from firmware_sim.world import world_from_spec

OPEN = world_from_spec({"name": "open", "size_north_m": 60, "size_east_m": 60, "layout_seed": 1})


def drive(v, act, seconds):
    for _ in range(int(seconds * 240)):
        v.step(1 / 240, act)


def test_right_steering_turns_clockwise_from_north():
    v = Vehicle(OPEN)
    v.reset(0, 0, 0)
    drive(v, Actuation(steer=1.0, throttle=1.0, brake=False), 1.0)
    assert v.s.yaw_rad > 0.3 and v.s.east_m > 0  # yaw grows (clockwise), the car moves east
    assert abs(v.s.steer_rad - math.radians(30)) < 1e-9


def test_servo_is_rate_limited_and_speed_settles_at_cruise():
    p = VehicleParams(cruise_speed_mps=2.5)
    v = Vehicle(OPEN, p)
    v.reset(0, 0, 0)
    v.step(1 / 240, Actuation(steer=1.0, throttle=1.0, brake=False))
    assert abs(v.s.steer_rad - p.steer_rate_rad_s / 240) < 1e-9
    drive(v, Actuation(steer=0.0, throttle=1.0, brake=False), 4.0)
    assert abs(v.s.speed_mps - 2.5) < 0.05


def test_brake_stops_within_distance():
    v = Vehicle(OPEN)
    v.reset(0, 0, 0)
    drive(v, Actuation(throttle=1.0, brake=False), 3.0)
    n0 = v.s.north_m
    drive(v, Actuation(brake=True), 1.0)
    assert v.s.speed_mps == 0.0 and v.s.north_m - n0 < 2.0**2 / (2 * 5.0) + 0.02


def test_collision_with_an_obstacle_stops_and_reports():
    w = world_from_spec({"name": "rock", "size_north_m": 40, "size_east_m": 40, "layout_seed": 3, "scatter": {"boulders": 20}})
    o = w.obstacles[0]
    v = Vehicle(w)
    v.reset(o.north_m - 4.0, o.east_m, 0.0)  # facing the rock from 4 m south
    if v.collision(v.s.north_m, v.s.east_m, 0.0) is not None:
        return
    drive(v, Actuation(throttle=1.0, brake=False), 5.0)
    assert v.s.collided and v.s.speed_mps == 0.0 and v.s.collided_with >= 0
    assert v.s.north_m < o.north_m
