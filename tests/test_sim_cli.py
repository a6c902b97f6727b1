"""`offroad sim` refuses bad arguments with a clear message, before it starts."""

import subprocess

import pytest
from conftest import offroad_cmd


def run(*args):
    return subprocess.run(offroad_cmd(*args), capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--world", "moon"], "unknown world 'moon'"),
        (["--link", "carrier-pigeon:1"], "unknown connection string"),
        (["--fault", "gps-glitch:at=5,north=3"], "needs for=SECONDS"),
        (["--fault", "meteor:at=5"], "unknown fault"),
        (["--require-signing"], "--require-signing needs --signing-key"),
        (["--signing-key", "/nonexistent/key"], "cannot read signing key"),
        (["--start=900,0,0"], "outside world"),
    ],
)
def test_bad_arguments(args, message):
    out = run("sim", "--no-gcs", "--no-peripherals", "--duration", "1", *args)
    assert out.returncode == 2
    assert message in out.stderr, out.stderr


def test_unknown_command_and_help():
    out = run("fly")
    assert out.returncode == 2 and "unknown command 'fly'" in out.stderr
    out = run("--help")
    assert out.returncode == 0 and "sim" in out.stdout
    out = run("--version")
    assert out.returncode == 0 and out.stdout.startswith("offroad 0.") and "onnxruntime 1." in out.stdout, out.stdout


def test_a_short_run_reports(tmp_path):
    rep = tmp_path / "r.json"
    out = run("sim", "--no-gcs", "--no-peripherals", "--lockstep", "--duration", "5", "--report", str(rep), "--status-period", "0")
    assert out.returncode == 0, out.stderr
    assert '"sim_time_s": 5.0' in out.stdout and rep.exists()
