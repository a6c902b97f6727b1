"""Export a trained TerrainModel to the project's ONNX model contract (docs/model.md).

The graph is written node by node from the torch weights rather than traced, so that its
shape is the one the planner needs and nothing else:

  images [1, 3M, H, W] -> conv branches -> (h0, c0)          (once per call, whatever K is)
  actions [K, H] -> rows in chunks of at most `rollout_chunk` -> ONNX LSTM -> head -> softmax
  -> probs [K, H, C]

Why chunks: ONNX Runtime's CPU LSTM splits its batch across the intra-op threads and runs the
gates row by row; with all 4096 rows in one LSTM each thread's gate buffer spills out of L2,
and the LSTM took 1.35x (N = 96) to 1.45x (N = 128) longer than in 1024-row chunks on the
2-core machine. The chunks run in an ONNX Loop, so K stays a dynamic dimension. Every op is a
standard ONNX op (opset 17), so ONNX Runtime alone (or TensorRT through it) runs the file.
Why the LSTM op: the same cell unrolled into standard ops (per step Gemm, Split, Sigmoid, Tanh,
Mul, Add on whole [rows, N] tensors) was slower at every chunk size, on the intra-op threads or
with the rows split over the threads (bench/lstm_cell.py: 1.11x the LSTM op at best, K = 4096).

The torch model stays the reference: every export is checked against it (parity_check).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import onnx
import torch
from onnx import TensorProto, helper, numpy_helper

from protocol.argtypes import check_output_file, non_negative_int, positive_int
from trainer.model import READOUT_LAYER, ModelConfig, TerrainModel, frames_to_input

FORMAT_VERSION = 1
OPSET = 17  # the newest opset JetPack's TensorRT 8.5 parses
IR_VERSION = 8  # the oldest IR that carries opset 17: older ONNX Runtime builds still load it
META_PREFIX = "offroad."
DEFAULT_ROLLOUT_CHUNK = 1024
PARITY_TARGET = 1e-4  # max |delta p| torch vs ONNX Runtime, the contract's target
INPUT_NORMALISATION = (
    "float32 in [0, 1] = uint8 RGB / 255; the M frames of a view stacked as channels, oldest first: "
    "[f0.R, f0.G, f0.B, f1.R, ...]; no mean/std normalisation"
)

# torch packs the LSTM gates (i, f, g, o); ONNX packs them (i, o, f, c)
_TORCH_TO_ONNX_GATES = (0, 3, 1, 2)


def _lstm_reorder(w: np.ndarray, n: int) -> np.ndarray:
    blocks = [w[g * n:(g + 1) * n] for g in range(4)]
    return np.concatenate([blocks[g] for g in _TORCH_TO_ONNX_GATES], axis=0)


def _f32(t: torch.Tensor) -> np.ndarray:
    return t.detach().cpu().float().numpy().copy()


class _Graph:
    """A small builder: unique names, initializers, nodes."""

    def __init__(self, prefix: str = ""):
        self.nodes: list[onnx.NodeProto] = []
        self.inits: list[onnx.TensorProto] = []
        self._n = 0
        self.prefix = prefix

    def name(self, base: str) -> str:
        self._n += 1
        return f"{self.prefix}{base}_{self._n}"

    def const(self, base: str, value) -> str:
        name = self.name(base)
        self.inits.append(numpy_helper.from_array(np.asarray(value), name))
        return name

    def op(self, op_type: str, inputs: list[str], base: str | None = None, n_out: int = 1, **attrs) -> str | list[str]:
        outs = [self.name(base or op_type.lower()) for _ in range(n_out)]
        self.nodes.append(helper.make_node(op_type, inputs, outs, name=self.name(op_type), **attrs))
        return outs[0] if n_out == 1 else outs


def _branch(g: _Graph, x: str, branch, tag: str, keep: int | None = None) -> tuple[str, str | None]:
    """The branch's flattened features, and the activation after layer `keep` if asked."""
    kept = None
    for i, (conv, (left, right, top, bottom)) in enumerate(zip(branch.convs, branch.pads)):
        w = g.const(f"{tag}_conv{i}_w", _f32(conv.weight))
        b = g.const(f"{tag}_conv{i}_b", _f32(conv.bias))
        k = conv.kernel_size
        x = g.op("Conv", [x, w, b], f"{tag}_conv{i}", kernel_shape=list(k), strides=list(conv.stride),
                 pads=[top, left, bottom, right])
        x = g.op("Relu", [x], f"{tag}_relu{i}")
        if i == keep:
            kept = x
    return g.op("Flatten", [x], f"{tag}_features", axis=1), kept  # (C, H, W) order, as torch's flatten


def _path_features(b: _Graph, a: str, read_map: str, model: TerrainModel, config: ModelConfig, shared: bool) -> str:
    """TerrainModel.path_grid and path_features in ONNX: the chunk's actions [kc, H] -> the
    readout map sampled where each step leads, [H, kc, R] (the LSTM's sequence-first layout)."""
    spec, r, hz = config.patch_spec, config.path_readout, config.horizon
    f32 = lambda v: b.const("c", np.array(v, np.float32))  # noqa: E731
    ax1 = b.const("ax1i", np.array(1, np.int64))
    turn = b.op("Mul", [b.op("Tan", [b.op("Mul", [a, f32(config.steer_max_rad)])]), f32(model.path_turn.item())])
    heading = b.op("CumSum", [turn, ax1], "heading")
    ds = f32(model.path_ds_m.item())
    forward = b.op("Mul", [b.op("CumSum", [b.op("Cos", [heading]), ax1]), ds], "forward")
    right = b.op("Mul", [b.op("CumSum", [b.op("Sin", [heading]), ax1]), ds], "right")
    gx = b.op("Mul", [right, f32(2.0 / spec.width_m)], "grid_x")
    gy = b.op("Mul", [b.op("Sub", [f32(spec.ahead_m), forward]), f32(2.0 / spec.length_m)], "grid_y")
    ax2 = b.const("ax2", np.array([2], np.int64))
    grid = b.op("Concat", [b.op("Unsqueeze", [gx, ax2]), b.op("Unsqueeze", [gy, ax2])], "grid", axis=2)  # [kc, H, 2]
    if shared:  # one map, every row's path in one sampling: [1, kc*H, 1, 2] -> [1, R, kc*H, 1]
        grid = b.op("Reshape", [grid, b.const("grid_1", np.array([1, -1, 1, 2], np.int64))])
        out = b.op("GridSample", [read_map, grid], "path_sampled", mode="bilinear", padding_mode="zeros", align_corners=0)
        out = b.op("Reshape", [out, b.const("rkh", np.array([r, -1, hz], np.int64))])  # [R, kc, H]
        return b.op("Transpose", [out], "path_x", perm=[2, 1, 0])
    grid = b.op("Unsqueeze", [grid, ax2])  # [kc, H, 1, 2]: each row its own map
    out = b.op("GridSample", [read_map, grid], "path_sampled", mode="bilinear", padding_mode="zeros", align_corners=0)
    out = b.op("Squeeze", [out, b.const("ax3", np.array([3], np.int64))])  # [kc, R, H]
    return b.op("Transpose", [out], "path_x", perm=[2, 0, 1])


def build_graph(model: TerrainModel, config: ModelConfig, rollout_chunk: int = DEFAULT_ROLLOUT_CHUNK,
                naive_encoder: bool = False) -> onnx.GraphProto:
    """The contract graph. naive_encoder=True builds the comparison graph of bench/planner.py
    instead: the images come in as [K, 3M, H, W] (one copy per sequence) and the encoder runs K times."""
    if rollout_chunk < 1:
        raise ValueError("rollout_chunk must be >= 1")
    model = model.eval()
    n, hz, c = config.hidden_size, config.horizon, config.num_classes
    g = _Graph()
    enc_batch: str | int = "K" if naive_encoder else 1
    img_shape = [enc_batch, config.channels, *config.image_hw]
    inputs = []
    feats = []
    read_map = None
    if config.uses_ground:
        inputs.append(helper.make_tensor_value_info("ground", TensorProto.FLOAT, img_shape))
        feats.append(_branch(g, "ground", model.ground, "ground")[0])
    if config.uses_aerial:
        inputs.append(helper.make_tensor_value_info("aerial", TensorProto.FLOAT, img_shape))
        f, kept = _branch(g, "aerial", model.aerial, "aerial", READOUT_LAYER if config.path_readout else None)
        feats.append(f)
        if kept is not None:
            read_map = g.op("Conv", [kept, g.const("readout_w", _f32(model.readout.weight)), g.const("readout_b", _f32(model.readout.bias))],
                            "read_map", kernel_shape=[1, 1])  # [B, R, h, w]
    inputs.append(helper.make_tensor_value_info("actions", TensorProto.FLOAT, ["K", hz]))

    z = g.op("Concat", feats, "features", axis=1) if len(feats) > 1 else feats[0]
    z = g.op("Gemm", [z, g.const("state_fc_w", _f32(model.state_fc.weight)), g.const("state_fc_b", _f32(model.state_fc.bias))],
             "state_fc", transB=1)
    z = g.op("Relu", [z], "state_fc_relu")
    hc = g.op("Gemm", [z, g.const("state_out_w", _f32(model.state_out.weight)), g.const("state_out_b", _f32(model.state_out.bias))],
              "state", transB=1)  # [B, 2N] -> h0, c0
    h0, c0 = g.op("Split", [hc, g.const("split_hc", np.array([n, n], np.int64))], "hc", n_out=2, axis=1)
    if config.bounded_state:
        h0, c0 = g.op("Tanh", [h0], "h0_bounded"), g.op("Tanh", [c0], "c0_bounded")

    # K, the number of chunks and the chunk size: n_chunks = ceil(K / chunk), kc = ceil(K / n_chunks)
    one = g.const("one", np.array([1], np.int64))
    k = g.op("Shape", ["actions"], "K", start=0, end=1)
    chunk = g.const("max_chunk", np.array([rollout_chunk], np.int64))
    n_chunks = g.op("Div", [g.op("Sub", [g.op("Add", [k, chunk]), one]), chunk], "n_chunks")
    kc = g.op("Div", [g.op("Sub", [g.op("Add", [k, n_chunks]), one]), n_chunks], "kc")
    k_pad = g.op("Mul", [n_chunks, kc], "k_pad")
    pad_rows = g.op("Sub", [k_pad, k], "pad_rows")
    zero = g.const("zero", np.array([0], np.int64))
    act_pads = g.op("Concat", [zero, zero, pad_rows, zero], "act_pads", axis=0)
    acts = g.op("Pad", ["actions", act_pads], "actions_padded")
    acts = g.op("Reshape", [acts, g.op("Concat", [n_chunks, kc, g.const("h", np.array([hz], np.int64))], axis=0)],
                "actions_chunks")  # [n_chunks, kc, H]
    if naive_encoder:  # per-sequence states, chunked like the actions
        st_shape = g.op("Concat", [n_chunks, kc, g.const("n", np.array([n], np.int64))], axis=0)
        st_pads = g.op("Concat", [zero, zero, pad_rows, zero], axis=0)
        h0 = g.op("Reshape", [g.op("Pad", [h0, st_pads]), st_shape], "h0_chunks")
        c0 = g.op("Reshape", [g.op("Pad", [c0, st_pads]), st_shape], "c0_chunks")
        if read_map is not None:  # [K, R, h, w] -> [n_chunks, kc, R, h, w]
            map_shape = g.op("Concat", [n_chunks, kc, g.op("Shape", [read_map], start=1)], axis=0)
            map_pads = g.op("Concat", [zero, zero, zero, zero, pad_rows, zero, zero, zero], axis=0)
            read_map = g.op("Reshape", [g.op("Pad", [read_map, map_pads]), map_shape], "read_map_chunks")
    else:
        h0 = g.op("Unsqueeze", [h0, zero], "h0_1")  # [1, 1, N]
        c0 = g.op("Unsqueeze", [c0, zero], "c0_1")

    # LSTM weights in ONNX layout, head transposed for MatMul
    w_ih = _lstm_reorder(_f32(model.lstm.weight_ih_l0), n)[None]  # [1, 4N, 1 + R]: the steering, then the path's readout
    w_hh = _lstm_reorder(_f32(model.lstm.weight_hh_l0), n)[None]  # [1, 4N, N]
    bias = np.concatenate([_lstm_reorder(_f32(model.lstm.bias_ih_l0), n),
                           _lstm_reorder(_f32(model.lstm.bias_hh_l0), n)])[None]  # [1, 8N]
    lstm_w, lstm_r, lstm_b = g.const("lstm_W", w_ih), g.const("lstm_R", w_hh), g.const("lstm_B", bias)
    head_w = g.const("head_w", _f32(model.head.weight).T.copy())  # [N, C]
    head_b = g.const("head_b", _f32(model.head.bias))

    # the loop body: one chunk of rows through the LSTM and the head
    b = _Graph(prefix="chunk/")
    a = b.op("Gather", [acts, "it"], "a", axis=0)  # [kc, H]
    x = b.op("Unsqueeze", [b.op("Transpose", [a], perm=[1, 0]), b.const("ax2", np.array([2], np.int64))], "x")  # [H, kc, 1]
    if read_map is not None:
        chunk_map = b.op("Gather", [read_map, "it"], "chunk_map", axis=0) if naive_encoder else read_map
        x = b.op("Concat", [x, _path_features(b, a, chunk_map, model, config, shared=not naive_encoder)], "x_path", axis=2)
    if naive_encoder:
        ax0 = b.const("ax0", np.array([0], np.int64))
        ih = b.op("Unsqueeze", [b.op("Gather", [h0, "it"], axis=0), ax0], "init_h")  # [1, kc, N]
        ic = b.op("Unsqueeze", [b.op("Gather", [c0, "it"], axis=0), ax0], "init_c")
    else:
        state_shape = b.op("Concat", [b.const("one", np.array([1], np.int64)), b.op("Shape", [a], start=0, end=1),
                                      b.const("n", np.array([n], np.int64))], axis=0)
        ih = b.op("Expand", [h0, state_shape], "init_h")  # the encoded state, shared by every row
        ic = b.op("Expand", [c0, state_shape], "init_c")
    y = b.op("LSTM", [x, lstm_w, lstm_r, lstm_b, "", ih, ic], "lstm_y", hidden_size=n)  # [H, 1, kc, N]
    y = b.op("Squeeze", [y, b.const("ax1", np.array([1], np.int64))], "y")  # [H, kc, N]
    logits = b.op("Add", [b.op("MatMul", [y, head_w]), head_b], "logits")  # [H, kc, C]
    p = b.op("Softmax", [logits], "p", axis=-1)
    p = b.op("Transpose", [p], "p_rows", perm=[1, 0, 2])  # [kc, H, C]
    b.nodes.append(helper.make_node("Identity", ["cond_in"], ["cond_out"], name="chunk/cond"))
    body = helper.make_graph(
        b.nodes, "rollout_chunk",
        [helper.make_tensor_value_info("it", TensorProto.INT64, []), helper.make_tensor_value_info("cond_in", TensorProto.BOOL, [])],
        [helper.make_tensor_value_info("cond_out", TensorProto.BOOL, []), helper.make_tensor_value_info(p, TensorProto.FLOAT, None)],
        b.inits,
    )
    trips = g.op("Squeeze", [n_chunks], "trips")
    cond = g.const("true", np.array(True))
    chunks = g.op("Loop", [trips, cond], "prob_chunks", body=body)  # [n_chunks, kc, H, C]
    flat = g.op("Reshape", [chunks, g.const("rows_hc", np.array([-1, hz, c], np.int64))], "prob_rows")
    g.nodes.append(helper.make_node("Slice", [flat, zero, k, zero], ["probs"], name="drop_padding"))

    outputs = [helper.make_tensor_value_info("probs", TensorProto.FLOAT, ["K", hz, c])]
    return helper.make_graph(g.nodes, "offroad_terrain", inputs, outputs, g.inits)


def git_revision(repo: Path | None = None) -> str:
    """HEAD of the source tree, '+dirty' when it has uncommitted changes; 'unknown' outside git."""
    cwd = str(repo or Path(__file__).resolve().parents[1])
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=cwd, capture_output=True, text=True, timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=cwd, capture_output=True,
                               text=True, timeout=10).stdout.strip()
        return rev + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def metadata(config: ModelConfig, dataset_hash: str, git_rev: str, rollout_chunk: int) -> dict[str, str]:
    """The metadata properties (all strings; JSON for lists and objects). docs/model.md."""
    inputs = (["ground"] if config.uses_ground else []) + (["aerial"] if config.uses_aerial else []) + ["actions"]
    patch = {}
    if config.uses_aerial:  # the geometry the on-board stack must cut (None in the config: the SPEC's)
        patch = {"aerial_patch": json.dumps(config.patch_spec.to_meta())}
    return {
        "format_version": str(FORMAT_VERSION),
        "variant": config.variant,
        "class_names": json.dumps(list(config.class_names)),
        "horizon": str(config.horizon),
        "history": str(config.history),
        "image_size": json.dumps(list(config.image_hw)),  # [height, width]
        "steer_max_rad": repr(float(config.steer_max_rad)),
        "control_period_s": repr(float(config.control_period_s)),
        "sampling": config.sampling,
        **({"step_m": repr(float(config.step_m))} if config.step_m is not None else {}),
        "dataset_hash": dataset_hash,
        "git_revision": git_rev,
        "input_normalisation": INPUT_NORMALISATION,
        "inputs": json.dumps(inputs),
        "hidden_size": str(config.hidden_size),
        "rollout_chunk": str(rollout_chunk),
        "model_config": config.to_json(),
        **patch,
    }


def to_onnx(model: TerrainModel, config: ModelConfig, dataset_hash: str = "unknown", git_rev: str | None = None,
            rollout_chunk: int = DEFAULT_ROLLOUT_CHUNK, naive_encoder: bool = False) -> onnx.ModelProto:
    graph = build_graph(model, config, rollout_chunk=rollout_chunk, naive_encoder=naive_encoder)
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)], producer_name="offroad",
                          producer_version=str(FORMAT_VERSION),
                          doc_string="offroad terrain model: p(terrain class at t+1..t+H | images, steering sequence)")
    m.ir_version = IR_VERSION
    meta = metadata(config, dataset_hash, git_rev if git_rev is not None else git_revision(), rollout_chunk)
    if naive_encoder:
        meta["naive_encoder"] = "1"  # a benchmark graph, not the contract
    helper.set_model_props(m, {META_PREFIX + k: v for k, v in meta.items()})
    onnx.checker.check_model(m, full_check=True)
    return m


# ---------------------------------------------------------------- parity

def _window_arrays(window: Mapping, config: ModelConfig) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray]:
    """A dataset item (uint8 frame stacks [M, 3, H, W], actions [H]) -> contract inputs."""
    def img(key):
        if not getattr(config, "uses_" + key):
            return None
        x = torch.as_tensor(np.asarray(window[key]))[None]
        return frames_to_input(x).numpy()
    return img("ground"), img("aerial"), np.asarray(window["actions"], np.float32).reshape(1, config.horizon)


def random_windows(config: ModelConfig, count: int, seed: int = 0) -> list[dict]:
    """Random frame stacks and actions, for checking an export where no validation data is at hand."""
    rng = np.random.default_rng(seed)
    shape = (config.history, 3, *config.image_hw)
    out = []
    for _ in range(count):
        w = {"actions": rng.uniform(-1, 1, config.horizon).astype(np.float32)}
        for key in ("ground", "aerial"):
            if getattr(config, "uses_" + key):
                w[key] = rng.integers(0, 256, shape, dtype=np.uint8)
        out.append(w)
    return out


@dataclass
class ParityReport:
    windows: int
    max_abs_diff_windows: float  # over the windows, each with its own action sequence (K = 1)
    max_abs_diff_by_k: dict[int, float]  # random sequences on the first window
    target: float = PARITY_TARGET
    seconds: float = 0.0

    @property
    def max_abs_diff(self) -> float:
        return float(np.max([self.max_abs_diff_windows, *self.max_abs_diff_by_k.values()]))  # NaN stays NaN

    @property
    def ok(self) -> bool:
        return self.max_abs_diff <= self.target  # False for NaN


def parity_check(model: TerrainModel, config: ModelConfig, onnx_path: str | Path, windows: Iterable[Mapping],
                 ks: Iterable[int] = (1, 4096), seed: int = 0) -> ParityReport:
    """max |p_torch - p_onnxruntime| over the windows (K = 1 each, the window's own actions)
    and over K random sequences for each K in `ks`."""
    import onnxruntime as ort

    t0 = time.perf_counter()
    model = model.eval()
    so = ort.SessionOptions()
    so.log_severity_level = 3
    sess = ort.InferenceSession(str(onnx_path), so, providers=["CPUExecutionProvider"])

    def both(gr, ae, actions):
        feeds = {"actions": actions}
        if gr is not None:
            feeds["ground"] = gr
        if ae is not None:
            feeds["aerial"] = ae
        p_ort = sess.run(["probs"], feeds)[0]
        with torch.no_grad():
            p_t = model.plan_probs(None if gr is None else torch.from_numpy(gr), None if ae is None else torch.from_numpy(ae),
                                   torch.from_numpy(actions)).numpy()
        if p_ort.shape != p_t.shape:
            raise AssertionError(f"ONNX output {p_ort.shape} != torch {p_t.shape}")
        return float(np.abs(p_ort - p_t).max())

    worst, count, first = 0.0, 0, None
    for w in windows:
        gr, ae, act = _window_arrays(w, config)
        first = first or (gr, ae)
        worst = float(np.max([worst, both(gr, ae, act)]))  # NaN stays NaN (max() would drop it)
        count += 1
    if first is None:
        first = _window_arrays(random_windows(config, 1, seed)[0], config)[:2]
    rng = np.random.default_rng(seed)
    by_k = {int(k): both(first[0], first[1], rng.uniform(-1, 1, (int(k), config.horizon)).astype(np.float32)) for k in ks}
    return ParityReport(count, worst, by_k, seconds=time.perf_counter() - t0)


# ---------------------------------------------------------------- the function API

@dataclass
class ExportReport:
    path: str
    sha256: str
    bytes: int
    metadata: dict[str, str]
    parity: ParityReport | None = None
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        d = asdict(self)
        if self.parity is not None:
            d["parity"]["max_abs_diff"] = self.parity.max_abs_diff
            d["parity"]["ok"] = self.parity.ok
        return d


def export_onnx(model: TerrainModel, config: ModelConfig, path: str | Path, dataset_hash: str = "unknown",
                parity_windows: Iterable[Mapping] | None = None, parity_ks: Iterable[int] = (1, 4096),
                git_rev: str | None = None, rollout_chunk: int = DEFAULT_ROLLOUT_CHUNK,
                require_parity: bool = True) -> ExportReport:
    """Write `model` to `path` and check it: onnx.checker, then torch vs ONNX Runtime over
    `parity_windows` (None: 16 random windows) and at each K in `parity_ks`. The file is written
    and checked beside `path` and moved there only once it passes, so a model that misses the
    parity target (RuntimeError, when require_parity is set) is never left at `path`, and a
    file there before stays as it was."""
    path = Path(path)
    m = to_onnx(model, config, dataset_hash=dataset_hash, git_rev=git_rev, rollout_chunk=rollout_chunk)
    data = m.SerializeToString()
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix="." + path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes it private; a model file is meant to be copied around
        report = ExportReport(str(path), hashlib.sha256(data).hexdigest(), len(data),
                              {k.removeprefix(META_PREFIX): v for k, v in ((p.key, p.value) for p in m.metadata_props)})
        if parity_windows is None:
            parity_windows = random_windows(config, 16)
            report.notes.append("parity over random windows (no validation windows given)")
        report.parity = parity_check(model, config, tmp, parity_windows, ks=parity_ks)
        if require_parity and not report.parity.ok:
            raise RuntimeError(f"export parity {report.parity.max_abs_diff:.3g} exceeds {report.parity.target:g}: "
                               f"{path} not written" + (" (the file there is as it was)" if path.exists() else ""))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return report


# ---------------------------------------------------------------- `offroad export RUN --out MODEL.onnx`

def main(argv: list[str] | None = None) -> int:
    from trainer import train as tr

    ap = argparse.ArgumentParser(prog="offroad export", description="export a training run's model to ONNX (docs/model.md)")
    ap.add_argument("run", type=Path, help="training run directory (written by offroad train)")
    ap.add_argument("--out", type=Path, required=True, help="the .onnx file to write")
    ap.add_argument("--checkpoint", default="best",
                    help="'best' (the lowest validation loss, the default), 'last', or a checkpoint file")
    ap.add_argument("--parity-windows", type=non_negative_int, default=1000, help="validation windows for the parity check")
    ap.add_argument("--data", default=None, help="dataset for the parity windows (default: the run's)")
    ap.add_argument("--rollout-chunk", type=positive_int, default=DEFAULT_ROLLOUT_CHUNK, help="rows per LSTM call inside the graph")
    ap.add_argument("--no-parity-k4096", action="store_true", help="check parity at K = 1 only (slow machines)")
    args = ap.parse_args(argv)

    try:
        check_output_file(args.out, "--out")  # before the minutes of building and checking
        run = tr.load_run(args.run, checkpoint=args.checkpoint)
    except (FileNotFoundError, ValueError) as e:
        print(f"offroad export: {e}", file=sys.stderr)
        return 2
    windows, source = None, "random"
    data = args.data or run.train_config.data
    if data and args.parity_windows > 0:
        try:
            _, val_ds, _ = tr.open_data(data, run.train_config)
            idx = np.linspace(0, len(val_ds) - 1, min(args.parity_windows, len(val_ds))).astype(int)
            windows, source = (val_ds[int(i)] for i in idx), f"validation windows of {data}"
        except Exception as e:  # noqa: BLE001 - the export still runs, on random windows, and says so
            print(f"offroad export: no validation windows ({e}); checking parity on random windows", file=sys.stderr)
    if windows is None:
        windows = random_windows(run.model_config, max(args.parity_windows, 1))
    try:
        report = export_onnx(run.model, run.model_config, args.out, dataset_hash=run.dataset_hash, parity_windows=windows,
                             parity_ks=(1,) if args.no_parity_k4096 else (1, 4096), rollout_chunk=args.rollout_chunk)
    except RuntimeError as e:
        print(f"offroad export: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"offroad export: cannot write {args.out}: {e.strerror or e}", file=sys.stderr)
        return 2
    d = report.to_dict()
    d["parity"]["source"] = source
    d["checkpoint"] = str(run.checkpoint_path)
    print(json.dumps(d, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())

