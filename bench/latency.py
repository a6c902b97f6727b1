"""Frame timestamp -> MANUAL_CONTROL on the wire, in realtime, through the whole stack.

`offroad sim` (realtime) takes a camera frame at every control step boundary and serves it on
the peripheral stream; `offroad onboard` stacks it, cuts the aerial patch, plans with K
sequences and sends MANUAL_CONTROL over UDP. The latency of a step is the board time at which
the emulator received the command minus the frame's timestamp (the step's boundary), read from
the emulator's own tlog. Measured at --k (the target: p99 <= 80 ms at K=4096) and, as the
baseline in the same run, at K=1 (the pipeline without the planner's work).

    python bench/latency.py --json bench/results/latency.json
"""

from __future__ import annotations

import argparse
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from common import machine, write  # noqa: E402
from onboard_fixtures import export_random_model, make_map  # noqa: E402

from protocol.tlog import read_tlog  # noqa: E402


def free_port(kind: int = 2) -> int:
    import socket

    s = socket.socket(socket.AF_INET, kind)
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def run(tmp: Path, model: Path, amap: Path, k: int, seconds: float) -> dict:
    port, periph = free_port(), free_port(1)
    tlog = tmp / f"sim-k{k}.tlog"
    cli = [sys.executable, "-m", "tools.cli"]
    sim = subprocess.Popen(cli + ["sim", "--world", "train", "--seed", "1", "--link", f"udpin:127.0.0.1:{port}", "--no-gcs",
                                  "--peripherals", f"tcpin:127.0.0.1:{periph}", "--tlog", str(tlog), "--status-period", "0"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sim.stdout.readline()
    onb = subprocess.Popen(cli + ["onboard", "--model", str(model), "--map", str(amap), "--link", f"udpout:127.0.0.1:{port}",
                                  "--peripherals", f"tcp:127.0.0.1:{periph}", "--k", str(k), "--log-dir", "none",
                                  "--status-period", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(seconds)
    for p in (onb, sim):
        p.send_signal(signal.SIGINT)
        p.wait(60)
    recs = [r for r in read_tlog(tlog) if r.msg is not None]
    imu = next(r for r in recs if r.msg.get_type() == "HIGHRES_IMU")
    offset = imu.unix_us - imu.msg.time_usec  # realtime tlog stamps = origin + board time
    period_us = 1e6 / 6.0
    lat = []
    for r in recs:
        if r.msg.get_type() == "MANUAL_CONTROL" and r.msg.z > 0:  # a planned step (not a warm-up brake)
            board_us = r.unix_us - offset
            frame_us = np.floor(board_us / period_us) * period_us  # the step boundary it answers
            lat.append((board_us - frame_us) / 1000.0)
    lat = np.array(lat)
    return {"k": k, "steps": int(len(lat)), "median_ms": round(float(np.median(lat)), 2), "p99_ms": round(float(np.percentile(lat, 99)), 2),
            "max_ms": round(float(lat.max()), 2)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--k", type=int, default=4096)
    ap.add_argument("--seconds", type=float, default=60.0, help="wall seconds of driving per run [60]")
    ap.add_argument("--json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        model = export_random_model(tmp / "fusion.onnx")
        amap = make_map("train", tmp)
        measured = run(tmp, model, amap, args.k, args.seconds)
        baseline = run(tmp, model, amap, 1, min(args.seconds, 30.0))
    result = {
        "benchmark": "camera frame timestamp to MANUAL_CONTROL received by the board, realtime, fusion model, ONNX Runtime CPU",
        "machine": machine(),
        "measured": measured,
        "baseline_k1": baseline,
        "target": {"k": 4096, "p99_ms": 80},
        "notes": "emulator and daemon on the same machine (they share its cores); latency quantised to the board's 4.2 ms tick",
    }
    write(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
