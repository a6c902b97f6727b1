"""`offroad reproduce`: the paper's simulation experiment, end to end, resumable.

    offroad reproduce --out runs/paper --profile paper     # 75,000 samples, 28,000 steps, 30 episodes
    offroad reproduce --out runs/small --profile small     # the same pipeline, sized for 45 minutes on 2 cores
    offroad reproduce --out runs/smoke --profile smoke     # every stage in about a minute: a check, not a result
    offroad reproduce --out runs/paper-b --profile paper --mirror 0 --data-from runs/paper   # train again on runs/paper's data
    offroad reproduce --out runs/paper --profile paper --device auto   # the trainings on the GPU where there is one

Stages, each skipped when its output is already there (so an interrupted run continues):
collect exploration drives in `train` -> self-supervised labels -> training windows -> train
fusion, ground and air (training resumes from its last checkpoint) -> export each to ONNX with
a parity check -> evaluate the three models and the random policy on policy in `train` and
`test` (a model as soon as it is exported, on a core the trainings left, while the others still
train) -> the report (report.md and PNG): Table I beside the paper's numbers, terrain shares,
per-horizon accuracy, smooth and rough rates.

`--data-from DIR` takes the maps, drives, labels and windows of an earlier run instead of
collecting and labelling again (they are linked, not copied), where DIR's collection and labels
are what this run's would be: the same samples, seed, collection workers, proximity stop,
label source and aerial patch. The same code collects the same bytes from the same seed, so only the training
settings differ between the two runs.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from dataclasses import MISSING, asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np

from firmware_sim.world import CLASS_NAMES
from onboard.aerial.patch import PATCHES, patch_spec
from onboard.recorder.drivelog import find_drives, write_json_atomic
from trainer.cores import usable_cores
from trainer.files import set_aside_checkpoints
from trainer.schedule import Task, run_tasks

VARIANTS = ("fusion", "ground", "air")
POLICIES = VARIANTS + ("random",)
WORLDS = ("train", "test")


@dataclass(frozen=True)
class Profile:
    samples: int
    train_steps: int
    eval_every: int
    episodes: int
    episode_s: float
    k: int
    parity_windows: int
    collect_workers: int = 2
    eval_workers: int = 2  # an evaluation in this many parts of its episodes, each a process of one ONNX Runtime thread
    view_dropout: float = 0.0  # the fusion model's (trainer.model.ModelConfig.view_dropout)
    # The fusion model's state layer (trainer.model.ModelConfig.state_fc_size), the one layer
    # between both views' concatenated features and the LSTM's initial state; the single-view
    # models keep the default 256, the width a view's features had before both were joined.
    fusion_state_fc: int = 256
    path_readout: int = 0  # fusion's and air's (trainer.model.ModelConfig.path_readout): 0, the paper's model
    label_source: str = "imu"  # trainer.label.LabelConfig.source: the IMU's self-supervised labels, or the emulator's truth
    class_weights: str | None = None  # trainer.train.TrainConfig.class_weights, for all three models ("1,1,1,4")
    mirror: float = 0.0  # trainer.train.TrainConfig.mirror, for all three models: a share of samples mirrored left-right
    ema_decay: float = 0.0  # trainer.train.TrainConfig.ema_decay, for all three models: 0, the weights as trained
    # trainer.train.TrainConfig.min_start_speed_mps, for all three models: 0, every window (the paper's)
    min_start_speed: float = 0.0
    collect_proximity_stop: bool = True  # trainer.collect.CollectConfig.proximity_stop: off, exploration drives end in collisions
    sampler: str = "uniform"  # the evaluations' planner (onboard.plan.PlannerConfig.sampler): uniform per step, the paper's
    # The aerial patch cut at collection (onboard.aerial.PATCHES): the SPEC's `field` (also what a
    # run from before it was kept had). The paper's simulated camera (`sim`, ~0.23 m per pixel)
    # hides the terrain's texture: on the small profile fusion then drove 5.9% rough in `test`
    # and gained 1.3 points of validation accuracy over ground-only, none in tall grass
    # (docs/results/small-sim), so it is not the default.
    aerial_patch: str = "field"


PROFILES = {
    # The paper's sizes: ~75,000 samples (3.5 h of driving), >28,000 training steps at batch 32,
    # 30+ episodes of up to two minutes per model and world.
    # View dropout: fusion 80.7% mean validation accuracy at 75,000 samples, 77.9% without. The
    # mirror: 81.1 / 79.3 / 79.7% for fusion / ground / air, against 80.7 / 78.2 / 78.5% without
    # (docs/results/paper-old-worlds, paper-no-mirror: the worlds before woods and grass sections).
    # End to end on 2 cores: 2 h 27 min then, about 2 h 42 min on the worlds at smooth_fraction 0.28
    # (docs/results/paper-smooth028), about 3 h on today's with other work sharing the cores (docs/results/paper).
    "paper": Profile(samples=75_000, train_steps=28_000, eval_every=2_000, episodes=30, episode_s=120.0, k=1024, parity_windows=1000,
                     view_dropout=0.3, mirror=0.5, fusion_state_fc=512),
    # Everything scaled down to fit 45 minutes on 2 cores: 41.5 minutes on today's worlds on an AMD EPYC
    # machine rendering at 0.53x the Xeon's speed (docs/results/small; 53.8 before the convolutions ran
    # channels-last, docs/results/small-channels-first); measured 41 minutes on the worlds with
    # sections of woods and grass (collection 2.8, training 31.9 two at a time, evaluation 5.7;
    # docs/results/small-smooth028; 38 minutes on the worlds before; 43 minutes at smooth_fraction 0.6, docs/results/small-sim). At 20,000 samples and
    # 4,000 steps the models were still learning (fusion 66% accuracy) and fusion drove worse than ground in `test`; 40,000 samples
    # and 8,000 steps fit once training flushed denormal floats (steps had been 3x slower late in
    # a run); 20 episodes per model and world (not 10) narrow the standard error of a mean return by 1.4x.
    # Half the samples mirrored: at seeds 1 and 2, validation accuracy 1.2 to 4.1 points higher for
    # every model, model collisions 38 -> 24 and 56 -> 46 of 120 episodes (docs/training.md).
    # View dropout, as the paper profile: fusion's `test` return 943 / 682 / 822 at seeds 1 / 2 / 3
    # against 837 / 718 / 582 without (ground 868 / 765 / 736; docs/training.md).
    # Fusion's state layer 512 wide, 256 per view: on the same 40,000 samples (seed 1) fusion's
    # validation accuracy 80.5% against 77.3% at 256, on turning windows 81.2% against 76.8%
    # (ground-only 75.5%); ground-only at 512 did not gain (74.5% against 75.6%; docs/training.md).
    # On policy the width moved nothing that 20 episodes tell apart (`test` fusion 854 at 512, 851
    # at 256; docs/results/small-channels-first). The paper profile takes the same width (docs/results/paper: validation
    # 82.6% against ground 80.1%, `test` fusion 1605, air 1357, ground 1109).
    "small": Profile(samples=40_000, train_steps=8_000, eval_every=1_000, episodes=20, episode_s=60.0, k=512, parity_windows=200,
                     view_dropout=0.3, mirror=0.5, fusion_state_fc=512),
    # Every stage and the report on minimal sizes, to check the pipeline (the test suite runs it),
    # on the `sim` aerial patch so that its path is checked too.
    "smoke": Profile(samples=600, train_steps=20, eval_every=10, episodes=1, episode_s=6.0, k=32, parity_windows=8, eval_workers=1,
                     view_dropout=0.3, fusion_state_fc=512, aerial_patch="sim"),
}


class Stage:
    def __init__(self, out: Path, log):
        self.out = out
        self.log = log
        self.state_path = out / "state.json"
        self.state = _json_object(self.state_path) if self.state_path.exists() else {"done": {}}
        if not isinstance(self.state.get("done"), dict):
            raise ValueError(f"{self.state_path} is corrupt: no 'done' stages (move it away to start the run again)")

    def done(self, name: str) -> bool:
        return name in self.state["done"]

    def mark(self, name: str, info: dict | None = None) -> None:
        self.state["done"][name] = {"at_unix_s": time.time(), **(info or {})}
        write_json_atomic(self.state_path, self.state)

    def forget(self, names: list[str]) -> None:
        for name in names:
            self.state["done"].pop(name, None)
        write_json_atomic(self.state_path, self.state)

    def forget_stale(self) -> list[str]:
        """Forget every stage marked done on the output of one that is not (its mark deleted by
        hand to do it again): what it made would be used with what replaces its input."""
        stale: list[str] = []  # in order, so that a stage forgotten makes those made from it stale too
        for name, needs in STAGE_NEEDS.items():
            if self.done(name) and any(m in stale or not self.done(m) for m in needs):
                stale.append(name)
        # A training done again starts anew: resumed from its finished checkpoints it would end at
        # once on the old data (whose labels, and so the dataset's name, may be the same). Set
        # aside before its mark goes, so that a kill between the two leaves it marked stale.
        for name in stale:
            if name.startswith("train-"):
                aside = set_aside_checkpoints(self.out / "runs" / name.removeprefix("train-"))
                if aside is not None:
                    self.log(f"[reproduce] {name}: the checkpoints of the training before are set aside in {aside}")
        if stale:
            self.forget(stale)
        return stale


def saved_profile(path: Path) -> dict:
    """A run's profile.json, with Profile's defaults for the fields it lacks: a run from before an
    option ran without it, so each such field's default is what runs did before it existed."""
    return {f.name: f.default for f in fields(Profile) if f.default is not MISSING} | _json_object(path)


def _json_object(path: Path) -> dict:
    """A run file (state.json, profile.json) read whole, or a ValueError naming it."""
    try:
        value = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as e:
        raise ValueError(f"{path} is corrupt: {e}") from None
    if not isinstance(value, dict):
        raise ValueError(f"{path} is corrupt: a JSON {type(value).__name__}, not an object")
    return value


def _patch_words(name: str) -> str:
    spec = patch_spec(name)
    where = "centred on the vehicle" if spec.ahead_m == 0 else f"centred {spec.ahead_m:g} m ahead"
    what = "the paper's simulated aerial camera's" if name == "sim" else "the SPEC's"
    return f"; aerial patches {spec.width_m:g} m x {spec.length_m:g} m {where}, {spec.resolution_m:.2f} m per pixel ({what}, '{name}')"


DATA_STAGES = ("maps", "collect", "label", "dataset")  # what --data-from takes from another run
# Each stage and the stages whose output it is made of, in the order they run. (The maps are
# made again as they were, from the worlds whose digests the maps mark checks, so nothing needs
# to be done again after them.)
STAGE_NEEDS: dict[str, tuple[str, ...]] = {
    "maps": (), "collect": (), "label": ("collect",), "dataset": ("label",),
    **{f"train-{v}": ("dataset",) for v in VARIANTS},
    **{f"export-{v}": (f"train-{v}",) for v in VARIANTS},
    **{f"eval-{p}-{w}": () if p == "random" else (f"export-{p}",) for p in POLICIES for w in WORLDS},
}


def check_data_source(src: Path, out: Path, prof: Profile, seed: int) -> dict:
    """The done-stage entries of an earlier run whose data this run can take as its own, or
    ValueError saying why not (before any work)."""
    if src.resolve() == out.resolve():
        raise ValueError(f"--data-from {src} is the run's own folder")
    try:
        done = json.loads((src / "state.json").read_text())["done"]
        before = saved_profile(src / "profile.json")
        collected = json.loads((src / "data" / "collect.json").read_text())["config"]
    except (OSError, ValueError, KeyError) as e:
        raise ValueError(f"--data-from {src}: not a reproduce folder with a collection ({e})") from e
    missing = [s for s in DATA_STAGES if s not in done]
    if missing:
        raise ValueError(f"--data-from {src}: its stages {', '.join(missing)} are not done: continue it first "
                         f"(offroad reproduce --out {src} --profile {before.get('name')})")
    check_worlds(done["maps"], f"--data-from {src}", "collect this run's data anew (without --data-from)")
    keys = ("samples", "collect_workers", "collect_proximity_stop", "label_source", "aerial_patch")
    theirs = {"seed": collected.get("seed")} | {k: before.get(k) for k in keys}
    ours = {"seed": seed} | {k: getattr(prof, k) for k in keys}
    differ = [f"{k} {theirs[k]} (this run's {ours[k]})" for k in ours if theirs[k] != ours[k]]
    if differ:
        raise ValueError(f"--data-from {src}: its data are not what this run would collect: " + ", ".join(differ))
    return {s: done[s] for s in DATA_STAGES}


def world_digests() -> dict[str, str]:
    from trainer.collect import world_digest_of

    return {w: world_digest_of(w) for w in WORLDS}


def check_worlds(maps_mark: dict, who: str, instead: str, unrecorded_ok: bool = False) -> None:
    """Refuse a run whose maps and drives were made of other versions of the worlds than today's:
    its models would be evaluated in worlds they were not collected in, against maps of other
    landmarks. A mark from before worlds were recorded cannot be checked: refused where a run
    would take it as its own data, said and let be where a run continues itself."""
    was = maps_mark.get("worlds")
    if was is None:
        if not unrecorded_ok:
            raise ValueError(f"{who}: its maps do not record which worlds they were made of (a run from before they did): {instead}")
        print(f"[reproduce] {who}: its maps do not record which worlds they were made of (a run from before they did): "
              "continuing without that check", flush=True)
        return
    changed = [w for w, d in world_digests().items() if was.get(w) != d]
    if changed:
        raise ValueError(f"{who}: made of other versions of the worlds {', '.join(changed)} than today's: {instead}")


def take_data(out: Path, src: Path, entries: dict, st: Stage) -> None:
    """Link the earlier run's maps, drives and label report into this run and mark its data
    stages done, naming where they came from; a run that has its own data is refused."""
    src = src.resolve()
    have = [s for s in DATA_STAGES if st.done(s)]
    if have:
        if all(st.state["done"][s].get("from") == str(src) for s in have) and len(have) == len(DATA_STAGES):
            return  # taken before: the run continues
        raise ValueError(f"{out} has data of its own (stages {', '.join(have)} done): use another --out for --data-from {src}")
    for name in ("maps", "data", "labels"):
        link = out / name
        if link.is_symlink() or link.exists():
            raise ValueError(f"{link} exists: use another --out for --data-from {src}")
    for name in ("maps", "data", "labels"):
        if (src / name).exists():
            (out / name).symlink_to(src / name, target_is_directory=True)
    for s in DATA_STAGES:
        st.mark(s, {k: v for k, v in entries[s].items() if k != "at_unix_s"} | {"from": str(src)})


def label_stage(data: Path, prof: Profile, report_dir: Path, st: Stage) -> None:
    """Label the run's drives; a drive that could not be labelled is said, its labels from
    before set aside (trainer/label.py), and kept in the stage's mark with the reason."""
    from trainer.label import LabelConfig, label_drives, skipped_words

    rep = label_drives(find_drives(data), LabelConfig(source=prof.label_source), report_dir)
    for s in rep.skipped:
        print(f"[reproduce] label: skipped {skipped_words(s)}", flush=True)
    st.mark("label", {"agreement": rep.agreement, "samples": rep.samples, "skipped": rep.skipped})


def check_seed(out: Path, before: dict, seed: int) -> None:
    """Refuse to continue a run with another --seed than it was made with (its collection, its
    trainings' initial weights and data order, its evaluations' episodes all follow from it). A
    run from before profile.json kept the seed: its collection's, where there is one."""
    was = before.get("seed")
    if was is None:
        try:
            was = json.loads((out / "data" / "collect.json").read_text())["config"]["seed"]
        except (OSError, ValueError, KeyError, TypeError):
            print(f"[reproduce] {out}: its profile.json and collection do not record the seed it was made with (a run from "
                  f"before they did): continuing with --seed {seed} unchecked", flush=True)
            return
    if was != seed:
        raise ValueError(f"{out} holds a run made with --seed {was}: pass it to continue the run, or use another --out for "
                         f"--seed {seed}")


def default_train_jobs() -> int:
    """Models trained at once: one per core, up to the three. On 2 cores two trainings of one
    thread each step 1.2x more in all than one of two threads (fusion 5.9 + 5.9 against 10.0 steps/s)."""
    return max(1, min(len(VARIANTS), usable_cores()))


def train_threads(jobs: int) -> int:
    """Torch threads per training: the CPUs this process may use, shared out among the trainings at once."""
    return max(1, usable_cores() // jobs)


def train_args(out: Path, v: str, prof: Profile, seed: int, device: str = "cpu", threads: int = 1) -> list[str]:
    return (["--data", str(out / "data"), "--run-dir", str(out / "runs" / v), "--variant", v, "--max-steps", str(prof.train_steps),
             "--eval-every", str(prof.eval_every), "--checkpoint-every", str(prof.eval_every), "--seed", str(seed), "--device", device,
             "--torch-threads", str(threads)]
            + (["--view-dropout", str(prof.view_dropout)] if v == "fusion" and prof.view_dropout else [])
            + (["--state-fc-size", str(prof.fusion_state_fc)] if v == "fusion" else [])
            + (["--path-readout", str(prof.path_readout)] if v != "ground" and prof.path_readout else [])
            + (["--class-weights", prof.class_weights] if prof.class_weights else [])
            + (["--mirror", str(prof.mirror)] if prof.mirror else [])
            + (["--ema-decay", str(prof.ema_decay)] if prof.ema_decay else [])
            + (["--min-start-speed-mps", str(prof.min_start_speed)] if prof.min_start_speed else []))


def _train_task(row: int, argv: list[str]) -> int:
    from trainer import train as tr_mod

    return tr_mod.main(argv + ["--progress-row", str(row)])


def _export_task(row: int, run_dir: str, model: str, parity_windows: int) -> int:
    import torch

    from trainer import export as ex_mod

    torch.set_num_threads(1)  # the one core the task takes, beside the trainings still going

    return ex_mod.main([run_dir, "--out", model, "--parity-windows", str(parity_windows)])


def _eval_task(row: int, cfg, episodes: list[int], what: str) -> dict:
    """Some of an evaluation's episodes, checked first as `offroad eval` checks them."""
    from tqdm import tqdm

    from trainer.evaluate import check, run_part

    t0 = time.time()
    info = check(cfg)
    with tqdm(total=len(episodes), desc=what, unit="episode", position=row) as bar:
        eps = run_part(cfg, episodes, threads=1, done=bar.update)
    return {"info": info, "episodes": eps, "started_unix_s": t0, "ended_unix_s": time.time()}


def _failure_words(failed: dict[str, str]) -> str:
    """What failed, in words, and what to do: the tasks that failed of themselves (those that were
    not started because they needed one are counted after)."""
    own = {n: why for n, why in failed.items() if not why.startswith("not started: needs")}
    verbs = {"train": "training", "export": "exporting", "eval": "evaluating"}

    def words(name: str) -> str:
        stage, _, part = name.partition("#")
        kind, _, what = stage.partition("-")
        if kind == "eval":
            p, w = what.split("-")
            what = f"{p} in {w}" + (f" (part {int(part) + 1})" if part else "")
        return f"{verbs[kind]} {what}"

    said = ", ".join(f"{words(n)} ({why})" for n, why in own.items())
    it = "it" if len(own) == 1 else "them"
    how = (" from its last checkpoint" if len(own) == 1 else " from their last checkpoints") if all(n.startswith("train-") for n in own) else ""
    left = len(failed) - len(own)
    return f"{said} failed; rerun to resume {it}{how}" + (f" ({left} task(s) that needed {it} not started)" if left else "")


def reproduce(out: Path, profile_name: str, seed: int = 1, label_source: str | None = None, class_weights: str | None = None,
              collect_proximity_stop: bool | None = None, mirror: float | None = None, view_dropout: float | None = None,
              data_from: Path | None = None, train_jobs: int | None = None, device: str = "cpu",
              torch_threads: int | None = None, redo_eval: bool = False, sampler: str | None = None,
              aerial_patch: str | None = None, fusion_state_fc: int | None = None, ema_decay: float | None = None,
              path_readout: int | None = None, min_start_speed: float | None = None) -> Path:
    from trainer.collect import CollectConfig, collect, ensure_map
    from trainer.dataset import open_dataset
    from trainer.model import check_view_dropout
    from trainer.train import check_ema_decay, check_min_start_speed, check_mirror, parse_class_weights, pick_device

    prof = PROFILES[profile_name]
    if label_source is not None:
        prof = replace(prof, label_source=label_source)
    if class_weights is not None:
        parse_class_weights(class_weights, CLASS_NAMES)  # refused here, not after the collection
        prof = replace(prof, class_weights=class_weights)
    if collect_proximity_stop is not None:
        prof = replace(prof, collect_proximity_stop=collect_proximity_stop)
    if mirror is not None:
        check_mirror(mirror)  # refused here, not after the collection
        prof = replace(prof, mirror=mirror)
    if view_dropout is not None:
        check_view_dropout(view_dropout)  # refused here, not after the collection
        prof = replace(prof, view_dropout=view_dropout)
    if ema_decay is not None:
        check_ema_decay(ema_decay)  # refused here, not after the collection
        prof = replace(prof, ema_decay=ema_decay)
    if min_start_speed is not None:
        check_min_start_speed(min_start_speed)  # refused here, not after the collection
        prof = replace(prof, min_start_speed=min_start_speed)
    if path_readout is not None:
        if path_readout < 0:
            raise ValueError(f"--path-readout {path_readout}: a count of channels, 0 or more")
        prof = replace(prof, path_readout=path_readout)
    if fusion_state_fc is not None:
        if fusion_state_fc < 1:
            raise ValueError(f"--fusion-state-fc {fusion_state_fc}: the width of a layer, at least 1")
        prof = replace(prof, fusion_state_fc=fusion_state_fc)
    if aerial_patch is not None:
        patch_spec(aerial_patch)  # refused here, not after the maps
        prof = replace(prof, aerial_patch=aerial_patch)
    if sampler is not None:
        from onboard.plan.config import SAMPLERS

        if sampler not in SAMPLERS:
            raise ValueError(f"--sampler must be one of {', '.join(SAMPLERS)}, not {sampler!r}")
        prof = replace(prof, sampler=sampler)
    device = str(pick_device(device))  # "auto" resolved, and no CUDA refused here, not after the collection
    entries = check_data_source(Path(data_from), out, prof, seed) if data_from is not None else None
    out.mkdir(parents=True, exist_ok=True)
    st = Stage(out, print)
    saved = out / "profile.json"
    if saved.exists():
        before = saved_profile(saved)
        if before["name"] != profile_name:
            raise ValueError(f"{out} holds a '{before['name']}' run: use another --out for '{profile_name}'")
        check_seed(out, before, seed)
        if before["label_source"] != prof.label_source:
            raise ValueError(f"{out} holds a run labelled by '{before['label_source']}': use another --out for "
                             f"--labels {prof.label_source}")
        if before["class_weights"] != prof.class_weights:
            raise ValueError(f"{out} holds a run trained with class weights {before['class_weights'] or 'none'}: use another --out "
                             f"for --class-weights {prof.class_weights or 'none'}")
        for field, what in (("mirror", "a run trained with"), ("view_dropout", "a run whose fusion model trains with"),
                            ("fusion_state_fc", "a run whose fusion model has"), ("ema_decay", "a run trained with"),
                            ("path_readout", "a run whose fusion and air models have"),
                            ("min_start_speed", "a run trained with")):
            was, now = before[field], getattr(prof, field)
            if was != now:
                flag = "--" + field.replace("_", "-")
                raise ValueError(f"{out} holds {what} {flag} {was:g}: pass it to continue the run, or use another --out for {flag} {now:g}")
        if sampler is None:  # an evaluation option: a run goes on with the sampler it was given
            prof = replace(prof, sampler=before["sampler"])
        # and with the aerial patch it was collected with (a run from before it was kept: the SPEC's)
        if aerial_patch is not None and aerial_patch != before["aerial_patch"]:
            raise ValueError(f"{out} holds a run collected with --aerial-patch {before['aerial_patch']}: pass it (or nothing) to "
                             f"continue it, or use another --out for --aerial-patch {aerial_patch}")
        prof = replace(prof, aerial_patch=before["aerial_patch"])
        was_on = before["collect_proximity_stop"]
        if was_on != prof.collect_proximity_stop:
            was, now = ("on", "off") if was_on else ("off", "on")
            raise ValueError(f"{out} holds a run collected with the proximity stop {was}: pass --proximity-stop {was} to "
                             f"continue it, or use another --out for --proximity-stop {now}")
    if st.done("maps"):  # its own maps, or those it took with --data-from (the mark is copied)
        check_worlds(st.state["done"]["maps"], str(out), "use another --out", unrecorded_ok=True)
    if entries is not None:
        take_data(out, Path(data_from), entries, st)
    stale = st.forget_stale()
    if stale:
        print(f"[reproduce] {', '.join(stale)}: made from a stage to be done again, so done again too", flush=True)
    # An evaluation's mark names its planner's sampler (those from before it was kept planned
    # uniform); the random policy plans nothing.
    planned = sorted({m.get("sampler", "uniform") for n, m in st.state["done"].items()
                      if n.startswith("eval-") and not n.startswith("eval-random-")} - {prof.sampler})
    if planned and not redo_eval:
        raise ValueError(f"{out} holds evaluations planned with --sampler {', '.join(planned)}: pass it to continue them, "
                         f"or --redo-eval to evaluate the models again with --sampler {prof.sampler}")
    saved.write_text(json.dumps({"name": profile_name, **asdict(prof), "seed": seed}, indent=2) + "\n")
    t0 = time.monotonic()
    data = out / "data"
    maps = {w: out / "maps" / w for w in WORLDS}

    def stage(name: str) -> bool:
        if st.done(name):
            print(f"[reproduce] {name}: done already")
            return False
        print(f"[reproduce] {name} ...", flush=True)
        return True

    if stage("maps"):
        for w in WORLDS:
            ensure_map(w, maps[w])
        st.mark("maps", {"worlds": world_digests()})
    if stage("collect"):
        if data.exists():
            shutil.rmtree(data)  # an interrupted collection starts over (it is the shortest stage)
        s = collect(CollectConfig(world="train", seed=seed, samples=prof.samples, out=str(data), workers=prof.collect_workers,
                                  map_dir=str(maps["train"]), proximity_stop=prof.collect_proximity_stop,
                                  aerial_patch=prof.aerial_patch))
        st.mark("collect", {"samples": s["samples"], "episodes": s["episodes"], "wall_s": s["wall_s"]})
    if stage("label"):
        label_stage(data, prof, out / "labels", st)
    if stage("dataset"):
        tr, va, info = open_dataset(data)
        st.mark("dataset", {"hash": info.dataset_hash, "train_windows": len(tr), "val_windows": len(va)})
    todo = [v for v in VARIANTS if not st.done(f"train-{v}")]
    for v in VARIANTS:
        if v not in todo:
            print(f"[reproduce] train-{v}: done already")
    # The float sums of a step, hence the weights, depend on the thread count (docs/training.md,
    # "Reproducible results"). It follows from the run's trainings at once, not from how many are
    # left, so a rerun that finishes an interrupted training keeps the thread count it started on.
    at_once = train_jobs or default_train_jobs()
    threads = torch_threads or train_threads(min(at_once, len(VARIANTS)))
    # A training takes its share of the cores (its threads, or less where --torch-threads asks
    # for more than the share), so --train-jobs N trains N at once where there are N cores.
    cores = usable_cores()
    train_cores = max(1, min(threads, cores // at_once))
    jobs = min(at_once, len(todo), max(1, cores // train_cores)) if todo else 1
    how = {"device": device, "jobs": jobs, "torch_threads": threads}  # kept with each training's mark
    if todo:
        print(f"[reproduce] train-{', train-'.join(todo)} ... "
              + (f"({jobs} at a time, {threads} torch thread(s) each)" if jobs > 1 else f"(one at a time, {threads} torch thread(s))"), flush=True)
    from trainer.evaluate import EvalConfig, episode_parts, plot_trajectories, result_of

    evals = [f"eval-{p}-{w}" for w in WORLDS for p in POLICIES]
    # After a change to the evaluation: nothing of the old one lost (also where the evaluations'
    # marks went with a stage done again).
    # An evaluating again that was interrupted goes on with what it evaluated (state.json's
    # "redo_eval_at" says it began) rather than set that aside too, unless that was planned
    # with another sampler than this one's.
    if redo_eval and ("redo_eval_at" not in st.state or planned) and (any(st.done(n) for n in evals)
                                                                      or any((out / "eval").glob("*.json"))):
        kept = out / f"eval-before-{int(time.time())}"
        if (out / "eval").exists():
            (out / "eval").rename(kept)
        st.state["redo_eval_at"] = time.time()
        st.forget(evals + ["report"])  # (which writes the state)
        print("[reproduce] evaluating again; " + (f"the evaluations before are in {kept}" if kept.exists() else "no evaluations were left"),
              flush=True)
    (out / "eval").mkdir(exist_ok=True)
    (out / "models").mkdir(exist_ok=True)
    # Training, export and evaluation as one set of tasks, each started as soon as what it needs
    # is done and a core is free (trainer/schedule.py): a model is evaluated while the others
    # still train. Highest priority first: the trainings (the costliest, fusion, first), then the
    # exports, then the evaluations, each in parts of its episodes on one ONNX Runtime thread
    # (an episode is seeded by its number and runs in lockstep: the part that drives it changes
    # nothing of it, so the returns are those of an evaluation run on its own).
    tasks = [Task(f"train-{v}", _train_task, (train_args(out, v, prof, seed, device, threads),), cores=train_cores, group="train",
                  fresh=True)
             for v in todo]
    for v in VARIANTS:
        if st.done(f"export-{v}"):
            print(f"[reproduce] export-{v}: done already")
        else:
            tasks.append(Task(f"export-{v}", _export_task, (str(out / "runs" / v), str(out / "models" / f"{v}.onnx"), prof.parity_windows),
                              needs=(f"train-{v}",)))
    evals_left: dict[str, tuple] = {}  # name: (its configuration, policy, world, parts)
    for p in POLICIES:
        for w in WORLDS:
            name = f"eval-{p}-{w}"
            if st.done(name):
                print(f"[reproduce] {name}: done already")
                continue
            logs = out / "eval" / f"{p}-{w}-episodes"
            if logs.exists():
                shutil.rmtree(logs)  # an interrupted evaluation starts over
            cfg = EvalConfig(
                model=None if p == "random" else str(out / "models" / f"{p}.onnx"), policy="random" if p == "random" else "model",
                world=w, episodes=prof.episodes, episode_s=prof.episode_s, seed=seed, workers=1, k=prof.k, sampler=prof.sampler,
                map_dir=str(maps[w]), logs_dir=str(logs))
            parts = episode_parts(prof.episodes, prof.eval_workers)
            evals_left[name] = (cfg, p, w, len(parts))
            tasks += [Task(f"{name}#{i}", _eval_task, (cfg, part, f"eval {p} in {w}" + (f" ({i + 1}/{len(parts)})" if len(parts) > 1 else "")),
                           needs=() if p == "random" else (f"export-{p}",)) for i, part in enumerate(parts)]
    parts_done: dict[str, list[dict]] = {}
    started: dict[str, float] = {}

    def on_start(t: Task) -> None:
        stage = t.name.partition("#")[0]
        if stage not in started:
            started[stage] = time.time()
            if not stage.startswith("train-"):
                print(f"[reproduce] {stage} ...", flush=True)

    def on_done(t: Task, res) -> str | None:
        stage = t.name.partition("#")[0]
        took = {"started_unix_s": round(started[stage], 1)}
        if stage.startswith(("train-", "export-")):
            if res != 0:
                return f"exit {res}"
            st.mark(stage, how | took if stage.startswith("train-") else took)
            print(f"[reproduce] {stage}: done", flush=True)
            return None
        parts_done.setdefault(stage, []).append(res)
        cfg, p, w, parts = evals_left[stage]
        if len(parts_done[stage]) == parts:
            got = parts_done.pop(stage)
            cfg = replace(cfg, workers=parts)
            result = result_of(cfg, got[0]["info"], [e for g in got for e in g["episodes"]],
                               max(g["ended_unix_s"] for g in got) - min(g["started_unix_s"] for g in got))
            (out / "eval" / f"{p}-{w}.json").write_text(json.dumps(result, indent=1) + "\n")
            plot_trajectories(result, out / "eval" / f"trajectories-{p}-{w}.png")
            st.mark(stage, {"return_mean": result["totals"]["return_mean"]} | ({} if p == "random" else {"sampler": prof.sampler}) | took)
            print(f"[reproduce] {stage}: done (return {result['totals']['return_mean']:.0f})", flush=True)
        return None

    failed = run_tasks(tasks, cores, {"train": jobs}, on_start, on_done)
    if failed:
        raise RuntimeError(_failure_words(failed))
    report = write_report(out, profile_name, prof)
    st.state.pop("redo_eval_at", None)  # evaluated again whole: a later --redo-eval starts another
    st.mark("report", {"total_wall_s_this_invocation": round(time.monotonic() - t0, 1)})
    return report


# ------------------------------------------------------------------------------------------
# The report
# ------------------------------------------------------------------------------------------
def _label_baselines(out: Path, min_start_speed: float = 0.0) -> dict:
    """Two predictors from the validation labels alone, per horizon step: the majority class,
    and the class at the window's own sample held over the horizon ("held": it needs the label
    of now, which the models are not given, so it is a yardstick of how much the terrain changes
    within a horizon rather than a model), also over the turning windows."""
    from trainer.dataset import open_dataset
    from trainer.model import ModelConfig

    _, val, info = open_dataset(out / "data", progress=False)
    if min_start_speed:  # the windows the models were validated on
        val = val.moving(min_start_speed)
    h = info.horizon
    labels, now, turn_deg = val.horizon_labels()
    turn = turn_deg >= val.cfg.turn_deg  # NaN (no heading): not turning
    known = now >= 0  # the held class needs the window's own label (the models' windows need only the horizon's)
    held = labels[known] == now[known, None]
    return {"majority": [float(np.bincount(labels[:, i]).max() / len(labels)) for i in range(h)],
            "held": held.mean(0).tolist() if known.any() else None,
            "held_turn": held[turn[known]].mean(0).tolist() if turn[known].any() else None,
            "held_windows": int(known.sum()), "turn_windows": int(turn.sum()), "windows": len(labels),
            "turn_deg": float(val.cfg.turn_deg),
            "horizon_s": h * (info.sampling["step_s"] if info.sampling else ModelConfig.control_period_s)}


def _training_line(done: dict) -> list[str]:
    """Where and how the models trained, from their stage marks ("not recorded" for a training
    marked before the marks kept it; nothing when none was)."""
    how = {v: done.get(f"train-{v}", {}) for v in VARIANTS}

    def says(h: dict) -> str:
        if "torch_threads" not in h:
            return "not recorded"
        n = h["torch_threads"]
        threads = f"{n} torch thread{'s' if n > 1 else ''}"
        return f"on {h['device']}, " + (f"{h['jobs']} at a time, {threads} each" if h["jobs"] > 1 else f"one at a time, {threads}")

    said = {v: says(h) for v, h in how.items()}
    if set(said.values()) == {"not recorded"}:
        return []
    if len(set(said.values())) == 1:
        return [f"Trained {said['fusion']}.", ""]
    return ["Trained: " + "; ".join(f"{v} {s}" for v, s in said.items()) + ".", ""]


def _time_line(done: dict) -> list[str]:
    """How long the trainings and evaluations took, and how much they overlapped, from their
    stage marks (nothing for a run whose marks are from before they kept their start). A stage
    resumed by a rerun counts from the rerun's start."""
    train = [done.get(f"train-{v}", {}) for v in VARIANTS]
    evals = [done.get(f"eval-{p}-{w}", {}) for p in POLICIES for w in WORLDS]
    if not all("started_unix_s" in m for m in train + evals):
        return []
    t0, t1 = min(m["started_unix_s"] for m in train), max(m["at_unix_s"] for m in train)
    e0, e1 = min(m["started_unix_s"] for m in evals), max(m["at_unix_s"] for m in evals)
    col = done.get("collect", {})
    first = col["at_unix_s"] - col["wall_s"] if "wall_s" in col and not col.get("from") else None  # not for data taken from a run
    return ["Run time: the trainings took " + f"{(t1 - t0) / 60:.1f} min from the first start to the last end, the evaluations {(e1 - e0) / 60:.1f}"
            + (f" ({max(0.0, t1 - e0) / 60:.1f} of it beside a training)" if e0 < t1 else "")
            + (f"; {(e1 - first) / 60:.1f} min from the collection's start to the last evaluation's end" if first else "") + ".", ""]


def _not_engaged_line(results: dict) -> list[str]:
    """Episodes in which the board never took COMPANION mode: a fault of the stack, not of the
    policy, said beside the table whose means they lower (each counts as return 0)."""
    never = [f"{p} in {w} {results[(p, w)]['totals']['not_engaged']}" for w in WORLDS for p in POLICIES
             if results[(p, w)]["totals"].get("not_engaged")]
    if not never:
        return []
    return ["**Episodes that never engaged** (the board never took COMPANION mode; each counted as return 0): " + ", ".join(never) + ".", ""]


def paired_difference(a: list[dict], b: list[dict]) -> dict:
    """Two policies' returns over the same episodes (start pose and seed): the mean of the
    per-episode differences and its standard error. Paired, what a start pose gives every policy
    alike leaves the comparison (small profile, `test`: the standard error of fusion − ground 77,
    against 96 for the difference of the two means)."""
    def episode(e: dict) -> tuple:
        return e["seed"], tuple(e["start"])

    theirs = {episode(e): e["return"] for e in b}
    d = np.array([e["return"] - theirs[k] for e in a if (k := episode(e)) in theirs], float)
    se = float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) >= 2 else None  # fewer: no spread to tell
    return {"mean": float(d.mean()) if len(d) else None, "se": se, "episodes": len(d)}


def _paired_words(d: dict) -> str:
    if d["se"] is None:
        return f"{d['mean']:+.0f} (one episode: no standard error)" if d["episodes"] else "(no episodes in common)"
    return f"{d['mean']:+.0f} ± {d['se']:.0f}" + ("" if abs(d["mean"]) >= 2 * d["se"] else " (within 2 standard errors)")


def write_report(out: Path, profile_name: str, prof: Profile) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from trainer.evaluate import PAPER_TABLE_I, PAPER_TEST_SHARES, PLACES, SEEN_P, VIEW_HALF_DEG, collisions_seen, plot_shares
    from trainer.train import BLINDED_SUBSETS, exported_evaluation

    results = {(p, w): json.loads((out / "eval" / f"{p}-{w}.json").read_text()) for p in POLICIES for w in WORLDS}
    acc = {v: exported_evaluation(out / "runs" / v) for v in VARIANTS}
    base = _label_baselines(out, prof.min_start_speed)
    majority = base["majority"]
    st = json.loads((out / "state.json").read_text())["done"]
    # Per-horizon accuracy, the three variants in one figure (the paper's Fig. 6).
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), dpi=110)
    steps = np.arange(1, len(majority) + 1)
    for v, colour in zip(VARIANTS, ("#1f6fb4", "#2ca02c", "#d62728")):
        axes[0].plot(steps, acc[v]["horizon_accuracy"], "o-", color=colour, label=v)
        if acc[v].get("turn_horizon_accuracy"):
            axes[1].plot(steps, acc[v]["turn_horizon_accuracy"], "o-", color=colour, label=v)
    for ax, title in zip(axes, ("all validation windows", "windows turning by >= 45 degrees")):
        ax.plot(steps, majority, "k--", label="majority class")
        ax.set_xlabel("horizon step")
        ax.set_ylabel("accuracy")
        ax.set_title(title)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "horizon_accuracy.png")
    plt.close(fig)
    for w in WORLDS:
        plot_shares({p: results[(p, w)] for p in POLICIES}, out / f"terrain_shares_{w}.png", f"terrain traversed on policy, {w} world")
    # Table I and the rates.
    lines = [f"# Reproduction of the paper's simulation results ({profile_name} profile)", ""]
    lines += [f"Profile: {prof.samples:,} exploration samples, {prof.train_steps:,} training steps at batch 32, {prof.episodes} episodes "
              f"of up to {prof.episode_s:g} s per model and world, K = {prof.k} sequences per planning step"
              + (f" drawn by the '{prof.sampler}' sampler (the paper's: uniform per step)" if prof.sampler != "uniform" else "")
              + (f"; fusion trained with view dropout {prof.view_dropout:g}" if prof.view_dropout else "")
              + (f"; fusion's state layer {prof.fusion_state_fc} wide (ground's and air's 256)" if prof.fusion_state_fc != 256 else "")
              + (f"; fusion and air reading {prof.path_readout} channels of the aerial view along each sequence's path"
                 if prof.path_readout else "")
              + (f"; all three trained with a share {prof.mirror:g} of their samples mirrored left-right" if prof.mirror else "")
              + (f"; all three validated and exported as the moving average of their weights (decay {prof.ema_decay:g} per step)"
                 if prof.ema_decay else "")
              + (f"; all three trained and validated on the windows moving at {prof.min_start_speed:g} m/s or more at their "
                 "start" if prof.min_start_speed else "")
              + (f"; all three trained with class weights {prof.class_weights} ({', '.join(CLASS_NAMES)})" if prof.class_weights else "")
              + ("; collected without the board's proximity stop (exploration drives end in collisions)"
                 if not prof.collect_proximity_stop else "")
              + _patch_words(prof.aerial_patch)
              + ".", ""]
    lines += _training_line(st)
    lines += _time_line(st)
    if st.get("collect", {}).get("from"):
        lines += [f"Collection, labels and training windows taken from {st['collect']['from']} (`--data-from`), collected and "
                  "labelled as this profile collects and labels.", ""]
    lab = st.get("label", {}).get("agreement") or {}
    if prof.label_source == "truth":
        lines += ["Trained on the emulator's truth as labels (as the paper's simulation experiments were)"
                  + (f"; the self-supervised labels of the same drives agree with it on {100 * lab['non_obstacle_agreement']:.1f}% of "
                     f"non-obstacle steps, obstacle recall {100 * lab['obstacle_recall']:.1f}%." if lab else "."), ""]
    elif lab:
        lines += [f"Self-supervised labels: {100 * lab['non_obstacle_agreement']:.1f}% agreement with the emulator's truth on "
                  f"non-obstacle steps, obstacle recall {100 * lab['obstacle_recall']:.1f}%.", ""]
    lines += ["## Table I: average on-policy return (± std)", "", "| world | " + " | ".join(POLICIES) + " |",
              "|---|" + "---|" * len(POLICIES)]
    for w in WORLDS:
        lines.append(f"| {w} (ours) | " + " | ".join(f"{results[(p, w)]['totals']['return_mean']:.0f} ± {results[(p, w)]['totals']['return_std']:.0f}"
                                               for p in POLICIES) + " |")
        lines.append(f"| {w} (paper) | " + " | ".join(f"{PAPER_TABLE_I[w][p][0]:.0f} ± {PAPER_TABLE_I[w][p][1]:.0f}" for p in POLICIES) + " |")
    order_ok = {w: [results[(p, w)]["totals"]["return_mean"] for p in POLICIES] for w in WORLDS}
    lines += ["", "Order fusion > ground > air > random: " + ", ".join(
        f"{w} {'holds' if all(a > b for a, b in zip(order_ok[w], order_ok[w][1:])) else 'does not hold'}" for w in WORLDS), ""]
    lines += _not_engaged_line(results)
    paired = {w: {f"{a}-{b}": paired_difference(results[(a, w)]["episodes"], results[(b, w)]["episodes"])
                  for a, b in zip(POLICIES, POLICIES[1:])} for w in WORLDS}
    lines += ["Each neighbour in that order against the next, over the same start poses: the mean of the episodes' differences in "
              "return ± its standard error" + "".join(
                  f"; {w} " + ", ".join(f"{k.replace('-', ' − ')} {_paired_words(d)}" for k, d in paired[w].items()) for w in WORLDS) + ".", ""]
    max_ret = results[("fusion", "test")]["totals"]["max_return_per_episode"]
    lines += [f"(The most an episode can return is {max_ret}: {prof.episode_s:g} s at 6 Hz, 3 per step.)", ""]
    lines += ["## Terrain traversed on policy (% of steps)", "",
              "| world | policy | smooth | medium | rough | obstacle | steps under canopy / in grass | collisions | "
              "under canopy / in grass / in the open | ahead / to the side | seen coming / not | distance (m) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for w in WORLDS:
        for p in POLICIES:
            t = results[(p, w)]["totals"]
            s = t["class_shares"]
            where = t.get("collisions_where")  # evaluations before it was kept: not known
            places = " / ".join(str(where.get(k, 0)) for k in PLACES) if where is not None else ""
            ps = t.get("place_shares")  # evaluations before it was kept: not known
            driven = f"{100 * ps['canopy']:.1f} / {100 * ps['grass']:.1f}" if ps else ""
            sides = t.get("collisions_ahead_side")  # evaluations before it was kept: not known
            side = f"{sides['ahead']} / {sides['side']}" if sides else ""
            seen = collisions_seen(results[(p, w)]["episodes"])  # evaluations before it was kept: not known; random predicts nothing
            seen = f"{seen['seen']} / {seen['unseen']}" if seen and p != "random" else ""
            lines.append(f"| {w} | {p} | {100 * s['smooth']:.1f} | {100 * s['medium']:.1f} | {100 * s['rough']:.2f} | {100 * s['obstacle']:.2f} | "
                         f"{driven} | {t['collisions']}/{t['episodes']} | {places} | {side} | {seen} | "
                         f"{t['distance_m_mean']:.0f} |")
    fs, gs = results[("fusion", "test")]["totals"]["class_shares"], results[("ground", "test")]["totals"]["class_shares"]
    ratio = gs["rough"] / fs["rough"] if fs["rough"] > 0 else float("inf")
    lines += ["", f"Ahead / to the side: where a collision's contact was, seen from the footprint's centre: within {VIEW_HALF_DEG:g}° "
              "either side of the heading (the ground camera's half field of view) or further round (beside the vehicle: swept into "
              "while turning). Seen coming / not: whether in the second before the collision the planner chose a path on which the "
              f"model predicted an obstacle with probability {SEEN_P:g} or more at some step (the model saw it, but every way the planner "
              "tried looked blocked: cornered), or every path it chose looked clear (the model did not see the collision coming)."]
    lines += ["", f"Test world: fusion keeps {100 * fs['smooth']:.1f}% of steps on smooth terrain (paper {100 * PAPER_TEST_SHARES['fusion_smooth']:.0f}%), "
              f"{100 * fs['rough']:.2f}% on rough (paper {100 * PAPER_TEST_SHARES['fusion_rough']:.2f}%), against {100 * gs['rough']:.2f}% for "
              f"ground-only (paper {100 * PAPER_TEST_SHARES['ground_rough']:.2f}%): {ratio:.1f}x less rough (paper 6.1x).", ""]
    lines += ["## Validation accuracy over the horizon", "",
              "Each model as exported: the checkpoint of its lowest validation loss (training step in the last column).", "",
              "| model | mean | step 1 | step 6 | step 12 | turning windows (mean) | above majority at every step | obstacle recall | checkpoint |",
              "|---|---|---|---|---|---|---|---|---|"]
    for v in VARIANTS:
        a = acc[v]["horizon_accuracy"]
        ta = acc[v].get("turn_horizon_accuracy") or [float("nan")]
        recall = (acc[v].get("class_recall") or [None])[-1]  # the obstacle class is the last
        lines.append(f"| {v} | {100 * np.mean(a):.1f}% | {100 * a[0]:.1f}% | {100 * a[min(5, len(a) - 1)]:.1f}% | {100 * a[-1]:.1f}% | "
                     f"{100 * np.nanmean(ta):.1f}% | {'yes' if all(x > m for x, m in zip(a, majority)) else 'no'} | "
                     f"{'-' if recall is None else f'{100 * recall:.1f}%'} | {acc[v]['step']:,} |")
    lines.append(f"| majority class | {100 * np.mean(majority):.1f}% | {100 * majority[0]:.1f}% | {100 * majority[min(5, len(majority) - 1)]:.1f}% | "
                 f"{100 * majority[-1]:.1f}% | | | | |")
    held, held_turn = base["held"], base["held_turn"]
    if held is not None:
        lines.append(f"| current class held | {100 * np.mean(held):.1f}% | {100 * held[0]:.1f}% | {100 * held[min(5, len(held) - 1)]:.1f}% | "
                     f"{100 * held[-1]:.1f}% | {'-' if held_turn is None else f'{100 * np.mean(held_turn):.1f}%'} | | | |")
    lines += ["", f"Current class held: the label of the window's own sample taken for every step of its horizon (the "
              f"{base['held_windows']:,} windows whose own label is known). It needs the label of now, which the models are "
              f"not given; it says how often the terrain {base['horizon_s']:g} s ahead is the terrain of now. "
              f"{base['turn_windows']:,} of the {base['windows']:,} validation windows turn by {base['turn_deg']:g}° or more."]
    if all(acc[v].get("grass_windows") or acc[v].get("canopy_windows") for v in VARIANTS):
        lines += ["", "Where a view is blinded (the emulator's truth along each window's path): mean accuracy over the horizon.", "",
                  "| model | path through tall grass (hidden from the ground camera) | path under canopy (hidden from the aerial image) "
                  "| neither |", "|---|---|---|---|"]
        for v in VARIANTS:
            cells = [f"{100 * np.mean(acc[v][k + '_horizon_accuracy']):.1f}%" if acc[v].get(k + "_windows") else "-"
                     for k in BLINDED_SUBSETS]
            lines.append(f"| {v} | " + " | ".join(cells) + " |")
        lines.append("| windows | " + " | ".join(f"{acc['fusion'].get(k + '_windows', 0):,}" for k in BLINDED_SUBSETS) + " |")
    lines += ["", "![per-horizon accuracy](horizon_accuracy.png)", "", "![terrain shares, test](terrain_shares_test.png)",
              "![terrain shares, train](terrain_shares_train.png)", "", "![fusion in test](eval/trajectories-fusion-test.png)", ""]
    lines += ["Every number above comes from the files under this folder: `eval/*.json` (each episode, and a drive log per episode "
              "that `offroad log summary` recomputes), `runs/*/val_accuracy.json`, `labels/labels_report.json`, `state.json`."]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    summary = {"profile": profile_name, "table_i": {w: {p: results[(p, w)]["totals"]["return_mean"] for p in POLICIES} for w in WORLDS},
               "test_shares": {p: results[(p, "test")]["totals"]["class_shares"] for p in POLICIES},
               "place_shares": {w: {p: results[(p, w)]["totals"].get("place_shares") for p in POLICIES} for w in WORLDS},
               "horizon_accuracy": {v: acc[v]["horizon_accuracy"] for v in VARIANTS},
               "turn_horizon_accuracy": {v: acc[v].get("turn_horizon_accuracy") for v in VARIANTS},
               "class_recall": {v: acc[v].get("class_recall") for v in VARIANTS},
               "blinded_mean_accuracy": {v: {k: float(np.mean(acc[v][k + "_horizon_accuracy"])) for k in BLINDED_SUBSETS
                                             if acc[v].get(k + "_windows")} for v in VARIANTS}, "majority": majority,
               "current_class_held": base["held"], "current_class_held_turn": base["held_turn"],
               "rough_ratio_ground_over_fusion": ratio, "paired_return_difference": paired}
    (out / "report.json").write_text(json.dumps(summary, indent=2) + "\n")
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad reproduce", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="the run's folder (rerun with the same folder to continue)")
    ap.add_argument("--profile", choices=tuple(PROFILES), default="small")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--labels", choices=("imu", "truth"), default=None,
                    help="train on the IMU's self-supervised labels or the emulator's truth [the profile's: imu]")
    ap.add_argument("--class-weights", default=None,
                    help="per-class weights of the training loss for all three models, e.g. 1,1,1,4 (offroad train --class-weights) [none]")
    ap.add_argument("--mirror", type=float, default=None,
                    help="share of the training samples mirrored left-right, for all three models (offroad train --mirror) [the profile's]")
    ap.add_argument("--view-dropout", type=float, default=None,
                    help="share of the fusion model's training samples with one view's features zeroed (offroad train "
                         "--view-dropout) [the profile's]")
    ap.add_argument("--fusion-state-fc", type=int, default=None, metavar="N",
                    help="the width of the fusion model's state layer, between both views' features and the LSTM's initial "
                         "state (offroad train --state-fc-size) [the profile's]")
    ap.add_argument("--path-readout", type=int, default=None, metavar="R",
                    help="channels of the aerial view the fusion and air models read along each steering sequence's path "
                         "(offroad train --path-readout) [the profile's: 0, the paper's model]")
    ap.add_argument("--ema-decay", type=float, default=None, metavar="D",
                    help="validate and export each model as the moving average of its weights, this decay per step "
                         "(offroad train --ema-decay) [the profile's: 0, the weights as trained]")
    ap.add_argument("--min-start-speed", type=float, default=None, metavar="MPS",
                    help="train and validate all three models on the windows whose vehicle moves at least this fast at "
                         "their start (offroad train --min-start-speed-mps) [the profile's: 0, every window]")
    ap.add_argument("--proximity-stop", choices=("on", "off"), default=None,
                    help="the board's obstacle stop while collecting (offroad collect --proximity-stop) [the profile's: on]")
    ap.add_argument("--data-from", default=None, metavar="DIR",
                    help="take the maps, drives, labels and windows of an earlier run collected and labelled as this one "
                         "would be, instead of collecting again [none]")
    ap.add_argument("--train-jobs", type=int, default=None, metavar="N",
                    help=f"models trained at once, the cores shared between them [one per core, up to 3: {default_train_jobs()} here]")
    ap.add_argument("--torch-threads", type=int, default=None, metavar="N",
                    help="torch threads per training [the CPUs divided by --train-jobs]; the weights depend on it (docs/training.md)")
    ap.add_argument("--redo-eval", action="store_true",
                    help="evaluate the models again (after a change to the evaluation); the evaluations before are kept in "
                         "eval-before-TIME/ (an evaluating again that was interrupted goes on with what it evaluated)")
    ap.add_argument("--sampler", default=None,
                    help="the evaluations' planner sampler: uniform (the paper's), held, cem or mppi (offroad eval --sampler); "
                         "another on a run already evaluated needs --redo-eval [uniform; a run's own when continued]")
    ap.add_argument("--aerial-patch", choices=tuple(PATCHES), default=None,
                    help="the aerial patch cut at collection (offroad collect --aerial-patch): sim = the paper's simulated aerial "
                         "camera, field = the SPEC's [field; a run's own when continued]")
    ap.add_argument("--device", default="cpu",
                    help="where the models train: cpu, cuda, cuda:N or auto (offroad train --device) [cpu]")
    args = ap.parse_args(argv)
    for flag in ("train_jobs", "torch_threads"):
        if getattr(args, flag) is not None and getattr(args, flag) < 1:
            ap.error(f"--{flag.replace('_', '-')} must be at least 1")
    out = Path(args.out)
    from trainer.evaluate import EvalError, ensure_writable

    try:
        ensure_writable(out)
    except EvalError as e:
        print(f"offroad reproduce: {e}", file=sys.stderr)
        return 2
    try:
        stop = None if args.proximity_stop is None else args.proximity_stop == "on"
        report = reproduce(out, args.profile, args.seed, args.labels, args.class_weights, stop, args.mirror, args.view_dropout,
                           args.data_from and Path(args.data_from), args.train_jobs, args.device, args.torch_threads,
                           args.redo_eval, args.sampler, args.aerial_patch, args.fusion_state_fc, args.ema_decay,
                           args.path_readout, args.min_start_speed)
    except (ValueError, RuntimeError, OSError) as e:  # OSError: a full disk, say; rerun to continue once mended
        print(f"offroad reproduce: {e}", file=sys.stderr)
        return 2
    print(f"offroad reproduce: report in {report}")
    print(report.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
