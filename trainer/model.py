"""The terrain-predictive network: p(terrain class at t+1..t+H | images, steering sequence).

Image state (M frames stacked as channels) -> one convolutional branch per view (ground,
aerial) -> concatenated features -> the LSTM's initial state (h0, c0); the steering sequence
a_t..a_{t+H-1} is the LSTM's input; a linear head and a softmax give the class
probabilities at each of the H steps (the paper's Fig. 2, after Kahn et al.'s GCG).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from typing import NamedTuple

import torch
import torch.nn.functional as F
from torch import nn

from onboard.aerial.patch import PatchSpec

VARIANTS = ("fusion", "ground", "air")
SAMPLINGS = ("step", "distance")  # how training samples are spaced: per control step, or by distance travelled

# The paper's convolutional block: (filters, kernel, stride), 'same' padding.
CONV_LAYERS: tuple[tuple[int, int, int], ...] = ((32, 8, 4), (64, 4, 2), (64, 4, 2), (64, 3, 1))

# LSTM hidden size N. The planner scores K = 4096 rollouts of H = 12 steps per control step on
# 2 CPU cores: per step a [K, N] x [N, 4N] recurrent matmul (8 K N^2 FLOPs, 94% of the call's
# FLOPs at N = 96) plus 5 transcendental gate functions per unit (O(K N)). The budget is 40 ms
# median / 60 ms p99 at K = 4096 and 12 ms at K = 1024. Measured with bench/planner.py (ONNX
# Runtime 1.32, 2 threads, quiet machine): N = 96 runs the full step in 32 ms median, 44 ms p99,
# 9.5 ms at K = 1024; N = 128 needs 46 ms median and 15 ms at K = 1024, over budget. The gate
# work grows with N and the matmuls with N^2, so the larger N would use the FLOPs better (2.0x
# vs 2.4x the time of a bare matmul of the same FLOPs) but does not fit the step; N = 64 fits
# easily but has under half the recurrent weights, to save ~10 ms the budget does not need. Hence 96.
DEFAULT_HIDDEN_SIZE = 96


def same_padding(size: int, kernel: int, stride: int) -> tuple[int, int]:
    """TensorFlow 'SAME' padding (the paper's implementation): output = ceil(size / stride),
    the odd pixel of padding goes after. Returns (before, after)."""
    out = -(-size // stride)
    total = max((out - 1) * stride + kernel - size, 0)
    return total // 2, total - total // 2


def conv_output_hw(image_hw: tuple[int, int]) -> tuple[int, int]:
    h, w = image_hw
    for _, _, stride in CONV_LAYERS:
        h, w = -(-h // stride), -(-w // stride)
    return h, w


def check_view_dropout(share: float) -> None:
    if not 0.0 <= share < 1.0:  # 1 would blind one view on every sample
        raise ValueError(f"--view-dropout {share}: a share of the fusion model's training samples, from 0 to below 1")


@dataclass(frozen=True)
class ModelConfig:
    variant: str = "fusion"  # fusion | ground | air
    class_names: tuple[str, ...] = ("smooth", "medium", "rough", "obstacle")  # index = label, 0 smoothest
    horizon: int = 12  # H: 12 in simulation, 16 in the field setup
    history: int = 4  # M frames per view, oldest first
    image_hw: tuple[int, int] = (72, 128)
    hidden_size: int = DEFAULT_HIDDEN_SIZE
    state_fc_size: int = 256  # hidden layer between the image features and (h0, c0)
    dropout: float = 0.0  # on the image features and the state layer; 0 disables
    # fusion only: the share of training samples whose ground or aerial features (one of the
    # two, at random) are zeroed. A fusion model trained without it leans on the ground view
    # and learns the aerial one only as far as it helps beside it, so where tall grass or
    # canopy hides the path from one view it predicts worse than the other view's model alone.
    view_dropout: float = 0.0
    # fusion and air: channels of the aerial view read where each step of the steering sequence
    # leads (dead-reckoned on the patch) and given to the LSTM beside that step's steering. 0: the
    # paper's model, where the LSTM must find the way from its initial state alone. On the paper
    # profile's data it learnt faster but ended no more accurate (docs/training.md), so it is off.
    path_readout: int = 0
    # (h0, c0) through tanh, in the range an LSTM's own state keeps. Unbounded, the image
    # features grow the initial state to |h0| ~ 5, |c0| ~ 8 within a few thousand steps: the
    # gates saturate, the recurrent term drowns the steering input ~100:1 and the prediction
    # stops depending on the actions, which is all the planner asks of it.
    bounded_state: bool = True
    steer_max_rad: float = math.radians(30.0)  # action +1 = this much right steering
    # One LSTM step = one step of the training data: a control step ("step"), or `step_m`
    # travelled ("distance", the paper's field sampling; control_period_s is then the time such
    # a step took at the speed driven). step_m: metres per step, None where the data did not say.
    control_period_s: float = 1.0 / 6.0
    sampling: str = "step"
    step_m: float | None = None
    # The aerial patches it learnt from: (width_m, length_m, ahead_m) of onboard.aerial.PatchSpec;
    # None: the SPEC's. The on-board stack must cut the same, so it travels in the metadata.
    aerial_patch_m: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise ValueError(f"variant must be one of {VARIANTS}, not {self.variant!r}")
        if len(self.class_names) < 2:
            raise ValueError("at least two classes are needed")
        if len(set(self.class_names)) != len(self.class_names):
            raise ValueError(f"class names repeat: {self.class_names}")
        if self.horizon < 1 or self.history < 1 or self.hidden_size < 1 or self.state_fc_size < 1:
            raise ValueError("horizon, history, hidden_size and state_fc_size must be positive")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), not {self.dropout}")
        check_view_dropout(self.view_dropout)
        if self.view_dropout > 0.0 and self.variant != "fusion":
            raise ValueError(f"view_dropout needs both views: the {self.variant!r} variant has one")
        if self.path_readout < 0 or (self.path_readout and not self.uses_aerial):
            raise ValueError(f"path_readout ({self.path_readout}) reads the aerial view: a count of channels, for fusion or air")
        if self.sampling not in SAMPLINGS:
            raise ValueError(f"sampling must be one of {SAMPLINGS}, not {self.sampling!r}")
        if not self.control_period_s > 0 or (self.step_m is not None and not self.step_m > 0):
            raise ValueError(f"control_period_s ({self.control_period_s}) and step_m ({self.step_m}) must be positive")
        if len(self.image_hw) != 2 or min(self.image_hw) < 1:
            raise ValueError(f"image_hw must be (height, width), not {self.image_hw}")
        # tuples survive a JSON round trip as lists; keep the dataclass hashable and comparable
        object.__setattr__(self, "class_names", tuple(self.class_names))
        object.__setattr__(self, "image_hw", tuple(int(v) for v in self.image_hw))
        if self.aerial_patch_m is not None:
            if len(self.aerial_patch_m) != 3:
                raise ValueError(f"aerial_patch_m must be (width_m, length_m, ahead_m), not {self.aerial_patch_m}")
            object.__setattr__(self, "aerial_patch_m", tuple(float(v) for v in self.aerial_patch_m))

    @property
    def num_classes(self) -> int:
        return len(self.class_names)

    @property
    def channels(self) -> int:
        return 3 * self.history  # RGB frames stacked: [f0.R, f0.G, f0.B, f1.R, ...]

    @property
    def uses_ground(self) -> bool:
        return self.variant in ("fusion", "ground")

    @property
    def uses_aerial(self) -> bool:
        return self.variant in ("fusion", "air")

    @property
    def patch_spec(self) -> PatchSpec:
        """The aerial patch geometry of aerial_patch_m: the SPEC's where it records none."""
        if self.aerial_patch_m is None:
            return PatchSpec()
        w, length, ahead = self.aerial_patch_m
        return PatchSpec(length_m=length, width_m=w, ahead_m=ahead)

    @staticmethod
    def patch_m(spec: PatchSpec) -> tuple[float, float, float] | None:
        """aerial_patch_m for a geometry: None for the SPEC's, so configs and checkpoints made
        before the geometry was recorded stay equal to those made after."""
        return None if spec == PatchSpec() else (spec.width_m, spec.length_m, spec.ahead_m)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["class_names"] = list(self.class_names)
        d["image_hw"] = list(self.image_hw)
        if self.aerial_patch_m is not None:
            d["aerial_patch_m"] = list(self.aerial_patch_m)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> ModelConfig:
        known = {f for f in cls.__dataclass_fields__}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown model config keys: {sorted(unknown)}")
        d = dict(d)
        d.setdefault("bounded_state", False)  # configs written before it existed had none
        return cls(**d)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)


def frames_to_input(frames: torch.Tensor, memory_format: torch.memory_format = torch.contiguous_format) -> torch.Tensor:
    """uint8 [B, M, 3, H, W] (oldest frame first) -> float32 [B, 3M, H, W] in [0, 1], channels
    [f0.R, f0.G, f0.B, f1.R, ...]: the model contract's input layout; memory_format, the order of
    its memory only (torch.channels_last for ConvBranch)."""
    if frames.dim() != 5 or frames.shape[2] != 3:
        raise ValueError(f"frames must be [B, M, 3, H, W], got {tuple(frames.shape)}")
    b, m, c, h, w = frames.shape
    x = frames.reshape(b, m * c, h, w).contiguous(memory_format=memory_format)
    return x.float().div_(255.0) if x.dtype == torch.uint8 else x.float()


class ConvBranch(nn.Module):
    """Four convolutions with ReLU, TF-'SAME' padding, flattened in (C, H, W) order.

    The activations run channels-last and a layer whose padding is the same on both sides pads
    inside its convolution (only the third layer's is uneven): the fusion model's training step
    at batch 32 takes 0.151 s instead of 0.178 on one thread of an AVX2 machine, the same
    arithmetic in another order (bench/train.py measures both layouts;
    bench/results/train_1thread.json). The layout is the tensors' memory order only: shapes,
    weights, checkpoints and the export are what they were."""

    memory_format = torch.channels_last  # torch.contiguous_format: the layout before (bench/train.py's baseline)

    def __init__(self, in_channels: int, image_hw: tuple[int, int]):
        super().__init__()
        self.convs = nn.ModuleList()
        self.pads: list[tuple[int, int, int, int]] = []  # (left, right, top, bottom) for F.pad
        h, w = image_hw
        c = in_channels
        for filters, kernel, stride in CONV_LAYERS:
            top, bottom = same_padding(h, kernel, stride)
            left, right = same_padding(w, kernel, stride)
            self.pads.append((left, right, top, bottom))
            self.convs.append(nn.Conv2d(c, filters, kernel, stride))
            h, w, c = -(-h // stride), -(-w // stride), filters
        self.out_features = c * h * w

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.features(x)[0]

    def features(self, x: torch.Tensor, keep: int | None = None) -> tuple[torch.Tensor, torch.Tensor | None]:
        """The flattened features, and the activation map after layer `keep` (0-based) if asked."""
        x = x.contiguous(memory_format=self.memory_format)
        kept = None
        for i, (conv, (left, right, top, bottom)) in enumerate(zip(self.convs, self.pads)):
            if left == right and top == bottom:  # no padded copy of the input
                x = F.conv2d(x, conv.weight, conv.bias, conv.stride, (top, left))
            else:
                x = conv(F.pad(x, (left, right, top, bottom)))
            x = F.relu(x)
            if i == keep:
                kept = x
        return x.flatten(1), kept


class State(NamedTuple):
    """What the images give the rollout: the LSTM's initial state, and the aerial map it reads
    along each path (path_readout; None without it)."""

    h0: torch.Tensor
    c0: torch.Tensor
    read_map: torch.Tensor | None = None


READOUT_LAYER = 1  # the convolution whose activation map path_readout reads (0-based)


class TerrainModel(nn.Module):
    """forward(ground, aerial, actions) -> logits [B, H, C]. Images are float32 [B, 3M, H, W]
    in [0, 1] (use frames_to_input for uint8 frame stacks); a branch the variant lacks takes None."""

    def __init__(self, config: ModelConfig):
        super().__init__()
        self.config = config
        n = config.hidden_size
        self.ground = ConvBranch(config.channels, config.image_hw) if config.uses_ground else None
        self.aerial = ConvBranch(config.channels, config.image_hw) if config.uses_aerial else None
        features = sum(b.out_features for b in (self.ground, self.aerial) if b is not None)
        self.dropout = nn.Dropout(config.dropout)
        self.state_fc = nn.Linear(features, config.state_fc_size)
        self.state_out = nn.Linear(config.state_fc_size, 2 * n)  # -> (h0, c0)
        self.lstm = nn.LSTM(input_size=1 + config.path_readout, hidden_size=n, batch_first=True)
        if config.path_readout:
            # read from the second layer's map (9 x 16 cells of 0.75 m x 1 m on the SPEC's patch):
            # the last one's 5 x 8 cells are as wide as the tightest turn (1 m radius)
            self.readout = nn.Conv2d(CONV_LAYERS[READOUT_LAYER][0], config.path_readout, 1)
            # the path dead-reckoned from the steering: per step ds metres on, the heading turning
            # by turn * tan(action * steer_max); started at the emulated vehicle's 2 m/s at 6 Hz
            # and 0.6 m wheelbase, and learnt (the servo's lag, the speed the data drove)
            ds = config.step_m or 2.0 * config.control_period_s
            self.path_ds_m = nn.Parameter(torch.tensor(ds))
            self.path_turn = nn.Parameter(torch.tensor(ds / 0.6))
        # torch draws every LSTM weight from U(+-1/sqrt(N)), a scale meant for N inputs; the
        # steering is one input, so its weights start at its own fan-in scale, U(+-1). At the
        # smaller scale the action path is learnt so slowly at lr 1e-4 that a model trained for
        # thousands of steps still predicts the same future for every steering sequence.
        nn.init.uniform_(self.lstm.weight_ih_l0, -1.0, 1.0)
        self.head = nn.Linear(n, config.num_classes)

    def encode(self, ground: torch.Tensor | None, aerial: torch.Tensor | None) -> State:
        """Images -> the LSTM's initial state (h0, c0), each [B, N], and with path_readout the
        aerial map the rollout reads its path from [B, R, h, w]."""
        parts, read_map = [], None
        for name, branch, x in (("ground", self.ground, ground), ("aerial", self.aerial, aerial)):
            if branch is None:
                continue
            if x is None:
                raise ValueError(f"variant {self.config.variant!r} needs the {name} images")
            keep = READOUT_LAYER if name == "aerial" and self.config.path_readout else None
            flat, kept = branch.features(x, keep)
            parts.append(flat)
            if kept is not None:
                read_map = self.readout(kept)
        if self.training and self.config.view_dropout > 0.0:
            parts, kept_views = self._drop_views(parts)
            if read_map is not None:  # a dropped aerial view is read from nowhere either
                read_map = read_map * kept_views[-1].to(read_map.dtype).view(-1, 1, 1, 1)
        z = self.dropout(torch.cat(parts, dim=1) if len(parts) > 1 else parts[0])
        z = self.dropout(F.relu(self.state_fc(z)))
        h0, c0 = self.state_out(z).chunk(2, dim=1)
        if self.config.bounded_state:
            h0, c0 = torch.tanh(h0), torch.tanh(c0)
        return State(h0, c0, read_map)

    def _drop_views(self, parts: list[torch.Tensor]) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
        """Zero one view's features, chosen at random, on a view_dropout share of the batch; and
        per view the samples that keep it."""
        b = parts[0].shape[0]
        dropped = torch.rand(b, device=parts[0].device) < self.config.view_dropout
        which = torch.randint(0, len(parts), (b,), device=parts[0].device)
        kept = [~(dropped & (which == i)) for i in range(len(parts))]
        return [p * k.to(p.dtype).unsqueeze(1) for p, k in zip(parts, kept)], kept

    def path_grid(self, actions: torch.Tensor) -> torch.Tensor:
        """actions [B, H] -> where each step ends on the aerial patch, in grid_sample's [-1, 1]
        coordinates [B, H, 2] (x across the patch, left to right; y along it, forward at the top)."""
        spec = self.config.patch_spec
        heading = torch.cumsum(torch.tan(actions * self.config.steer_max_rad) * self.path_turn, dim=1)  # + right
        forward = torch.cumsum(torch.cos(heading), dim=1) * self.path_ds_m
        right = torch.cumsum(torch.sin(heading), dim=1) * self.path_ds_m
        return torch.stack((right / (spec.width_m / 2), (spec.ahead_m - forward) / (spec.length_m / 2)), dim=-1)

    def path_features(self, read_map: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """The readout map [1 or B, R, h, w] sampled along each sequence's path -> [B, H, R];
        zero beyond the patch."""
        b, hz = actions.shape
        grid = self.path_grid(actions)
        shared = read_map.shape[0] == 1  # one image, every sequence: all paths in one sampling
        grid = grid.reshape(1, b * hz, 1, 2) if shared else grid.unsqueeze(2)
        out = F.grid_sample(read_map, grid, mode="bilinear", padding_mode="zeros", align_corners=False).squeeze(-1)
        return out.reshape(-1, b, hz).permute(1, 2, 0) if shared else out.permute(0, 2, 1)  # [1, R, B*H] | [B, R, H] -> [B, H, R]

    def rollout(self, state: State, actions: torch.Tensor) -> torch.Tensor:
        """The state (h0, c0 [B, N], or [1, N] shared by every sequence) and actions [B, H] -> logits [B, H, C]."""
        if actions.dim() != 2 or actions.shape[1] != self.config.horizon:
            raise ValueError(f"actions must be [B, {self.config.horizon}], got {tuple(actions.shape)}")
        b = actions.shape[0]
        h0 = state.h0.expand(b, -1).unsqueeze(0).contiguous()
        c0 = state.c0.expand(b, -1).unsqueeze(0).contiguous()
        x = actions.unsqueeze(-1)
        if state.read_map is not None:
            x = torch.cat((x, self.path_features(state.read_map, actions)), dim=-1)
        y, _ = self.lstm(x, (h0, c0))
        return self.head(y)

    def forward(self, ground: torch.Tensor | None, aerial: torch.Tensor | None, actions: torch.Tensor) -> torch.Tensor:
        return self.rollout(self.encode(ground, aerial), actions)

    @torch.no_grad()
    def plan_probs(self, ground: torch.Tensor | None, aerial: torch.Tensor | None, actions: torch.Tensor) -> torch.Tensor:
        """The contract's computation in torch: images [1, 3M, H, W] encoded once, K sequences
        [K, H] -> probs [K, H, C]. The reference the ONNX export is checked against."""
        return torch.softmax(self.rollout(self.encode(ground, aerial), actions), dim=-1)


def l2_penalty(model: nn.Module) -> torch.Tensor:
    """sum of squared weights (matrices and kernels; biases are not regularised)."""
    terms = [p.pow(2).sum() for name, p in model.named_parameters() if p.dim() > 1]
    return torch.stack(terms).sum()


@dataclass(frozen=True)
class FlopCount:
    """FLOPs of one planning call with K sequences: 2 per multiply-accumulate in the
    convolutions, the linear layers and the LSTM projections; 1 per elementwise operation
    (bias adds, gate nonlinearities, cell update, softmax terms), listed apart."""

    conv: int
    state_fc: int
    lstm_input: int
    lstm_recurrent: int
    head: int
    elementwise: int
    details: dict = field(default_factory=dict)

    @property
    def matmul_like(self) -> int:
        return self.conv + self.state_fc + self.lstm_input + self.lstm_recurrent + self.head

    @property
    def total(self) -> int:
        return self.matmul_like + self.elementwise


def count_flops(config: ModelConfig, k: int, encoder_batch: int = 1) -> FlopCount:
    """FLOPs of the planning graph: the encoder on `encoder_batch` image stacks (1 in the
    contract graph, K in the naive one), then K rollouts of H steps."""
    n, hz, c = config.hidden_size, config.horizon, config.num_classes
    branches = int(config.uses_ground) + int(config.uses_aerial)
    conv = 0
    h, w = config.image_hw
    cin = config.channels
    for filters, kernel, stride in CONV_LAYERS:
        h, w = -(-h // stride), -(-w // stride)
        conv += 2 * h * w * filters * cin * kernel * kernel
        cin = filters
    conv *= branches * encoder_batch
    features = branches * cin * h * w
    state_fc = 2 * encoder_batch * (features * config.state_fc_size + config.state_fc_size * 2 * n)
    lstm_input = 2 * k * hz * 4 * n * (1 + config.path_readout)  # the steering, and the path's readout channels
    lstm_recurrent = 2 * k * hz * n * 4 * n
    head = 2 * k * hz * n * c
    # per unit and step: 2 bias adds x 4 gates, 3 sigmoid + 2 tanh, 3 for the cell, 1 for h
    elementwise = k * hz * n * (8 + 5 + 3 + 1) + k * hz * c * 3  # softmax: exp, sum, divide
    if config.path_readout:  # dead reckoning (tan, cos, sin, 3 sums, 5 scalings) and bilinear sampling (4 corners)
        elementwise += k * hz * (11 + 8 * config.path_readout)
        rh, rw = config.image_hw
        for _, _, stride in CONV_LAYERS[:READOUT_LAYER + 1]:  # the readout layer's map
            rh, rw = -(-rh // stride), -(-rw // stride)
        conv += 2 * encoder_batch * rh * rw * CONV_LAYERS[READOUT_LAYER][0] * config.path_readout
    return FlopCount(conv, state_fc, lstm_input, lstm_recurrent, head, elementwise,
                     details={"k": k, "encoder_batch": encoder_batch, "hidden_size": n, "horizon": hz})
