"""ONNX export (trainer/export.py): checker, parity with torch at K = 1 and K = 4096, metadata
round trip, ONNX Runtime alone runs the file, `offroad export RUN --out MODEL.onnx`."""

import json
import subprocess
import sys
import textwrap

import numpy as np
import onnx
import pytest
import torch
from conftest import REPO, offroad_cmd, offroad_in_process
from model_helpers import export, images_np, sharp_model

from onboard.infer.errors import ModelContractError
from onboard.infer.session import parse_metadata
from trainer.export import META_PREFIX, PARITY_TARGET, parity_check, random_windows, to_onnx
from trainer.model import ModelConfig


@pytest.fixture(scope="module")
def fusion(tmp_path_factory):
    cfg = ModelConfig(variant="fusion")
    m, path, report = export(tmp_path_factory.mktemp("fusion"), cfg, parity_ks=(1, 4096))
    return cfg, m, path, report


def test_checker_and_contract_io(fusion):
    cfg, _, path, _ = fusion
    m = onnx.load(str(path))
    onnx.checker.check_model(m, full_check=True)
    ins = {i.name: [d.dim_param or d.dim_value for d in i.type.tensor_type.shape.dim] for i in m.graph.input}
    assert ins == {"ground": [1, 12, 72, 128], "aerial": [1, 12, 72, 128], "actions": ["K", 12]}
    outs = {o.name: [d.dim_param or d.dim_value for d in o.type.tensor_type.shape.dim] for o in m.graph.output}
    assert outs == {"probs": ["K", 12, 4]}
    assert m.opset_import[0].version == 17
    # only standard ONNX ops (TensorRT and any ONNX Runtime build take it)
    assert all(n.domain in ("", "ai.onnx") for n in m.graph.node)
    # the encoder runs once per call: all 8 convolutions sit in the main graph on the batch-1
    # images, none in the per-chunk loop body (which holds the LSTM and the head)
    loop = next(n for n in m.graph.node if n.op_type == "Loop")
    body = next(a.g for a in loop.attribute if a.name == "body")
    assert sum(n.op_type == "Conv" for n in m.graph.node) == 8
    assert {n.op_type for n in body.node} >= {"LSTM", "Softmax"} and not any(n.op_type == "Conv" for n in body.node)


def test_parity_k1_and_k4096(fusion):
    cfg, model, path, report = fusion
    assert report.parity.max_abs_diff_by_k.keys() == {1, 4096}
    assert report.parity.max_abs_diff <= PARITY_TARGET
    # the check is not vacuous: the predictions are far from uniform
    g, a = images_np(cfg)
    p = model.plan_probs(torch.from_numpy(g), torch.from_numpy(a), torch.rand(64, 12) * 2 - 1).numpy()
    assert p.max() > 0.9 and p.min() < 0.02


@pytest.mark.parametrize("chunk,ks", [(1024, (1, 7, 1025, 3000)), (5, (1, 4, 5, 6, 23))])
def test_parity_any_k_and_chunking(tmp_path, chunk, ks):
    """K need not divide into the LSTM chunks: the padded rows are dropped again."""
    cfg = ModelConfig(variant="fusion", horizon=16, class_names=("smooth", "rough", "obstacle"))
    model, path, _ = export(tmp_path, cfg, rollout_chunk=chunk)
    r = parity_check(model, cfg, path, random_windows(cfg, 3, seed=5), ks=ks)
    assert r.max_abs_diff <= PARITY_TARGET, r


@pytest.mark.parametrize("variant", ["ground", "air"])
def test_single_branch_variants(tmp_path, variant):
    cfg = ModelConfig(variant=variant)
    _, path, report = export(tmp_path, cfg, parity_ks=(1, 300))
    names = [i.name for i in onnx.load(str(path)).graph.input]
    assert names == (["ground", "actions"] if variant == "ground" else ["aerial", "actions"])
    assert report.parity.ok


def test_metadata_round_trip(fusion):
    cfg, _, path, report = fusion
    props = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    assert all(k.startswith(META_PREFIX) for k in props)
    info = parse_metadata(str(path), props)
    assert info.variant == "fusion"
    assert info.class_names == cfg.class_names
    assert (info.horizon, info.history, info.image_hw) == (12, 4, (72, 128))
    assert info.steer_max_rad == cfg.steer_max_rad and info.control_period_s == cfg.control_period_s
    assert info.dataset_hash == "test-dataset" and info.git_revision == "0123abc"
    assert info.format_version == 1
    assert "oldest first" in info.input_normalisation
    assert ModelConfig.from_dict(json.loads(props[META_PREFIX + "model_config"])) == cfg
    assert report.metadata["class_names"] == json.dumps(list(cfg.class_names))


def test_naive_graph_matches_the_contract_graph(tmp_path):
    """The benchmark's per-sequence encoder graph computes the same probabilities."""
    import onnxruntime as ort

    cfg = ModelConfig(variant="fusion")
    model = sharp_model(cfg)
    g, a = images_np(cfg)
    actions = np.random.default_rng(0).uniform(-1, 1, (9, 12)).astype(np.float32)
    contract = ort.InferenceSession(to_onnx(model, cfg, git_rev="x").SerializeToString(), providers=["CPUExecutionProvider"])
    naive = ort.InferenceSession(to_onnx(model, cfg, git_rev="x", naive_encoder=True, rollout_chunk=4).SerializeToString(),
                                 providers=["CPUExecutionProvider"])
    p1 = contract.run(None, {"ground": g, "aerial": a, "actions": actions})[0]
    p2 = naive.run(None, {"ground": np.repeat(g, 9, 0), "aerial": np.repeat(a, 9, 0), "actions": actions})[0]
    assert np.abs(p1 - p2).max() < 1e-5


def test_onnxruntime_alone_runs_the_file(fusion, tmp_path):
    """A plain script, isolated interpreter (-I: no project on the path), numpy + onnxruntime only."""
    cfg, model, path, _ = fusion
    g, a = images_np(cfg, seed=3)
    actions = np.random.default_rng(3).uniform(-1, 1, (50, 12)).astype(np.float32)
    np.savez(tmp_path / "inputs.npz", ground=g, aerial=a, actions=actions)
    script = tmp_path / "plain.py"
    script.write_text(textwrap.dedent(f"""
        import json, sys
        import numpy as np
        import onnxruntime as ort
        s = ort.InferenceSession({str(path)!r}, providers=["CPUExecutionProvider"])
        meta = s.get_modelmeta().custom_metadata_map
        x = dict(np.load({str(tmp_path / "inputs.npz")!r}))
        p = s.run(["probs"], x)[0]
        np.save({str(tmp_path / "probs.npy")!r}, p)
        bad = [m for m in sys.modules if m.split(".")[0] in ("torch", "trainer", "onboard", "firmware_sim", "onnx")]
        print(json.dumps({{"shape": list(p.shape), "classes": json.loads(meta["offroad.class_names"]), "imported": bad}}))
    """))
    out = subprocess.run([sys.executable, "-I", str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout.strip().splitlines()[-1])
    assert res == {"shape": [50, 12, 4], "classes": list(cfg.class_names), "imported": []}
    p = np.load(tmp_path / "probs.npy")
    ref = model.plan_probs(torch.from_numpy(g), torch.from_numpy(a), torch.from_numpy(actions)).numpy()
    assert np.abs(p - ref).max() <= PARITY_TARGET


def test_cli_export_of_a_training_run(tmp_path, capsys):
    run = tmp_path / "run"
    code, _, stderr = offroad_in_process(capsys, "train", "--data", "synthetic:48", "--run-dir", str(run), "--max-steps", "2",
                                         "--batch-size", "4", "--hidden-size", "32", "--no-progress", "--eval-every", "2")
    assert code == 0, stderr
    out = tmp_path / "model.onnx"
    r = subprocess.run(offroad_cmd("export", str(run), "--out", str(out), "--parity-windows", "12"),
                       cwd=REPO, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["parity"]["ok"] and report["parity"]["windows"] == 12
    assert report["parity"]["source"].startswith("validation windows")
    assert set(report["parity"]["max_abs_diff_by_k"]) == {"1", "4096"}
    assert report["metadata"]["hidden_size"] == "32"
    assert len(report["metadata"]["dataset_hash"]) == 16  # the run's dataset, not a placeholder
    assert out.exists() and report["bytes"] == out.stat().st_size
    code, _, stderr = offroad_in_process(capsys, "export", str(tmp_path / "nope"), "--out", str(out))
    assert code == 2 and "no checkpoints" in stderr


def test_metadata_carries_the_aerial_patch(fusion, tmp_path):
    """A model's aerial patch geometry travels in its metadata: the SPEC's when it learnt from
    that, the paper's simulated camera's when it learnt from that; none for ground-only."""
    from onboard.aerial import PATCHES, PatchSpec

    _, _, path, _ = fusion
    props = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    assert json.loads(props[META_PREFIX + "aerial_patch"]) == PatchSpec().to_meta()
    assert parse_metadata(str(path), props).aerial_patch == PatchSpec()
    # a model from before the key existed learnt from the SPEC's patch
    old = {k: v for k, v in props.items() if k != META_PREFIX + "aerial_patch"}
    assert parse_metadata(str(path), old).aerial_patch == PatchSpec()
    sim = PATCHES["sim"]
    cfg = ModelConfig(variant="air", aerial_patch_m=(sim.width_m, sim.length_m, sim.ahead_m))
    _, air, _ = export(tmp_path, cfg, name="air.onnx", parity_ks=(1,))
    props = {p.key: p.value for p in onnx.load(str(air)).metadata_props}
    assert parse_metadata(str(air), props).aerial_patch == sim
    assert ModelConfig.from_dict(json.loads(props[META_PREFIX + "model_config"])) == cfg
    _, ground, _ = export(tmp_path, ModelConfig(variant="ground"), name="ground.onnx", parity_ks=(1,))
    props = {p.key: p.value for p in onnx.load(str(ground)).metadata_props}
    assert META_PREFIX + "aerial_patch" not in props and parse_metadata(str(ground), props).aerial_patch is None
    bad = {**old, META_PREFIX + "aerial_patch": json.dumps({"width_m": 30.0})}
    with pytest.raises(ModelContractError, match="aerial patch"):
        parse_metadata(str(path), bad)



def over_sharp_model(cfg: ModelConfig):
    """A model whose logits are so large that the float32 summation order of torch and ONNX
    Runtime shows in the probabilities where two classes come close (7e-4 at K = 4096)."""
    m = sharp_model(cfg)
    with torch.no_grad():
        m.head.weight.mul_(1000.0)
    return m


def test_a_failed_parity_check_leaves_nothing_at_out(tmp_path):
    """The model is written and checked beside --out and moved there only once it passes: one
    that misses the parity target leaves no file at --out and no temporary beside it, and a model
    already there stays as it was."""
    from trainer.export import export_onnx

    cfg = ModelConfig(variant="ground")
    bad = over_sharp_model(cfg)
    out = tmp_path / "models" / "ground.onnx"
    with pytest.raises(RuntimeError, match="exceeds 0.0001: .*ground.onnx not written$"):
        export_onnx(bad, cfg, out, parity_windows=random_windows(cfg, 2), parity_ks=(1, 4096))
    assert list(out.parent.iterdir()) == []
    _, _, good = export(tmp_path / "models", cfg, name="ground.onnx")
    kept = out.read_bytes()
    with pytest.raises(RuntimeError, match="the file there is as it was"):
        export_onnx(bad, cfg, out, parity_windows=random_windows(cfg, 2), parity_ks=(1, 4096))
    assert out.read_bytes() == kept and list(out.parent.iterdir()) == [out]
    assert good.parity.ok and good.path == str(out)
    # asked not to insist, the file is written whatever the parity
    loose = export_onnx(bad, cfg, tmp_path / "loose.onnx", parity_windows=random_windows(cfg, 2), parity_ks=(4096,),
                        require_parity=False)
    assert not loose.parity.ok and (tmp_path / "loose.onnx").stat().st_size == loose.bytes


def test_a_model_of_nan_fails_the_parity_check(tmp_path):
    """NaN probabilities (in torch and ONNX Runtime alike) are no parity: every difference is
    NaN, and a NaN never passes as the largest of them."""
    from trainer.export import export_onnx

    cfg = ModelConfig(variant="ground")
    nan = sharp_model(cfg)
    with torch.no_grad():
        nan.head.bias.fill_(float("nan"))
    with pytest.raises(RuntimeError, match="export parity nan exceeds"):
        export_onnx(nan, cfg, tmp_path / "nan.onnx", parity_windows=random_windows(cfg, 2), parity_ks=(1, 8))
    assert not (tmp_path / "nan.onnx").exists()


@pytest.mark.parametrize("variant", ["fusion", "air"])
def test_path_readout_exports_with_parity_on_both_graphs(tmp_path, variant):
    """The readout's dead reckoning and sampling in standard ops (CumSum, Tan, Cos, Sin,
    GridSample), in the contract graph (one map for every row) and the naive one (a map per row),
    chunked with padding (K = 23 in chunks of 5)."""
    import onnxruntime as ort

    cfg = ModelConfig(variant=variant, path_readout=4)
    model, path, report = export(tmp_path, cfg, parity_ks=(1, 23), rollout_chunk=5)
    assert report.parity.max_abs_diff <= PARITY_TARGET
    body = next(a.g for n in onnx.load(str(path)).graph.node if n.op_type == "Loop" for a in n.attribute if a.name == "body")
    assert {"GridSample", "CumSum", "Tan"} <= {n.op_type for n in body.node}
    g, a = images_np(cfg)
    feeds = {"aerial": a} | ({"ground": g} if g is not None else {})
    actions = np.random.default_rng(1).uniform(-1, 1, (9, 12)).astype(np.float32)
    naive = ort.InferenceSession(to_onnx(model, cfg, git_rev="x", naive_encoder=True, rollout_chunk=4).SerializeToString(),
                                 providers=["CPUExecutionProvider"])
    p_naive = naive.run(None, {k: np.repeat(v, 9, 0) for k, v in feeds.items()} | {"actions": actions})[0]
    p_torch = model.plan_probs(*(None if x is None else torch.from_numpy(x) for x in (g, a)), torch.from_numpy(actions)).numpy()
    assert np.abs(p_naive - p_torch).max() <= PARITY_TARGET
    # the readout counts: without it the same weights predict otherwise
    with torch.no_grad():
        model.readout.weight.zero_(), model.readout.bias.zero_()
    p_blind = model.plan_probs(*(None if x is None else torch.from_numpy(x) for x in (g, a)), torch.from_numpy(actions)).numpy()
    assert np.abs(p_blind - p_torch).max() > 1e-3
