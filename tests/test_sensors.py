import numpy as np

from firmware_sim.faults import Faults, parse_fault
from firmware_sim.noise import NormalStream, UniformStream
from firmware_sim.sensors.gps import FIX_3D, FIX_NONE, FIX_RTK_FIXED, FIX_RTK_FLOAT, GpsParams, GpsReceiver
from firmware_sim.suspension import Suspension, SuspensionParams
from protocol.geo import Home


def vibration_rms(speed, roughness, cls, seed=0, seconds=30):
    rng = np.random.default_rng(seed)
    s = Suspension(SuspensionParams(), 1 / 240, NormalStream(rng), UniformStream(rng))
    a = np.array([s.step(speed, roughness, cls) for _ in range(int(seconds * 240))])
    a60 = a.reshape(-1, 4).mean(axis=1)[120:]  # HIGHRES_IMU rate, settled
    windows = a60[: len(a60) // 20 * 20].reshape(-1, 20)  # the labels' 20-sample windows
    return a60.std(), windows.std(axis=1)


def test_vibration_grows_with_class_and_speed_and_overlaps():
    rms = {c: vibration_rms(2.0, r, c)[0] for c, r in ((0, 1.0), (1, 6.0), (2, 30.0))}
    assert rms[0] < rms[1] < rms[2]
    assert vibration_rms(1.0, 6.0, 1)[0] < vibration_rms(2.0, 6.0, 1)[0] < vibration_rms(3.0, 6.0, 1)[0]
    # Window by window the classes overlap (paper, Fig. 8): not separable by one threshold.
    _, w_smooth = vibration_rms(2.0, 1.6, 0, seed=1)
    _, w_medium = vibration_rms(2.0, 3.5, 1, seed=2)
    assert np.percentile(w_smooth, 99) > np.percentile(w_medium, 1)


def gps(faults=()):
    return GpsReceiver(Home(45.5, -73.6, 40), GpsParams(), NormalStream(np.random.default_rng(0)), Faults(tuple(parse_fault(f) for f in faults)))


def run(rx, t0, t1, canopy=False, corrections=True, true=(10.0, -5.0)):
    fixes = []
    t = t0
    while t < t1:
        if corrections and abs(t - round(t)) < 1e-6:
            rx.feed_corrections(t, 3)
        fixes.append(rx.epoch(t, int(t * 1e6), true[0], true[1], 0.0, 0.0, canopy))
        t = round(t + 0.1, 6)
    return fixes


def errors(rx, fixes, true=(10.0, -5.0)):
    return np.array([np.hypot(*np.subtract(rx.home.lla_to_ned(f.lat_deg, f.lon_deg)[:2], true)) for f in fixes])


def test_rtk_fixed_in_the_open_is_centimetre_level():
    rx = gps()
    fixes = run(rx, 0, 60)
    late = [f for f in fixes[60:]]
    assert all(f.fix_type == FIX_RTK_FIXED for f in late)
    assert errors(rx, late).max() < 0.05


def test_float_under_canopy_and_3d_without_corrections():
    rx = gps()
    run(rx, 0, 10)
    under = run(rx, 10, 20, canopy=True)
    assert {f.fix_type for f in under} == {FIX_RTK_FLOAT}
    none = run(rx, 20, 40, corrections=False)
    assert none[-1].fix_type == FIX_3D and errors(rx, none).max() > 0.1


def test_glitch_and_loss_faults():
    rx = gps(["gps-glitch:at=5,for=2,north=10", "gps-loss:at=10,for=3"])
    fixes = run(rx, 0, 15)
    by_t = {round(f.time_usec / 1e6, 1): f for f in fixes}
    n_glitch = rx.home.lla_to_ned(by_t[6.0].lat_deg, by_t[6.0].lon_deg)[0]
    assert abs(n_glitch - 20.0) < 0.3
    assert by_t[11.0].fix_type == FIX_NONE and by_t[14.0].fix_type != FIX_NONE


def test_a_velocity_fault_moves_the_velocity_not_the_position():
    rx = gps(["gps-velocity:at=5,for=2,north=0,east=2"])
    fixes = run(rx, 0, 10)
    by_t = {round(f.time_usec / 1e6, 1): f for f in fixes}
    assert abs(by_t[6.0].vel_e_mps - 2.0) < 0.1 and abs(by_t[8.0].vel_e_mps) < 0.1
    assert errors(rx, [by_t[6.0]]).max() < 0.05  # the position is still the truth's
