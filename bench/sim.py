"""Emulator speed: simulated seconds per wall second, on one core.

Measured, each as the median of --repeats runs of --seconds simulated seconds of exploration
(the built-in driver on the remote, every board telemetry stream on, OFFROAD_TRUTH on):
- in_process: the Simulation with its telemetry packed into MAVLink bytes on an in-memory link
  (what collection and evaluation use); target >= 100x.
- udp_lockstep: the `offroad sim --lockstep` process, pinned to one core, sending all telemetry
  to a UDP link drained by a receiver on another core that counts what arrives; target >= 50x.
- baseline_core: the same simulation with no MAVLink at all (the physics, sensors and firmware
  alone), so the cost of the telemetry is visible.

    python bench/sim.py --json bench/results/sim.json
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine, median, pin_to_one_core, write  # noqa: E402

from firmware_sim.simulation import SimConfig, Simulation  # noqa: E402
from protocol import ids  # noqa: E402
from protocol.endpoint import MavEndpoint  # noqa: E402
from protocol.links import MemoryLink  # noqa: E402


def run_in_process(seconds: float, seed: int, telemetry: bool) -> float:
    sim = Simulation(SimConfig(world="train", seed=seed, drive="explore", on_collision="reset", lidar=False, camera=False))
    a, b = MemoryLink.pair()
    ep = MavEndpoint(a, ids.VEHICLE_SYSTEM_ID, ids.BOARD_COMPONENT_ID)
    ticks = int(seconds * 240)
    t0 = time.perf_counter()
    for _ in range(ticks):
        sim.tick()
        out = sim.take_outbox()
        if telemetry:
            for item in out:
                ep.send(item.msg)
            b.inbox.clear()  # the consumer's decoding is not the emulator's cost
    return seconds / (time.perf_counter() - t0)


def run_udp(seconds: float, seed: int, core: int | None, rx_core: int | None) -> dict:
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 * 1024 * 1024)
    rx.bind(("127.0.0.1", 0))
    port = rx.getsockname()[1]
    rx.settimeout(0.5)
    counts = {"datagrams": 0, "bytes": 0}
    done = threading.Event()

    def receive() -> None:
        while not done.is_set():
            try:
                data = rx.recv(65536)
            except TimeoutError:
                continue
            counts["datagrams"] += 1
            counts["bytes"] += len(data)

    th = threading.Thread(target=receive, daemon=True)
    th.start()
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.json"
        cmd = [sys.executable, "-m", "tools.cli", "sim", "--world", "train", "--seed", str(seed), "--lockstep", "--drive", "explore",
               "--duration", str(seconds), "--no-gcs", "--no-peripherals", "--link", f"udpout:127.0.0.1:{port}",
               "--status-period", "0", "--report", str(report)]
        pre = (lambda: os.sched_setaffinity(0, {core})) if core is not None else None
        subprocess.run(cmd, check=True, capture_output=True, preexec_fn=pre, timeout=seconds * 2 + 60)
        rep = json.loads(report.read_text())
    time.sleep(0.3)
    done.set()
    th.join()
    rx.close()
    sent = rep["links"][0]["tx_messages"]
    return {"speed_x": rep["speed_x"], "messages_sent": sent, "datagrams_received": counts["datagrams"],
            "received_fraction": round(counts["datagrams"] / max(1, sent), 4)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per run [120]")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", help="write the result here")
    args = ap.parse_args()
    cores = sorted(os.sched_getaffinity(0))
    sim_core = cores[0]
    rx_core = cores[1] if len(cores) > 1 else None
    udp = [run_udp(args.seconds, s, sim_core, rx_core) for s in range(args.repeats)]
    pin_to_one_core(sim_core)
    in_proc = [run_in_process(args.seconds, s, telemetry=True) for s in range(args.repeats)]
    core_only = [run_in_process(args.seconds, s, telemetry=False) for s in range(args.repeats)]
    result = {
        "benchmark": "emulator speed, simulated seconds per wall second, one core",
        "machine": machine(),
        "simulated_seconds_per_run": args.seconds,
        "repeats": args.repeats,
        "in_process_x": {"median": round(median(in_proc), 2), "runs": [round(v, 2) for v in in_proc], "target": 100},
        "udp_lockstep_x": {"median": round(median([u["speed_x"] for u in udp]), 2), "runs": udp, "target": 50},
        "baseline_core_only_x": {"median": round(median(core_only), 2), "runs": [round(v, 2) for v in core_only]},
        "notes": "exploration driver, every board stream plus OFFROAD_TRUTH; Lidar and camera off (they run only "
                 "while a peripheral client listens); UDP receiver on another core",
    }
    write(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
