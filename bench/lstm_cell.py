"""Benchmark: the planner's rollout (K sequences through the LSTM and the head) as ONNX Runtime's
LSTM op, against the same cell unrolled into standard ops, on the CPU provider.

    python bench/lstm_cell.py [--k 4096] [--threads 2] [--out bench/results/lstm_cell.json]

Why: the LSTM op takes about 1.85x the time of its recurrent matmuls alone (bench/planner.py),
because its CPU kernel computes the gates row by row. An unrolled cell computes them on whole
[rows, N] tensors instead: per step one Gemm of [h, a_t] (N + 1 inputs, bias fused), Split,
Sigmoid over the three sigmoid gates, Tanh, and the cell's Mul and Add. Both run in the
export's Loop over row chunks (trainer/export.py), at several chunk sizes, on the intra-op
threads or with the rows split over the threads (one single-threaded call each); every variant
is checked against the LSTM op's probabilities. Measured in the same run, alternating in blocks,
with a square MatMul of the same FLOPs (counted as trainer.model.count_flops counts them).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine  # noqa: E402

from trainer.export import _Graph as Graph  # noqa: E402  (the export's graph builder: same names, same ops)

N, H, C = 96, 12, 4
CHUNKS = (256, 1024, 4096)


def weights(seed: int = 0) -> dict:
    """Random weights in ONNX's LSTM layout (gates i, o, f, c)."""
    rng = np.random.default_rng(seed)
    return {"W": rng.uniform(-1, 1, (4 * N, 1)).astype(np.float32), "R": rng.uniform(-0.1, 0.1, (4 * N, N)).astype(np.float32),
            "B": rng.uniform(-0.1, 0.1, 8 * N).astype(np.float32), "head_w": rng.uniform(-0.1, 0.1, (N, C)).astype(np.float32),
            "head_b": np.zeros(C, np.float32)}


def lstm_body(b: Graph, a: str, rows: int, w: dict) -> str:
    """The export's loop body: ONNX LSTM over [H, rows, 1], then the head."""
    x = b.op("Unsqueeze", [b.op("Transpose", [a], perm=[1, 0]), b.const("ax2", np.array([2], np.int64))])
    shape = b.const("state_shape", np.array([1, rows, N], np.int64))
    ax0 = b.const("ax0", np.array([0], np.int64))
    h0, c0 = (b.op("Expand", [b.op("Unsqueeze", [s, ax0]), shape]) for s in ("h0", "c0"))
    y = b.op("LSTM", [x, b.const("W", w["W"][None]), b.const("R", w["R"][None]), b.const("B", w["B"][None]), "", h0, c0], hidden_size=N)
    y = b.op("Squeeze", [y, b.const("ax1", np.array([1], np.int64))])  # [H, rows, N]
    logits = b.op("Add", [b.op("MatMul", [y, b.const("head_w", w["head_w"])]), b.const("head_b", w["head_b"])])
    return b.op("Transpose", [b.op("Softmax", [logits], axis=-1)], perm=[1, 0, 2])


def cell_body(b: Graph, a: str, rows: int, w: dict) -> str:
    """The same cell unrolled over the H steps in standard ops, gates reordered to (i, f, o | c)."""
    def ifo_c(m):
        i, o, f, c = np.split(m, 4, axis=0)
        return np.concatenate([i, f, o, c], axis=0)

    wc = b.const("Wc", np.concatenate([ifo_c(w["R"]).T, ifo_c(w["W"]).T], axis=0))  # [N + 1, 4N]
    bc = b.const("bc", ifo_c(w["B"][: 4 * N] + w["B"][4 * N :]))
    cols = b.op("Split", [a, b.const("ones", np.ones(H, np.int64))], n_out=H, axis=1)  # H x [rows, 1]
    shape = b.const("state_shape", np.array([rows, N], np.int64))
    split_gates = b.const("split_gates", np.array([3 * N, N], np.int64))
    split_ifo = b.const("split_ifo", np.array([N, N, N], np.int64))
    ax1 = b.const("ax1", np.array([1], np.int64))
    h, c = b.op("Expand", ["h0", shape]), b.op("Expand", ["c0", shape])
    hs = []
    for t in range(H):
        gates = b.op("Gemm", [b.op("Concat", [h, cols[t]], axis=1), wc, bc])
        sig, cand = b.op("Split", [gates, split_gates], n_out=2, axis=1)
        i, f, o = b.op("Split", [b.op("Sigmoid", [sig]), split_ifo], n_out=3, axis=1)
        c = b.op("Add", [b.op("Mul", [f, c]), b.op("Mul", [i, b.op("Tanh", [cand])])])
        h = b.op("Mul", [o, b.op("Tanh", [c])])
        hs.append(b.op("Unsqueeze", [h, ax1]))
    y = b.op("Concat", hs, axis=1)  # [rows, H, N]
    logits = b.op("Add", [b.op("MatMul", [y, b.const("head_w", w["head_w"])]), b.const("head_b", w["head_b"])])
    return b.op("Softmax", [logits], axis=-1)


def model(body, chunk: int, w: dict):
    """actions [K, H] (K a multiple of chunk), h0 and c0 [1, N] -> probs [K, H, C], rows in a Loop of chunks."""
    from onnx import TensorProto, helper

    g = Graph()
    k = g.op("Shape", ["actions"], start=0, end=1)
    rows = g.const("chunk", np.array([chunk], np.int64))
    n_chunks = g.op("Div", [k, rows])
    acts = g.op("Reshape", ["actions", g.op("Concat", [n_chunks, rows, g.const("h", np.array([H], np.int64))], axis=0)])
    b = Graph("chunk/")
    p = body(b, b.op("Gather", [acts, "it"], axis=0), chunk, w)
    b.nodes.append(helper.make_node("Identity", ["cond_in"], ["cond_out"]))
    loop_body = helper.make_graph(b.nodes, "rollout_chunk",
                                  [helper.make_tensor_value_info("it", TensorProto.INT64, []),
                                   helper.make_tensor_value_info("cond_in", TensorProto.BOOL, [])],
                                  [helper.make_tensor_value_info("cond_out", TensorProto.BOOL, []),
                                   helper.make_tensor_value_info(p, TensorProto.FLOAT, None)], b.inits)
    out = g.op("Loop", [g.op("Squeeze", [n_chunks]), g.const("true", np.array(True))], body=loop_body)
    g.nodes.append(helper.make_node("Reshape", [out, g.const("rows_hc", np.array([-1, H, C], np.int64))], ["probs"]))
    graph = helper.make_graph(g.nodes, "rollout", [helper.make_tensor_value_info("actions", TensorProto.FLOAT, ["K", H]),
                                                   helper.make_tensor_value_info("h0", TensorProto.FLOAT, [1, N]),
                                                   helper.make_tensor_value_info("c0", TensorProto.FLOAT, [1, N])],
                              [helper.make_tensor_value_info("probs", TensorProto.FLOAT, None)], g.inits)
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    m.ir_version = 8
    return m


def rollout_flops(k: int) -> int:
    """As trainer.model.count_flops counts the rollout: 2 per multiply-accumulate, 1 per elementwise op."""
    return 2 * k * H * N * 4 * N + 2 * k * H * 4 * N + 2 * k * H * N * C + k * H * N * 17 + k * H * C * 3


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--k", type=int, default=4096)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=60)
    ap.add_argument("--block", type=int, default=10)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "lstm_cell.json")
    args = ap.parse_args(argv)
    from concurrent.futures import ThreadPoolExecutor

    import onnxruntime as ort
    from planner import matmul_session

    def options(threads: int):
        so = ort.SessionOptions()
        so.intra_op_num_threads, so.inter_op_num_threads, so.log_severity_level = threads, 1, 3
        return so

    w = weights()
    rng = np.random.default_rng(1)
    h0, c0 = (rng.uniform(-0.5, 0.5, (1, N)).astype(np.float32) for _ in range(2))
    actions = rng.uniform(-1, 1, (args.k, H)).astype(np.float32)
    feeds = {"actions": actions, "h0": h0, "c0": c0}
    parts = [{"actions": a, "h0": h0, "c0": c0} for a in np.array_split(actions, args.threads)]
    pool = ThreadPoolExecutor(args.threads)
    calls = {}
    for name, body in (("lstm_op", lstm_body), ("unrolled_cell", cell_body)):
        for ch in CHUNKS:
            if args.k % ch:
                continue
            s = ort.InferenceSession(model(body, ch, w).SerializeToString(), options(args.threads), providers=["CPUExecutionProvider"])
            calls[f"{name}_chunk{ch}"] = lambda s=s: s.run(None, feeds)[0]
            if (args.k // args.threads) % ch == 0:  # the rows split over the threads, one single-threaded call each
                s1 = ort.InferenceSession(model(body, ch, w).SerializeToString(), options(1), providers=["CPUExecutionProvider"])
                calls[f"{name}_chunk{ch}_rows_split_over_threads"] = (
                    lambda s1=s1: np.concatenate(list(pool.map(lambda f: s1.run(None, f)[0], parts))))
    n = int(round((rollout_flops(args.k) / 2) ** (1 / 3)))
    square = matmul_session(ort, (n, n), (n, n), args.threads, (True, True))
    ref = calls[f"lstm_op_chunk{CHUNKS[0]}"]()
    diffs = {key: float(np.abs(fn() - ref).max()) for key, fn in calls.items()}
    calls["square_matmul_same_flops"] = square
    times: dict = {key: [] for key in calls}
    for fn in calls.values():
        for _ in range(5):
            fn()
    for _ in range(-(-args.repeats // args.block)):  # interleaved blocks: every variant sees the same load
        for key, fn in calls.items():
            for _ in range(args.block):
                t0 = time.perf_counter()
                fn()
                times[key].append(time.perf_counter() - t0)
    base = float(np.median(times["square_matmul_same_flops"]))
    results = {key: {"median_ms": float(np.median(t)) * 1e3, "p90_ms": float(np.percentile(t, 90)) * 1e3, "repeats": len(t),
                     "ratio_to_square_matmul": float(np.median(t)) / base, "max_abs_diff_vs_lstm_op": diffs.get(key)}
               for key, t in times.items()}
    best = {name: min((v["median_ms"], key) for key, v in results.items() if key.startswith(name)) for name in ("lstm_op", "unrolled_cell")}
    out = {"benchmark": "rollout only (LSTM + head + softmax over K sequences of H steps from one shared state), ONNX Runtime CPU; "
                        "wall time per call; baseline: one square fp32 MatMul of the same FLOPs", "machine": machine(),
           "onnxruntime": ort.__version__, "shape": {"k": args.k, "horizon": H, "hidden_size": N, "classes": C},
           "threads": {"intra_op": args.threads, "inter_op": 1}, "flops": rollout_flops(args.k), "square_matmul_n": n,
           "results": results, "best": {name: {"config": key, "median_ms": v, "ratio_to_square_matmul": v / (base * 1e3)}
                                        for name, (v, key) in best.items()},
           "unrolled_over_lstm_op": best["unrolled_cell"][0] / best["lstm_op"][0]}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps({"best": out["best"], "unrolled_over_lstm_op": out["unrolled_over_lstm_op"], "out": str(args.out)}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
