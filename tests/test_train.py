"""Training (trainer/train.py): the run directory, checkpoint/resume equal to an uninterrupted
run, kill -9 then automatic resume (a real subprocess), the window format, and
DistributedDataParallel under a real torchrun (gloo on CPU)."""

import dataclasses
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import REPO, offroad_in_process

from trainer.batch import DatasetFormatError, DatasetInfo, ListWindows, check_item, collate
from trainer.synthetic import open_synthetic
from trainer.train import TrainConfig, best_checkpoint_path, checkpoint_paths, load_checkpoint, load_run, mirror, train

WORKER = REPO / "tests" / "train_worker.py"
TORCHRUN = Path(sys.executable).with_name("torchrun")


def small(run_dir, **kw) -> TrainConfig:
    base = dict(run_dir=str(run_dir), batch_size=4, hidden_size=32, lr=1e-3, max_steps=6, eval_every=3, checkpoint_every=3,
                progress=False, val_max_windows=16, keep_checkpoints=10)
    return TrainConfig(**{**base, **kw})


def same_weights(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def max_diff(a: dict, b: dict) -> float:
    return max((a[k].float() - b[k].float()).abs().max().item() for k in a)


def test_run_directory_with_an_in_memory_dataset(tmp_path):
    tr, va, info = open_synthetic(48)
    # what hides each validation window's path: none, grass, canopy, both, and unknown (-1)
    hidden = [(-1, 0, 1, 2, 3)[i % 5] for i in range(len(va))]
    train_ds, val_ds = ListWindows([tr[i] for i in range(len(tr))]), ListWindows([{**va[i], "hidden": hidden[i]} for i in range(len(va))])
    model = train(small(tmp_path, max_steps=6, keep_checkpoints=1), train_ds, val_ds, info.to_dict())  # info as a plain dict
    cfg = json.loads((tmp_path / "config.json").read_text())
    assert cfg["model"]["class_names"] == list(info.class_names) and cfg["dataset"]["dataset_hash"] == info.dataset_hash
    rows = (tmp_path / "metrics.csv").read_text().strip().splitlines()
    assert rows[0].startswith("step,epoch") and len(rows) == 1 + 6
    val = json.loads((tmp_path / "val_accuracy.json").read_text())["evaluations"]
    assert [e["step"] for e in val] == [3, 6]
    assert len(val[-1]["horizon_accuracy"]) == 12 and all(0 <= v <= 1 for v in val[-1]["horizon_accuracy"])
    assert "turn_horizon_accuracy" in val[-1] and val[-1]["windows"] == 12
    assert (tmp_path / "val_accuracy.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in checkpoint_paths(tmp_path)] == ["step_00000006.pt"]  # keep_checkpoints=1
    ck = load_checkpoint(checkpoint_paths(tmp_path)[0])
    assert ck["step"] == 6 and {"model", "optimizer", "rng", "epoch", "batch_in_epoch"} <= ck.keys()
    run = load_run(tmp_path)
    assert same_weights(run.model.state_dict(), model.state_dict()) and run.dataset_hash == info.dataset_hash
    # best.pt: the evaluation with the lowest validation loss, what export takes by default
    best_step = min(val, key=lambda e: e["val_loss"])["step"]
    assert json.loads((tmp_path / "val_accuracy.json").read_text())["best"]["step"] == best_step
    best = load_run(tmp_path, "best")
    assert best.step == best_step and best.checkpoint_path.name == "best.pt"
    # the steering's effect: mean total variation, own actions vs negated, per horizon step
    from trainer.batch import collate
    from trainer.model import frames_to_input

    b = collate([val_ds[i] for i in range(len(val_ds))])
    with torch.no_grad():
        g, a = frames_to_input(b["ground"]), frames_to_input(b["aerial"])
        p, q = model.eval()(g, a, b["actions"]).softmax(-1), model(g, a, -b["actions"]).softmax(-1)
    tv = (0.5 * (p - q).abs().sum(-1)).mean(0).numpy()
    assert np.allclose(val[-1]["action_sensitivity_tv"], tv, atol=1e-6) and tv.max() > 0
    # per class over every step: true rows, predicted columns; recall and precision from them
    y, pred = b["labels"].numpy().ravel(), p.argmax(-1).numpy().ravel()
    conf = np.array([[np.sum((y == t) & (pred == c)) for c in range(4)] for t in range(4)])
    assert val[-1]["confusion_truth_rows_pred_cols"] == conf.tolist()
    for c in range(4):
        want = conf[c, c] / conf[c].sum() if conf[c].sum() else None
        assert val[-1]["class_recall"][c] == pytest.approx(want) if want is not None else val[-1]["class_recall"][c] is None
    # accuracy on the windows whose path a view cannot see, and on those neither view misses
    correct = (p.argmax(-1) == b["labels"]).double().numpy()
    h = np.array(hidden)
    for name, sel in (("grass", (h >= 0) & (h & 1 > 0)), ("canopy", (h >= 0) & (h & 2 > 0)), ("clear", h == 0),
                      ("turn", b["turn"].numpy()), ("straight", ~b["turn"].numpy())):
        if not sel.any():
            assert f"{name}_windows" not in val[-1], name
            continue
        assert val[-1][f"{name}_windows"] == sel.sum(), name
        assert np.allclose(val[-1][f"{name}_horizon_accuracy"], correct[sel].mean(0), atol=1e-9), name
    assert all(val[-1].get(f"{n}_windows") for n in ("grass", "canopy", "clear"))


def test_best_checkpoint_follows_the_validation_loss_across_resumes(tmp_path, monkeypatch):
    """best.pt is the evaluation with the lowest finite loss (a tie keeps the earlier one, NaN and
    an empty validation set never count); a resumed run keeps it, a fresh start drops it."""
    import trainer.train as tr_mod

    losses = {2: float("nan"), 4: 3.0, 6: 5.0, 8: 3.0, 10: 4.0, 12: 2.0}
    real = tr_mod.evaluate

    def forced(model, val_ds, mc, config, rank, world):
        ev = real(model, val_ds, mc, config, rank, world)
        step = forced.step
        forced.step += config.eval_every
        return ev | {"val_loss": forced.losses[step]}

    monkeypatch.setattr(tr_mod, "evaluate", forced)
    tr, va, info = open_synthetic(48)
    forced.step, forced.losses = 2, losses
    train(small(tmp_path, max_steps=10, eval_every=2, checkpoint_every=5), tr, va, info)
    doc = json.loads((tmp_path / "val_accuracy.json").read_text())
    assert doc["best"]["step"] == 4 and doc["best"]["val_loss"] == 3.0  # not the NaN first, not the tie at 8
    assert load_run(tmp_path, "best").step == 4 and load_checkpoint(tmp_path / "checkpoints" / "best.pt")["best"]["step"] == 4
    # resumed from step 10: best.pt stays until step 12 beats it
    forced.step = 12
    train(small(tmp_path, max_steps=12, eval_every=2, checkpoint_every=5), tr, va, info)
    assert load_run(tmp_path, "best").step == 12
    assert json.loads((tmp_path / "val_accuracy.json").read_text())["best"]["step"] == 12
    # resumed from an earlier checkpoint (step 5): the best.pt of step 12 is not in its history, so
    # it goes, and the next evaluation writes the new best (step 4's file is gone)
    forced.step, forced.losses = 6, {6: 4.5}
    train(small(tmp_path, max_steps=6, eval_every=2, checkpoint_every=5, resume=str(tmp_path / "checkpoints" / "step_00000005.pt")),
          tr, va, info)
    assert load_run(tmp_path, "best").step == 6
    assert json.loads((tmp_path / "val_accuracy.json").read_text())["best"] == {
        "step": 6, "val_loss": 4.5, "by": "val_loss", "checkpoint": "checkpoints/best.pt"}
    # a fresh start in the same directory: no best until its own evaluation, and an empty
    # validation set never makes one (export then takes the last checkpoint)
    monkeypatch.setattr(tr_mod, "evaluate", lambda *a: real(*a) | {"windows": 0, "val_loss": 0.0})
    train(small(tmp_path, max_steps=4, eval_every=2, checkpoint_every=2, no_auto_resume=True), tr, va, info)
    assert not (tmp_path / "checkpoints" / "best.pt").exists()
    assert json.loads((tmp_path / "val_accuracy.json").read_text())["best"] is None
    assert load_run(tmp_path, "best").checkpoint_path.name.startswith("step_")


def test_loss_goes_down(tmp_path):
    tr, va, info = open_synthetic(12)  # 9 training windows: it has to fit them
    train(small(tmp_path, max_steps=40, lr=3e-3, eval_every=40, checkpoint_every=40), tr, va, info)
    losses = [float(r.split(",")[3]) for r in (tmp_path / "metrics.csv").read_text().strip().splitlines()[1:]]
    assert np.mean(losses[-6:]) < np.mean(losses[:6]) - 0.5


def test_class_weights_weigh_the_training_loss_only(tmp_path):
    """--class-weights 1,1,1,1 is the unweighted loss exactly; another weighting trains other
    weights from the same start; a wrong count or a non-positive weight is refused with the reason."""
    tr, va, info = open_synthetic(12)
    runs = {}
    for name, w in (("plain", None), ("ones", "1,1,1,1"), ("obstacle", "1,1,1,8")):
        train(small(tmp_path / name, max_steps=3, eval_every=3, checkpoint_every=3, class_weights=w), tr, va, info)
        runs[name] = load_checkpoint(checkpoint_paths(tmp_path / name)[-1])
    assert same_weights(runs["plain"]["model"], runs["ones"]["model"])
    assert not same_weights(runs["plain"]["model"], runs["obstacle"]["model"])
    assert runs["obstacle"]["train_config"]["class_weights"] == "1,1,1,8"
    val = [json.loads((tmp_path / n / "val_accuracy.json").read_text())["evaluations"][-1]["val_loss"] for n in ("plain", "ones")]
    assert val[0] == val[1]  # the validation loss is unweighted whatever the training's weights
    for bad, why in (("1,1,1", "needs 4 positive weights"), ("1,1,0,1", "needs 4 positive weights"), ("a,b,c,d", "numbers")):
        with pytest.raises(ValueError, match=why):
            train(small(tmp_path / "bad", class_weights=bad), tr, va, info)


def test_mirror_flips_both_views_and_negates_the_steering_of_the_same_samples():
    torch.manual_seed(0)
    g, a = torch.rand(4000, 12, 3, 5), torch.rand(4000, 12, 3, 5)
    act = torch.rand(4000, 6) * 2 - 1
    assert mirror(g, a, act, 0.0) == (g, a, act)
    g1, a1, x1 = mirror(g, a, act, 1.0)
    assert torch.equal(g1, g.flip(-1)) and torch.equal(a1, a.flip(-1)) and torch.equal(x1, -act)
    gh, ah, xh = mirror(g, a, act, 0.5)
    flipped = (xh == -act).all(1)
    assert 0.45 < flipped.float().mean().item() < 0.55
    assert torch.equal(gh[flipped], g[flipped].flip(-1)) and torch.equal(ah[flipped], a[flipped].flip(-1))
    assert torch.equal(gh[~flipped], g[~flipped]) and torch.equal(ah[~flipped], a[~flipped])
    g2, a2, _ = mirror(None, a, act, 1.0)  # a single-view model's missing view stays missing
    assert g2 is None and torch.equal(a2, a.flip(-1))


def test_mirror_trains_other_weights_and_is_recorded(tmp_path):
    tr, va, info = open_synthetic(12)
    runs = {}
    for name, share in (("plain", 0.0), ("mirrored", 0.5)):
        train(small(tmp_path / name, max_steps=3, eval_every=3, checkpoint_every=3, mirror=share), tr, va, info)
        runs[name] = load_checkpoint(checkpoint_paths(tmp_path / name)[-1])
    assert not same_weights(runs["plain"]["model"], runs["mirrored"]["model"])
    assert json.loads((tmp_path / "mirrored" / "config.json").read_text())["train"]["mirror"] == 0.5
    with pytest.raises(ValueError, match="from 0 to 1"):
        train(small(tmp_path / "bad", mirror=1.5), tr, va, info)


def test_resume_gives_the_uninterrupted_result(tmp_path, capsys):
    """Across an epoch boundary (9 batches per epoch here) and with dropout (RNG state restored)."""
    tr, va, info = open_synthetic(48)
    full = train(small(tmp_path / "full", max_steps=12, checkpoint_every=5, dropout=0.3), tr, va, info)
    part = tmp_path / "part"
    train(small(part, max_steps=5, checkpoint_every=5, dropout=0.3), tr, va, info)
    assert [p.name for p in checkpoint_paths(part)] == ["step_00000005.pt"]
    resumed = train(small(part, max_steps=12, checkpoint_every=5, dropout=0.3), tr, va, info)  # the run dir's last checkpoint
    assert same_weights(full.state_dict(), resumed.state_dict())
    # the same training losses, no duplicated rows (the short run's evaluation at its last step is its own)
    strip = lambda p: [r.split(",")[:2] + r.split(",")[3:6] for r in (p / "metrics.csv").read_text().splitlines()]  # noqa: E731
    assert strip(part) == strip(tmp_path / "full")
    # an explicit checkpoint into a fresh directory
    other = train(small(tmp_path / "other", max_steps=12, checkpoint_every=5, dropout=0.3,
                        resume=str(tmp_path / "full" / "checkpoints" / "step_00000005.pt")), tr, va, info)
    assert same_weights(full.state_dict(), other.state_dict())
    # a checkpoint from before a config field existed (here aerial_patch_m) resumes: the field's
    # default is what it was trained with
    old = tmp_path / "old"
    train(small(old, max_steps=5, checkpoint_every=5, dropout=0.3), tr, va, info)
    ck_path = checkpoint_paths(old)[-1]
    ck = load_checkpoint(ck_path)
    del ck["model_config"]["aerial_patch_m"]
    torch.save(ck, ck_path)
    resumed_old = train(small(old, max_steps=12, checkpoint_every=5, dropout=0.3), tr, va, info)
    assert same_weights(full.state_dict(), resumed_old.state_dict())
    # a checkpoint from before the steps' length was recorded (no sampling, step_m nor period)
    # resumes and takes the run's, here of a dataset sampled every 0.35 m; its weights are those
    # of the same steps (the step's length says what the data was, not how the model computes)
    field = dataclasses.replace(info, sampling={"by": "distance", "step_s": 0.2, "step_m": 0.35})
    pre = tmp_path / "pre-sampling"
    train(small(pre, max_steps=5, checkpoint_every=5, dropout=0.3), tr, va, field)
    ck_path = checkpoint_paths(pre)[-1]
    ck = load_checkpoint(ck_path)
    assert ck["model_config"]["sampling"] == "distance" and ck["model_config"]["step_m"] == 0.35
    for key in ("sampling", "step_m", "control_period_s"):
        del ck["model_config"][key]
    torch.save(ck, ck_path)
    capsys.readouterr()
    resumed_pre = train(small(pre, max_steps=12, checkpoint_every=5, dropout=0.3), tr, va, field)
    assert f"resumed from {ck_path} at step 5" in capsys.readouterr().err
    assert same_weights(full.state_dict(), resumed_pre.state_dict())
    after = load_checkpoint(checkpoint_paths(pre)[-1])["model_config"]
    assert (after["sampling"], after["step_m"], after["control_period_s"]) == ("distance", 0.35, 0.2)
    # a mismatched run directory is refused
    with pytest.raises(ValueError, match=r"--hidden-size 32 \(this run's 16\)"):
        train(small(part, max_steps=13, hidden_size=16), tr, va, info)


def test_resume_with_other_settings_that_decide_the_weights_is_refused(tmp_path):
    """Each setting that decides the weights is named with the checkpoint's value and this run's,
    before any step; the ones that do not (a longer run, other evaluation and checkpoint
    intervals) resume to the weights of an uninterrupted run."""
    tr, va, info = open_synthetic(48)
    run = tmp_path / "run"
    train(small(run, max_steps=5, checkpoint_every=5, dropout=0.3), tr, va, info)
    before = (run / "config.json").read_text()
    changed = dict(lr=2e-3, batch_size=8, seed=3, mirror=0.5, l2=1e-5, class_weights="1,1,1,4", view_dropout=0.3,
                   val_max_windows=8, dropout=0.1, ema_decay=0.9)
    with pytest.raises(ValueError) as refused:
        train(small(run, max_steps=12, checkpoint_every=5, **changed), tr, va, info)
    said = str(refused.value)
    for words in ("--lr 0.001 (this run's 0.002)", "--batch-size 4 (this run's 8)", "--seed 0 (this run's 3)",
                  "--mirror 0.0 (this run's 0.5)", "--l2 1e-06 (this run's 1e-05)", "--class-weights none (this run's 1,1,1,4)",
                  "--view-dropout 0.0 (this run's 0.3)", "--val-max-windows 16 (this run's 8)", "--dropout 0.3 (this run's 0.1)",
                  "--ema-decay 0.0 (this run's 0.9)", "another --run-dir", "--no-auto-resume"):
        assert words in said, (words, said)
    assert "\n" not in said and (run / "config.json").read_text() == before  # nothing of the run touched
    assert [p.name for p in checkpoint_paths(run)] == ["step_00000005.pt"]
    shutil.copy(checkpoint_paths(run)[0], tmp_path / "run-5.pt")
    with pytest.raises(ValueError, match=r"--lr 0.001 \(this run's 0.002\)"):  # a checkpoint named, into another folder too
        train(small(tmp_path / "other", lr=2e-3, dropout=0.3, resume=str(checkpoint_paths(run)[0])), tr, va, info)
    # the same class weights written otherwise are the same weights
    weighted = tmp_path / "weighted"
    train(small(weighted, max_steps=3, checkpoint_every=3, class_weights="1,1,1,4"), tr, va, info)
    train(small(weighted, max_steps=4, checkpoint_every=4, class_weights="1.0,1,1,4.0"), tr, va, info)
    # anew in the same folder with --no-auto-resume (the run before's checkpoints set aside, so
    # its step 5 neither wins a later resume or `export --checkpoint last` nor prunes this run's),
    # or continued with the settings free to change
    train(small(run, max_steps=2, no_auto_resume=True, **changed), tr, va, info)
    assert [p.name for p in checkpoint_paths(run)] == ["step_00000002.pt"]
    (aside,) = run.glob("checkpoints.replaced-*")
    assert (aside / "step_00000005.pt").is_file()
    full = train(small(tmp_path / "full", max_steps=8, checkpoint_every=5, dropout=0.3), tr, va, info)
    resumed = train(small(run, max_steps=8, checkpoint_every=4, eval_every=4, keep_checkpoints=2, tensorboard=False,
                          torch_threads=torch.get_num_threads(), dropout=0.3, resume=str(tmp_path / "run-5.pt")), tr, va, info)
    assert same_weights(full.state_dict(), resumed.state_dict())


def test_resuming_an_older_checkpoint_sets_the_later_ones_aside(tmp_path, capsys):
    """--resume of step 2 in a run that went on to step 6: the later checkpoints are set aside
    (kept), so this run's own are neither pruned in their place nor beaten by them at the next
    resume; the run ends on the weights of one never interrupted."""
    tr, va, info = open_synthetic(48)
    run = tmp_path / "run"
    train(small(run, max_steps=6, checkpoint_every=2, eval_every=2, keep_checkpoints=3), tr, va, info)
    assert [p.name for p in checkpoint_paths(run)] == ["step_00000002.pt", "step_00000004.pt", "step_00000006.pt"]
    shutil.copy(checkpoint_paths(run)[0], tmp_path / "at-2.pt")
    best_step = load_checkpoint(best_checkpoint_path(run))["step"]
    first = train(small(run, max_steps=5, checkpoint_every=2, eval_every=2, keep_checkpoints=3, resume=str(tmp_path / "at-2.pt")),
                  tr, va, info)
    assert "the checkpoints after step 2 are set aside" in capsys.readouterr().err
    assert [p.name for p in checkpoint_paths(run)] == ["step_00000002.pt", "step_00000004.pt", "step_00000005.pt"]
    (aside,) = run.glob("checkpoints.replaced-*")
    # and the best of those later steps with them (the resumed run writes its own)
    assert sorted(p.name for p in aside.iterdir()) == sorted(["step_00000004.pt", "step_00000006.pt"] + (["best.pt"] if best_step > 2 else []))
    again = train(small(run, max_steps=5, checkpoint_every=2, eval_every=2, keep_checkpoints=3), tr, va, info)  # resumes its own 5
    whole = train(small(tmp_path / "whole", max_steps=5, checkpoint_every=2, eval_every=2, keep_checkpoints=3), tr, va, info)
    assert same_weights(first.state_dict(), whole.state_dict()) and same_weights(again.state_dict(), whole.state_dict())


def test_ema_validates_and_exports_the_average_of_the_weights_and_resumes_it(tmp_path):
    """The average leaves training alone (the same weights step by step as without it); after
    two steps it is decay x the first step's weights + (1 - decay) x the second's; validation,
    best.pt and load_run (export) take it; a resumed run continues it."""
    tr, va, info = open_synthetic(48)
    d = 0.75
    plain = tmp_path / "plain"
    train(small(plain, max_steps=2, eval_every=2, checkpoint_every=1), tr, va, info)
    w1, w2 = (load_checkpoint(p)["model"] for p in checkpoint_paths(plain))
    ema = tmp_path / "ema"
    train(small(ema, max_steps=2, eval_every=2, checkpoint_every=1, ema_decay=d), tr, va, info)
    ck = load_checkpoint(checkpoint_paths(ema)[-1])
    assert same_weights(ck["model"], w2) and ck["ema_n_averaged"] == 2
    assert max_diff(ck["ema_model"], {k: d * w1[k].float() + (1 - d) * w2[k].float() for k in w1}) < 1e-6
    assert max_diff(ck["ema_model"], w2) > 1e-4  # the average is not the last weights
    assert same_weights(load_run(ema, "best").model.state_dict(), ck["ema_model"])
    assert same_weights(load_run(plain, "best").model.state_dict(), w2)
    val = lambda run: json.loads((run / "val_accuracy.json").read_text())["evaluations"][-1]["val_loss"]  # noqa: E731
    assert val(ema) != val(plain)
    # resumed at step 3 of 6, the average is that of the uninterrupted run
    full = tmp_path / "full"
    train(small(full, max_steps=6, ema_decay=d), tr, va, info)
    part = tmp_path / "part"
    train(small(part, max_steps=3, ema_decay=d), tr, va, info)
    train(small(part, max_steps=6, ema_decay=d), tr, va, info)
    a, b = (load_checkpoint(checkpoint_paths(r)[-1]) for r in (full, part))
    assert same_weights(a["ema_model"], b["ema_model"]) and same_weights(a["model"], b["model"])
    with pytest.raises(ValueError, match="--ema-decay must be in"):
        small(tmp_path / "bad", ema_decay=1.0)


def test_an_empty_split_is_refused_before_training(tmp_path):
    tr, va, info = open_synthetic(24)
    for train_ds, val_ds, empty in ((ListWindows([]), va, "no training windows"), (tr, ListWindows([]), "no validation windows"),
                                    (ListWindows([]), ListWindows([]), "no training and no validation windows")):
        with pytest.raises(ValueError, match=empty + ".*collect more drives"):
            train(small(tmp_path, check_items=False), train_ds, val_ds, info)
    assert not (tmp_path / "config.json").exists()


def test_rng_state_round_trips_and_a_cpu_state_loads_anywhere():
    """The random streams a checkpoint keeps: restored, the next draws are those after the save.
    A state saved on the CPU has no GPU stream, and restoring it for a GPU leaves that stream be."""
    import random

    from trainer.train import _rng_state, _set_rng_state

    state = _rng_state(torch.device("cpu"))
    assert "cuda" not in state
    drawn = (torch.rand(4), np.random.rand(4), random.random())
    torch.manual_seed(123)
    np.random.seed(123)
    random.seed(123)
    _set_rng_state(state, torch.device("cpu"))
    again = (torch.rand(4), np.random.rand(4), random.random())
    assert torch.equal(drawn[0], again[0]) and np.array_equal(drawn[1], again[1]) and drawn[2] == again[2]
    _set_rng_state(state, torch.device("cuda"))  # a CPU checkpoint resumed on a GPU: no GPU stream to restore
    assert torch.equal(torch.rand(4), drawn[0])


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_resume_on_cuda_continues_the_gpu_random_stream(tmp_path):
    """On a GPU dropout and the mirror draw from the device's generator: a resumed run restores
    it, so it draws what the uninterrupted run draws."""
    from trainer.train import _rng_state, _set_rng_state

    dev = torch.device("cuda")
    state = _rng_state(dev)
    assert "cuda" in state
    drawn = torch.rand(8, device=dev)
    torch.cuda.manual_seed(123)
    _set_rng_state(state, dev)
    assert torch.equal(drawn, torch.rand(8, device=dev))
    tr, va, info = open_synthetic(48)
    kw = dict(device="cuda", dropout=0.3, mirror=0.5, checkpoint_every=5)
    full = train(small(tmp_path / "full", max_steps=12, **kw), tr, va, info)
    train(small(tmp_path / "part", max_steps=5, **kw), tr, va, info)
    assert "cuda" in load_checkpoint(checkpoint_paths(tmp_path / "part")[-1])["rng"][0]
    resumed = train(small(tmp_path / "part", max_steps=12, **kw), tr, va, info)
    # the GPU's kernels need not sum in the same order run to run; another mirror or dropout
    # draw would move the weights by far more than that
    assert max_diff(full.state_dict(), resumed.state_dict()) < 1e-5


def _worker(run_dir, *args, **popen):
    return subprocess.Popen([sys.executable, str(WORKER), "--run-dir", str(run_dir), *args], cwd=REPO,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


def test_kill9_then_resume_from_the_last_checkpoint(tmp_path):
    args = ["--steps", "30", "--checkpoint-every", "3", "--batch-size", "4", "--dropout", "0.2"]
    ref = _worker(tmp_path / "ref", *args)
    victim = _worker(tmp_path / "run", *args)
    deadline = time.time() + 240
    while time.time() < deadline:  # kill once it is well into training
        steps = [int(p.stem.split("_")[1]) for p in checkpoint_paths(tmp_path / "run")]
        if steps and max(steps) >= 9:
            break
        if victim.poll() is not None:
            pytest.fail(f"training ended early: {victim.communicate()[1][-2000:]}")
        time.sleep(0.05)
    os.kill(victim.pid, signal.SIGKILL)
    victim.wait(timeout=30)
    victim.communicate()
    assert victim.returncode == -signal.SIGKILL
    assert not (tmp_path / "run" / "final_rank0.pt").exists()
    saved = checkpoint_paths(tmp_path / "run")
    for p in saved:  # every checkpoint the killed run left is whole
        load_checkpoint(p)
    last = int(saved[-1].stem.split("_")[1])
    assert 9 <= last < 30
    again = _worker(tmp_path / "run", *args)
    _, err = again.communicate(timeout=300)
    assert again.returncode == 0, err[-3000:]
    m = re.search(r"resumed from .*step_(\d+)\.pt at step (\d+)", err)
    assert m and int(m.group(2)) == last
    _, err = ref.communicate(timeout=300)
    assert ref.returncode == 0, err[-3000:]
    a = torch.load(tmp_path / "ref" / "final_rank0.pt")
    b = torch.load(tmp_path / "run" / "final_rank0.pt")
    assert same_weights(a, b)


def _worker_args(steps: int, extra=()) -> list[str]:
    return ["--steps", str(steps), "--hidden-size", "32", "--lr", "1e-3", *extra]


def _run_worker(launcher: list[str], run_dir, batch_size: int, args: list[str]) -> dict:
    """tests/train_worker.py under `launcher` (the interpreter, or torchrun); rank 0's final weights."""
    r = subprocess.run([*launcher, str(WORKER), "--run-dir", str(run_dir), "--batch-size", str(batch_size), *args], cwd=REPO,
                       capture_output=True, text=True, timeout=600, env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert r.returncode == 0, r.stderr[-3000:]
    return torch.load(run_dir / "final_rank0.pt")


def _ddp_pair(tmp_path, steps: int, extra=()):
    """2 processes x batch 4 under torchrun vs 1 process x batch 8: the same global batches."""
    args = _worker_args(steps, extra)
    r0 = _run_worker([str(TORCHRUN), "--standalone", "--nproc_per_node", "2"], tmp_path / "ddp", 4, args)
    r1 = torch.load(tmp_path / "ddp" / "final_rank1.pt")
    single = _run_worker([sys.executable], tmp_path / "one", 8, args)
    init = torch.load(next(iter(checkpoint_paths(tmp_path / "one"))), weights_only=False)["model"]
    return r0, r1, single, init


# DDP averages the two ranks' gradients where the single process sums one batch: the same
# mathematics, a different float32 summation order. Adam divides by sqrt(v), so a gradient
# element near zero turns a 1e-7 relative difference into a visible one, and the differences
# compound over steps. Adam moves a weight by at most about lr per step, so lr * steps bounds
# how far training can move any weight; the tolerance is 2% of that bound. Measured on the
# 2-core machine: 6.7e-6 after 4 steps (tolerance 8e-5).
def ddp_tolerance(steps: int, lr: float = 1e-3) -> float:
    return 0.02 * lr * steps


def test_ddp_two_processes_match_one_at_double_batch(tmp_path):
    r0, r1, single, init = _ddp_pair(tmp_path, steps=4, extra=["--checkpoint-every", "1", "--ema-decay", "0.5"])
    assert same_weights(r0, r1)  # identical on both ranks, bit for bit
    d = max_diff(r0, single)
    print(f"DDP vs one process: max |dw| = {d:.3g} (tolerance {ddp_tolerance(4):.3g})")
    assert d <= ddp_tolerance(4), d
    assert max_diff(single, init) > 10 * ddp_tolerance(4)  # the weights moved (since step 1): the comparison means something
    # the weights' average too (what validation and export take)
    ema = [load_checkpoint(checkpoint_paths(tmp_path / run)[-1]) for run in ("ddp", "one")]
    assert ema[0]["ema_n_averaged"] == ema[1]["ema_n_averaged"] == 4
    assert max_diff(ema[0]["ema_model"], ema[1]["ema_model"]) <= ddp_tolerance(4)
    assert max_diff(ema[1]["ema_model"], single) > 10 * ddp_tolerance(4)
    # The global batch and each process's share of the data follow from the process count: the
    # two processes' run does not go on in one (train() itself, as a resume would call it)
    tr, va, info = open_synthetic(96, seed=0)
    config = TrainConfig(run_dir=str(tmp_path / "ddp"), max_steps=8, batch_size=4, checkpoint_every=1, hidden_size=32, lr=1e-3,
                         torch_threads=1, progress=False, val_max_windows=16, ema_decay=0.5)
    with pytest.raises(ValueError, match=r"2 process\(es\) \(this run's 1\)") as refused:
        train(config, tr, va, info)
    assert "--" not in str(refused.value).split("trained with other settings than this run's:")[1].split(". They")[0]
    assert [p.name for p in checkpoint_paths(tmp_path / "ddp")][-1] == "step_00000004.pt"


def relative_distance(a: dict, b: dict, since: dict) -> float:
    """||a - b|| over ||b - since||, all weights as one vector: how far apart two runs end, in
    units of how far training moved b since the checkpoint `since`."""
    a, b, since = (torch.cat([d[k].float().flatten() for k in d if d[k].is_floating_point()]) for d in (a, b, since))
    return ((a - b).norm() / (b - since).norm()).item()


# Over 30 steps the element-wise bound above does not hold on every CPU: Adam's amplification
# compounds at a rate set by the kernels' summation order (on an AMD EPYC max |dw| reaches 0.019,
# on an Intel Xeon 1.3e-4). What DDP must keep is the trajectory as a whole: the runs' distance
# in units of how far training moved since step 10 was 0.20 on the EPYC, where a process that
# does not average with the other rank (one process at batch 4) ends 1.8 away.
@pytest.mark.slow
def test_ddp_longer_run_with_evaluation(tmp_path):
    steps = 30
    r0, r1, single, step10 = _ddp_pair(tmp_path, steps=steps, extra=["--checkpoint-every", "10", "--eval-every", "10"])
    assert same_weights(r0, r1)
    unsynced = _run_worker([sys.executable], tmp_path / "half", 4, _worker_args(steps))
    d = relative_distance(r0, single, step10)
    ref = relative_distance(unsynced, single, step10)
    print(f"after {steps} steps, DDP vs one process at double batch: {d:.3g}; unsynced batch 4 vs the same: {ref:.3g}")
    assert d <= 0.5 and ref >= 1.0, (d, ref)
    ev = json.loads((tmp_path / "ddp" / "val_accuracy.json").read_text())["evaluations"]
    assert [e["step"] for e in ev] == [10, 20, 30] and ev[-1]["windows"] == 16  # sharded over the ranks, summed


def test_window_format_checks():
    tr, _, info = open_synthetic(8)
    item = dict(tr[0])
    check_item(item, 4, 12, 4, (72, 128), ("ground", "aerial"))
    batch = collate([tr[0], tr[1]])
    assert batch["ground"].shape == (2, 4, 3, 72, 128) and batch["ground"].dtype == torch.uint8
    assert batch["labels"].dtype == torch.int64 and batch["turn"].dtype == torch.bool
    bad = [
        ({**item, "labels": item["labels"] + 4}, "labels must be in"),
        ({**item, "ground": item["ground"].astype(np.float32)}, "ground must be uint8"),
        ({k: v for k, v in item.items() if k != "aerial"}, "lacks 'aerial'"),
        ({**item, "actions": item["actions"][:11]}, "actions must be"),
        ({**item, "actions": item["actions"] * 3}, r"\[-1, 1\]"),
    ]
    for it, match in bad:
        with pytest.raises(DatasetFormatError, match=match):
            check_item(it, 4, 12, 4, (72, 128), ("ground", "aerial"))
    assert DatasetInfo.coerce(info.to_dict()) == info
    with pytest.raises(DatasetFormatError):
        DatasetInfo.coerce({"class_names": ["a", "b"]})


def test_train_refuses_bad_items(tmp_path):
    tr, va, info = open_synthetic(24)
    items = [dict(tr[i]) for i in range(len(tr))]
    items[-1]["labels"] = items[-1]["labels"] * 0 + 7
    with pytest.raises(DatasetFormatError):
        train(small(tmp_path), ListWindows(items), va, info)


def test_air_variant_needs_only_aerial(tmp_path):
    tr, va, info = open_synthetic(32, views=("aerial",))
    model = train(small(tmp_path, variant="air", max_steps=2), tr, va, info)
    assert model.ground is None and model.aerial is not None


def test_cli(tmp_path, capsys):
    """The command's help and refusals, through its own main(), as `offroad train` calls it
    (`offroad reproduce` runs that main in a process of its own for each training)."""
    with pytest.raises(SystemExit) as e:
        offroad_in_process(capsys, "train", "--help")
    out = capsys.readouterr().out
    assert e.value.code == 0 and "--batch-size" in out and "--resume" in out
    code, _, err = offroad_in_process(capsys, "train", "--run-dir", str(tmp_path))
    assert code == 2 and "--data" in err
    code, _, err = offroad_in_process(capsys, "train", "--data", "synthetic:24", "--run-dir", str(tmp_path), "--resume", "--no-progress",
                                      "--batch-size", "4", "--max-steps", "1")
    assert code == 2 and "no checkpoint" in err


def test_a_capped_validation_takes_windows_spread_over_every_drive_and_shards_them():
    from trainer.train import val_indices

    assert val_indices(10, 0) == list(range(10)) and val_indices(10, 50) == list(range(10))
    picked = val_indices(1000, 100)
    assert len(set(picked)) == 100 and picked[0] == 0 and picked[-1] >= 990  # the last drives too, not the first 100 windows
    ranks = [val_indices(1000, 100, r, 2) for r in range(2)]
    assert sorted(ranks[0] + ranks[1]) == picked and not set(ranks[0]) & set(ranks[1])
