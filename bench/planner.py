"""Benchmark: one full planning step (sample K sequences, encode the images, score, select) on
ONNX Runtime's CPU provider, with a randomly initialised exported model.

    python bench/planner.py [--hidden-size N] [--threads 2] [--out bench/results/planner.json]
    nice -n -15 python bench/planner.py     # on a shared machine: ahead of other work, as the planner is on board

Measured in the same run, alternating in blocks of --block repeats so all see the same machine load:
  - the planning step at K = 4096 and K = 1024 (H = 12, fusion: two image inputs);
  - a plain matrix multiply (one ONNX Runtime MatMul, square, same threads) of the same FLOPs
    as the step's model call. FLOPs: 2 per multiply-accumulate in the convolutions, linear
    layers and LSTM projections, plus 1 per elementwise operation (trainer.model.count_flops);
  - the recurrent matmuls alone in their real shape ([H] x [K, N] x [N, 4N], one batched MatMul);
  - the cell's activations alone (per chunk of the export's rows, one Sigmoid over the three
    sigmoid gates of all its K x H cells, one Tanh over their candidates and cells): with the
    recurrent matmuls and the step's work outside the model call, a floor under the step on
    these kernels, before the encoder, the head, the cell's multiplies and adds, and any
    per-step overhead;
  - the naive step: the image stacks copied K times and encoded once per sequence.
Targets: K=4096 median <= 40 ms, p99 <= 60 ms, <= 1.5x the matmul
baseline; K=1024 median <= 12 ms.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine  # noqa: E402

TARGETS = {"k4096_median_ms": 40.0, "k4096_p99_ms": 60.0, "k4096_matmul_ratio": 1.5, "k1024_median_ms": 12.0}


def loadavg() -> list[float] | None:
    try:
        return [float(v) for v in Path("/proc/loadavg").read_text().split()[:3]]
    except OSError:
        return None


def cpu_snapshot() -> dict | None:
    """Machine-wide busy and steal time (/proc/stat) and this process's CPU time, to tell how
    much of the machine other processes (or the hypervisor) took while we measured."""
    try:
        f = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:9]]
    except (OSError, ValueError):
        return None
    hz = os.sysconf("SC_CLK_TCK")
    user, nice, system, _idle, _iowait, irq, softirq, steal = f
    t = os.times()
    return {"busy_s": (user + nice + system + irq + softirq) / hz, "steal_s": steal / hz, "own_s": t.user + t.system,
            "wall_s": time.monotonic()}


def foreign_load(a: dict | None, b: dict | None) -> dict | None:
    if not a or not b:
        return None
    wall = b["wall_s"] - a["wall_s"]
    others = (b["busy_s"] - a["busy_s"]) - (b["own_s"] - a["own_s"])
    cpus = os.cpu_count() or 1
    return {"wall_s": round(wall, 2), "other_processes_cpu_fraction": round(max(others, 0.0) / (wall * cpus), 3),
            "steal_fraction": round((b["steal_s"] - a["steal_s"]) / (wall * cpus), 3)}


def summary(ts_s: list[float]) -> dict:
    t = np.asarray(ts_s) * 1e3
    return {"repeats": int(t.size), "median_ms": float(np.median(t)), "p99_ms": float(np.percentile(t, 99)),
            "p90_ms": float(np.percentile(t, 90)), "min_ms": float(t.min()), "mean_ms": float(t.mean()), "max_ms": float(t.max())}


def graph_session(ort, graph, threads: int, spinning: tuple[bool, bool]):
    """An ONNX Runtime CPU session of one onnx GraphProto, at the benchmark's threads and spinning."""
    from onnx import helper

    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    m.ir_version = 8
    return ort.InferenceSession(m.SerializeToString(), _options(ort, threads, spinning), providers=["CPUExecutionProvider"])


def matmul_session(ort, shape_a, shape_b, threads: int, spinning: tuple[bool, bool]):
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(1)
    b = numpy_helper.from_array(rng.standard_normal(shape_b).astype(np.float32), "B")
    s = graph_session(ort, helper.make_graph([helper.make_node("MatMul", ["A", "B"], ["Y"])], "matmul",
                                             [helper.make_tensor_value_info("A", TensorProto.FLOAT, list(shape_a))],
                                             [helper.make_tensor_value_info("Y", TensorProto.FLOAT, None)], [b]), threads, spinning)
    a = rng.standard_normal(shape_a).astype(np.float32)
    return lambda: s.run(None, {"A": a})


def activations_session(ort, k: int, rows: int, n: int, horizon: int, threads: int, spinning: tuple[bool, bool]):
    """The LSTM cell's activations for K sequences over the horizon, by the export's chunks of
    rows: per chunk one Sigmoid over the three sigmoid gates of all its cells [rows * H, 3N] and
    one Tanh over their candidates and cells [rows * H, 2N], ceil(K / rows) calls. Each op over
    a whole chunk: ONNX Runtime's kernels without per-step or per-row overhead (of the ways
    measured, the fastest: one op over all K x H rows took 9.2 ms against 7.0 at K = 4096)."""
    from onnx import TensorProto, helper

    rows = min(rows, k)
    rng = np.random.default_rng(2)
    feeds = {"gates": rng.standard_normal((rows * horizon, 3 * n)).astype(np.float32),
             "cand_cell": rng.standard_normal((rows * horizon, 2 * n)).astype(np.float32)}
    g = helper.make_graph([helper.make_node("Sigmoid", ["gates"], ["s"]), helper.make_node("Tanh", ["cand_cell"], ["t"])], "activations",
                          [helper.make_tensor_value_info(name, TensorProto.FLOAT, list(v.shape)) for name, v in feeds.items()],
                          [helper.make_tensor_value_info(name, TensorProto.FLOAT, None) for name in ("s", "t")])
    s = graph_session(ort, g, threads, spinning)
    calls = -(-k // rows)
    return lambda: [s.run(None, feeds) for _ in range(calls)]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hidden-size", type=int, default=None, help="LSTM hidden size (default: the model's)")
    ap.add_argument("--variant", default="fusion", choices=("fusion", "ground", "air"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--spinning", choices=("default", "all"), default="all",
                    help="ONNX Runtime worker spinning: the session's default (spin during a call, stop after it), or "
                         "that plus spinning off and spinning never stopped; the default is the primary result")
    ap.add_argument("--repeats", type=int, default=200)
    ap.add_argument("--warmup", type=int, default=20)
    ap.add_argument("--block", type=int, default=10, help="repeats per block; the step and the baselines alternate by block")
    ap.add_argument("--naive-repeats", type=int, default=3)
    ap.add_argument("--rollout-chunk", type=int, default=None)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "planner.json")
    args = ap.parse_args(argv)
    load_before = loadavg()

    import torch

    torch.set_num_threads(1)
    import onnxruntime as ort

    from onboard.infer import InferConfig, ModelExpectation, ModelSession, stack_frames
    from onboard.plan import Planner, PlannerConfig
    from trainer.export import DEFAULT_ROLLOUT_CHUNK, export_onnx, random_windows, to_onnx
    from trainer.model import ModelConfig, TerrainModel, count_flops

    chunk = args.rollout_chunk or DEFAULT_ROLLOUT_CHUNK
    cfg = ModelConfig(variant=args.variant, **({"hidden_size": args.hidden_size} if args.hidden_size else {}))
    torch.manual_seed(0)
    model = TerrainModel(cfg).eval()
    tmp = Path(tempfile.mkdtemp(prefix="offroad-bench-"))
    path = tmp / "model.onnx"
    report = export_onnx(model, cfg, path, dataset_hash="random-init", parity_windows=random_windows(cfg, 8),
                         parity_ks=(1, 4096), rollout_chunk=chunk)
    naive_path = tmp / "naive.onnx"
    naive_path.write_bytes(to_onnx(model, cfg, dataset_hash="random-init", rollout_chunk=chunk, naive_encoder=True).SerializeToString())
    del model

    rng = np.random.default_rng(0)
    frames = {v: rng.integers(0, 256, (cfg.history, 72, 128, 3), dtype=np.uint8) for v in ("ground", "aerial")}
    dflt = InferConfig(str(path))
    modes = {"default": (dflt.allow_spinning, dflt.stop_spinning_between_calls), "off": (False, True), "on_never_stopped": (True, False)}
    if args.spinning == "default":
        modes = {"default": modes["default"]}

    results: dict = {}
    for mode, spinning in modes.items():
        key = f"spinning_{mode}"
        res = results[key] = {"allow_spinning": spinning[0], "stop_spinning_between_calls": spinning[1]}
        for k in (4096, 1024):
            sess = ModelSession(InferConfig(str(path), ModelExpectation(horizon=cfg.horizon), intra_op_threads=args.threads,
                                            allow_spinning=spinning[0], stop_spinning_between_calls=spinning[1],
                                            warmup_runs=3, warmup_k=k))
            planner = Planner(sess, PlannerConfig(k=k, sampler="uniform", seed=0))
            flops = count_flops(cfg, k)
            n = int(round((flops.total / 2) ** (1 / 3)))
            square = matmul_session(ort, (n, n), (n, n), args.threads, spinning)
            recurrent = matmul_session(ort, (cfg.horizon, k, cfg.hidden_size), (cfg.horizon, cfg.hidden_size, 4 * cfg.hidden_size),
                                       args.threads, spinning)
            cell = activations_session(ort, k, chunk, cfg.hidden_size, cfg.horizon, args.threads, spinning)

            def step(planner=planner):
                g = stack_frames(frames["ground"]) if cfg.uses_ground else None
                a = stack_frames(frames["aerial"]) if cfg.uses_aerial else None
                return planner.plan(g, a)

            for _ in range(args.warmup):
                step(), square(), recurrent(), cell()
            t_step, t_sq, t_rec, t_cell, parts = [], [], [], [], []
            snap = cpu_snapshot()
            # interleaved in blocks: the three see the same machine load, and a block of one does
            # not start on the cache and clock state the other left behind more than once per block
            for _ in range(-(-args.repeats // args.block)):
                for _ in range(args.block):
                    t0 = time.perf_counter()
                    r = step()
                    t_step.append(time.perf_counter() - t0)
                    parts.append(r.timings_ms)
                for fn, out in ((square, t_sq), (recurrent, t_rec), (cell, t_cell)):
                    for _ in range(args.block):
                        t0 = time.perf_counter()
                        fn()
                        out.append(time.perf_counter() - t0)
            s_step, s_sq, s_rec, s_cell = summary(t_step), summary(t_sq), summary(t_rec), summary(t_cell)
            step_parts = {p: float(np.median([x[p] for x in parts])) for p in parts[0]}
            outside_ms = step_parts["sample_ms"] + step_parts["score_ms"] + step_parts["stats_ms"]  # the step's work outside the call
            floor_ms = s_rec["median_ms"] + s_cell["median_ms"] + outside_ms  # each part at its own best speed
            load = foreign_load(snap, cpu_snapshot())
            res[f"k{k}"] = {
                "step": s_step,
                "step_parts_median_ms": step_parts,
                "matmul_baseline": {"shape": [n, n, n], "flops": 2 * n**3, **s_sq},
                "recurrent_matmul": {"shape": [cfg.horizon, k, cfg.hidden_size, 4 * cfg.hidden_size],
                                     "flops": flops.lstm_recurrent, **s_rec},
                "cell_activations": {"calls": -(-k // min(chunk, k)), "shape_per_call": {
                    "sigmoid": [cfg.horizon * min(chunk, k), 3 * cfg.hidden_size], "tanh": [cfg.horizon * min(chunk, k), 2 * cfg.hidden_size]},
                    **s_cell},
                "floor": {
                    "what": "recurrent matmuls alone + the cell's activations alone + the step's sampling, scoring and statistics "
                            "(medians): the step without its encoder, head, softmax and the cell's multiplies and adds",
                    "ms": floor_ms, "ratio_to_matmul": floor_ms / s_sq["median_ms"]},
                "machine_load_while_measuring": load,
                "ratio_to_matmul": s_step["median_ms"] / s_sq["median_ms"],
                "ratio_to_recurrent_matmul": s_step["median_ms"] / s_rec["median_ms"],
                "flops": {"total": flops.total, "matmul_like": flops.matmul_like, "conv": flops.conv, "state_fc": flops.state_fc,
                          "lstm_input": flops.lstm_input, "lstm_recurrent": flops.lstm_recurrent, "head": flops.head,
                          "elementwise": flops.elementwise},
            }
            del sess, planner

            # naive: the images copied K times and encoded once per sequence
            nsess = ort.InferenceSession(str(naive_path), _options(ort, args.threads, spinning), providers=["CPUExecutionProvider"])
            feeds = {"actions": rng.uniform(-1, 1, (k, cfg.horizon)).astype(np.float32)}
            for v in ("ground", "aerial"):
                if getattr(cfg, "uses_" + v):
                    feeds[v] = np.repeat(stack_frames(frames[v]), k, axis=0)
            nsess.run(None, feeds)
            t_naive = []
            for _ in range(args.naive_repeats):
                t0 = time.perf_counter()
                nsess.run(None, feeds)
                t_naive.append(time.perf_counter() - t0)
            nflops = count_flops(cfg, k, encoder_batch=k)
            res[f"k{k}"]["naive_encoder_per_sequence"] = {**summary(t_naive), "flops": nflops.total,
                                                          "ratio_to_step": float(np.median(t_naive)) * 1e3 / s_step["median_ms"]}
            del nsess, feeds

    primary = results["spinning_default"]
    checks = {
        "k4096_median_ms": primary["k4096"]["step"]["median_ms"],
        "k4096_p99_ms": primary["k4096"]["step"]["p99_ms"],
        "k4096_matmul_ratio": primary["k4096"]["ratio_to_matmul"],
        "k1024_median_ms": primary["k1024"]["step"]["median_ms"],
    }
    out = {
        "benchmark": "planner step: sample K uniform sequences, stack and normalise 2x4 uint8 frames, one ONNX Runtime call "
                     "(encode once, K rollouts), score, argmax; wall time per step",
        "machine": machine(),
        "onnxruntime": ort.__version__,
        "numpy": np.__version__,
        "threads": {"intra_op": args.threads, "inter_op": 1},
        "repeats": {"per_measurement": args.repeats, "block": args.block, "warmup": args.warmup, "naive": args.naive_repeats},
        "primary": "spinning_default: allow_spinning={}, stop_spinning_between_calls={} (the session's defaults)".format(*modes["default"]),
        "model": {**cfg.to_dict(), "rollout_chunk": chunk, "onnx_bytes": report.bytes},
        "parity_max_abs_diff": report.parity.max_abs_diff if report.parity else None,
        "flop_counting": "2 FLOPs per multiply-accumulate (convolutions, linear layers, LSTM input and recurrent "
                         "projections, head) + 1 per elementwise op (bias adds, 3 sigmoid + 2 tanh + 4 cell ops per unit "
                         "and step, softmax); the baseline is one square fp32 MatMul with 2n^3 = that total",
        "load_average": {"before": load_before, "after": loadavg()},
        "results": results,
        "targets": TARGETS,
        "checks": {k: {"value": v, "target": TARGETS[k], "met": v <= TARGETS[k]} for k, v in checks.items()},
        "floor_k4096": primary["k4096"]["floor"],
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({"checks": out["checks"], "floor_k4096": out["floor_k4096"], "out": str(args.out)}, indent=2))
    return 0


def _options(ort, threads: int, spinning: tuple[bool, bool]):
    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    so.add_session_config_entry("session.intra_op.allow_spinning", "1" if spinning[0] else "0")
    so.add_session_config_entry("session.force_spinning_stop", "1" if spinning[1] else "0")
    so.log_severity_level = 3
    return so


if __name__ == "__main__":
    sys.exit(main())
