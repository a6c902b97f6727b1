"""The board's EKF against the emulator's truth (the emulated vehicle issue's point 6), measured
the way anyone can: `offroad sim --tlog` then `offroad log estimator`."""

import json
import subprocess

import pytest
from conftest import offroad_cmd

from protocol.tlog import read_tlog
from tools.log.estimator import analyse


def sim_run(tmp_path, seconds, *faults, seed=1, world="train"):
    tlog = tmp_path / "run.tlog"
    args = ["sim", "--world", world, "--seed", str(seed), "--lockstep", "--drive", "explore", "--duration", str(seconds),
            "--tlog", str(tlog), "--no-gcs", "--no-peripherals", "--status-period", "0"]
    for f in faults:
        args += ["--fault", f]
    subprocess.run(offroad_cmd(*args), check=True, capture_output=True, timeout=300)
    return tlog


def texts(tlog):
    return [r.msg.text for r in read_tlog(tlog) if r.msg is not None and r.msg.get_type() == "STATUSTEXT"]


@pytest.mark.parametrize("seconds", [pytest.param(600, marks=pytest.mark.slow), 180])
def test_ten_minutes_of_exploration_rtk_fixed_accuracy(tmp_path, seconds):
    """Ten minutes (the on-board issue's point 3; `pytest -m slow`), three in the default run."""
    tlog = sim_run(tmp_path, seconds)
    rep = analyse(str(tlog))
    fixed = rep["by_fix"]["rtk_fixed"]
    print(json.dumps(fixed))
    assert fixed["samples"] > seconds * 50 / 3  # most of the drive is RTK fixed (10,000 samples in ten minutes)
    assert fixed["pos_rmse_m"] <= 0.05
    assert fixed["heading_rmse_deg"] <= 1.0


def test_a_ten_metre_glitch_is_rejected(tmp_path, woodless_world):
    tlog = sim_run(tmp_path, 100, "gps-glitch:at=60,for=3,north=10", world=woodless_world)
    w = analyse(str(tlog), [(60.0, 70.0)])["windows"][0]
    assert w["pos_max_m"] <= 0.2, w
    assert any("GPS position rejected (10" in t for t in texts(tlog))
    assert not any("reset onto GPS" in t for t in texts(tlog))


def test_a_persistent_offset_is_recovered_from(tmp_path, woodless_world):
    tlog = sim_run(tmp_path, 100, "gps-offset:at=60,north=3,east=-2", world=woodless_world)
    before, rejecting, after = analyse(str(tlog), [(55.0, 60.0), (60.0, 64.0), (66.0, 75.0)])["windows"]
    assert before["vs_gps_last_s_median_m"] < 0.05
    assert rejecting["pos_max_m"] < 0.2  # first taken for a glitch...
    assert after["vs_gps_last_s_median_m"] < 0.05  # ...then believed: the estimate follows the receiver again
    assert any("reset onto GPS (3.6 m)" in t for t in texts(tlog))


def test_gps_loss_degrades_gracefully(tmp_path, woodless_world):
    tlog = sim_run(tmp_path, 110, "gps-loss:at=60,for=15", world=woodless_world)
    during, back = analyse(str(tlog), [(60.0, 75.0), (95.0, 110.0)])["windows"]
    assert during["pos_max_m"] < 1.0 and during["heading_max_deg"] < 5.0, during  # dead reckoning
    assert back["pos_max_m"] < 0.1, back  # and it converges again once RTK is back
    flags = [(r.msg.time_usec / 1e6, r.msg.flags) for r in read_tlog(tlog) if r.msg is not None and r.msg.get_type() == "ESTIMATOR_STATUS"]
    abs_pos = 16  # ESTIMATOR_POS_HORIZ_ABS
    assert all(f & abs_pos for t, f in flags if 40 < t < 60)
    assert not any(f & abs_pos for t, f in flags if 63 < t < 75)  # it says it is dead reckoning
    acc = [r.msg.pos_horiz_accuracy for r in read_tlog(tlog) if r.msg is not None and r.msg.get_type() == "ESTIMATOR_STATUS"
           and 60 < r.msg.time_usec / 1e6 < 75]
    assert acc[-1] > 3 * acc[0]  # and its stated uncertainty grows


@pytest.mark.parametrize("world", ["test"])
def test_other_world_and_seed(tmp_path, world):
    tlog = sim_run(tmp_path, 180, seed=5, world=world)
    fixed = analyse(str(tlog))["by_fix"]["rtk_fixed"]
    assert fixed["pos_rmse_m"] <= 0.05 and fixed["heading_rmse_deg"] <= 1.0
