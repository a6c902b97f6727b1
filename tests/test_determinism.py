"""Two lockstep runs with the same seed and the same inputs write byte-identical tlogs."""

import subprocess
import sys
from pathlib import Path

from conftest import free_port, offroad_cmd

from protocol.tlog import read_tlog

HERE = Path(__file__).resolve().parent


def run_explore(tlog: Path, seed: int) -> None:
    subprocess.run(offroad_cmd("sim", "--world", "test", "--seed", str(seed), "--lockstep", "--drive", "explore", "--duration", "60",
                               "--tlog", str(tlog), "--no-gcs", "--no-peripherals", "--status-period", "0"),
                   check=True, capture_output=True, timeout=120)


def test_explore_runs_are_byte_identical(tmp_path):
    a, b, c = tmp_path / "a.tlog", tmp_path / "b.tlog", tmp_path / "c.tlog"
    run_explore(a, 7)
    run_explore(b, 7)
    run_explore(c, 8)
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()  # the seed matters
    assert len(list(read_tlog(a))) > 10000


def run_with_companion(tlog: Path, steps: int = 180) -> int:
    port = free_port()
    sim = subprocess.Popen(offroad_cmd("sim", "--world", "train", "--seed", "2", "--lockstep", "--wait-companion", "30",
                                       "--duration", str(steps / 6), "--link", f"udpin:127.0.0.1:{port}", "--no-gcs",
                                       "--no-peripherals", "--tlog", str(tlog), "--status-period", "0"),
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first = sim.stdout.readline()  # printed once its links are open: the companion's inputs are not lost
    assert first.startswith("offroad sim: world"), first
    comp = subprocess.run([sys.executable, str(HERE / "lockstep_companion.py"), f"udpout:127.0.0.1:{port}", str(steps)],
                          capture_output=True, text=True, timeout=120)
    out, _ = sim.communicate(timeout=120)
    assert sim.returncode == 0, first + out
    return int(comp.stdout.strip() or 0)


def test_lockstep_runs_with_a_companion_are_byte_identical(tmp_path):
    a, b = tmp_path / "a.tlog", tmp_path / "b.tlog"
    assert run_with_companion(a) >= 179
    assert run_with_companion(b) >= 179
    assert a.read_bytes() == b.read_bytes()
    msgs = [r.msg for r in read_tlog(a) if r.msg is not None]
    assert sum(m.get_type() == "MANUAL_CONTROL" for m in msgs) >= 179
    modes = {m.custom_mode for m in msgs if m.get_type() == "HEARTBEAT" and m.get_srcComponent() == 1}
    assert 15 in modes  # it really drove in COMPANION mode
