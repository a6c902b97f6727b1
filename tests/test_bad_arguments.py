"""Every command refuses nonsense with the reason and exit code 2, before any work: counts,
durations and speeds out of range, ports past 65535, a world file that is not an object, an
output path that cannot be written (not a traceback, and not after the work is done)."""

from __future__ import annotations

import json

import pytest
from conftest import offroad_in_process


@pytest.mark.parametrize("args,said", [
    (["sim", "--world", "train", "--duration", "-1"], "--duration: must be more than 0"),
    (["sim", "--world", "train", "--speedup", "0"], "--speedup: must be more than 0"),
    (["sim", "--world", "train", "--cruise-speed", "nan"], "--cruise-speed: must be finite"),
    (["sim", "--world", "train", "--no-gcs", "--link", "udpin:0.0.0.0:99999"], "port 99999 is not in 1..65535"),
    (["sim", "--world", "train", "--no-gcs", "--no-peripherals", "--fault", "gps-glitch:at=-1,for=3"], "at= must be 0 or more"),
    (["onboard", "--record-only", "--throttle", "5"], "--throttle: must be in (0, 1]"),
    (["onboard", "--record-only", "--k", "0"], "--k: must be 1 or more"),
    (["collect", "--episode-s", "0", "--out", "{tmp}/c"], "--episode-s: must be more than 0"),
    (["label", "{tmp}", "--every-m", "0"], "--every-m: must be more than 0"),
    (["train", "--data", "synthetic:32", "--batch-size", "0", "--run-dir", "{tmp}/r"], "--batch-size must be 1 or more"),
    (["train", "--data", "synthetic:0", "--run-dir", "{tmp}/r"], "synthetic:N needs a whole number N of 4 or more"),
    (["train", "--data", "synthetic:32", "--device", "bogus", "--run-dir", "{tmp}/r"], "--device bogus: not a device"),
    (["export", "{tmp}/r", "--out", "{tmp}/m.onnx", "--rollout-chunk", "0"], "--rollout-chunk: must be 1 or more"),
    (["export", "{tmp}/r", "--out", "{tmp}/a-file/m.onnx"], "a-file is a file, so the folder cannot be made"),
    (["eval", "--policy", "random", "--json", "{tmp}/a-dir"], "is a folder, not a file"),
    (["eval", "--policy", "random", "--json", "{tmp}/e.json", "--k", "0"], "--k: must be 1 or more"),
    (["demo", "--out", "{tmp}/demo", "--episodes", "0"], "--episodes: must be 1 or more"),
    (["log", "estimator", "{tmp}/x.tlog", "--window", "5:1"], "before its END"),
])
def test_refused_with_the_reason(tmp_path, capsys, args, said):
    (tmp_path / "a-file").write_text("")
    (tmp_path / "a-dir").mkdir()
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    try:
        code, _, err = offroad_in_process(capsys, *args)
    except SystemExit as e:  # argparse's own refusal
        code, err = e.code, capsys.readouterr().err
    assert code == 2, err
    assert said in err and "Traceback" not in err, err


def test_a_world_file_that_is_not_an_object(tmp_path, capsys):
    for text, said in (("[1, 2]", "a world is a JSON object, not a list"), ('{"size_north_m": 50, "size_east_m": 50, "home": "x"}', "malformed world")):
        (tmp_path / "w.json").write_text(text)
        code, _, err = offroad_in_process(capsys, "sim", "--world", str(tmp_path / "w.json"), "--no-gcs", "--no-peripherals")
        assert code == 2 and said in err, err


def test_a_drive_whose_meta_is_not_an_object(tmp_path, capsys):
    drive = tmp_path / "drive"
    drive.mkdir()
    (drive / "meta.json").write_text(json.dumps([1]))
    code, _, err = offroad_in_process(capsys, "log", "summary", str(drive))
    assert code == 2 and "not an object" in err, err


def test_a_drive_whose_telemetry_is_a_folder(tmp_path, capsys):
    from onboard.recorder.drivelog import DriveLogWriter

    w = DriveLogWriter(tmp_path / "drive", {"source": "test"})
    w.close()
    (tmp_path / "drive" / "telemetry.tlog").unlink()
    (tmp_path / "drive" / "telemetry.tlog").mkdir()
    code, _, err = offroad_in_process(capsys, "log", "summary", str(tmp_path / "drive"))
    assert code == 2 and "telemetry.tlog is not a file" in err, err


def test_turn_accuracy_of_a_run_without_models(tmp_path, capsys):
    from tools.turn_accuracy import turn_accuracy

    (tmp_path / "run" / "runs").mkdir(parents=True)
    with pytest.raises(FileNotFoundError, match="no trained model"):
        turn_accuracy(tmp_path / "run", [0.0, 45.0, 180.0])


def test_an_output_file_is_tried_not_asked_of_its_permissions(tmp_path):
    """Root passes os.access anywhere: a file in /proc is refused because writing it was tried; a
    file that is there keeps its bytes, and one that was not is not left behind."""
    from protocol.argtypes import check_output_file

    with pytest.raises(ValueError, match="--json /proc/version: not writable"):
        check_output_file("/proc/version", "--json")
    kept = tmp_path / "kept.json"
    kept.write_text("{}")
    check_output_file(str(kept), "--json")
    check_output_file(str(tmp_path / "new" / "out.json"), "--json")
    check_output_file("/dev/null", "--json")
    assert kept.read_text() == "{}" and list((tmp_path / "new").iterdir()) == []


def test_a_reproduce_run_continues_only_with_its_own_seed(tmp_path, capsys):
    """Refused before any work (here before the check of the worlds its maps were made of, which
    refuses this folder too): the seed in profile.json; for a run from before it was kept there,
    its collection's; where neither says, the run goes on with a warning."""
    from dataclasses import asdict

    from trainer.reproduce import PROFILES

    out = tmp_path / "run"
    (out / "data").mkdir(parents=True)
    (out / "state.json").write_text(json.dumps({"done": {"maps": {"worlds": {"train": "other", "test": "other"}}}}))
    profile = {"name": "smoke", **asdict(PROFILES["smoke"])}
    args = ("reproduce", "--out", str(out), "--profile", "smoke", "--seed", "2")
    (out / "profile.json").write_text(json.dumps(profile | {"seed": 1}))
    code, _, err = offroad_in_process(capsys, *args)
    assert code == 2 and "holds a run made with --seed 1: pass it to continue the run, or use another --out for --seed 2" in err, err
    (out / "profile.json").write_text(json.dumps(profile))
    (out / "data" / "collect.json").write_text(json.dumps({"config": {"seed": 1}}))
    code, _, err = offroad_in_process(capsys, *args)
    assert code == 2 and "made with --seed 1" in err, err
    (out / "data" / "collect.json").unlink()
    code, said, err = offroad_in_process(capsys, *args)
    assert "do not record the seed it was made with" in said and code == 2 and "other versions of the worlds" in err, (said, err)
    assert sorted(p.name for p in out.iterdir()) == ["data", "profile.json", "state.json"]
    assert "seed" not in json.loads((out / "profile.json").read_text())  # nothing written before the refusal
