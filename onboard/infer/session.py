"""The terrain model in ONNX Runtime, checked against the model contract at load.

    session = ModelSession(InferConfig("model.onnx", ModelExpectation(horizon=12)))
    probs = session.run(ground, aerial, actions)      # [K, H, C]

Load refuses (with a typed error from onboard.infer.errors) a file it cannot parse, a model that
breaks the contract (docs/model.md), and a model other than the configured one.
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np
import onnxruntime as ort

from onboard.aerial.patch import PatchSpec
from onboard.infer.config import InferConfig
from onboard.infer.errors import (
    InferenceInputError,
    InferenceOutputError,
    ModelContractError,
    ModelFileError,
    ModelMismatchError,
    ProviderError,
)

log = logging.getLogger(__name__)

META_PREFIX = "offroad."
ORT_PROVIDER_NAMES = {"tensorrt": "TensorrtExecutionProvider", "cuda": "CUDAExecutionProvider", "cpu": "CPUExecutionProvider"}
REQUIRED_META = ("format_version", "variant", "class_names", "horizon", "history", "image_size", "steer_max_rad",
                 "control_period_s", "dataset_hash", "git_revision")


@dataclass(frozen=True)
class ModelInfo:
    """The model's metadata properties, parsed (docs/model.md)."""

    format_version: int
    variant: str
    class_names: tuple[str, ...]
    horizon: int
    history: int
    image_hw: tuple[int, int]
    steer_max_rad: float
    control_period_s: float
    dataset_hash: str
    git_revision: str
    input_normalisation: str
    image_inputs: tuple[str, ...]
    raw: dict[str, str] = field(repr=False, default_factory=dict)
    # The aerial patch it expects (metadata `aerial_patch`; a model without it learnt from the
    # SPEC's); None for a model without the aerial view.
    aerial_patch: PatchSpec | None = None
    # What one prediction step is (metadata `sampling`, `step_m`): a control step or a distance
    # travelled, and its length in metres; a model without them: a control step, length unknown.
    sampling: str = "step"
    step_m: float | None = None

    @property
    def num_classes(self) -> int:
        return len(self.class_names)

    @property
    def channels(self) -> int:
        return 3 * self.history


def parse_metadata(path: str, props: dict[str, str]) -> ModelInfo:
    meta = {k.removeprefix(META_PREFIX): v for k, v in props.items() if k.startswith(META_PREFIX)}
    missing = [k for k in REQUIRED_META if k not in meta]
    if missing:
        raise ModelContractError(path, f"metadata lacks {', '.join(META_PREFIX + k for k in missing)} (not an offroad model?)")
    try:
        class_names = tuple(json.loads(meta["class_names"]))
        image_hw = tuple(int(v) for v in json.loads(meta["image_size"]))
        info = ModelInfo(
            format_version=int(meta["format_version"]), variant=meta["variant"],
            class_names=class_names, horizon=int(meta["horizon"]), history=int(meta["history"]),
            image_hw=image_hw,  # type: ignore[arg-type]
            steer_max_rad=float(meta["steer_max_rad"]), control_period_s=float(meta["control_period_s"]),
            dataset_hash=meta["dataset_hash"], git_revision=meta["git_revision"],
            input_normalisation=meta.get("input_normalisation", ""),
            image_inputs=tuple(n for n, use in (("ground", meta["variant"] in ("fusion", "ground")),
                                                ("aerial", meta["variant"] in ("fusion", "air"))) if use),
            raw=meta,
            aerial_patch=PatchSpec.from_meta(json.loads(meta["aerial_patch"]) if "aerial_patch" in meta else None, *image_hw)
            if meta["variant"] in ("fusion", "air") else None,
            sampling=meta.get("sampling", "step"),
            step_m=float(meta["step_m"]) if meta.get("step_m") else None,
        )
    except (ValueError, TypeError, json.JSONDecodeError) as e:
        raise ModelContractError(path, f"malformed metadata: {e}") from e
    if (len(info.image_hw) != 2 or len(info.class_names) < 2 or not all(isinstance(c, str) for c in info.class_names)
            or info.horizon < 1 or info.history < 1 or info.sampling not in ("step", "distance")
            or not 0 < info.control_period_s < math.inf or not 0 < info.steer_max_rad < math.inf
            or (info.step_m is not None and not 0 < info.step_m < math.inf)):
        raise ModelContractError(path, f"malformed metadata: classes {info.class_names}, horizon {info.horizon}, "
                                       f"history {info.history}, image size {info.image_hw}, sampling {info.sampling!r}, "
                                       f"period {info.control_period_s} s, step {info.step_m} m, full steering {info.steer_max_rad} rad")
    return info


class ModelSession:
    """One ONNX Runtime session for the contract's model, with per-call timing."""

    def __init__(self, config: InferConfig):
        self.config = config
        path = config.model_path
        data = self._read(path)
        self.providers, self.unavailable_providers = self._providers()
        so = ort.SessionOptions()
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        so.intra_op_num_threads = config.intra_op_threads
        so.inter_op_num_threads = config.inter_op_threads
        so.add_session_config_entry("session.intra_op.allow_spinning", "1" if config.allow_spinning else "0")
        so.add_session_config_entry("session.inter_op.allow_spinning", "1" if config.allow_spinning else "0")
        so.add_session_config_entry("session.force_spinning_stop", "1" if config.stop_spinning_between_calls else "0")
        so.log_severity_level = config.log_severity
        # metadata first (a cheap session on the CPU provider would parse the file twice): ONNX
        # Runtime parses the protobuf and builds the graph here; any failure means a bad file
        try:
            self._session = ort.InferenceSession(data, so, providers=self._provider_list(None))
        except Exception as e:  # noqa: BLE001 - ONNX Runtime raises several unrelated types for bad files
            raise ModelFileError(path, f"ONNX Runtime cannot load it ({type(e).__name__}: {str(e).strip()[:300]})") from e
        self.info = parse_metadata(path, self._session.get_modelmeta().custom_metadata_map)
        self._check_contract()
        self._check_expectation()
        if "tensorrt" in self.providers:  # TensorRT needs the shapes (from the metadata) for its profile
            self._session = ort.InferenceSession(data, so, providers=self._provider_list(self.info))
        self.active_providers = tuple(self._session.get_providers())
        self._timings_ms: deque[float] = deque(maxlen=config.timing_window)
        self.last_call_ms = float("nan")
        self.warmup_ms: list[float] = []
        self._warm_up()

    # ---------------------------------------------------------------- load

    @staticmethod
    def _read(path: str) -> bytes:
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as e:
            raise ModelFileError(path, f"cannot read it ({e.strerror or e})") from e
        if not data:
            raise ModelFileError(path, "empty file")
        return data

    def _providers(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        available = set(ort.get_available_providers())
        wanted = self.config.providers
        usable = tuple(p for p in wanted if ORT_PROVIDER_NAMES[p] in available)
        missing = tuple(p for p in wanted if p not in usable)
        if not usable:
            raise ProviderError(self.config.model_path, f"none of the providers {wanted} is in this ONNX Runtime build "
                                                        f"(it has {sorted(available)})")
        if self.config.require_first_provider and wanted[0] not in usable:
            raise ProviderError(self.config.model_path, f"required provider {wanted[0]!r} is not available")
        if missing:
            log.warning("execution providers %s unavailable, falling back to %s", missing, usable)
        return usable, missing

    def _provider_list(self, info: ModelInfo | None) -> list:
        out = []
        for p in self.providers:
            if p == "tensorrt":
                if info is None:
                    continue  # the first (metadata) load skips TensorRT: building an engine takes minutes
                out.append((ORT_PROVIDER_NAMES[p], self.config.tensorrt.provider_options(
                    info.horizon, info.image_inputs, info.channels, info.image_hw)))
            elif p == "cuda":
                out.append((ORT_PROVIDER_NAMES[p], self.config.cuda.provider_options()))
            else:
                out.append(ORT_PROVIDER_NAMES[p])
        if not any(p == "CPUExecutionProvider" or (isinstance(p, tuple) and p[0] == "CPUExecutionProvider") for p in out):
            out.append("CPUExecutionProvider")  # ops a GPU provider does not take fall back here
        return out

    def _check_contract(self) -> None:
        path, info = self.config.model_path, self.info
        if info.format_version not in self.config.expect.format_versions:
            raise ModelMismatchError(path, f"format version {info.format_version}, expected one of {self.config.expect.format_versions}")
        if info.variant not in ("fusion", "ground", "air"):
            raise ModelContractError(path, f"unknown variant {info.variant!r}")
        inputs = {i.name: i for i in self._session.get_inputs()}
        wanted = {*info.image_inputs, "actions"}
        if set(inputs) != wanted:
            missing, extra = sorted(wanted - set(inputs)), sorted(set(inputs) - wanted)
            raise ModelContractError(path, f"variant {info.variant!r} needs inputs {sorted(wanted)}; "
                                           f"missing {missing}, unexpected {extra}")
        for name in info.image_inputs:
            i = inputs[name]
            want = [1, info.channels, *info.image_hw]
            if i.type != "tensor(float)" or list(i.shape) != want:
                raise ModelContractError(path, f"input {name!r} is {i.type} {i.shape}, the contract says tensor(float) {want}")
        a = inputs["actions"]
        if a.type != "tensor(float)" or len(a.shape) != 2 or a.shape[1] != info.horizon:
            raise ModelContractError(path, f"input 'actions' is {a.type} {a.shape}, the contract says tensor(float) [K, {info.horizon}]")
        if isinstance(a.shape[0], int):
            raise ModelContractError(path, f"input 'actions' has a fixed K = {a.shape[0]}; K must be a dynamic dimension")
        outputs = self._session.get_outputs()
        if [o.name for o in outputs] != ["probs"]:
            raise ModelContractError(path, f"outputs are {[o.name for o in outputs]}, the contract says ['probs']")
        o = outputs[0]
        if o.type != "tensor(float)" or len(o.shape) != 3 or o.shape[1] != info.horizon or o.shape[2] != info.num_classes:
            raise ModelContractError(path, f"output 'probs' is {o.type} {o.shape}, the contract says "
                                           f"tensor(float) [K, {info.horizon}, {info.num_classes}]")

    def _check_expectation(self) -> None:
        path, info, exp = self.config.model_path, self.info, self.config.expect
        if info.variant not in exp.variants:
            raise ModelMismatchError(path, f"variant {info.variant!r}, expected one of {exp.variants}")
        if exp.class_names is not None and info.class_names != exp.class_names:
            raise ModelMismatchError(path, f"classes {list(info.class_names)}, expected {list(exp.class_names)}")
        if exp.horizon is not None and info.horizon != exp.horizon:
            raise ModelMismatchError(path, f"horizon {info.horizon}, expected {exp.horizon}")
        if info.history != exp.history:
            raise ModelMismatchError(path, f"history {info.history} frames, expected {exp.history}")
        if info.image_hw != exp.image_hw:
            raise ModelMismatchError(path, f"image size {list(info.image_hw)}, expected {list(exp.image_hw)}")
        if exp.steer_max_rad is not None and abs(info.steer_max_rad - exp.steer_max_rad) > 1e-3 * exp.steer_max_rad:
            raise ModelMismatchError(path, f"full steering {math.degrees(info.steer_max_rad):.1f} deg, this vehicle's is "
                                           f"{math.degrees(exp.steer_max_rad):.1f} deg: its actions would turn the wheels another way")
        # By distance, a step's time depends on the speed: the pilot checks the length instead.
        if (exp.control_period_s is not None and info.sampling == "step"
                and abs(info.control_period_s - exp.control_period_s) > 1e-3 * exp.control_period_s):
            raise ModelMismatchError(path, f"control period {info.control_period_s:.4g} s ({1 / info.control_period_s:.3g} Hz), "
                                           f"expected {exp.control_period_s:.4g} s ({1 / exp.control_period_s:.3g} Hz): "
                                           f"each of its steps predicts one control step")

    def _warm_up(self) -> None:
        if self.config.warmup_runs == 0:
            return
        rng = np.random.default_rng(0)
        img = np.full((1, self.info.channels, *self.info.image_hw), 0.5, np.float32)
        actions = rng.uniform(-1, 1, (self.config.warmup_k, self.info.horizon)).astype(np.float32)
        for _ in range(self.config.warmup_runs):
            t0 = time.perf_counter()
            try:
                self.run(img if "ground" in self.info.image_inputs else None, img if "aerial" in self.info.image_inputs else None, actions)
            except InferenceOutputError as e:  # a model that answers no probabilities is refused at load
                raise ModelContractError(self.config.model_path, f"at warm-up: {e}") from e
            self.warmup_ms.append((time.perf_counter() - t0) * 1e3)
        self._timings_ms.clear()

    # ---------------------------------------------------------------- run

    @property
    def horizon(self) -> int:
        return self.info.horizon

    @property
    def class_names(self) -> tuple[str, ...]:
        return self.info.class_names

    def feeds(self, ground: np.ndarray | None, aerial: np.ndarray | None, actions: np.ndarray) -> dict[str, np.ndarray]:
        info = self.info
        out = {}
        for name, x in (("ground", ground), ("aerial", aerial)):
            if name not in info.image_inputs:
                continue
            if x is None:
                raise InferenceInputError(f"the {info.variant!r} model needs the {name} images")
            x = np.asarray(x)
            if x.ndim == 3:  # one [3M, H, W] stack (onboard.camera.stack): the batch of 1 is implied
                x = x[None]
            if x.dtype != np.float32:
                raise InferenceInputError(f"{name} must be float32 in [0, 1], got {x.dtype}")
            if x.shape != (1, info.channels, *info.image_hw):
                raise InferenceInputError(f"{name} must be [1, {info.channels}, {info.image_hw[0]}, {info.image_hw[1]}], got {list(x.shape)}")
            out[name] = np.ascontiguousarray(x)
        a = np.asarray(actions)
        if a.dtype != np.float32 or a.ndim != 2 or a.shape[1] != info.horizon or a.shape[0] < 1:
            raise InferenceInputError(f"actions must be float32 [K >= 1, {info.horizon}], got {a.dtype} {list(a.shape)}")
        out["actions"] = np.ascontiguousarray(a)
        return out

    def run(self, ground: np.ndarray | None, aerial: np.ndarray | None, actions: np.ndarray) -> np.ndarray:
        """probs [K, H, C] for K steering sequences [K, H] from one image state (encoded once)."""
        feeds = self.feeds(ground, aerial, actions)
        t0 = time.perf_counter()
        probs = self._session.run(["probs"], feeds)[0]
        self.last_call_ms = (time.perf_counter() - t0) * 1e3
        self._timings_ms.append(self.last_call_ms)
        check_probs(probs, (len(actions), self.info.horizon, self.info.num_classes))
        return probs

    def stats(self) -> dict[str, float]:
        """Per-call wall time (ms) over the last `timing_window` calls."""
        t = np.asarray(self._timings_ms, float)
        if t.size == 0:
            return {"calls": 0}
        return {"calls": int(t.size), "median_ms": float(np.median(t)), "p99_ms": float(np.percentile(t, 99)),
                "max_ms": float(t.max()), "last_ms": self.last_call_ms}

    def describe(self) -> dict:
        return {"path": os.path.abspath(self.config.model_path), "variant": self.info.variant,
                "classes": list(self.info.class_names), "horizon": self.info.horizon,
                "dataset_hash": self.info.dataset_hash, "git_revision": self.info.git_revision,
                "aerial_patch": self.info.aerial_patch.to_meta() if self.info.aerial_patch else None,
                "steer_max_rad": self.info.steer_max_rad, "control_period_s": self.info.control_period_s,
                "sampling": self.info.sampling, "step_m": self.info.step_m,
                "providers": list(self.active_providers), "unavailable_providers": list(self.unavailable_providers),
                "intra_op_threads": self.config.intra_op_threads, "allow_spinning": self.config.allow_spinning,
                "stop_spinning_between_calls": self.config.stop_spinning_between_calls,
                "warmup_ms": self.warmup_ms}


# A softmax in float32 sums to 1 within about 1e-6; in float16 (TensorRT's fp16 engines) within
# about 2e-3 over 4 classes. 1e-2 still tells any output that is not a probability per class.
PROB_SUM_TOLERANCE = 1e-2


def check_probs(probs: np.ndarray, shape: tuple[int, int, int]) -> None:
    """Raise InferenceOutputError unless probs is [K, H, C] of finite probabilities: a NaN row
    would otherwise win or lose the planner's argmax at random and the vehicle drive on it."""
    if probs.shape != shape:
        raise InferenceOutputError(f"the model answered probs of shape {list(probs.shape)}, expected {list(shape)}")
    sums = probs.sum(-1)  # a NaN or infinite value makes its row's sum non-finite: one pass finds both
    if not np.isfinite(sums).all():
        raise InferenceOutputError(f"the model answered {int((~np.isfinite(probs)).sum())} non-finite probabilities")
    if probs.min() < 0.0 or np.abs(sums - 1.0).max() > PROB_SUM_TOLERANCE:
        raise InferenceOutputError("the model's probabilities are negative or do not sum to 1 over the classes")
