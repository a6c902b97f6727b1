"""Configuration of the model session: what model is expected, where it runs, how many threads."""

from __future__ import annotations

from dataclasses import dataclass, field

VARIANTS = ("fusion", "ground", "air")
PROVIDERS = ("tensorrt", "cuda", "cpu")


@dataclass(frozen=True)
class ModelExpectation:
    """What the daemon is built for; a model that differs is refused at load (ModelMismatchError).
    None means "any" for class_names and horizon."""

    variants: tuple[str, ...] = VARIANTS
    class_names: tuple[str, ...] | None = None
    horizon: int | None = None
    history: int = 4
    image_hw: tuple[int, int] = (72, 128)
    format_versions: tuple[int, ...] = (1,)
    # The period of the control loop that will run the model, for a model sampled per control
    # step (one LSTM step per control step): a model that learnt another step predicts another
    # stretch of ground per step. None: any. (A model sampled by distance: the pilot checks
    # the length of the steps the vehicle drives, PilotConfig.model_speed_mps.)
    control_period_s: float | None = None
    # The vehicle's full steering angle (MANUAL_CONTROL y = +-1000): a model's action +-1 must
    # mean the same wheel angle. None: any.
    steer_max_rad: float | None = None

    def __post_init__(self) -> None:
        bad = set(self.variants) - set(VARIANTS)
        if bad or not self.variants:
            raise ValueError(f"variants must be a non-empty subset of {VARIANTS}, got {self.variants}")
        object.__setattr__(self, "variants", tuple(self.variants))
        if self.class_names is not None:
            object.__setattr__(self, "class_names", tuple(self.class_names))
        object.__setattr__(self, "image_hw", tuple(int(v) for v in self.image_hw))


@dataclass(frozen=True)
class CudaOptions:
    device_id: int = 0
    gpu_mem_limit_bytes: int = 0  # 0: no limit
    cudnn_conv_algo_search: str = "HEURISTIC"  # EXHAUSTIVE re-tunes at every new K; HEURISTIC starts fast

    def provider_options(self) -> dict[str, str]:
        opts = {"device_id": str(self.device_id), "cudnn_conv_algo_search": self.cudnn_conv_algo_search,
                "arena_extend_strategy": "kSameAsRequested"}
        if self.gpu_mem_limit_bytes:
            opts["gpu_mem_limit"] = str(self.gpu_mem_limit_bytes)
        return opts


@dataclass(frozen=True)
class TensorRTOptions:
    device_id: int = 0
    fp16: bool = True  # Jetson GPUs run fp16 at twice the fp32 rate; re-check parity on the device
    engine_cache_dir: str = ""  # engines take minutes to build on a Jetson: cache them ("" = no cache)
    max_workspace_bytes: int = 1 << 30
    # the dynamic K dimension needs an optimisation profile: min / opt / max rollouts per call
    k_min: int = 1
    k_opt: int = 4096
    k_max: int = 4096

    def provider_options(self, horizon: int, image_inputs: tuple[str, ...], channels: int, image_hw: tuple[int, int]) -> dict[str, str]:
        def shapes(k: int) -> str:
            imgs = [f"{name}:1x{channels}x{image_hw[0]}x{image_hw[1]}" for name in image_inputs]
            return ",".join([*imgs, f"actions:{k}x{horizon}"])

        opts = {
            "device_id": str(self.device_id),
            "trt_fp16_enable": "1" if self.fp16 else "0",
            "trt_max_workspace_size": str(self.max_workspace_bytes),
            "trt_profile_min_shapes": shapes(self.k_min),
            "trt_profile_opt_shapes": shapes(self.k_opt),
            "trt_profile_max_shapes": shapes(self.k_max),
        }
        if self.engine_cache_dir:
            opts |= {"trt_engine_cache_enable": "1", "trt_engine_cache_path": self.engine_cache_dir}
        return opts


@dataclass(frozen=True)
class InferConfig:
    model_path: str
    expect: ModelExpectation = field(default_factory=ModelExpectation)
    # preference order; providers this ONNX Runtime build lacks are skipped (and reported), so
    # ("tensorrt", "cuda", "cpu") runs on a Jetson and on this CPU machine alike
    providers: tuple[str, ...] = ("cpu",)
    require_first_provider: bool = False  # refuse to start when the first choice is missing
    cuda: CudaOptions = field(default_factory=CudaOptions)
    tensorrt: TensorRTOptions = field(default_factory=TensorRTOptions)
    # One planning call is one chain of ops (encoder, then the LSTM chunks): the ops, not the
    # graph, are parallel, so inter-op threads gain nothing and intra-op threads should be the
    # cores the planner owns (2 here; leave the others to the estimator and the recorder).
    intra_op_threads: int = 2
    inter_op_threads: int = 1
    # Spinning: idle workers poll for work instead of sleeping. Within a call it saves a wake-up
    # per parallel section (in a VM a sleeping vCPU takes long to wake; bench/planner.py measures
    # the step with and without); between calls (6 Hz, ~140 ms idle) it would only burn the cores
    # the estimator, the camera and the recorder share. So: spin during a call, stop at its end.
    allow_spinning: bool = True
    stop_spinning_between_calls: bool = True  # ONNX Runtime's session.force_spinning_stop
    warmup_runs: int = 3  # first runs allocate arenas and pack weights (TensorRT: build the engine)
    warmup_k: int = 4096
    timing_window: int = 512  # per-call timings kept for stats()
    log_severity: int = 3  # ONNX Runtime's own log: 3 = errors only

    def __post_init__(self) -> None:
        bad = [p for p in self.providers if p not in PROVIDERS]
        if bad or not self.providers:
            raise ValueError(f"providers must be a non-empty sequence of {PROVIDERS}, got {self.providers}")
        object.__setattr__(self, "providers", tuple(self.providers))
        if self.intra_op_threads < 0 or self.inter_op_threads < 0:
            raise ValueError("thread counts must be >= 0 (0 = ONNX Runtime's default)")
        if self.warmup_runs < 0 or self.warmup_k < 1:
            raise ValueError("warmup_runs must be >= 0 and warmup_k >= 1")
