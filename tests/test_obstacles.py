import math

import numpy as np
import pytest

from onboard.obstacles import StopConfig, VehicleGeometry, obstacle_ahead, obstacle_distance
from protocol.dialect import mavlink
from protocol.peripheral import LidarScan

G, C = VehicleGeometry(), StopConfig()


def scan_with(points_body):
    """A 270-degree scan whose only returns are the given (x, y) points of the vehicle frame."""
    n = 1081
    amin, inc = -math.radians(135), math.radians(270) / (n - 1)
    r = np.full(n, np.inf, np.float32)
    for x, y in points_body:
        lx, ly = x - G.lidar_forward_m, y
        k = int(round((math.atan2(ly, lx) - amin) / inc))
        r[k] = math.hypot(lx, ly)
    return LidarScan(0, 0, 0, amin, inc, 0.1, 30.0, r)


def test_obstacle_straight_ahead_stops_and_one_beside_does_not():
    assert obstacle_ahead(scan_with([(G.front_reach_m + 0.8, 0.0)]), 0.0, G, C) is not None
    assert obstacle_ahead(scan_with([(G.front_reach_m + 2.0, 0.0)]), 0.0, G, C) is None  # beyond stop distance
    assert obstacle_ahead(scan_with([(G.front_reach_m + 0.5, 1.0)]), 0.0, G, C) is None  # beside the corridor


def test_the_path_follows_the_steering():
    # An obstacle ahead-right is in the way when turning right, not when turning hard left.
    pt = [(G.front_reach_m + 0.6, 0.45)]
    assert obstacle_ahead(scan_with(pt), 0.6, G, C) is not None
    assert obstacle_ahead(scan_with(pt), -1.0, G, C) is None


def test_obstacle_distance_message():
    m = obstacle_distance(scan_with([(3.0, 0.0)]), 123)
    buf = m.pack(mavlink.MAVLink(None, 1, 191))
    out = mavlink.MAVLink(None, 0, 0).decode(bytearray(buf))
    d = list(out.distances)
    assert len(d) == 72 and out.frame == mavlink.MAV_FRAME_BODY_FRD
    assert abs(out.angle_offset - (-135 + out.increment_f / 2)) < 1e-3  # element 0's direction: its sector's centre
    k = int(np.argmin(d))
    assert 35 <= k <= 36 and abs(d[k] - (3.0 - G.lidar_forward_m) * 100) < 2
    assert sorted(set(d))[-1] == out.max_distance + 1  # empty sectors say "no obstacle"
    # A return's bearing read back as a receiver reads it (angle_offset + k * increment) is within
    # half a sector of the return's own, on either side and straight ahead.
    for bearing_deg in (-100.0, -20.0, 0.0, 33.0, 120.0):
        r = 2.0
        lx, ly = r * math.cos(math.radians(bearing_deg)), r * math.sin(math.radians(bearing_deg))
        out = mavlink.MAVLink(None, 0, 0).decode(bytearray(obstacle_distance(scan_with([(lx + G.lidar_forward_m, ly)]), 0)
                                                           .pack(mavlink.MAVLink(None, 1, 191))))
        k = int(np.argmin(list(out.distances)))
        assert abs(out.angle_offset + k * out.increment_f - bearing_deg) <= out.increment_f / 2 + 0.13, bearing_deg


def board_brakes_for(points_body, stop_m: float) -> bool:
    """Whether the emulated board's proximity stop brakes, driving straight, for a forwarded scan
    with these returns."""
    from firmware_sim.board.firmware import Board
    from firmware_sim.board.params import BoardParams
    from firmware_sim.vehicle import VehicleParams
    from protocol.geo import Home

    board = Board(Home(45.0, -73.0), VehicleParams(), BoardParams(proximity_stop_m=stop_m))
    board.handle(from_onboard(obstacle_distance(scan_with(points_body), 0)))
    return board._proximity_blocked(0.0)


def from_onboard(msg, system_id: int | None = None):
    """The message as the board receives it: packed and parsed, from the on-board computer's ids
    (or another system's)."""
    from protocol import ids

    mav = mavlink.MAVLink(None, ids.VEHICLE_SYSTEM_ID if system_id is None else system_id, ids.ONBOARD_COMPONENT_ID)
    return mav.decode(bytearray(msg.pack(mav)))


def test_the_boards_stop_brakes_within_its_distance_and_never_when_off():
    ahead, beside_front = [(G.front_reach_m + 0.5, 0.0)], [(G.front_reach_m - 0.13, 0.3)]
    assert board_brakes_for(ahead, 1.0) and board_brakes_for(beside_front, 1.0)
    assert not board_brakes_for([(G.front_reach_m + 2.0, 0.0)], 1.0)
    # PRX_STOP_DIST 0 is off: not even for a return beside the front (evaluation and collection rely on it)
    assert not board_brakes_for(ahead, 0.0) and not board_brakes_for(beside_front, 0.0)


def test_the_boards_stop_releases_only_after_the_path_is_clear_for_0_3_s_on_end():
    """A post the Lidar sees on 3 scans of 4 (10 Hz) keeps the stop on: each scan that sees it
    starts the 0.3 s of clear path again. Another system's clear scans change nothing, a scan
    whose angles are not numbers is dropped (said once), and a clear path releases the stop."""
    from firmware_sim.board.firmware import Board
    from firmware_sim.board.params import BoardParams
    from firmware_sim.vehicle import VehicleParams
    from protocol.geo import Home

    board = Board(Home(45.0, -73.0), VehicleParams(), BoardParams(proximity_stop_m=1.0))
    post, clear = scan_with([(G.front_reach_m + 0.6, 0.0)]), scan_with([])
    stopped = []
    for k in range(40):  # 4 s
        board.now_us = k * 100_000
        board.handle(from_onboard(obstacle_distance(clear if k % 4 == 3 else post, board.now_us)))
        board.handle(from_onboard(obstacle_distance(clear, board.now_us), system_id=7))  # another vehicle's
        stopped.append(board._proximity_blocked(0.0))
    assert all(stopped) and board.drive_stats["proximity_stops"] == 1
    nan = from_onboard(obstacle_distance(clear, 0))
    nan.angle_offset = float("nan")
    board.handle(nan)
    board.handle(nan)
    assert board.rejected_scans == 2 and sum("not finite" in t for _, _, t in board.events) == 1
    released = []
    for k in range(40, 50):
        board.now_us = k * 100_000
        board.handle(from_onboard(obstacle_distance(clear, board.now_us)))
        released.append(board._proximity_blocked(0.0))
    assert released.index(False) == 2, released  # clear from 3.9 s (the last scan above), released at 4.2 s
    assert board.state.proximity_stop is False


def test_a_scan_that_cannot_be_a_lidars_is_refused_by_the_stream_reader():
    """CRC-valid records whose geometry is impossible (NaN or 0 increment, one range, a range
    limit past OBSTACLE_DISTANCE's 655.35 m) are counted as corrupt and skipped; the good scan
    after them is read; a range below range_min (a Lidar's error code) is no return."""
    from dataclasses import replace

    from onboard.obstacles import points_in_vehicle_frame
    from protocol.peripheral import PeripheralDecoder, encode_lidar

    good = LidarScan(0, 1, 1000, -math.radians(135), math.radians(0.25), 0.1, 30.0, np.full(1081, np.inf, np.float32))
    bad = [replace(good, angle_increment_rad=float("nan")), replace(good, angle_increment_rad=0.0),
           replace(good, ranges_m=good.ranges_m[:1]), replace(good, range_max_m=1e4), replace(good, range_min_m=-1.0)]
    dec = PeripheralDecoder()
    out = dec.feed(b"".join(encode_lidar(replace(b, seq=i)) for i, b in enumerate(bad)) + encode_lidar(replace(good, seq=9)))
    assert [r.seq for r in out] == [9] and dec.stats.corrupt["payload_format"] == len(bad)
    ranges = good.ranges_m.copy()
    ranges[540], ranges[541] = 0.0, 2.0  # ahead: an error code, and a return at 2 m
    pts = points_in_vehicle_frame(replace(good, ranges_m=ranges), G)
    assert len(pts) == 1 and pts[0][0] == pytest.approx(G.lidar_forward_m + 2.0, abs=1e-4)
