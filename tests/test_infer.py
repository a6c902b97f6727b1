"""The on-board model session (onboard/infer): contract checks at load with typed errors,
providers with fallback, warm-up, per-call timing, input checks; no torch on board."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import onnx
import pytest
from conftest import REPO
from model_helpers import export, images_np
from onnx import TensorProto, helper

from onboard.infer import (
    InferConfig,
    InferenceInputError,
    ModelContractError,
    ModelError,
    ModelExpectation,
    ModelFileError,
    ModelMismatchError,
    ModelSession,
    ProviderError,
    stack_frames,
)
from trainer.model import ModelConfig

SIM = ("smooth", "medium", "rough", "obstacle")


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    cfg = ModelConfig(variant="fusion")
    model, path, _ = export(tmp_path_factory.mktemp("infer"), cfg)
    return cfg, model, path


def session(path, **kw):
    expect = kw.pop("expect", ModelExpectation(class_names=SIM, horizon=12))
    return ModelSession(InferConfig(str(path), expect, warmup_runs=kw.pop("warmup_runs", 1), warmup_k=kw.pop("warmup_k", 64), **kw))


def test_loads_runs_and_times(model_file):
    cfg, model, path = model_file
    s = session(path, warmup_runs=2)
    assert s.info.variant == "fusion" and s.info.class_names == SIM and s.horizon == 12
    assert s.active_providers == ("CPUExecutionProvider",)
    assert len(s.warmup_ms) == 2 and s.stats() == {"calls": 0}  # warm-up calls are not counted
    g, a = images_np(cfg)
    actions = np.random.default_rng(0).uniform(-1, 1, (300, 12)).astype(np.float32)
    p = s.run(g, a, actions)
    assert p.shape == (300, 12, 4) and np.allclose(p.sum(-1), 1, atol=1e-5)
    import torch

    ref = model.plan_probs(torch.from_numpy(g), torch.from_numpy(a), torch.from_numpy(actions)).numpy()
    assert np.abs(p - ref).max() < 1e-4
    s.run(g, a, actions[:1])
    st = s.stats()
    assert st["calls"] == 2 and st["median_ms"] > 0 and s.last_call_ms > 0
    d = s.describe()
    assert d["dataset_hash"] == "test-dataset" and d["intra_op_threads"] == 2 and d["allow_spinning"] and d["stop_spinning_between_calls"]


@pytest.mark.parametrize("expect,match", [
    (ModelExpectation(class_names=("smooth", "rough", "obstacle")), "classes"),
    (ModelExpectation(horizon=16), "horizon"),
    (ModelExpectation(variants=("ground",)), "variant"),
    (ModelExpectation(image_hw=(96, 128)), "image size"),
    (ModelExpectation(history=3), "history"),
    (ModelExpectation(control_period_s=0.25), "control period"),
    (ModelExpectation(steer_max_rad=0.4), "full steering"),
])
def test_mismatched_model_is_refused(model_file, expect, match):
    _, _, path = model_file
    with pytest.raises(ModelMismatchError, match=match) as e:
        session(path, expect=expect)
    assert e.value.path == str(path)


def test_truncated_corrupt_missing_files(model_file, tmp_path):
    _, _, path = model_file
    data = Path(path).read_bytes()
    for frac in (0.0001, 0.01, 0.3, 0.7, 0.999):
        cut = tmp_path / f"cut{frac}.onnx"
        cut.write_bytes(data[: int(len(data) * frac)])
        with pytest.raises(ModelError) as e:
            session(cut)
        assert isinstance(e.value, (ModelFileError, ModelContractError)), type(e.value)
    cut = tmp_path / "cut_last_byte.onnx"
    cut.write_bytes(data[:-1])
    with pytest.raises(ModelError):
        session(cut)
    junk = tmp_path / "random.onnx"
    junk.write_bytes(np.random.default_rng(0).integers(0, 256, 100_000, dtype=np.uint8).tobytes())
    with pytest.raises(ModelFileError, match="cannot load"):
        session(junk)
    empty = tmp_path / "empty.onnx"
    empty.write_bytes(b"")
    with pytest.raises(ModelFileError, match="empty"):
        session(empty)
    with pytest.raises(ModelFileError, match="cannot read"):
        session(tmp_path / "does-not-exist.onnx")


def _edit(path, out, fn):
    m = onnx.load(str(path))
    fn(m)
    onnx.save(m, str(out))
    return out


def _set_meta(m, key, value):
    for p in m.metadata_props:
        if p.key == "offroad." + key:
            p.value = value
            return
    m.metadata_props.add(key="offroad." + key, value=value)


def _del_meta(m, *keys):
    keep = [(p.key, p.value) for p in m.metadata_props if p.key.removeprefix("offroad.") not in keys]
    del m.metadata_props[:]
    for k, v in keep:
        m.metadata_props.add(key=k, value=v)


def test_contract_violations(model_file, tmp_path):
    _, _, path = model_file
    # metadata says fusion but the graph lacks the aerial input: a ground model relabelled
    cfg = ModelConfig(variant="ground")
    _, ground_path, _ = export(tmp_path, cfg, name="ground.onnx")
    bad = _edit(ground_path, tmp_path / "relabelled.onnx", lambda m: _set_meta(m, "variant", "fusion"))
    with pytest.raises(ModelContractError, match="missing \\['aerial'\\]"):
        session(bad)
    # a fixed K
    def fix_k(m):
        m.graph.input[-1].type.tensor_type.shape.dim[0].dim_value = 16
    with pytest.raises(ModelContractError, match="dynamic"):
        session(_edit(path, tmp_path / "fixed_k.onnx", fix_k))
    # malformed metadata
    with pytest.raises(ModelContractError, match="malformed"):
        session(_edit(path, tmp_path / "meta.onnx", lambda m: _set_meta(m, "class_names", "smooth,rough")))
    # horizon in the metadata disagrees with the graph
    with pytest.raises(ModelContractError, match="actions"):
        session(_edit(path, tmp_path / "h.onnx", lambda m: _set_meta(m, "horizon", "16")), expect=ModelExpectation())
    # a sampling the contract does not know, a step of no length
    with pytest.raises(ModelContractError, match="sampling 'time'"):
        session(_edit(path, tmp_path / "s.onnx", lambda m: _set_meta(m, "sampling", "time")))
    with pytest.raises(ModelContractError, match="step -0.3 m"):
        session(_edit(path, tmp_path / "m.onnx", lambda m: _set_meta(m, "step_m", "-0.3")))
    # an ONNX model that is not an offroad model at all
    g = helper.make_graph([helper.make_node("Identity", ["x"], ["y"])], "g",
                          [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1])],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1])])
    other = tmp_path / "other.onnx"
    onnx.save(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]), str(other))
    with pytest.raises(ModelContractError, match="not an offroad model"):
        session(other)


def test_what_a_step_is_travels_in_the_metadata(tmp_path):
    # A model learnt from samples every 0.35 m (the paper's field data): each step took 0.175 s
    # at the speed driven; the control period is not compared (the pilot checks the length).
    cfg = ModelConfig(variant="ground", sampling="distance", step_m=0.35, control_period_s=0.175)
    _, path, _ = export(tmp_path, cfg, name="field.onnx")
    info = session(path, expect=ModelExpectation(control_period_s=1 / 6)).info
    assert (info.sampling, info.step_m, info.control_period_s) == ("distance", 0.35, 0.175)
    # sampled per step: the period is the model's own; a model that does not say has no length
    info = session(_edit(path, tmp_path / "old.onnx", lambda m: _del_meta(m, "sampling", "step_m"))).info
    assert (info.sampling, info.step_m) == ("step", None)
    with pytest.raises(ModelMismatchError, match="control period 0.175 s"):
        session(tmp_path / "old.onnx", expect=ModelExpectation(control_period_s=1 / 6))


def test_providers_fall_back_in_order(model_file):
    _, _, path = model_file
    s = session(path, providers=("tensorrt", "cuda", "cpu"))
    assert s.active_providers[-1] == "CPUExecutionProvider"
    import onnxruntime as ort

    if "CUDAExecutionProvider" not in ort.get_available_providers():
        assert set(s.unavailable_providers) >= {"tensorrt", "cuda"}
        with pytest.raises(ProviderError, match="tensorrt"):
            session(path, providers=("tensorrt", "cpu"), require_first_provider=True)
        with pytest.raises(ProviderError, match="none of the providers"):
            session(path, providers=("cuda",))


def test_tensorrt_profile_options():
    from onboard.infer import TensorRTOptions

    o = TensorRTOptions(engine_cache_dir="/var/cache/trt", k_opt=4096).provider_options(12, ("ground", "aerial"), 12, (72, 128))
    assert o["trt_profile_opt_shapes"] == "ground:1x12x72x128,aerial:1x12x72x128,actions:4096x12"
    assert o["trt_profile_min_shapes"].endswith("actions:1x12")
    assert o["trt_engine_cache_enable"] == "1" and o["trt_fp16_enable"] == "1"


def test_bad_inputs_are_refused(model_file):
    cfg, _, path = model_file
    s = session(path)
    g, a = images_np(cfg)
    act = np.zeros((4, 12), np.float32)
    with pytest.raises(InferenceInputError, match="aerial"):
        s.run(g, None, act)
    with pytest.raises(InferenceInputError, match="float32"):
        s.run(g.astype(np.float64), a, act)
    with pytest.raises(InferenceInputError, match="actions"):
        s.run(g, a, np.zeros((4, 11), np.float32))
    with pytest.raises(InferenceInputError, match="actions"):
        s.run(g, a, np.zeros((0, 12), np.float32))
    with pytest.raises(InferenceInputError):
        s.run(g[:, :9], a, act)
    assert np.array_equal(s.run(g[0], a[0], act), s.run(g, a, act))  # a [3M, H, W] stack (onboard.camera) is taken as is


def test_stack_frames_layout():
    frames = np.zeros((4, 72, 128, 3), np.uint8)  # camera layout, oldest first
    for f in range(4):
        frames[f, ..., 0], frames[f, ..., 1], frames[f, ..., 2] = 10 * f, 10 * f + 1, 10 * f + 2
    x = stack_frames(frames)
    assert x.shape == (1, 12, 72, 128) and x.dtype == np.float32
    assert np.allclose(x[0, :, 5, 7] * 255, [10 * f + c for f in range(4) for c in range(3)])
    assert np.array_equal(stack_frames(frames.transpose(0, 3, 1, 2)), x)  # dataset layout gives the same
    with pytest.raises(ValueError):
        stack_frames(np.zeros((72, 128, 3), np.uint8))


def test_onboard_never_imports_torch_or_trainer():
    code = ("import sys, json; import onboard.infer, onboard.plan; "
            "print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in ('torch', 'trainer', 'firmware_sim', 'onnx'))))")
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout) == []
    import re

    for pkg in ("infer", "plan"):
        for f in (REPO / "onboard" / pkg).rglob("*.py"):
            bad = re.findall(r"^\s*(?:import|from)\s+(torch|trainer|firmware_sim)\b", f.read_text(), re.M)
            assert not bad, f"{f} imports {bad}"
