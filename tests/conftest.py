import json
import os
import shutil
import socket
import sys
import tempfile
from pathlib import Path

import pytest

# pymavlink parses MAVLink 2 only when this is set before it is imported.
os.environ.setdefault("MAVLINK20", "1")

REPO = Path(__file__).resolve().parents[1]


def pytest_configure(config):
    # Python keeps its compiled modules (__pycache__, which git ignores) for every process the
    # suite starts: with PYTHONDONTWRITEBYTECODE each of its ~150 processes would compile the 1.8 MB
    # generated MAVLink dialect and the rest of the code again, 0.3 s apiece. (A PYTHONPYCACHEPREFIX
    # of the run's own would also recompile the installed packages, torch's thousands of files.)
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    sys.dont_write_bytecode = False
    # The emulator's raster cache (firmware_sim/cache.py) in a folder of this run's own, inherited
    # by every process a test starts: the suite neither reads nor fills the user's cache, and each
    # world's rasters are built once per run. OFFROAD_CACHE_DIR=off runs it without a cache.
    from firmware_sim.cache import ENV, OFF

    if os.environ.get(ENV, "on").strip().lower() not in OFF:
        os.environ[ENV] = config._offroad_cache = tempfile.mkdtemp(prefix="offroad-cache-")


def pytest_unconfigure(config):
    shutil.rmtree(getattr(config, "_offroad_cache", ""), ignore_errors=True)


def free_port(kind: int = socket.SOCK_DGRAM) -> int:
    s = socket.socket(socket.AF_INET, kind)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.fixture
def udp_port() -> int:
    return free_port(socket.SOCK_DGRAM)


@pytest.fixture
def tcp_port() -> int:
    return free_port(socket.SOCK_STREAM)


def offroad_cmd(*args: str) -> list[str]:
    """Command line running the installed `offroad` entry point with this interpreter."""
    return [sys.executable, "-m", "tools.cli", *args]


def offroad_in_process(capsys, *args: str) -> tuple[int, str, str]:
    """`offroad ARGS` through the command's own main(), as the console script calls it: for
    refusals, decided before any work, without an interpreter start per case. Exit code, stdout,
    stderr."""
    from tools.cli import main

    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="session")
def woodless_world(tmp_path_factory) -> str:
    """`train`'s recipe without its woods (and so another layout): RTK stays fixed all over, for
    the tests that measure a GPS fault's effect against a clean fix (under the crowns the fix is
    float, ~0.25 m, whatever an estimator does)."""
    from firmware_sim.world import load_world

    spec = json.loads(json.dumps(load_world("train").spec))
    spec.update(name="open", forests={"count": 0}, scatter={**spec["scatter"], "trees": 0})
    path = tmp_path_factory.mktemp("woodless") / "open.json"
    path.write_text(json.dumps(spec))
    return str(path)


@pytest.fixture(scope="session")
def train_map(tmp_path_factory):
    """The train world's aerial map (its survey aligned by `offroad align`), made once: every test
    only reads it."""
    from onboard_fixtures import make_map

    return make_map("train", tmp_path_factory.mktemp("train_map"))


@pytest.fixture(scope="session")
def exploration(tmp_path_factory, train_map) -> Path:
    """1,000 exploration steps in the train world, recorded by `offroad collect` as its users run
    it (a process of its own, two workers), made once: test_label_dataset works in it (labelling
    it in place), the other tests copy its drives."""
    import subprocess

    out = tmp_path_factory.mktemp("exploration") / "col"
    r = subprocess.run(offroad_cmd("collect", "--world", "train", "--seed", "2", "--samples", "1000", "--map", str(train_map),
                                   "--workers", "2", "--out", str(out)), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="session")
def model_and_map(tmp_path_factory, train_map):
    """A randomly initialised fusion model that follows the contract, and the train world's map."""
    from onboard_fixtures import export_random_model

    return export_random_model(tmp_path_factory.mktemp("onboard") / "fusion.onnx"), train_map
